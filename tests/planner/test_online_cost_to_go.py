"""The cost-to-go of eq. (24) round the walls already seen (planner.online.cost_to_go)."""

from __future__ import annotations

import numpy as np

from stairkit.maps.mapping import MapSnapshot
from stairkit.planner.online.cost_to_go import (
    blocked_cells,
    goal_distance,
    goal_distance_reference,
    goal_field,
    goal_seeds,
)
from stairkit.planner.online.planner import OnlinePlanner, Stance
from stairkit.planner.online.retrieval import select_vertex
from tests.planner.maps import FOOT, HALF_WIDTH, PARAMS, RES, ROBOT, flat, with_band

GOAL = ((2.6, 0.6), 0.3)
START = Stance(np.array([0.6, 1.125, 0.0, 0.0]), np.array([0.6, 0.875, 0.0, 0.0]), 1)


def walled() -> np.ndarray:
    """3 x 2 m of floor; a 1.2 m wall x in [1.6, 1.7) from y = 0 to 1.5 m (open above)."""
    return with_band(flat(3.0, 2.0), 1.6, 1.7, 1.2, 0.0, 1.5)


def test_the_distance_goes_round_a_known_wall_and_not_through_unknown_ground() -> None:
    heights = walled()
    field = goal_field(heights, None, (0.0, 0.0), RES, GOAL, 0.16, HALF_WIDTH)
    straight = float(np.hypot(2.6 - 1.2, 0.6 - 0.6)) - 0.3
    behind = float(field.at(np.array([[1.2, 0.6, 0.0, 0.0]]))[0])
    # round the wall's end at y = 1.5 m plus the half width: well beyond the straight line
    assert behind > straight + 1.0
    # without the wall, within the 8-connected path's 8 % of the straight line
    open_field = goal_field(flat(3.0, 2.0), None, (0.0, 0.0), RES, GOAL, 0.16, HALF_WIDTH)
    free = float(open_field.at(np.array([[1.2, 0.6, 0.0, 0.0]]))[0])
    assert straight - RES <= free <= 1.09 * straight + RES
    # unknown ground is free; an 8 cm riser is no wall
    unknown = walled()
    unknown[:, 100:110] = np.nan
    unknown = with_band(unknown, 2.0, 3.0, 0.08)
    again = goal_field(unknown, None, (0.0, 0.0), RES, GOAL, 0.16, HALF_WIDTH)
    assert float(again.at(np.array([[1.2, 0.6, 0.0, 0.0]]))[0]) == behind
    # a wall seen only by its face points (heights unknown) blocks as well
    faces = np.full(heights.shape, np.nan, dtype=np.float32)
    seen = heights.copy()
    wall = heights > 1.0
    seen[wall], faces[wall] = np.nan, 0.9
    by_faces = goal_field(seen, faces, (0.0, 0.0), RES, GOAL, 0.16, HALF_WIDTH)
    assert float(by_faces.at(np.array([[1.2, 0.6, 0.0, 0.0]]))[0]) > straight + 1.0
    # enclosed: nowhere reaches the disc
    shut = with_band(heights, 1.6, 1.7, 1.2)
    assert np.isinf(goal_field(shut, None, (0.0, 0.0), RES, GOAL, 0.16,
                               HALF_WIDTH).at(np.array([[1.2, 0.6, 0, 0]]))).all()


def test_distance_kernel_and_twin_agree() -> None:
    rng = np.random.default_rng(5)
    for _ in range(5):
        blocked = rng.random((25, 35)) < 0.5
        seeds = goal_seeds(blocked.shape, (0.0, 0.0), RES, (0.5, 0.25), 0.06)
        expected = goal_distance_reference(blocked, seeds, RES)
        got = goal_distance(blocked, seeds, RES)
        assert np.array_equal(np.isinf(got), np.isinf(expected))
        assert np.allclose(got[np.isfinite(got)], expected[np.isfinite(expected)])
        assert np.isfinite(expected).any() and np.isinf(expected[~blocked]).any()
    assert blocked_cells(walled(), None, 0.16, HALF_WIDTH, RES).sum() > (walled() > 1).sum()


def test_the_frontier_behind_a_known_wall_is_not_chosen() -> None:
    """Two unknown patches: one straight towards the goal but behind the wall's closed
    side, one by the wall's open end. The straight-line g of §4.5 picks the first (the
    Corridor's dead-end room); g round the wall the second."""
    heights = walled()
    heights[round(0.4 / RES):round(0.8 / RES), round(1.25 / RES):round(1.45 / RES)] = np.nan
    heights[round(1.55 / RES):round(1.95 / RES), round(1.25 / RES):round(1.45 / RES)] = np.nan
    snapshot = MapSnapshot(heights=heights, origin=np.zeros(2), resolution=RES)
    planner = OnlinePlanner(PARAMS, ROBOT.online.planner, FOOT, (0.0, 0.0), heights.shape,
                            RES, GOAL[0], GOAL[1], seed=0)
    plan = planner.replan(START, None, snapshot, iterations=1500, until_found=False)
    assert plan.kind == "frontier"
    assert plan.subgoal[1] > 1.2, plan.subgoal  # towards the wall's open end
    tree = planner.tree
    assert tree is not None
    weight = float(planner.problem.weights[0])
    kind, best, _ = select_vertex(tree, planner.goal, float(PARAMS.longest_step), weight,
                                  planner.views)
    assert kind == "frontier"
    lower, upper = np.array([1.35, 0.6]), np.array([1.35, 1.75])  # the patches' centres
    chosen = tree.sup[best, :2]
    assert np.hypot(*(chosen - lower)) < np.hypot(*(chosen - upper)), chosen  # closed side
    assert np.hypot(*(plan.subgoal[:2] - upper)) < np.hypot(*(plan.subgoal[:2] - lower))
