"""The stance field (yaw bins, yaw footing, reversed catalogue edges) and its twins."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stairkit.planner.kernels.distance_field import block_of, footable_cells
from stairkit.planner.kernels.grid_cells import wrap_angle
from stairkit.planner.kernels.requirements import r1_footstep_ok_reference
from stairkit.planner.kernels.stance_field import (
    block_offsets,
    predecessor_table,
    stance_bfs,
    stance_bfs_reference,
    stance_hops,
    stance_hops_reference,
)
from stairkit.planner.kernels.yaw_bins import (
    arc_image,
    bin_arc,
    bin_of,
    bin_of_reference,
    yaw_bins,
)
from stairkit.planner.kernels.yaw_footing import (
    bin_cell_offsets,
    yaw_footable,
    yaw_footable_reference,
)
from stairkit.planner.offline.optimal import problem_field
from stairkit.planner.offline.optimal_checks import offsets_max, reach_max, square_reach
from stairkit.planner.offline.optimal_heuristic import problem_guides
from tests.planner.maps import HALF_LENGTH, HALF_WIDTH, PARAMS, flat, problem, with_band

PRIMS = np.ascontiguousarray(PARAMS.primitives_right_support)
TURNS = np.concatenate([PRIMS[:, 2], -PRIMS[:, 2]])


def _random_yaw_in(bins, b: int, rng: np.random.Generator) -> float:
    start, length = bin_arc(bins, b)
    if length == 0.0:
        return start
    return start + length * (1e-6 + (1 - 2e-6) * rng.random())


@pytest.mark.parametrize("turns", [TURNS, np.array([0.0, 0.25, -0.25, 0.1])])
def test_yaw_bins_hold_every_yaw_and_every_turn_lands_in_an_image(turns) -> None:
    rng = np.random.default_rng(0)
    bins = yaw_bins(turns, 0.3)
    assert bins.n_bins == 2 * len(bins.points) and np.all(np.diff(bins.points) > 0)
    for yaw in rng.uniform(-4, 4, 300).tolist() + bins.points.tolist():
        assert bin_of(bins.points, yaw) == bin_of_reference(bins, yaw)
    for b in range(bins.n_bins):
        for t in np.unique(turns):
            image = arc_image(bins, b, float(t))
            for _ in range(5):
                yaw = _random_yaw_in(bins, b, rng)
                assert bin_of(bins.points, yaw) == b
                assert bin_of(bins.points, yaw + t) in image


def test_the_robots_turns_are_counted_exactly_from_the_start_yaw() -> None:
    bins = yaw_bins(TURNS, 0.0)
    for j in range(-16, 17):  # every heading of up to 16 turns of 0.4 rad is a point
        b = bin_of(bins.points, wrap_angle(0.4 * j))
        assert b % 2 == 0
        assert arc_image(bins, b, 0.4) == [bin_of(bins.points, wrap_angle(0.4 * (j + 1)))]


def test_block_offsets_hold_every_footstep_a_primitive_places() -> None:
    rng = np.random.default_rng(1)
    bins = yaw_bins(TURNS, 0.0)
    side = 0.04
    for b in rng.choice(bins.n_bins, 12, replace=False):
        start, length = bin_arc(bins, int(b))
        for dx, dy, _ in PRIMS:
            offsets = set(block_offsets(dx, dy, start, length, side))
            for _ in range(20):
                px, py = rng.random(2) * side * (1 - 1e-9)
                yaw = _random_yaw_in(bins, int(b), rng)
                x = px + math.cos(yaw) * dx - math.sin(yaw) * dy
                y = py + math.sin(yaw) * dx + math.cos(yaw) * dy
                assert (math.floor(y / side), math.floor(x / side)) in offsets


def test_yaw_footing_is_necessary_for_r1_and_matches_its_twin() -> None:
    rng = np.random.default_rng(2)
    heights = flat(1.2, 1.0)
    heights = with_band(heights, 0.5, 0.72, 0.1)  # a 0.22 m beam across the map
    heights[rng.random(heights.shape) < 0.01] = -np.inf
    bins = yaw_bins(TURNS, 0.0)
    offsets = bin_cell_offsets(bins, 0.02, HALF_LENGTH, HALF_WIDTH)
    footable = footable_cells(heights, 0.02, HALF_WIDTH)
    cells = yaw_footable(heights, footable, offsets)
    assert np.array_equal(cells, yaw_footable_reference(heights, footable, offsets))
    passed = 0
    for _ in range(3000):
        x, y = rng.uniform(0.1, 1.1), rng.uniform(0.1, 0.9)
        yaw = float(rng.choice(bins.points)) if rng.random() < 0.5 else rng.uniform(-4, 4)
        iy, ix = math.floor(y / 0.02), math.floor(x / 0.02)
        if r1_footstep_ok_reference(heights, 0.0, 0.0, 0.02, x, y, float(heights[iy, ix]), yaw,
                                    HALF_LENGTH, HALF_WIDTH):
            passed += 1
            assert cells[bin_of(bins.points, yaw), iy, ix]
    assert passed > 100
    # the sole (0.27 m enlarged) fits the beam across (yaw 1.6 rad), not along it (yaw 0)
    beam = (slice(None), slice(25, 36))
    assert cells[bin_of(bins.points, 1.6)][beam].any() and not cells[0][beam].any()


def test_stance_bfs_matches_its_twin() -> None:
    rng = np.random.default_rng(3)
    bins = yaw_bins(TURNS, 0.0)
    walk = rng.random((bins.n_bins, 12, 14)) < 0.8
    z = np.round(rng.random((12, 14)) * 3) * 0.08
    seeds = np.zeros((12, 14), dtype=np.bool_)
    seeds[6, 7] = True
    left = np.ascontiguousarray(PARAMS.primitives_left_support)
    rows, starts = predecessor_table(bins, PRIMS, left, 0.04)
    mid = np.where(rng.random((24, 28)) < 0.15, 1.0, -np.inf)
    for mid_top, z_b in ((np.full((24, 28), -np.inf), 0.0), (mid, 0.3)):
        dist = stance_bfs(walk, z, z, seeds, rows, starts, 0.16, 0.16, mid_top, z_b)
        assert np.array_equal(dist, stance_bfs_reference(walk, z, z, seeds, rows, starts,
                                                         0.16, 0.16, mid_top, z_b))
        assert (dist > 2).any()
    # the body rule only drops edges: never a smaller distance, and some larger
    free = stance_bfs(walk, z, z, seeds, rows, starts, 0.16, 0.16, np.full((24, 28), -np.inf),
                      0.0)
    assert ((dist < 0) | ((free >= 0) & (dist >= free))).all()
    assert (dist != free).any()


def test_stance_field_bounds_the_steps_of_a_turn_and_reads_like_its_twin() -> None:
    pb = problem(flat(2.4, 1.6), (0.3, 0.8), start_x=1.6, start_y=0.8)
    field = problem_field(pb)
    stance, _ = problem_guides(pb, field)
    s = pb.start_support
    h = stance_hops_reference(stance, s[0], s[1], s[3], pb.support_foot)
    assert h == stance_hops(stance.dist, stance.x0, stance.y0, stance.side, stance.points,
                            s[0], s[1], s[3], pb.support_foot)
    # 1.3 m behind the robot: turning around takes 8 steps of 0.4 rad on top of the walk,
    # which the distance field (any direction, one hop per step) does not see
    hops = int(field.hops[block_of(field, s[0], s[1])])
    assert h >= hops + 4


def test_fast_reach_maximum_matches_its_twin() -> None:
    rng = np.random.default_rng(4)
    values = np.round(rng.random((40, 55)) * 3) * 0.1
    values[rng.random(values.shape) < 0.05] = -np.inf
    for radius in (0.05, 0.17, 0.53):
        for outside in (-np.inf, np.inf):
            assert np.array_equal(reach_max(values, 0.02, radius, outside),
                                  offsets_max(values, square_reach(0.02, radius), outside))
