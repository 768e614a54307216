"""The point field's body rule from R3's volume: its discs lie in V, and the field stays sound."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stairkit.planner.kernels.body_axis import (
    axis_clear,
    axis_clear_reference,
    half_grid_disc_max,
    half_grid_disc_max_reference,
    point_body_rule,
)
from stairkit.planner.kernels.body_volume import volume_max_height_reference
from stairkit.planner.kernels.dense_field import dense_field_hops_reference
from stairkit.planner.kernels.dense_field_edges import grid_yaws
from stairkit.planner.kernels.dense_field_points import build_point_field
from stairkit.planner.kernels.distance_field import footable_cells
from stairkit.planner.offline.optimal_dense_kernel import POS_QUANTUM, YAW_QUANTUM
from tests.planner.maps import BOUNDS, HALF_LENGTH, HALF_WIDTH, PARAMS, RES, flat, with_band
from tests.planner.test_dense_field_points import GOAL, MAPS, assert_consistent

VOLUME = (float(PARAMS.r_b), float(PARAMS.z_b), float(PARAMS.body_ahead),
          float(PARAMS.body_behind))
TURN = 0.5 * max(float(BOUNDS[6]), float(BOUNDS[7])) + 1e-6

#: a post of 0.6 m in the way
POST = with_band(flat(2.4, 1.6), 1.1, 1.2, 0.6, 0.5, 0.9)


def _field(heights: np.ndarray, body: tuple[float, ...]):
    footable = footable_cells(heights, RES, HALF_WIDTH)
    return build_point_field(heights, footable, (0.0, 0.0), RES, POS_QUANTUM, YAW_QUANTUM,
                             BOUNDS, (HALF_LENGTH, HALF_WIDTH), GOAL[0], GOAL[1], body=body)


def test_the_half_grid_disc_maximum_equals_its_scan() -> None:
    rng = np.random.default_rng(3)
    high = rng.uniform(0.0, 1.0, (9, 11))
    high[2, 3] = np.inf  # an unknown cell
    for radius in (0.7, 1.0, 2.3, 3.49, 6.0):
        for base in ((0, 0), (1, 2)):
            fast = half_grid_disc_max(high, base, (2 * 9 - 2 * base[0], 2 * 11 - 2 * base[1]),
                                      radius)
            assert np.array_equal(fast, half_grid_disc_max_reference(
                high, base, fast.shape, radius)), (radius, base)


def test_every_disc_of_the_rule_lies_in_the_volume_of_every_heading_in_reach() -> None:
    # At random midpoints of the half grid, support yaw points and headings within the
    # turn, the exact volume's highest cell is at least each disc's (the rule only drops
    # steps R3 drops), and the axis discs reach cells the midpoint's disc does not.
    heights = np.random.default_rng(5).uniform(0.0, 1.0, (60, 70))
    yaws = grid_yaws(YAW_QUANTUM)
    shape = (2 * 61, 2 * 71)
    rule = point_body_rule(heights, (0.0, 0.0), RES, POS_QUANTUM, (0.0, 0.0), shape, yaws,
                           VOLUME[0], VOLUME[2], VOLUME[3], TURN)
    assert rule is not None
    mid_top, axis = rule
    assert axis.top.shape[0] == 5 and axis.shift.shape == (len(yaws), 5, 2)
    rng = np.random.default_rng(6)
    beyond = 0
    for _ in range(3000):
        my, mx = int(rng.integers(30, 92)), int(rng.integers(30, 112))
        a = int(rng.integers(len(yaws)))
        heading = float(yaws[a]) + rng.uniform(-TURN, TURN)
        exact = volume_max_height_reference(heights, 0.0, 0.0, RES, 0.5 * mx * POS_QUANTUM,
                                            0.5 * my * POS_QUANTUM, heading, VOLUME[0],
                                            VOLUME[2], VOLUME[3])
        assert mid_top[my, mx] <= exact
        tops = [axis.top[k, my + axis.shift[a, k, 0], mx + axis.shift[a, k, 1]]
                for k in range(axis.top.shape[0])]
        assert max(tops) <= exact
        assert axis_clear(axis, a, my, mx, max(tops) + 1e-9)
        assert not axis_clear_reference(axis, a, my, mx, max(tops))
        beyond += max(tops) > mid_top[my, mx]
    assert beyond > 300
    # off the map's cell corners the rule is not defined
    assert point_body_rule(heights, (0.01, 0.0), RES, POS_QUANTUM, (0.0, 0.0), shape, yaws,
                           VOLUME[0], VOLUME[2], VOLUME[3], TURN) is None


@pytest.mark.parametrize("name", ["wall", "post", "step", "treads"])
def test_the_volume_field_is_consistent_and_at_least_the_disc_field(name) -> None:
    # Every random lattice step R3's volume accepts is an edge (h(s) <= h(t) + 1); the
    # field only loses edges against the block rule's, and by a wall or a post it bounds
    # more, the start's too (10 against 8 steps beside the wall).
    heights = POST if name == "post" else MAPS[name]
    volume = _field(heights, VOLUME)
    disc = _field(heights, VOLUME[:2])
    assert assert_consistent(volume, heights, VOLUME, 13) > 600
    d_vol, d_disc = volume.dist, disc.dist
    assert ((d_disc >= 0) | (d_vol < 0)).all()  # no edge added
    assert ((d_vol < 0) | (d_disc < 0) | (d_vol >= d_disc)).all()
    higher = int(((d_disc >= 0) & ((d_vol > d_disc) | (d_vol < 0))).sum())
    if name in ("wall", "post"):
        assert higher > 10000, higher
    start = (0.4, 0.68, 0.0, 1)
    if name == "wall":
        assert (dense_field_hops_reference(volume, *start)
                > dense_field_hops_reference(disc, *start) >= 0)


def test_a_paper_body_reads_only_the_exact_midpoint_disc() -> None:
    # ahead = behind = 0 (the paper's B): no axis samples, and the exact disc at the
    # midpoints still bounds at least what the shrunk disc of the block rule does.
    heights = MAPS["wall"]
    paper = _field(heights, VOLUME[:2] + (0.0, 0.0))
    disc = _field(heights, VOLUME[:2])
    assert assert_consistent(paper, heights, VOLUME[:2] + (0.0, 0.0), 17) > 600
    assert ((paper.dist < 0) | (paper.dist >= disc.dist)).all()
    assert math.isfinite(float(paper.dist.max()))


def test_the_compiled_search_with_the_axis_rule_equals_its_twin(monkeypatch) -> None:
    # The point field's breadth-first search, run with the volume's rule on a small map
    # (coarse yaws, a small R2 box: the twin walks every edge; axis samples 0.03 and 0.06
    # ahead, 0.04 behind), equals its Python twin.
    import stairkit.planner.kernels.dense_field_points as module
    from stairkit.planner.kernels.dense_field import dense_bfs, dense_bfs_reference

    samples = []

    def both(*args):
        fast = dense_bfs(*args)
        assert np.array_equal(fast, dense_bfs_reference(*args))
        samples.append(args[-1].top.shape[0])
        return fast

    monkeypatch.setattr(module, "dense_bfs", both)
    heights = with_band(flat(0.8, 0.6), 0.5, 0.54, 0.6, 0.0, 0.3)  # a wall to pass by
    r2 = np.array([0.04, 0.06, 0.02, 0.02, 0.16, 0.16, 0.4, 0.4, 0.12])
    field = build_point_field(heights, footable_cells(heights, RES, 0.03), (0.0, 0.0), RES,
                              POS_QUANTUM, 0.4, r2, (0.04, 0.03), (0.7, 0.45), 0.06,
                              body=(0.12, 0.3, 0.06, 0.04))
    assert samples == [3] and (field.dist >= 0).sum() > 500 and field.dist.max() >= 6
