"""The gait of one on-line step (sim.online.gait): a new plan from the state of the last step."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from stairkit.control.reference import SUPPORT_DOUBLE
from stairkit.errors import GaitError
from stairkit.gait.ismpc import IsMpc, MpcState
from stairkit.planner.online import OnlinePlan, OnlinePlanner, Stance
from stairkit.sim.online.gait import (
    closing_step,
    in_place,
    is_in_place,
    own_plan,
    reference,
    resting,
    stance_after,
    stance_where_the_soles_are,
    step_gait,
)
from tests.planner.maps import FOOT, PARAMS, RES, ROBOT, flat

TIMING = (ROBOT.gait.single_support, ROBOT.gait.double_support)
# A staircase along +x: the first tread at z 0.08 (x >= 0.6), the second at z 0.16.
LEFT0, RIGHT0 = [0.4, 1.1, 0.0, 0.0], [0.4, 0.9, 0.0, 0.0]
LEFT1, RIGHT1 = [0.75, 1.1, 0.08, 0.0], [0.75, 0.9, 0.08, 0.0]
RIGHT2, LEFT2 = [1.1, 0.9, 0.16, 0.0], [1.1, 1.1, 0.16, 0.0]


def planner() -> OnlinePlanner:
    return OnlinePlanner(PARAMS, ROBOT.online.planner, FOOT, (0.0, 0.0), flat().shape, RES,
                         (2.4, 1.0), 0.3)


def plan(poses: list[list[float]], first_foot: int) -> OnlinePlan:
    arr = np.array(poses, dtype=np.float64)
    return OnlinePlan(arr, first_foot, np.full(len(arr) - 2, 0.12), "goal", 0.0, 0.0, 0, 0, 0,
                      0, 0)


def step_up(p: OnlinePlanner) -> MpcState:
    """Step j: the left foot steps up onto the first tread; P^j's next footstep (the right
    foot joining it on the same tread) does not climb, so the box ends the step at the mean
    height of floor and tread."""
    first = plan([LEFT0, RIGHT0, LEFT1, RIGHT1, LEFT1], 0)
    *_, state = step_gait(own_plan(p, first, TIMING, walking_on=True), ROBOT, True, None, False)
    assert state.zmp[2] == pytest.approx(0.04, abs=0.005)
    return state


def test_after_a_step_up_a_new_plan_that_climbs_on_is_realized() -> None:
    p = planner()
    state = step_up(p)
    # P^{j+1}: the right foot climbs to the second tread instead of joining (a new plan).
    switched = plan([RIGHT0, LEFT1, RIGHT2, LEFT2], 1)
    fplan, mpc, k0, k1, states, after = step_gait(
        own_plan(p, switched, TIMING, walking_on=True), ROBOT, False, state, False)
    # The new plan's box starts where the step up left it and rises onto the tread.
    assert mpc.schedule.box_center[k0, 2] == pytest.approx(float(state.zmp[2]))
    assert after.zmp[2] > 0.075
    assert len(states) == k1 - k0
    # From the support footstep's height instead (the box jumps by half the riser), the
    # first QP of the new plan is infeasible: the stall of every staircase on-line.
    walking = replace(ROBOT, gait=replace(ROBOT.gait, initial_rest=0.0))
    mpc = IsMpc(own_plan(p, switched, TIMING, walking_on=True), walking, lift_z=None)
    with pytest.raises(GaitError, match="infeasible"):
        mpc.step(state, k0)


def test_after_a_step_up_the_robot_can_stop() -> None:
    p = planner()
    state = step_up(p)
    stop = closing_step(stance_after(plan([LEFT0, RIGHT0, LEFT1], 0)),
                        float(PARAMS.ell), 0.05)
    *_, after = step_gait(own_plan(p, stop, TIMING), ROBOT, False, state, True)
    # At rest on the tread: the box at the midpoint of the two feet there.
    assert after.zmp[2] == pytest.approx(0.08, abs=0.005)
    assert np.linalg.norm(after.com_vel) < 0.05


def test_with_no_valid_stop_the_walking_robot_comes_to_rest_in_double_support() -> None:
    """After a step forward, the step in place (the last stopping candidate) breaks R2 if
    the swing foot is lifted and put back; ``resting`` walks its CoM and ZMP with both
    soles held on their footsteps: the robot stops in the stance it is in."""
    p = planner()
    back, front = [0.4, 1.1, 0.0, 0.0], [0.62, 0.9, 0.0, 0.0]
    first = plan([[0.4, 0.9, 0.0, 0.0], back, front], 1)  # the right foot steps 0.22 m
    *_, state = step_gait(own_plan(p, first, TIMING, walking_on=True), ROBOT, True, None,
                          False)
    stance = stance_after(first)
    stop = in_place(stance, float(PARAMS.h_min))
    assert is_in_place(stop) and not is_in_place(plan([back, front, [0.62, 1.1, 0, 0]], 0))
    fplan, mpc, k0, k1, states, after = step_gait(own_plan(p, stop, TIMING), ROBOT, False,
                                                  state, True)
    lifted = reference(mpc, fplan, range(k0, k1), states, mpc.schedule.delta)
    assert lifted.left[:, 2].max() > 0.01  # the step in place lifts the back foot
    rest = resting(lifted)
    assert (rest.support == SUPPORT_DOUBLE).all() and not rest.swings
    np.testing.assert_allclose(rest.left, np.repeat([back], len(rest), axis=0), atol=1e-9)
    np.testing.assert_allclose(rest.right, np.repeat([front], len(rest), axis=0), atol=1e-9)
    np.testing.assert_array_equal(rest.com, lifted.com)
    # At rest between the feet, the ZMP within the support polygon of the two soles.
    assert np.linalg.norm(after.com_vel) < 0.05
    assert 0.4 <= after.zmp[0] <= 0.62


def _zmp_off_sole(stance: Stance, sole: np.ndarray) -> float:
    """Largest distance of the ZMP reference outside ``sole`` while the right foot swings
    (a step of the right foot from ``stance`` at rest, the left foot its support) [m]."""
    p = planner()
    step = plan([stance.swing, stance.support, [0.75, 0.9, 0.0, 0.0]], 1)
    fplan, mpc, k0, k1, states, _ = step_gait(own_plan(p, step, TIMING), ROBOT, True, None,
                                              True)
    ref = reference(mpc, fplan, range(k0, k1), states, mpc.schedule.delta)
    single = ref.right[:, 2] > 0.01  # the right foot in the air
    assert single.sum() > 10
    c, s = np.cos(sole[3]), np.sin(sole[3])
    d = ref.zmp[single, :2] - sole[:2]
    along, across = np.abs(d @ [c, s]), np.abs(d @ [-s, c])
    return float(max((along - FOOT[0] / 2).max(), (across - FOOT[1] / 2).max(), 0.0))


def test_the_standing_robot_plans_from_a_sole_that_slipped() -> None:
    """descend_bridge (physics) fell as the right foot swung with the left sole 8.5 cm
    from its footstep (it slid at rest, held down but unloaded): the ZMP reference stayed at
    the footstep, beside the real sole. Planned from where the soles are, the ZMP of the
    next step's single support lies on the real sole."""
    right, left = np.array([0.4, 0.9, 0.0, 0.0]), np.array([0.4, 1.1, 0.0, 0.0])
    stance = Stance(right, left, 0)
    # Measured: the left sole slid 8.7 cm, mostly inwards (and turned), the right landed 5 mm off.
    slid = np.array([0.42, 1.015, 0.002, 0.05])
    soles = np.array([slid, right + [0.005, 0.0, 0.0, 0.0]])
    moved = stance_where_the_soles_are(stance, soles)
    np.testing.assert_allclose(moved.support, [0.42, 1.015, 0.0, 0.05])  # z: the footstep's
    np.testing.assert_array_equal(moved.swing, right)  # within SLIP_DISTANCE: kept
    assert moved.support_foot == 0
    assert _zmp_off_sole(stance, slid) > 0.01  # before: the ZMP beside the real sole
    assert _zmp_off_sole(moved, slid) == 0.0


def test_a_stop_on_the_tread_after_a_previewed_step_down_holds_the_descending_com() -> None:
    """Step j walks the right foot onto a tread at 0.16 m previewing P^j's next footstep,
    the left foot down to the floor: IS-MPC lowers the box in that step's single support, so
    at the lift-off the CoM already moves down. A stop on the tread (no next plan: the
    step in place) then holds the box at the tread; its QP was infeasible at the first
    tick (descend_bridge, physics: the walk ended, no stop realizable). The first
    touchdown's box now dips as far as that motion needs (gait.vertical) and the robot
    comes to rest on the tread at its standing height."""
    p = planner()
    left_top, right_top = [0.75, 1.1, 0.16, 0.0], [0.75, 0.9, 0.16, 0.0]
    right_ahead, left_down = [0.97, 0.9, 0.16, 0.0], [1.19, 1.1, 0.0, 0.0]
    first = plan([right_top, left_top, right_ahead, left_down, right_ahead], 1)
    *_, state = step_gait(own_plan(p, first, TIMING, walking_on=True), ROBOT, True, None,
                          False)
    held = state.com[2] + state.com_vel[2] / ROBOT.gait.eta - ROBOT.gait.com_height
    assert state.com_vel[2] < -0.02 and held < 0.16 - 0.5 * ROBOT.gait.box_size[2]
    stop = in_place(stance_after(first), float(PARAMS.h_min))
    fplan, mpc, k0, k1, states, after = step_gait(own_plan(p, stop, TIMING), ROBOT, False,
                                                  state, True)
    # The box dips below the tread in the single support, then comes back to it.
    assert mpc.schedule.box_center[k0:k1, 2].min() < 0.16 - 0.02
    assert after.zmp[2] == pytest.approx(0.16, abs=0.005)
    assert after.com[2] - 0.16 == pytest.approx(ROBOT.gait.com_height, abs=0.005)
    assert np.linalg.norm(after.com_vel) < 0.05
    # With the footsteps' own box (the tread's height) the first QP is infeasible.
    walking = replace(ROBOT, gait=replace(ROBOT.gait, initial_rest=0.0))
    mpc = IsMpc(own_plan(p, stop, TIMING), walking, lift_z=float(state.zmp[2]))
    with pytest.raises(GaitError, match="infeasible"):
        mpc.step(state, k0)
