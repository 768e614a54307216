"""The step that stops the walking robot of an on-line walk (sim.online.stop)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from stairkit.maps import ElevationMap
from stairkit.maps.mapping import MapSnapshot
from stairkit.planner.online.planner import OnlinePlanner, Stance
from stairkit.sim.online.checks import step_failure_on_map, step_ok_on_map
from stairkit.sim.online.stop import stop_candidates, stop_step
from tests.planner.maps import FOOT, PARAMS, RES, ROBOT, flat

ONLINE = replace(ROBOT.online.planner, body_reach=ROBOT.planner.r_b + 0.1)  # margin 0.1
# The paper's cylinder (the robot file's body volume reaches 0.40 m ahead of the midpoint):
# the walls below are placed against r_b and the on-line margin.
CYLINDER = replace(PARAMS, body_ahead=0.0, body_behind=0.0)
# The right foot has just landed 0.2 m ahead of the left one (the robot walks along +x).
STANCE = Stance(np.array([1.0, 1.125, 0.0, 0.0]), np.array([1.2, 0.875, 0.0, 0.0]), 1)


def planner() -> OnlinePlanner:
    return OnlinePlanner(CYLINDER, ONLINE, FOOT, (0.0, 0.0), flat().shape, RES, (2.4, 1.0),
                         0.3)


def cells(x0: float, x1: float, y0: float, y1: float) -> tuple[slice, slice]:
    return slice(round(y0 / RES), round(y1 / RES)), slice(round(x0 / RES), round(x1 / RES))


def ok(p: OnlinePlanner, heights: np.ndarray | MapSnapshot, plan: object,
       margin: float = 0.0) -> bool:
    snapshot = heights if isinstance(heights, MapSnapshot) else ElevationMap(
        heights, np.zeros(2), RES)
    return step_ok_on_map(p.problem, snapshot,
                          plan.poses, plan.first_foot, float(plan.apexes[0]),  # type: ignore
                          float(p.search.height_tolerance), margin,
                          float(ONLINE.known_ratio))


def test_on_known_flat_ground_the_robot_stops_with_its_feet_side_by_side() -> None:
    p = planner()
    plan = stop_step(p, ElevationMap(flat(), np.zeros(2), RES), STANCE)
    np.testing.assert_allclose(plan.poses[2], [1.2, 1.125, 0.0, 0.0], atol=1e-9)


def test_unseen_ground_beside_the_support_foot_gives_another_valid_step() -> None:
    """Measured on online_block, doorway and Corridor: the cells beside the support foot
    were never seen (the camera looks ahead), every step beside it failed R1 and the robot
    stopped with a step in place, which breaks R2 after a step forward."""
    p = planner()
    heights = flat()
    ceiling = np.full_like(heights, np.inf)
    unseen = cells(1.2, 1.4, 1.1, 1.3)  # beside the support foot; free rays passed above
    heights[unseen], ceiling[unseen] = np.nan, 0.1
    heights[cells(0.9, 1.1, 1.06, 1.19)] = np.nan  # under the swing foot (it stands there)
    snapshot = MapSnapshot(heights=heights, origin=np.zeros(2), resolution=RES,
                           ceiling=ceiling, variance=None)
    beside = stop_candidates(p, STANCE)[:4]
    assert not any(ok(p, snapshot, c) for c in beside)
    plan = stop_step(p, snapshot, STANCE)
    assert not np.allclose(plan.poses[2], STANCE.swing)  # not in place
    assert ok(p, snapshot, plan, 0.1)


def test_a_wall_within_the_body_margin_is_avoided_when_a_step_can() -> None:
    """A wall 0.32 m ahead of the side-by-side stance's midpoint: clear of the paper's r_b,
    not of the known cells grown by body_margin; the stop step keeps the margin (a step
    beside the support foot 8 cm back) when one can."""
    p = planner()
    heights = flat()
    heights[cells(1.52, 3.0, 0.0, 2.0)] = 1.2
    beside = stop_candidates(p, STANCE)[0]
    assert ok(p, heights, beside) and not ok(p, heights, beside, 0.1)
    plan = stop_step(p, ElevationMap(heights, np.zeros(2), RES), STANCE)
    assert not np.allclose(plan.poses[2], STANCE.swing)
    assert ok(p, heights, plan, 0.1)
    assert plan.poses[2, 0] < beside.poses[2, 0]


def test_the_failing_requirement_of_a_stopping_step_is_named() -> None:
    """step_failure_on_map says which test a candidate fails (None when it passes)."""
    p = planner()
    beside = stop_candidates(p, STANCE)[0]

    def why(heights: np.ndarray, margin: float = 0.0) -> str | None:
        return step_failure_on_map(p.problem, ElevationMap(heights, np.zeros(2), RES),
                                   beside.poses, beside.first_foot, float(beside.apexes[0]),
                                   float(p.search.height_tolerance), margin,
                                   float(ONLINE.known_ratio))

    assert why(flat()) is None
    wall = flat()
    wall[cells(1.52, 3.0, 0.0, 2.0)] = 1.2  # 0.32 m ahead of the new stance's midpoint
    assert why(wall) is None
    reason = why(wall, 0.1)
    assert reason is not None and reason.startswith("body margin")
    close = flat()
    close[cells(1.4, 3.0, 0.0, 2.0)] = 1.2  # 0.2 m ahead: within r_b
    reason = why(close)
    assert reason is not None and reason.startswith("R3") and "body cylinder" in reason
    unseen = flat()
    unseen[cells(1.0, 1.45, 1.0, 1.3)] = np.nan  # the landing's cells never seen
    reason = why(unseen)
    assert reason is not None and reason.startswith("known z: unknown")


def test_with_no_valid_step_the_swing_foot_is_put_back() -> None:
    p = planner()
    heights = np.full_like(flat(), np.nan)
    heights[cells(0.85, 1.35, 0.8, 0.95)] = 0.0  # only under the support foot
    plan = stop_step(p, ElevationMap(heights, np.zeros(2), RES), STANCE)
    np.testing.assert_allclose(plan.poses[2], STANCE.swing)


def test_each_executed_footstep_is_judged_once_at_its_landing() -> None:
    """check_landing: a bad footstep is reported by its own landing, not by the next two."""
    from stairkit.sim.online.checks import check_landing

    p = planner()
    truth = flat()
    truth[cells(1.05, 3.0, 1.0, 2.0)] = 0.08  # a tread's corner (1.05, 1.0) under the left sole
    emap = ElevationMap(truth, np.zeros(2), RES)
    left = np.array([1.0, 1.125, 0.0, 0.0])  # straddles the edge: its own landing broke R1
    right = np.array([0.8, 0.875, 0.0, 0.0])
    bad = check_landing(p.problem, emap, np.array([[0.8, 1.125, 0.0, 0.0], right, left]), 0,
                        float(PARAMS.h_min), 2, 1.0)
    assert not bad.ok and bad.requirement == "R1" and "footstep 2" in bad.message
    # The next step, right foot from x = 0.8 to 0.95 m, lands well: ok, although the left
    # sole it walks past still straddles the edge.
    nxt = check_landing(p.problem, emap, np.array([right, left, [0.95, 0.875, 0.0, 0.0]]), 1,
                        float(PARAMS.h_max), 3, 2.0)
    assert nxt.ok, nxt.message
    # A landing that straddles the edge itself is reported.
    worse = check_landing(p.problem, emap, np.array([right, left, [1.0, 0.95, 0.0, 0.0]]),
                          1, float(PARAMS.h_max), 3, 2.0)
    assert not worse.ok and worse.requirement == "R1" and "footstep 2" in worse.message


def test_the_standing_robot_turns_towards_a_target_beyond_the_necks_reach() -> None:
    from stairkit.sim.online.stop import NECK_REACH, bearing, view_turn

    p = planner()
    snap = ElevationMap(flat(), np.zeros(2), RES)
    stance = Stance(np.array([1.2, 1.125, 0.0, 0.0]), np.array([1.2, 0.875, 0.0, 0.0]), 1)
    ahead, behind = np.array([2.2, 1.0, 0.0]), np.array([0.2, 1.1, 0.0])
    assert view_turn(p, snap, stance, ahead) is None  # seen without turning
    assert abs(bearing(stance, behind)) > NECK_REACH
    turn = view_turn(p, snap, stance, behind)
    assert turn is not None and turn.first_foot == 0  # the left foot swings
    after = Stance(turn.poses[1], turn.poses[2], turn.first_foot)
    assert abs(bearing(after, behind)) < abs(bearing(stance, behind)) - 0.1
    assert ok(p, flat(), turn)
    # Turning left (towards +y, where the target lies a little) is the shorter way round.
    assert turn.poses[2][3] > 0.0


def test_stop_steps_end_with_the_step_in_place() -> None:
    from stairkit.sim.online.stop import stop_steps

    p = planner()
    walled = flat()
    walled[cells(0.0, 3.0, 0.0, 2.0)] = np.nan  # nothing known: only the step in place
    walled[cells(0.85, 1.35, 0.8, 1.2)] = 0.0
    steps = list(stop_steps(p, ElevationMap(walled, np.zeros(2), RES), STANCE))
    last = steps[-1]
    np.testing.assert_array_equal(last.poses[2], STANCE.swing)
    assert len(steps) >= 1
