"""The dense stance field on the lattice's points: offsets, soundness on random lattice steps."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stairkit.planner.kernels.dense_field import build_dense_field, dense_field_hops_reference
from stairkit.planner.kernels.dense_field_edges import grid_yaws, step_rectangle
from stairkit.planner.kernels.dense_field_points import (
    build_point_field,
    on_points,
    point_footing,
    point_grid,
    point_offsets,
    point_offsets_reference,
)
from stairkit.planner.kernels.distance_field import footable_cells
from stairkit.planner.kernels.requirements import (
    LEFT,
    body_clear_reference,
    r1_footstep_ok_reference,
    r2_stance_ok_reference,
)
from stairkit.planner.offline.optimal_dense_kernel import POS_QUANTUM, YAW_QUANTUM
from tests.planner.maps import BOUNDS, HALF_LENGTH, HALF_WIDTH, PARAMS, RES, flat, with_band

BODY = (float(PARAMS.r_b), float(PARAMS.z_b))
GOAL = ((2.0, 0.8), 0.15)


def _wall(heights: np.ndarray, x: float, y_to: float) -> np.ndarray:
    return with_band(heights, x, x + 0.04, 1.0, 0.0, y_to)


MAPS = {
    "step": with_band(flat(2.4, 1.6), 1.2, 2.4, 0.12),
    "wall": _wall(flat(2.4, 1.6), 1.2, 1.2),
    "holes": with_band(with_band(flat(2.4, 1.6), 0.9, 1.0, -np.inf, 0.0, 1.0), 1.5, 1.56,
                       -np.inf),
    # treads of 0.30 m rising 0.12 m: forward steps of R2 (0.24 m) cannot climb them
    "treads": with_band(with_band(flat(2.4, 1.6), 1.2, 1.5, 0.12), 1.5, 2.4, 0.24),
}


def _points(heights: np.ndarray, body=BODY):
    footable = footable_cells(heights, RES, HALF_WIDTH)
    return build_point_field(heights, footable, (0.0, 0.0), RES, POS_QUANTUM, YAW_QUANTUM,
                             BOUNDS, (HALF_LENGTH, HALF_WIDTH), GOAL[0], GOAL[1], body=body)


def _blocks(heights: np.ndarray):
    footable = footable_cells(heights, RES, HALF_WIDTH)
    return build_dense_field(heights, footable, (0.0, 0.0), RES, 2, YAW_QUANTUM, BOUNDS,
                             (HALF_LENGTH, HALF_WIDTH), GOAL[0], GOAL[1], body=BODY,
                             start=(0.4, 0.675))


def _snap(v: float, q: float) -> float:
    return round(v / q) * q


def test_point_offsets_are_those_of_the_one_by_one_twin() -> None:
    for foot in (0, 1):
        rect = step_rectangle(BOUNDS, foot)
        for yaw in (*grid_yaws(YAW_QUANTUM)[::5], 0.0, math.pi / 4):
            fast = {tuple(o) for o in point_offsets(rect, float(yaw), POS_QUANTUM)}
            slow = set(point_offsets_reference(rect, float(yaw), POS_QUANTUM))
            assert fast == slow and len(fast) > 60


def test_the_points_are_the_snapped_poses_and_their_cells_are_r1s() -> None:
    heights = MAPS["step"]
    px, py, cx, cy = point_grid((0.0, 0.0), RES, heights.shape, POS_QUANTUM)
    rng = np.random.default_rng(2)
    for x in rng.uniform(0.0, 2.39, 300):
        sx = _snap(float(x), POS_QUANTUM)
        j = int(np.flatnonzero(px == sx)[0])  # the very float the lattice computes
        assert cx[j] == math.floor((sx - 0.0) / RES)
        assert on_points(POS_QUANTUM, YAW_QUANTUM, sx, sx, 0.0)
    assert not on_points(POS_QUANTUM, YAW_QUANTUM, 0.801, 0.8, 0.0)
    assert not on_points(POS_QUANTUM, YAW_QUANTUM, 0.8, 0.8, 0.05)
    assert len(py) == heights.shape[0] + 1


def random_lattice_steps(heights: np.ndarray, body: tuple[float, ...], n: int, seed: int):
    """Random steps between lattice poses passing R1 at both, R2 and R3's body ``body``.

    ``body``: (r_b, z_b, ahead, behind); yields (support, landing, support foot).
    """
    points = grid_yaws(YAW_QUANTUM)
    rng = np.random.default_rng(seed)
    ny, nx = heights.shape
    for _ in range(n):
        foot = int(rng.integers(2))
        s = np.array([_snap(rng.uniform(0.1, nx * RES - 0.1), POS_QUANTUM),
                      _snap(rng.uniform(0.1, ny * RES - 0.1), POS_QUANTUM), 0.0,
                      float(points[rng.integers(len(points))])])
        s[2] = heights[math.floor(s[1] / RES), math.floor(s[0] / RES)]
        if not r1_footstep_ok_reference(heights, 0.0, 0.0, RES, s[0], s[1], s[2], s[3],
                                        HALF_LENGTH, HALF_WIDTH):
            continue
        along = rng.uniform(-BOUNDS[0] - 0.01, BOUNDS[1] + 0.01)
        side = rng.uniform(BOUNDS[8] - BOUNDS[2] - 0.01, BOUNDS[8] + BOUNDS[3] + 0.01)
        side = -side if foot == LEFT else side
        turn = (-1.0 if foot == LEFT else 1.0) * rng.uniform(-BOUNDS[6], BOUNDS[7])
        c, sn = math.cos(s[3]), math.sin(s[3])
        t = np.array([_snap(s[0] + c * along - sn * side, POS_QUANTUM),
                      _snap(s[1] + sn * along + c * side, POS_QUANTUM), 0.0,
                      _snap((s[3] + turn + math.pi) % (2 * math.pi) - math.pi, YAW_QUANTUM)])
        if not (0 < t[0] < nx * RES and 0 < t[1] < ny * RES):
            continue
        t[2] = heights[math.floor(t[1] / RES), math.floor(t[0] / RES)]
        if (r1_footstep_ok_reference(heights, 0.0, 0.0, RES, t[0], t[1], t[2], t[3],
                                     HALF_LENGTH, HALF_WIDTH)
                and r2_stance_ok_reference(foot, s, t, BOUNDS)
                and body_clear_reference(heights, 0.0, 0.0, RES, s, t, body[1], body[0],
                                         body[2], body[3])):
            yield s, t, foot


def assert_consistent(field, heights: np.ndarray, body: tuple[float, ...], seed: int) -> int:
    """h(s) <= h(t) + 1 and h(s) >= 0 when h(t) >= 0 on random steps; returns their number."""
    checked = 0
    for s, t, foot in random_lattice_steps(heights, body, 15000, seed):
        hs = dense_field_hops_reference(field, s[0], s[1], s[3], foot)
        ht = dense_field_hops_reference(field, t[0], t[1], t[3], 1 - foot)
        if ht >= 0:
            assert 0 <= hs <= ht + 1, (s, t, hs, ht)
        elif math.hypot(t[0] - GOAL[0][0], t[1] - GOAL[0][1]) <= GOAL[1]:
            raise AssertionError(f"a goal pose {t} is not a seed")
        checked += 1
    return checked


@pytest.mark.parametrize("name", sorted(MAPS))
def test_every_random_lattice_step_that_passes_r1_r2_and_the_body_is_an_edge(name) -> None:
    # A step between two lattice poses (the landing snapped to the 2 cm / 0.1 rad grid, as
    # the dense lattice snaps it) passing R1 at both, R2 on the snapped poses and the body
    # cylinder keeps the field consistent: h(s) <= h(t) + 1, h(s) >= 0 when h(t) >= 0.
    heights = MAPS[name]
    assert assert_consistent(_points(heights), heights, BODY + (0.0, 0.0), 11) > 600


@pytest.mark.parametrize("name", sorted(MAPS))
def test_the_points_bound_at_least_the_blocks_and_more_on_treads(name) -> None:
    # Each edge of the point field is one of the block field's (no slack), so its bound is
    # at least the block field's at every lattice pose; on treads deeper than a forward
    # step plus the sole it is higher (the blocks' slack lets the feet climb facing ahead).
    heights = MAPS[name]
    pts, blk = _points(heights), _blocks(heights)
    rng = np.random.default_rng(4)
    points = grid_yaws(YAW_QUANTUM)
    higher = 0
    for _ in range(4000):
        x = _snap(rng.uniform(0.05, 2.35), POS_QUANTUM)
        y = _snap(rng.uniform(0.05, 1.55), POS_QUANTUM)
        yaw, foot = float(points[rng.integers(len(points))]), int(rng.integers(2))
        hp = dense_field_hops_reference(pts, x, y, yaw, foot)
        hb = dense_field_hops_reference(blk, x, y, yaw, foot)
        if hb < 0:
            continue
        assert hp < 0 or hp >= hb
        higher += hp > hb
    if name == "treads":
        assert higher > 100


@pytest.mark.parametrize("name", ["treads", "holes", "step"])
def test_the_sole_footing_holds_wherever_r1_does_and_is_tighter_than_the_cells(name) -> None:
    # point_footing is R1 at the point itself but for the tolerance: every lattice pose R1
    # accepts passes it; and it rejects poses the per-cell footing (centre anywhere in the
    # cell, yaw anywhere in its bin) lets through, next to the edges.
    heights = MAPS[name]
    px, py, cx, cy = point_grid((0.0, 0.0), RES, heights.shape, POS_QUANTUM)
    yaws = grid_yaws(YAW_QUANTUM)
    level = point_footing(heights, (0.0, 0.0), RES, POS_QUANTUM, yaws,
                          (HALF_LENGTH, HALF_WIDTH), px, py)
    assert level is not None and level.shape == (len(yaws), len(py), len(px))
    rng = np.random.default_rng(9)
    accepted = rejected = 0
    for _ in range(6000):
        r, p = int(rng.integers(len(px))), int(rng.integers(len(py)))
        b = int(rng.integers(len(yaws)))
        x, y, yaw = float(px[r]), float(py[p]), float(yaws[b])
        if not (0 <= cx[r] < heights.shape[1] and 0 <= cy[p] < heights.shape[0]):
            continue
        z = heights[cy[p], cx[r]]
        ok = r1_footstep_ok_reference(heights, 0.0, 0.0, RES, x, y, z, yaw, HALF_LENGTH,
                                      HALF_WIDTH)
        if ok:
            assert level[b, p, r], (x, y, yaw)
            accepted += 1
        elif level[b, p, r]:
            pass  # only the tolerance and the cells at the margin differ
        else:
            rejected += 1
    assert accepted > 1000 and rejected > 200
    # off the cell corners (a map corner off the grid) there is no such test
    assert point_footing(heights, (0.01, 0.0), RES, POS_QUANTUM, yaws,
                         (HALF_LENGTH, HALF_WIDTH), px, py) is None


def test_the_sole_footing_raises_the_bound_on_treads() -> None:
    heights = MAPS["treads"]
    field = _points(heights)
    footable = footable_cells(heights, RES, HALF_WIDTH)
    import stairkit.planner.kernels.dense_field_points as module

    keep = module.point_footing
    try:
        module.point_footing = lambda *a, **k: None  # the per-cell footing alone
        cells = build_point_field(heights, footable, (0.0, 0.0), RES, POS_QUANTUM,
                                  YAW_QUANTUM, BOUNDS, (HALF_LENGTH, HALF_WIDTH), GOAL[0],
                                  GOAL[1], body=BODY)
    finally:
        module.point_footing = keep
    start = (0.4, 0.68, 0.0, 1)
    assert dense_field_hops_reference(field, *start) > dense_field_hops_reference(cells, *start)
