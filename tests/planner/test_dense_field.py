"""The dense stance field: twin, soundness against random R2 steps, and what it proves."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stairkit.planner.kernels.dense_field import (
    build_dense_field,
    dense_bfs,
    dense_bfs_reference,
    dense_field_hops,
    dense_field_hops_reference,
)
from stairkit.planner.kernels.dense_field_edges import (
    block_offsets,
    block_offsets_reference,
    grid_yaws,
    offset_table,
    step_rectangle,
    turn_sources,
)
from stairkit.planner.kernels.distance_field import footable_cells
from stairkit.planner.kernels.requirements import (
    LEFT,
    body_clear_reference,
    r1_footstep_ok_reference,
    r2_stance_ok_reference,
)
from stairkit.planner.offline.optimal_dense_kernel import YAW_QUANTUM
from tests.planner.maps import BOUNDS, HALF_LENGTH, HALF_WIDTH, PARAMS, RES, flat, with_band

BODY = (float(PARAMS.r_b), float(PARAMS.z_b))


def _wall(heights: np.ndarray, x: float, y_to: float) -> np.ndarray:
    """A 4 cm wall 1 m high at x, from y = 0 to ``y_to`` (far above the body's base)."""
    return with_band(heights, x, x + 0.04, 1.0, 0.0, y_to)


MAPS = {
    "flat": flat(2.4, 1.6),
    "step": with_band(flat(2.4, 1.6), 1.2, 2.4, 0.12),
    "wall": _wall(flat(2.4, 1.6), 1.2, 1.2),
    "holes": with_band(with_band(flat(2.4, 1.6), 0.9, 1.0, -np.inf, 0.0, 1.0), 1.5, 1.56,
                       -np.inf),
}
GOAL = ((2.0, 0.8), 0.15)
#: Small maps for the twin (a Python search over every edge): a step and a wall, holes.
SMALL = {
    "step_wall": _wall(with_band(flat(1.2, 0.8), 0.8, 1.2, 0.12), 0.5, 0.5),
    "holes": with_band(with_band(flat(1.2, 0.8), 0.5, 0.6, -np.inf, 0.0, 0.5), 0.8, 0.86,
                       -np.inf),
}
SMALL_GOAL = ((1.0, 0.4), 0.1)


def _field(heights: np.ndarray, k: int = 2, body=BODY, goal=GOAL, start=(0.4, 0.675)):
    footable = footable_cells(heights, RES, HALF_WIDTH)
    return build_dense_field(heights, footable, (0.0, 0.0), RES, k, YAW_QUANTUM, BOUNDS,
                             (HALF_LENGTH, HALF_WIDTH), goal[0], goal[1], body=body,
                             start=start)


def test_the_yaw_grid_is_the_snapped_yaws() -> None:
    points = grid_yaws(YAW_QUANTUM)
    rng = np.random.default_rng(0)
    for yaw in rng.uniform(-math.pi, math.pi, 2000):
        snapped = round(yaw / YAW_QUANTUM) * YAW_QUANTUM
        assert np.min(np.abs(points - snapped)) == 0.0
    assert len(points) == 63 and np.all(np.diff(points) > 0)


@pytest.mark.parametrize("name", sorted(SMALL))
def test_compiled_search_matches_its_twin(name) -> None:
    heights = SMALL[name]
    field = _field(heights, k=3, goal=SMALL_GOAL, start=(0.2, 0.3))
    # the twin on the same inputs, rebuilt here from the field's parts
    points = grid_yaws(YAW_QUANTUM)
    rows, starts = offset_table(points, BOUNDS, 3 * RES)
    sources = turn_sources(points, BOUNDS)
    from stairkit.planner.kernels.body_axis import no_axis_rule
    from stairkit.planner.kernels.body_field import midpoint_floor
    from stairkit.planner.kernels.distance_field import coarse_blocks, goal_blocks
    from stairkit.planner.kernels.yaw_bins import YawBins
    from stairkit.planner.kernels.yaw_footing import bin_cell_offsets, block_walk, yaw_footable

    footable = footable_cells(heights, RES, HALF_WIDTH)
    sx, sy = field.sx, field.sy
    ny, nx = heights.shape
    pad_h = np.full((ny + sy, nx + sx), -np.inf)
    pad_h[sy:, sx:] = heights
    pad_f = np.zeros((ny + sy, nx + sx), dtype=bool)
    pad_f[sy:, sx:] = footable
    cells = yaw_footable(heights, footable, bin_cell_offsets(
        YawBins(points, 2 * len(points)), RES, HALF_LENGTH, HALF_WIDTH)[0::2])
    pad_c = np.zeros((len(points), ny + sy, nx + sx), dtype=bool)
    pad_c[:, sy:, sx:] = cells
    _, zmin, zmax = coarse_blocks(pad_h, pad_f, 3)
    walk = block_walk(pad_c, 3)
    x0, y0 = -sx * RES, -sy * RES
    seeds = goal_blocks(zmin.shape, x0, y0, 3 * RES, SMALL_GOAL[0], SMALL_GOAL[1])
    mid = midpoint_floor(heights, (0.0, 0.0), RES, x0, y0, 3 * RES,
                         (2 * zmin.shape[0], 2 * zmin.shape[1]), BODY[0])
    args = (walk, zmin, zmax, seeds, sources, rows, starts, 0.16 + 1e-6, 0.16 + 1e-6, mid,
            BODY[1], no_axis_rule(len(points)))
    twin = dense_bfs_reference(*args)
    assert np.array_equal(dense_bfs(*args), twin)
    assert np.array_equal(field.dist, twin)
    assert (twin >= 0).sum() > 1000 and twin.max() >= 4
    for x, y, yaw, foot in [(0.2, 0.3, 0.0, 1), (0.3, 0.6, 3 * YAW_QUANTUM, 0),
                            (0.77, 0.31, -12 * YAW_QUANTUM, 1), (0.5, 0.5, 0.05, 0)]:
        assert (dense_field_hops(field, x, y, yaw, foot)
                == dense_field_hops_reference(field, x, y, yaw, foot))


def _r2_offsets(rng: np.random.Generator, foot: int, n: int) -> np.ndarray:
    """(n, 2) landing offsets R2 admits from a support of ``foot``, in its frame (from the
    bounds themselves, not from the module's rectangle)."""
    along = rng.uniform(-BOUNDS[0], BOUNDS[1], n)
    side = rng.uniform(BOUNDS[8] - BOUNDS[2], BOUNDS[8] + BOUNDS[3], n)
    # corners and edges are where a narrowed rule would fail: a third of the samples there
    edge = rng.random(n) < 0.33
    along = np.where(edge & (rng.random(n) < 0.5), BOUNDS[1], along)
    side = np.where(edge & (rng.random(n) < 0.5), BOUNDS[8] + BOUNDS[3], side)
    return np.stack([along, side if foot != LEFT else -side], axis=1)


def test_block_offsets_hold_every_turned_offset_of_the_rectangle() -> None:
    rng = np.random.default_rng(1)
    side = 0.04
    for foot in (0, 1):
        rect = step_rectangle(BOUNDS, foot)
        for yaw in (0.0, 0.3, -1.7, 3.1):
            offs = {tuple(o) for o in block_offsets(rect, yaw, side)}
            c, s = math.cos(yaw), math.sin(yaw)
            p = rng.uniform(0.0, side, (3000, 2))
            d = _r2_offsets(rng, foot, 3000)
            q = p + np.stack([c * d[:, 0] - s * d[:, 1], s * d[:, 0] + c * d[:, 1]], axis=1)
            for qx, qy in q:
                assert (math.floor(qy / side), math.floor(qx / side)) in offs


def test_block_offsets_are_those_of_the_cell_by_cell_twin() -> None:
    for foot in (0, 1):
        rect = step_rectangle(BOUNDS, foot)
        for yaw in (*grid_yaws(YAW_QUANTUM)[::7], math.pi / 4, -math.pi / 2):
            for side in (0.02, 0.04, 0.06):
                fast = block_offsets(rect, float(yaw), side)
                assert len(fast) > 0
                np.testing.assert_array_equal(fast, block_offsets_reference(rect, float(yaw),
                                                                            side))


@pytest.mark.parametrize("name", ["step", "wall", "holes"])
def test_every_random_step_that_passes_r1_r2_and_the_body_is_an_edge(name) -> None:
    # A real step from support s to footstep t (R1 at both, R2, the body cylinder) must
    # keep the field consistent: h(s) <= h(t) + 1, and h(s) >= 0 when h(t) >= 0.
    heights = MAPS[name]
    field = _field(heights)
    points = grid_yaws(YAW_QUANTUM)
    rng = np.random.default_rng(7)
    ny, nx = heights.shape
    checked = 0
    for _ in range(12000):
        foot = int(rng.integers(2))
        s = np.array([rng.uniform(0.1, nx * RES - 0.1), rng.uniform(0.1, ny * RES - 0.1),
                      0.0, float(points[rng.integers(len(points))])])
        s[2] = heights[int(s[1] // RES), int(s[0] // RES)]
        if not r1_footstep_ok_reference(heights, 0.0, 0.0, RES, s[0], s[1], s[2], s[3],
                                        HALF_LENGTH, HALF_WIDTH):
            continue
        lx, ly = _r2_offsets(rng, foot, 1)[0]
        mirror = -1.0 if foot == LEFT else 1.0
        turn = mirror * rng.uniform(-BOUNDS[6], BOUNDS[7])
        yaw = round(((s[3] + turn + math.pi) % (2 * math.pi) - math.pi) / YAW_QUANTUM)
        c, sn = math.cos(s[3]), math.sin(s[3])
        t = np.array([s[0] + c * lx - sn * ly, s[1] + sn * lx + c * ly, 0.0,
                      yaw * YAW_QUANTUM])
        if not (0 < t[0] < nx * RES and 0 < t[1] < ny * RES):
            continue
        t[2] = heights[int(t[1] // RES), int(t[0] // RES)]
        if not (r1_footstep_ok_reference(heights, 0.0, 0.0, RES, t[0], t[1], t[2], t[3],
                                         HALF_LENGTH, HALF_WIDTH)
                and r2_stance_ok_reference(foot, s, t, BOUNDS)
                and body_clear_reference(heights, 0.0, 0.0, RES, s, t, BODY[1], BODY[0], 0.0,
                                             0.0)):
            continue
        hs = dense_field_hops_reference(field, s[0], s[1], s[3], foot)
        ht = dense_field_hops_reference(field, t[0], t[1], t[3], 1 - foot)
        if ht >= 0:
            assert 0 <= hs <= ht + 1, (s, t, hs, ht)
        checked += 1
    assert checked > 600


def test_walls_count_and_trenches_too_wide_for_a_step_are_proofs() -> None:
    start = (0.4, 0.675, 0.0, 1)
    open_h = dense_field_hops_reference(_field(MAPS["flat"]), *start)
    walled = dense_field_hops_reference(_field(MAPS["wall"]), *start)
    no_body = dense_field_hops_reference(_field(MAPS["wall"], body=None), *start)
    assert 0 < open_h < walled and no_body < walled  # the body may not pass over the wall
    narrow = with_band(flat(2.4, 1.6), 1.2, 1.3, -np.inf)
    wide = with_band(flat(2.4, 1.6), 1.2, 1.56, -np.inf)  # wider than R2's 0.32 m lateral
    assert dense_field_hops_reference(_field(narrow), *start) > open_h
    assert dense_field_hops_reference(_field(wide), *start) == -1
