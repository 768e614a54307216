"""The optimal planner's fine field (kernels/fine_field.py): kernels against their twins."""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.fine_field import fine_bfs, fine_bfs_reference, fine_hops_reference
from stairkit.planner.kernels.fine_footing import (
    fine_walk,
    fine_walk_reference,
    square_feasible_reference,
)
from stairkit.planner.kernels.fine_lattice import (
    EMPTY,
    exit_candidates,
    exit_candidates_reference,
    fine_edges,
    near_points,
)
from stairkit.planner.kernels.requirements import r1_footstep_ok_reference
from stairkit.planner.kernels.yaw_bins import yaw_bins
from stairkit.planner.offline.optimal import problem_field, run_optimal
from stairkit.planner.offline.optimal_checks import build_shortcuts
from stairkit.planner.offline.optimal_heuristic import lower_bound, problem_fine, problem_guides
from tests.planner.maps import HALF_LENGTH, HALF_WIDTH, PARAMS, RES, flat, problem, with_band

PRIMS = np.ascontiguousarray(PARAMS.primitives_right_support)
LEFT = np.ascontiguousarray(PARAMS.primitives_left_support)
TURNS = np.concatenate([PRIMS[:, 2], LEFT[:, 2]])


def _tread_map() -> np.ndarray:
    """A 0.30 m tread 0.15 m up between two floors (a 0.6 x 0.5 m map)."""
    return with_band(flat(0.6, 0.5), 0.2, 0.5, 0.15)


def test_near_points_are_the_turns_from_the_start_and_index_the_stance_bins() -> None:
    bins = yaw_bins(TURNS, 0.3)
    points, of_bin = near_points(TURNS, 0.3, 2, bins)
    assert len(points) == 5 and np.all(np.diff(points) > 0)
    assert np.allclose(sorted(points), sorted(((0.3 + 0.4 * np.arange(-2, 3) + math.pi)
                                              % (2 * math.pi)) - math.pi))
    assert sorted(of_bin[of_bin >= 0].tolist()) == list(range(5))
    for b in np.nonzero(of_bin >= 0)[0]:
        assert b % 2 == 0 and bins.points[b // 2] == points[of_bin[b]]


def test_footing_keeps_every_square_holding_a_footstep_that_passes_r1() -> None:
    heights = _tread_map()
    rng = np.random.default_rng(1)
    side = 0.01
    kept = 0
    for _ in range(400):
        yaw = float(rng.choice([0.0, 0.4, -0.8, 1.2]))
        x, y = rng.uniform(0.1, 0.5), rng.uniform(0.1, 0.4)
        z = float(heights[math.floor(y / RES), math.floor(x / RES)])
        qx = (math.floor(x / side) + 0.5) * side
        qy = (math.floor(y / side) + 0.5) * side
        feasible = square_feasible_reference(heights, 0.0, 0.0, RES, qx, qy, side, yaw,
                                             HALF_LENGTH, HALF_WIDTH, z, 3)
        if r1_footstep_ok_reference(heights, 0.0, 0.0, RES, x, y, z, yaw, HALF_LENGTH,
                                    HALF_WIDTH):
            assert feasible
            kept += 1
    assert kept > 20


def test_fine_walk_matches_its_twin_and_drops_headings_that_do_not_fit_the_tread() -> None:
    heights = _tread_map()
    footable = np.isfinite(heights)
    cuts = build_shortcuts(heights, RES, HALF_LENGTH, HALF_WIDTH, PARAMS.r_b, 0.36,
                           np.ones((2, *heights.shape), dtype=bool), np.zeros(1))
    points = np.array([-0.8, 0.0, 0.4, 1.6])
    walk = fine_walk(heights, footable, cuts.flat, 0.0, 0.0, RES, 2, points, HALF_LENGTH,
                     HALF_WIDTH, 3)
    assert np.array_equal(walk, fine_walk_reference(heights, footable, cuts.flat, 0.0, 0.0,
                                                    RES, 2, points, HALF_LENGTH, HALF_WIDTH,
                                                    3))
    on_tread = slice(20, 50)  # x in [0.2, 0.5): fine columns 20..49
    # yaw 0.4 spans 0.27 cos 0.4 + 0.15 sin 0.4 = 0.307 m along x: it never fits the tread
    assert not walk[2, 20:30, on_tread].any()
    assert walk[1, 20:30, on_tread].any() and walk[3, 20:30, on_tread].any()


def test_every_footstep_of_a_primitive_lands_in_a_listed_cell() -> None:
    bins = yaw_bins(TURNS, 0.0)
    points, _ = near_points(TURNS, 0.0, 3, bins)
    side = 0.01
    rows, starts, exits = fine_edges(points, PRIMS, LEFT, side, bins.points)
    n = len(points)
    rng = np.random.default_rng(2)
    for foot, prims in ((1, PRIMS), (0, LEFT)):
        for j in range(n):
            for dx, dy, dth in prims:
                turned = math.remainder(points[j] + dth, 2 * math.pi)
                to = [k for k in range(n) if abs(math.remainder(turned - points[k],
                                                                2 * math.pi)) < 1e-9]
                if not to:
                    assert any(e[0] == foot and e[1] == j for e in exits)
                    continue
                fj = (1 - foot) * n + to[0]
                listed = {(int(r[1]), int(r[2])) for r in rows[starts[fj]:starts[fj + 1]]
                          if r[0] == j}
                c, s = math.cos(points[j]), math.sin(points[j])
                for _ in range(5):
                    px, py = rng.uniform(0, side, 2)
                    x, y = px + c * dx - s * dy, py + s * dx + c * dy
                    assert (math.floor(y / side), math.floor(x / side)) in listed


def test_fine_bfs_and_exit_candidates_match_their_twins() -> None:
    rng = np.random.default_rng(3)
    npts, ny, nx = 3, 14, 16
    walk = rng.random((npts, ny, nx)) < 0.8
    hz = rng.choice([0.0, 0.1, 0.3], size=(ny, nx))
    seeds = np.zeros((ny, nx), dtype=bool)
    seeds[6:8, 13:15] = True
    points = np.array([-0.4, 0.0, 0.4])
    prims = np.array([[0.02, 0.02, 0.0], [0.03, 0.0, 0.4], [0.0, 0.03, -0.4]])
    rows, starts, exits = fine_edges(points, prims, prims, 0.01, np.array([-0.8, -0.4, 0.0,
                                                                            0.4, 0.8]))
    assert len(exits) > 0
    cdist = rng.integers(-1, 9, size=(2, 10, 4, 5)).astype(np.int16)
    args = (walk, exits, cdist, -0.01, 0.0, 0.04, 0.0, 0.0, 0.01)
    cand = exit_candidates(*args)
    assert np.array_equal(cand, exit_candidates_reference(*args))
    assert (cand < EMPTY).any()
    mid = np.where(rng.random((2 * ny, 2 * nx)) < 0.05, 1.0, -np.inf)
    got = fine_bfs(walk, hz, seeds, rows, starts, 0.16, 0.16, mid, 0.3, cand)
    assert np.array_equal(got, fine_bfs_reference(walk, hz, seeds, rows, starts, 0.16, 0.16,
                                                  mid, 0.3, cand))
    assert (got > 0).any() and (got < 0).any()


def test_fine_bound_reads_like_its_twin_and_tightens_the_heuristic_on_a_tread() -> None:
    heights = with_band(flat(2.4, 1.6), 1.0, 1.3, 0.15)
    pb = problem(heights, (2.0, 0.8), start_y=0.8)
    field = problem_field(pb)
    stance, cuts = problem_guides(pb, field)
    fine = problem_fine(pb, field, stance, cuts)
    best = run_optimal(pb)
    assert best.status == "found" and best.h0 <= best.steps
    from stairkit.planner.offline.optimal_heuristic import build_bounds

    coarse = build_bounds(field, stance)
    bounds = build_bounds(field, stance, fine)
    s0 = pb.start_support
    with_fine = lower_bound(bounds, s0[0], s0[1], s0[3], pb.support_foot, 0.0, 0.0, 0.0,
                            False)
    without = lower_bound(coarse, s0[0], s0[1], s0[3], pb.support_foot, 0.0, 0.0, 0.0, False)
    assert without < with_fine == best.h0
    rng = np.random.default_rng(4)
    for _ in range(200):
        x, y = rng.uniform(0, 2.4), rng.uniform(0, 1.6)
        b = int(rng.integers(0, 2 * len(stance.points)))
        foot = int(rng.integers(0, 2))
        from stairkit.planner.kernels.fine_field import fine_hops

        assert fine_hops(fine.dist, fine.of_bin, fine.x0, fine.y0, fine.side, b, x, y,
                         foot) == fine_hops_reference(fine, b, x, y, foot)
