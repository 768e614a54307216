"""Sensor-based planner of §4.3: on-line z/R1 twin, tree reuse, update, retrieval, fallback."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from stairkit.errors import PlannerError
from stairkit.maps import ElevationMap
from stairkit.planner.checker import check_plan
from stairkit.planner.kernels.expand import FLAG_UNKNOWN
from stairkit.planner.kernels.known_cells import (
    Z_KNOWN,
    Z_UNKNOWN,
    Z_VIOLATED,
    footstep_height,
    footstep_height_reference,
)
from stairkit.planner.online.clearance import with_apex_margin
from stairkit.planner.online.kernel import preorder
from stairkit.planner.online.margin import dilate_known
from stairkit.planner.online.planner import OnlineParams, OnlinePlanner, Stance
from stairkit.robot.params import PlannerParams
from tests.planner.maps import FOOT, HALF_LENGTH, HALF_WIDTH, PARAMS, RES, ROBOT, flat, with_band

ONLINE = ROBOT.online.planner
MARGIN = 0.1  # body margin of the margin tests (body_reach - r_b; robot.yaml: 0.34 - 0.25)
START = Stance(np.array([0.4, 1.125, 0.0, 0.0]), np.array([0.4, 0.875, 0.0, 0.0]), 1)
GOAL = ((2.4, 1.0), 0.3)


def planner(heights: np.ndarray, online: OnlineParams = ONLINE,
            params: PlannerParams = PARAMS) -> OnlinePlanner:
    return OnlinePlanner(params, online, FOOT, (0.0, 0.0), heights.shape, RES, GOAL[0],
                         GOAL[1], seed=0)


def snapshot(heights: np.ndarray) -> ElevationMap:
    return ElevationMap(heights, np.zeros(2), RES)


def unknown_beyond(heights: np.ndarray, x: float) -> np.ndarray:
    out = heights.copy()
    out[:, round(x / RES):] = np.nan
    return out


def next_stance(plan) -> Stance:  # type: ignore[no-untyped-def]
    return Stance(plan.poses[1], plan.poses[2], plan.first_foot)


def _random_map(rng: np.random.Generator) -> tuple[np.ndarray, float]:
    """A 0.6 m map at one level with up to three rectangles of unknown, holes or steps."""
    base = float(rng.choice([0.0, 0.08]))
    heights = np.full((30, 30), base, dtype=np.float32)
    for _ in range(rng.integers(0, 4)):
        iy, ix = rng.integers(0, 30, size=2)
        dy, dx = rng.integers(1, 15, size=2)
        heights[iy:iy + dy, ix:ix + dx] = rng.choice([np.nan, np.nan, 0.08, 0.01, -np.inf])
    if rng.random() < 0.3:
        heights += rng.uniform(-0.005, 0.005, heights.shape).astype(np.float32)
    return heights, base


def test_footstep_height_matches_its_twin_on_random_maps() -> None:
    rng = np.random.default_rng(3)
    seen = set()
    for _ in range(400):
        heights, base = _random_map(rng)
        x, y = rng.uniform(0.2, 0.4, size=2)
        yaw = rng.uniform(-np.pi, np.pi)
        args = (heights, 0.0, 0.0, RES, x, y, yaw, HALF_LENGTH, HALF_WIDTH, 0.9, 0.02, base)
        fast, slow = footstep_height(*args), footstep_height_reference(*args)
        assert fast[1] == slow[1]
        seen.add(fast[1])
        if fast[1] != Z_VIOLATED:
            assert fast[0] == pytest.approx(slow[0], abs=1e-6)
    assert seen == {Z_KNOWN, Z_UNKNOWN, Z_VIOLATED}


def test_footstep_height_rules() -> None:
    heights = flat(1.0, 1.0)
    args = (0.0, 0.0, RES, 0.5, 0.5, 0.0, HALF_LENGTH, HALF_WIDTH, 0.9, 0.02)
    assert footstep_height(heights, *args, 0.3) == (0.0, Z_KNOWN)
    noisy = heights + np.float32(0.015) * (np.arange(heights.size) % 2).reshape(heights.shape)
    z, status = footstep_height(noisy.astype(np.float32), *args, 0.3)
    assert status == Z_KNOWN and 0.0 < z < 0.015
    half = unknown_beyond(heights, 0.5)
    assert footstep_height(half, *args, 0.0) == (0.0, Z_UNKNOWN)
    assert footstep_height(half, *args, 0.05)[1] == Z_VIOLATED  # known cells at 0, z = 0.05
    hole = heights.copy()
    hole[25, 25] = -np.inf
    assert footstep_height(hole, *args, 0.0)[1] == Z_VIOLATED


def test_preorder_puts_parents_first_with_depths() -> None:
    p = planner(flat())
    p.replan(START, None, snapshot(flat()), iterations=2000)
    tree = p.tree
    assert tree is not None
    order = np.empty(tree.n, dtype=np.int32)
    depth = np.zeros(tree.capacity, dtype=np.int32)
    m = preorder(tree.first_child, tree.next_sibling, tree.alive, 0, order, depth,
                 tree.stack.copy())
    assert m == tree.size
    position = np.full(tree.n, -1)
    position[order[:m]] = np.arange(m)
    for v in order[1:m]:
        assert position[tree.parent[v]] < position[v]
        assert depth[v] == depth[tree.parent[v]] + 1


def test_known_map_plan_reaches_goal_and_passes_the_checker() -> None:
    heights = with_band(flat(), 1.2, 1.4, 0.5, 0.0, 1.2)  # a wall with a gap at y > 1.2
    p = planner(heights)
    plan = p.replan(START, None, snapshot(heights), iterations=6000)
    assert plan.kind == "goal"
    report = check_plan(p.footstep_plan(plan, (0.6, 0.4)), snapshot(heights), PARAMS,
                        GOAL[0], GOAL[1], FOOT)
    assert report.ok, report.message


def test_body_margin_keeps_stances_farther_from_known_walls() -> None:
    """On-line the swing and body tests read known cells grown by body_margin (the walking
    robot's thighs and arms reach 0.34 m from the stance midpoint): no stance of the tree
    has its midpoint within r_b + the grown cells of a wall, which the paper's r_b allows."""
    wall = 1.5
    heights = with_band(flat(), wall, wall + 0.2, 1.2)  # the goal is walled off
    grown = int(MARGIN / RES) * RES  # whole cells within the margin
    reach = {}
    for margin in (0.0, MARGIN):
        # The paper's cylinder: the margin is measured against r_b (the robot file's body
        # volume already keeps midpoints 0.40 m from a wall ahead).
        p = planner(heights, replace(ONLINE, body_reach=PARAMS.r_b + margin),
                    replace(PARAMS, body_ahead=0.0, body_behind=0.0))
        p.replan(START, None, snapshot(heights), iterations=3000)
        tree = p.tree
        assert tree is not None
        alive = np.flatnonzero(tree.alive[:tree.n])
        mid = 0.5 * (tree.swg[alive, 0] + tree.sup[alive, 0])
        reach[margin] = float(mid.max())
    # Wall cells start at x = 1.5 (centres 1.51): a midpoint clears them up to 1.51 - r_b.
    assert reach[MARGIN] <= wall + 0.5 * RES - grown - PARAMS.r_b
    assert reach[0.0] > wall + 0.5 * RES - grown - PARAMS.r_b


def test_dilate_known_grows_known_obstacle_cells_only() -> None:
    heights = flat(0.4, 0.4)
    heights[5, 5] = 1.0
    heights[12, 12] = 0.08  # a riser, not an obstacle
    heights[2, 12] = 0.004  # floor noise
    grown = dilate_known(heights, 0.05, RES)
    assert grown[5, 7] == 1.0 and grown[6, 7] == 1.0 and grown[5, 5] == 1.0  # 2.5 cells
    assert np.isneginf(grown[7, 7]) and np.isneginf(grown[5, 8])
    assert np.isneginf(grown[12, 13]) and np.isneginf(grown[2, 13])
    assert np.isneginf(dilate_known(heights, 0.0, RES)).all()
    unseen = np.full_like(heights, np.nan)
    unseen[5, 5], unseen[5, 6] = 1.0, 0.0
    grown = dilate_known(unseen, 0.05, RES)
    assert grown[5, 7] == 1.0 and np.isneginf(grown[5, 9])  # unknown cells add nothing


def test_partial_map_gives_a_frontier_plan_on_known_ground() -> None:
    heights = unknown_beyond(flat(), 1.0)
    p = planner(heights)
    plan = p.replan(START, None, snapshot(heights), iterations=3000)
    assert plan.kind == "frontier" and plan.n_steps >= 1 and plan.frontier > 0
    for pose in plan.poses[2:]:
        z, status = footstep_height(heights, 0.0, 0.0, RES, pose[0], pose[1], pose[3],
                                    HALF_LENGTH, HALF_WIDTH, 0.9, 0.02, 0.0)
        assert status == Z_KNOWN and z == 0.0
    tree = p.tree
    assert tree is not None
    n = tree.n
    unknown = np.flatnonzero((tree.alive[:n] == 1) & (tree.flags[:n] & FLAG_UNKNOWN != 0))
    assert unknown.size > 0
    assert (tree.first_child[unknown] == -1).all()  # never parents
    assert (tree.sup_cell[unknown] == -1).all() and (tree.mid_cell[unknown] == -1).all()
    # The subgoal is the parent of an unknown stance.
    assert np.isin(p._plan[-1], tree.parent[unknown])


def test_replan_reuses_the_subtree_and_keeps_costs_consistent() -> None:
    heights = flat()
    p = planner(heights)
    plan = p.replan(START, None, snapshot(heights), iterations=3000)
    size = plan.tree_size
    again = p.replan(next_stance(plan), None, snapshot(heights), iterations=0)
    assert 1 < again.reused < size and again.removed == 0
    assert again.kind == "goal" and again.n_steps == plan.n_steps - 1
    np.testing.assert_allclose(again.poses[:2], plan.poses[1:3])
    tree = p.tree
    assert tree is not None
    alive = np.flatnonzero(tree.alive[:tree.n])[1:]
    np.testing.assert_allclose(tree.cost[alive], tree.cost[tree.parent[alive]] + 1.0)
    np.testing.assert_array_equal(tree.swg[alive], tree.sup[tree.parent[alive]])


def test_update_removes_vertices_blocked_by_a_new_obstacle() -> None:
    heights = flat()
    p = planner(heights)
    plan = p.replan(START, None, snapshot(heights), iterations=3000)
    assert plan.kind == "goal"
    # 0.8 m on either side: wider than the on-line body cylinder (2 (r_b + body_margin));
    # far enough ahead that the next stance can still step (dx_minus) away from it
    blocked = with_band(heights, 1.2, 1.4, 0.5, 0.8, 1.2)
    again = p.replan(next_stance(plan), None, snapshot(blocked), iterations=4000)
    assert again.removed > 0 and again.kind == "goal"
    report = check_plan(p.footstep_plan(again, (0.6, 0.4)), snapshot(blocked), PARAMS,
                        GOAL[0], GOAL[1], FOOT)
    assert report.ok, report.message


def test_fallback_keeps_the_valid_part_of_the_plan() -> None:
    heights = flat()
    # Update the whole tree (a depth bound would leave deep goal stances unchecked).
    p = planner(heights, OnlineParams(max_depth=100))
    plan = p.replan(START, None, snapshot(heights), iterations=3000)
    assert plan.kind == "goal" and plan.n_steps >= 5
    # The goal is now walled off by holes and nothing is unknown: no goal, no frontier;
    # a block on footstep 5 cuts the plan.
    walled = with_band(heights, 2.0, 3.0, -np.inf)
    third = plan.poses[5]
    cut = with_band(walled, third[0] - 0.02, third[0] + 0.02, 0.5, third[1] - 0.02,
                    third[1] + 0.02)
    again = p.replan(next_stance(plan), None, snapshot(cut), iterations=0)
    assert again.kind == "fallback" and p.fallbacks == 1
    assert 1 <= again.n_steps < plan.n_steps - 1
    np.testing.assert_allclose(again.poses, plan.poses[1:again.poses.shape[0] + 1])


def test_standstill_search_stops_at_the_first_subgoal() -> None:
    heights = unknown_beyond(flat(), 1.0)
    p = planner(heights)
    plan = p.replan(START, None, snapshot(heights))
    assert plan.kind == "frontier" and plan.time_s < ONLINE.standstill_budget


def test_bad_online_parameters_are_rejected() -> None:
    p = planner(flat())
    with pytest.raises(PlannerError, match="shape"):
        p.replan(START, 0.01, snapshot(flat(1.0, 1.0)))


def test_a_wall_seen_only_by_its_face_is_an_obstacle() -> None:
    """Cells unknown from above but with a face bound (MapSnapshot.faces) are obstacles
    at that height for the swing and body tests, and grown by the body margin."""
    from stairkit.maps.mapping import MapSnapshot

    wall = 1.5
    heights = flat()
    faces = np.full_like(heights, np.nan)
    band = with_band(flat(), wall, wall + 0.2, 1.0) > 0.5
    heights[band] = np.nan  # never seen from above
    faces[band] = 0.8  # seen from the side up to 0.8 m
    ceiling = np.where(band, np.float32(np.inf), np.float32(0.0)).astype(np.float32)
    snap = MapSnapshot(heights=heights, origin=np.zeros(2), resolution=RES, ceiling=ceiling,
                       faces=faces)
    p = planner(heights, replace(ONLINE, body_reach=PARAMS.r_b + MARGIN))
    p.replan(START, None, snap, iterations=3000)
    tree = p.tree
    assert tree is not None
    alive = np.flatnonzero(tree.alive[:tree.n])
    mid = 0.5 * (tree.swg[alive, 0] + tree.sup[alive, 0])
    grown = int(MARGIN / RES) * RES
    assert float(mid.max()) <= wall + 0.5 * RES - grown - PARAMS.r_b


#: 3 x 2 m floor with steps of 0.40 m treads and 0.08 m rises from x = 1.0 (Corridor's and
#: the Maze's staircases), its last treads unknown.
STEPS = flat(3.0, 2.0)
for _k in range(3):
    STEPS = with_band(STEPS, 1.0 + 0.4 * _k, 3.0, 0.08 * (_k + 1))
STEPS_PARTIAL = with_band(STEPS, 2.2, 3.0, np.nan)


@pytest.mark.parametrize("seed", range(40))
def test_adjusted_known_footstep_matches_its_twin_and_satisfies_r1_and_r2(seed: int) -> None:
    from stairkit.planner.kernels.adjust import (
        adjust_known_footstep,
        adjust_known_footstep_reference,
        adjust_offsets,
    )
    from tests.planner.maps import BOUNDS

    rng = np.random.default_rng(seed)
    x, y, yaw = rng.uniform(0.9, 2.4), rng.uniform(0.6, 1.4), rng.uniform(-1.6, 1.6)
    offsets = adjust_offsets(0.06, 0.2, RES)
    sup = np.array([x - 0.1, y - 0.25, float(STEPS[int((y - 0.25) / RES), int((x - 0.1) / RES)]),
                    yaw])
    rule = (ONLINE.known_ratio, ONLINE.height_tolerance)
    found, ax, ay, az, ayaw = adjust_known_footstep(
        STEPS_PARTIAL, 0.0, 0.0, RES, offsets, HALF_LENGTH, HALF_WIDTH, *rule, BOUNDS, 1, sup,
        x, y, yaw)
    want = adjust_known_footstep_reference(STEPS_PARTIAL, (0.0, 0.0), RES, offsets,
                                           (HALF_LENGTH, HALF_WIDTH), rule, BOUNDS, 1, sup,
                                           (x, y, yaw))
    assert found == (want is not None)
    if found:
        assert (ax, ay, az, ayaw) == pytest.approx(want, abs=1e-6)
        z, status = footstep_height_reference(STEPS_PARTIAL, 0.0, 0.0, RES, ax, ay, ayaw,
                                              HALF_LENGTH, HALF_WIDTH, *rule, float(sup[2]))
        assert status == Z_KNOWN and z == pytest.approx(az, abs=1e-6)


def test_online_adjustment_climbs_treads_of_0_4_m() -> None:
    """A 0.40 m tread leaves the 0.27 m enlarged sole a 0.13 m window, and R2's forward
    reach (0.24 m) is shorter than the 0.27 m between two soles on consecutive treads:
    catalogue candidates alone rarely land on the treads; slid by the footstep adjustment
    (as off-line) the on-line tree climbs them."""
    tops, on_treads = {}, {}
    for adjust in (False, True):
        p = planner(STEPS, replace(ONLINE, adjust_shift=0.06 if adjust else 0.0))
        p.replan(START, None, snapshot(STEPS), iterations=1000)
        tree = p.tree
        assert tree is not None
        alive = np.flatnonzero(tree.alive[:tree.n])
        tops[adjust] = float(tree.sup[alive, 2].max())
        on_treads[adjust] = int((tree.sup[alive, 2] > 0.04).sum())
    assert tops[True] >= 0.24 - 1e-6 > tops[False]  # 1000 iterations: 0.24 vs 0.08 m
    assert on_treads[True] > 10 * on_treads[False]  # 278 vs 9 vertices


def test_budgeted_invocations_measure_their_stop_latency() -> None:
    """The reserve kept from the budget learns the planner's own stop latency (from the
    expansion's deadline to the return); fixed-count invocations leave it alone."""
    p = planner(flat())
    p.replan(START, None, snapshot(flat()), iterations=300)
    assert p.stop_latency == 0.0
    p.replan(START, 0.05, snapshot(flat()))
    first = p.stop_latency
    assert first > 0.0
    p.replan(START, 0.05, snapshot(flat()), iterations=100)
    assert p.stop_latency == first


def test_the_apex_margin_raises_the_swings_that_clear_something() -> None:
    low, high = float(PARAMS.h_min), float(PARAMS.h_max)
    # step i from poses[i] to poses[i + 2]: a step up, then level steps (the second one
    # over something: its apex above the lowest; the third at the highest already)
    poses = np.array([[0.0, 0.125, 0.0, 0.0], [0.0, -0.125, 0.08, 0.0],
                      [0.2, 0.125, 0.08, 0.0], [0.4, -0.125, 0.08, 0.0],
                      [0.6, 0.125, 0.08, 0.0], [0.8, -0.125, 0.08, 0.0]])
    apexes = [low, low, low + 0.04, high]
    np.testing.assert_allclose(with_apex_margin(poses, apexes, low, high, 0.0, 0.02), apexes)
    np.testing.assert_allclose(with_apex_margin(poses, apexes, low, high, 0.02, 0.02),
                               [low + 0.02, low, low + 0.06, high])
    # the planner's plans carry it: a plan up the steps
    p = planner(STEPS, replace(ONLINE, adjust_shift=0.06))
    plan = p.replan(START, None, snapshot(STEPS), iterations=3000)
    assert plan.n_steps > 0 and plan.poses[:, 2].max() > 0.04
    tree = p.tree
    assert tree is not None
    raw = [float(tree.apex[v]) for v in p._plan[1:]]
    np.testing.assert_allclose(plan.apexes, with_apex_margin(
        plan.poses, raw, low, high, float(ONLINE.apex_margin), float(ONLINE.height_tolerance)))
    assert (plan.apexes > np.array(raw) + 0.01).any()
