"""Field-guided sampling and footstep adjustment: kernels against their twins, and behaviour."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stairkit.planner.kernels.adjust import (
    adjust_footstep,
    adjust_footstep_reference,
    adjust_offsets,
)
from stairkit.planner.kernels.distance_field import footable_cells, hop_offsets
from stairkit.planner.kernels.guide import (
    GOAL_REACHED,
    NO_LEVEL,
    descending_primitive,
    descending_primitive_reference,
    field_guide,
    guide_level,
    guide_level_reference,
    next_frontier,
    next_frontier_reference,
    sample_level,
    sample_level_reference,
    scan_frontier,
    tree_level,
)
from stairkit.planner.kernels.guide_field import guide_bfs, guide_bfs_reference, guide_hops
from stairkit.planner.kernels.requirements import r1_footstep_ok_reference, r2_stance_ok_reference
from stairkit.planner.kernels.rng import random_unit, seed_state
from stairkit.planner.kernels.sampling import sample_point, sample_point_reference
from stairkit.planner.offline.rrtstar import run_rrtstar, search_inputs
from tests.planner.maps import (
    BOUNDS as PARAMS_R2,
)
from tests.planner.maps import HALF_LENGTH, HALF_WIDTH, PARAMS, RES, flat, problem, with_band

#: 4 x 3 m: a 1.2 m wall 0.1 m thick across x = 2.0, open above y = 2.4.
WALL = with_band(flat(4.0, 3.0), 2.0, 2.1, 1.2, 0.0, 2.4)
#: 3 x 2 m floor with steps of 0.30 m treads and 0.15 m rises from x = 1.2.
STAIRS = flat(3.0, 2.0)
for _k in range(4):
    STAIRS = with_band(STAIRS, 1.2 + 0.3 * _k, 3.0, 0.15 * (_k + 1))


def _guide(heights, goal):
    hops, side = guide_hops(heights, (0.0, 0.0), RES, HALF_WIDTH, PARAMS.longest_step,
                            PARAMS.dz_plus, PARAMS.dz_minus, PARAMS.z_b, PARAMS.r_b, goal, 0.3)
    return field_guide(hops, (0.0, 0.0), side), hops


def test_guide_field_matches_its_twin_and_goes_round_a_wall_the_hops_jump() -> None:
    from stairkit.planner.kernels.distance_field import coarse_blocks
    from stairkit.planner.kernels.guide_field import body_top, goal_blocks

    k = 2
    side = k * RES
    walk, zmin, zmax = coarse_blocks(WALL, footable_cells(WALL, RES, HALF_WIDTH), k)
    top = body_top(WALL, RES, PARAMS.r_b - side / math.sqrt(2) - RES)
    seeds = goal_blocks(walk.shape, (0.0, 0.0), side, (3.5, 0.5), 0.3)
    args = (walk, zmin, zmax, seeds, hop_offsets(side, PARAMS.longest_step), 0.16, 0.16, top,
            k, PARAMS.z_b)
    np.testing.assert_array_equal(guide_bfs(*args), guide_bfs_reference(*args))
    guide, hops = _guide(WALL, (3.5, 0.5))
    # Straight through the wall is 5 steps at most; round its open end (y > 2.4) far more.
    near = guide_level_reference(guide, 1.6, 0.5)
    assert near > 2 * 1.9 / PARAMS.longest_step
    assert guide_level_reference(guide, 3.5, 0.5) == 0
    assert (hops[:58, 50:53] == -1).all()  # on and beside the wall: no footstep


def test_guide_levels_list_every_reachable_block_once_by_level() -> None:
    guide, hops = _guide(STAIRS, (2.7, 1.0))
    flat_hops = hops.reshape(-1)
    assert sorted(guide.order.tolist()) == np.flatnonzero(flat_hops >= 0).tolist()
    for level in range(len(guide.start) - 1):
        blocks = guide.order[guide.start[level]:guide.start[level + 1]]
        assert (flat_hops[blocks] == level).all()
    for x, y in [(0.3, 0.5), (1.35, 1.0), (5.0, 1.0), (-1.0, 0.0)]:
        assert guide_level(guide, x, y) == guide_level_reference(guide, x, y)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32), frontier=st.integers(0, 40),
       spread=st.sampled_from([0.0, 0.5, 2.0]))
def test_level_sampling_matches_its_twin_and_lands_beyond_the_frontier(seed, frontier,
                                                                       spread) -> None:
    guide, _ = _guide(STAIRS, (2.7, 1.0))
    rng = seed_state(seed)
    twin = rng.copy()
    for _ in range(10):
        got = sample_level(rng, guide, frontier, spread)
        want = sample_level_reference(lambda: random_unit(twin), guide, frontier, spread)
        assert got == want and rng[0] == twin[0]
        level = guide_level_reference(guide, *got)
        assert level >= 0
        if spread == 0.0:  # the level just below the frontier (or the highest one)
            top = len(guide.start) - 2
            assert level == min(max(frontier - 1, 0), top)


def test_field_draws_follow_the_field_bias_and_leave_the_paper_stream_alone() -> None:
    keys = {"field_bias": 0.6, "field_spread": 0.0, "field_k_mu": 0.0, "goal_bias": 0.0}
    pb = problem(STAIRS, goal=(2.7, 1.0), extra=keys)
    terrain, search = search_inputs(pb)
    rng = seed_state(7)
    twin = rng.copy()
    guided = 0
    for _ in range(2000):
        px, py, guided_draw = sample_point(rng, search, terrain, 6)
        want = sample_point_reference(lambda: random_unit(twin), (2.7, 1.0, 0.3), 0.0,
                                      pb.extent, pb.sample_cells, STAIRS.shape[1], (0.0, 0.0),
                                      RES, terrain.guide, (0.6, 0.0), 6)
        assert (px, py) == want
        if guided_draw and guide_level_reference(terrain.guide, px, py) == 5:
            guided += 1
    assert 0.55 < guided / 2000 < 0.7  # 0.6 plus the level's share of uniform samples
    # Without a known frontier (-1) no field draw is made: the stream is the plain one.
    rng, copy = seed_state(3), seed_state(3)
    assert sample_point(rng, search, terrain, -1)[:2] == (
        random_unit(copy) * 3.0, random_unit(copy) * 2.0)


@settings(max_examples=60, deadline=None)
@given(x=st.floats(0.2, 2.8), y=st.floats(0.2, 1.8), yaw=st.floats(-3.1, 3.1),
       u=st.floats(0.0, 0.999))
def test_descending_primitive_matches_its_twin_and_lands_lowest(x, y, yaw, u) -> None:
    guide, _ = _guide(STAIRS, (2.7, 1.0))
    prims = PARAMS.primitives_right_support
    k = descending_primitive(guide, prims, x, y, yaw, u)
    assert k == descending_primitive_reference(guide, prims, x, y, yaw, u)
    c, s = math.cos(yaw), math.sin(yaw)
    levels = [guide_level_reference(guide, x + c * dx - s * dy, y + s * dx + c * dy)
              for dx, dy, _ in prims]
    if any(lv >= 0 for lv in levels):
        assert levels[k] == min(lv for lv in levels if lv >= 0)


def test_tree_frontier_level_is_the_lowest_level_reached() -> None:
    pb = problem(STAIRS, goal=(2.7, 1.0))
    tree = run_rrtstar(pb, iterations=600, seed=1).tree
    guide = search_inputs(pb)[0].guide
    n = tree.n
    assert tree.counts[8] == tree_level(guide, tree.sup[:n], tree.alive[:n] | 1)
    assert tree.counts[8] >= 0  # no goal stance yet at 600 iterations
    assert tree_level(guide, tree.sup[:0], tree.alive[:0]) == NO_LEVEL


@settings(max_examples=60, deadline=None)
@given(x=st.floats(-0.5, 3.5), y=st.floats(-0.5, 2.5), frontier=st.integers(-2, 60))
def test_next_frontier_matches_its_twin_and_turns_the_guide_off_in_the_goal_disc(
        x, y, frontier) -> None:
    guide, _ = _guide(STAIRS, (2.7, 1.0))
    got = next_frontier(guide, frontier, x, y, 2.7, 1.0, 0.3)
    assert got == next_frontier_reference(guide, frontier, x, y, 2.7, 1.0, 0.3)
    if frontier < 0:
        assert got == frontier  # not tracked, or already off: stays so
    elif math.hypot(x - 2.7, y - 1.0) <= 0.3:
        assert got == GOAL_REACHED
    else:
        assert 0 <= got <= frontier


def test_guide_stops_steering_once_a_goal_stance_is_in_the_tree() -> None:
    # A goal stance switches the guide off for good: no field-guided draw after it, so the
    # rest of the run is the paper's uniform sampling improving the plan.
    pb = problem(WALL, goal=(3.5, 0.5))
    found = run_rrtstar(pb, iterations=3000, seed=1)
    assert found.success
    guide = search_inputs(pb)[0].guide
    tree = found.tree
    assert tree.counts[8] == GOAL_REACHED
    assert tree_level(guide, tree.sup[:tree.n], tree.alive[:tree.n],
                      (3.5, 0.5, 0.3)) == GOAL_REACHED
    # Continuing the tree keeps the guide off (the driver recomputes the frontier).
    more = run_rrtstar(pb, iterations=50, seed=2, tree=tree)
    assert more.tree.counts[8] == GOAL_REACHED and more.cost <= found.cost
    # From scratch (after a rewiring removed subtrees): the compiled scan and its twin agree,
    # and without a goal stance the frontier is the lowest level again.
    n, goal = tree.n, (3.5, 0.5, 0.3)
    assert scan_frontier(guide, tree.sup, tree.alive, n, *goal) == GOAL_REACHED
    away = (-5.0, -5.0, 0.1)  # a disc outside the map
    assert scan_frontier(guide, tree.sup, tree.alive, n, *away) == tree_level(
        guide, tree.sup[:n], tree.alive[:n], away) == tree_level(guide, tree.sup[:n],
                                                                 tree.alive[:n])


def test_adjust_offsets_are_ordered_and_bounded() -> None:
    offsets = adjust_offsets(0.06, 0.2, RES)
    assert offsets.shape == (7 * 7 * 5 - 1, 3)
    assert np.abs(offsets[:, :2]).max() == pytest.approx(0.06)
    assert np.abs(offsets[:, 2]).max() == pytest.approx(0.2)
    size = np.abs(offsets[:, :2]).sum(axis=1) / RES + np.abs(offsets[:, 2]) / 0.1
    assert (np.diff(np.round(size)) >= 0).all()
    assert adjust_offsets(0.0, 0.2, RES).shape == (0, 3)


@settings(max_examples=60, deadline=None)
@given(x=st.floats(1.0, 2.2), y=st.floats(0.6, 1.4), yaw=st.floats(-1.6, 1.6),
       quick=st.booleans())
def test_adjusted_footstep_matches_its_twin_and_satisfies_r1_and_r2(x, y, yaw, quick) -> None:
    offsets = adjust_offsets(0.06, 0.2, RES)
    sup = np.array([x - 0.1, y - 0.25, float(STAIRS[int((y - 0.25) / RES), int((x - 0.1) / RES)]),
                    yaw])
    footable = footable_cells(STAIRS, RES, HALF_WIDTH) if quick else np.zeros((0, 0), bool)
    found, ax, ay, az, ayaw = adjust_footstep(STAIRS, footable, 0.0, 0.0, RES, offsets,
                                              HALF_LENGTH, HALF_WIDTH, PARAMS_R2, 1, sup, x, y,
                                              yaw)
    want = adjust_footstep_reference(STAIRS, (0.0, 0.0), RES, offsets,
                                     (HALF_LENGTH, HALF_WIDTH), PARAMS_R2, 1, sup, (x, y, yaw))
    assert found == (want is not None)
    if found:
        assert (ax, ay, az, ayaw) == pytest.approx(want, abs=1e-12)
        assert r1_footstep_ok_reference(STAIRS, 0.0, 0.0, RES, ax, ay, az, ayaw, HALF_LENGTH,
                                        HALF_WIDTH)
        assert r2_stance_ok_reference(1, sup, np.array([ax, ay, az, ayaw]), PARAMS_R2)


def test_adjustment_lands_more_candidates_on_treads() -> None:
    base = {"field_bias": 0.0, "goal_bias": 0.0}
    plain = run_rrtstar(problem(STAIRS, goal=(2.7, 1.0), extra={**base, "adjust_shift": 0.0}),
                        iterations=1500, seed=2)
    adjusted = run_rrtstar(problem(STAIRS, goal=(2.7, 1.0), extra=base), iterations=1500,
                           seed=2)
    assert adjusted.rejections["R1"] < plain.rejections["R1"]
    assert adjusted.tree.sup[:adjusted.tree.n, 2].max() > plain.tree.sup[:plain.tree.n, 2].max()



@settings(max_examples=80, deadline=None)
@given(x=st.floats(0.2, 2.8), y=st.floats(0.2, 1.8), yaw=st.floats(-3.1, 3.1),
       noise=st.sampled_from([0.0, 4e-7]))
def test_quick_r1_test_never_rejects_a_footstep_r1_accepts(x, y, yaw, noise) -> None:
    from stairkit.planner.kernels.adjust import footable_within_tolerance, sole_may_fit
    from stairkit.planner.kernels.requirements import height_at_point_reference

    heights = STAIRS + np.float32(noise) * (np.arange(STAIRS.size) % 3).reshape(STAIRS.shape)
    heights = heights.astype(np.float32)
    footable = footable_within_tolerance(heights, RES, HALF_WIDTH)
    z = height_at_point_reference(heights, 0.0, 0.0, RES, x, y)
    if r1_footstep_ok_reference(heights, 0.0, 0.0, RES, x, y, z, yaw, HALF_LENGTH, HALF_WIDTH):
        assert sole_may_fit(footable, heights, 0.0, 0.0, RES, x, y, z, yaw, HALF_LENGTH,
                            HALF_WIDTH)
