"""The heel lift before a climb, sized from the leg's reach (``control/leg_reach.py``)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from stairkit.control.leg_reach import MIN_KNEE, LegReach, climb_heel_lift
from stairkit.control.reference import SUPPORT_DOUBLE, SUPPORT_LEFT, reference_from_gait
from stairkit.gait import generate_gait
from stairkit.robot import load_robot
from stairkit.robot.model import load_robot_model
from tests.fixtures.walks import footstep_grid, grid_plan, primitive_poses


@pytest.fixture(scope="module")
def rmodel():
    return load_robot_model(load_robot("hrp4-long"))


@pytest.fixture(scope="module")
def climb(rmodel):
    return staircase(rmodel, 0.32, 0.16)


def staircase(rmodel, dx, dz, steps=4):
    robot = rmodel.robot
    poses = primitive_poses(robot, [(dx, robot.planner.ell, 0.0)] * steps,
                            dz=[0.0] + [dz] * (steps - 2) + [0.0])
    grid = footstep_grid(poses, tuple(robot.foot_size))
    plan = grid_plan(poses, grid, foot_size=tuple(robot.foot_size))
    return reference_from_gait(generate_gait(plan, robot), rmodel.control.control_period)


def test_geometry_from_the_model(rmodel):
    reach = LegReach.from_model(rmodel)
    # Thigh and shank of 0.32 m each: the reach at a 0.5 rad knee is 2 cm short of 0.64 m.
    assert reach.length == pytest.approx(0.64 * np.cos(MIN_KNEE / 2), abs=1e-3)
    assert reach.hip[0, 1] == pytest.approx(-reach.hip[1, 1])
    # Flat (angle 0): the ankle is where the model puts it over its sole.
    data = rmodel.model.createData()
    pin.framesForwardKinematics(rmodel.model, data, rmodel.q_nominal)
    sole = data.oMf[rmodel.left_sole]
    pose = np.r_[sole.translation, 0.0]
    ankle = data.oMi[rmodel.model.getJointId("l_ankle_p")].translation
    np.testing.assert_allclose(reach.ankle_positions(pose, np.array([0.0]))[0], ankle,
                               atol=1e-9)
    # Rolled about the toe edge the ankle rises and comes forward.
    up = reach.ankle_positions(pose, np.array([0.3]))[0]
    assert up[2] > ankle[2] + 0.03 and up[0] > ankle[0]
    with pytest.raises(ValueError, match="hip"):
        LegReach(hip=np.zeros(3), length=0.6, ankle=np.zeros(3), half_length=0.1)


def test_climb_lifts_the_trailing_heel_only_as_far_as_the_reach_needs(rmodel, climb):
    reach = LegReach.from_model(rmodel)
    ref = climb
    lift = climb_heel_lift(ref.support, ref.left, ref.right, ref.com, reach, 0.4)
    assert 0.1 < lift.max() <= 0.4
    # Every tick with a lift: a double support before a climbing swing of that foot, or
    # the start of that swing.
    for k in np.flatnonzero(lift.any(axis=1)):
        foot = int(np.argmax(lift[k]))
        poses = (ref.left, ref.right)
        if ref.support[k] == SUPPORT_DOUBLE:
            assert poses[foot][k, 2] < poses[1 - foot][k, 2]
    # At each lift-off the lifted ankle is within reach of the hip, the flat one is not.
    lifts = np.flatnonzero((ref.support[:-1] == SUPPORT_DOUBLE)
                           & (ref.support[1:] != SUPPORT_DOUBLE))
    checked = 0
    for k in lifts:
        trail = 1 if ref.support[k + 1] == SUPPORT_LEFT else 0
        if lift[k, trail] == 0.0:
            continue
        sole = (ref.left, ref.right)[trail][k]
        yaw = 0.5 * (ref.left[k, 3] + ref.right[k, 3])
        rot = pin.utils.rpyToMatrix(0.0, 0.0, yaw)
        hip = ref.com[k] + rot @ reach.hip[trail]
        ankles = reach.ankle_positions(sole, np.array([0.0, lift[k, trail]]))
        distance = np.linalg.norm(ankles - hip, axis=1)
        assert distance[0] > reach.length
        if lift[k, trail] < 0.4:
            assert distance[1] <= reach.length + 1e-9  # the least lift that reaches ...
        else:
            assert distance[1] < distance[0] - 0.02  # ... or the largest, as close as it gets
        checked += 1
    assert checked >= 1
    # The lift never comes down within a double support.
    ds = ref.support == SUPPORT_DOUBLE
    assert np.all(np.diff(lift, axis=0)[ds[1:] & ds[:-1]] >= -1e-12)


def test_no_lift_on_flat_ground_or_when_off(rmodel, climb):
    reach = LegReach.from_model(rmodel)
    flat = staircase(rmodel, 0.32, 0.0)
    assert not climb_heel_lift(flat.support, flat.left, flat.right, flat.com, reach,
                               0.4).any()
    ref = climb
    assert not climb_heel_lift(ref.support, ref.left, ref.right, ref.com, reach, 0.0).any()
