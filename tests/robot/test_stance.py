"""Standing configurations put the soles exactly on the footstep poses."""

from __future__ import annotations

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from stairkit.robot import load_robot
from stairkit.robot.model import load_robot_model, robot_mjspec
from stairkit.robot.stance import mean_yaw, stance_configuration, stance_qpos


@pytest.fixture(scope="module")
def robot():
    return load_robot("hrp4")


@pytest.mark.parametrize("left,right", [
    ([0.0, 0.125, 0.0, 0.0], [0.0, -0.125, 0.0, 0.0]),
    ([1.0, 2.125, 0.08, 0.3], [0.9, 1.875, 0.0, 0.2]),
    ([-0.5, 0.3, 0.4, -1.2], [-0.4, 0.06, 0.4, -1.0]),
])
def test_soles_on_footsteps(robot, left, right):
    rmodel = load_robot_model(robot)
    model, data = rmodel.model, rmodel.model.createData()
    q = stance_configuration(rmodel, np.array(left), np.array(right))
    pin.framesForwardKinematics(model, data, q)
    for fid, pose in ((rmodel.left_sole, left), (rmodel.right_sole, right)):
        placement = data.oMf[fid]
        assert np.all(np.abs(placement.translation - pose[:3]) < 1e-4)
        assert placement.translation[2] >= pose[2] - 1e-12  # touching, not penetrating
        assert pin.rpy.matrixToRpy(placement.rotation) == pytest.approx([0, 0, pose[3]], abs=1e-4)
    assert np.all(q[rmodel.q_index] >= rmodel.lower) and np.all(q[rmodel.q_index] <= rmodel.upper)
    com = pin.centerOfMass(model, data, q)
    assert com[2] == pytest.approx((left[2] + right[2]) / 2 + robot.gait.com_height, abs=2e-3)


def test_stance_qpos_rests_on_flat_ground(robot):
    spec = robot_mjspec(robot)
    floor = spec.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_PLANE, size=[5, 5, 0.1])
    floor.conaffinity = 1
    model = spec.compile()
    data = mujoco.MjData(model)
    data.qpos[:] = stance_qpos(robot, [0.3, 0.5, 0.0, 0.4], [0.3, 0.25, 0.0, 0.4])
    mujoco.mj_forward(model, data)
    for site in (robot.left_sole_frame, robot.right_sole_frame):
        assert data.site(site).xpos[2] == pytest.approx(0.0, abs=1e-4)
    assert data.qpos.shape == (model.nq,)
    assert mean_yaw(3.1, -3.1) == pytest.approx(np.pi, abs=1e-9)
