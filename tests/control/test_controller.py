"""The kinematic controller tracks CoM and feet references within the joint limits."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from stairkit.control.controller import ControllerOptions, KinematicController
from stairkit.control.reference import SUPPORT_DOUBLE, WalkReference, reference_from_gait
from stairkit.gait import generate_gait
from stairkit.robot import load_robot
from stairkit.robot.joint_map import JointMap
from stairkit.robot.model import load_robot_model
from stairkit.robot.stance import stance_configuration
from stairkit.sim import WalkSimulator
from tests.fixtures.walks import profile_scene, straight_plan

LEFT = np.array([0.0, 0.125, 0.0, 0.3])
RIGHT = np.array([0.05, -0.12, 0.0, 0.3])


@pytest.fixture(scope="module")
def rmodel():
    return load_robot_model(load_robot("hrp4"))


def weight_shift(rmodel, duration=3.0, amplitude=0.06):
    """Both feet down, the CoM swaying laterally over the feet (a test reference)."""
    q0 = stance_configuration(rmodel, LEFT, RIGHT)
    com0 = pin.centerOfMass(rmodel.model, rmodel.model.createData(), q0)
    t = np.arange(0.0, duration, 0.01)
    w = 2 * np.pi / duration
    com = np.tile(com0, (len(t), 1))
    com[:, 1] += amplitude * np.sin(w * t)
    vel = np.zeros_like(com)
    vel[:, 1] = amplitude * w * np.cos(w * t)
    n = len(t)
    ref = WalkReference(t, com, vel, com.copy(), np.tile(LEFT, (n, 1)), np.tile(RIGHT, (n, 1)),
                        np.full(n, SUPPORT_DOUBLE, dtype=np.int8), np.full(n, -1))
    return ref, q0


def test_open_loop_tracks_com_and_keeps_feet(rmodel):
    ref, q0 = weight_shift(rmodel)
    ctl = KinematicController(rmodel, ref, q0, ControllerOptions(feedback=False))
    data = rmodel.model.createData()
    torso = rmodel.model.getFrameId(rmodel.torso_link)
    for k in range(len(ref)):
        q = ctl.step(k)
        joints = q[rmodel.q_index]
        assert np.all(joints >= rmodel.lower) and np.all(joints <= rmodel.upper)
        pin.framesForwardKinematics(rmodel.model, data, q)
        com = pin.centerOfMass(rmodel.model, data, q)
        k1 = min(k + 1, len(ref) - 1)
        assert np.linalg.norm(com - ref.com[k1]) < 2e-3
        for fid, pose in ((rmodel.left_sole, LEFT), (rmodel.right_sole, RIGHT)):
            assert np.linalg.norm(data.oMf[fid].translation - pose[:3]) < 1e-3
        # Torso upright, facing the feet's mean yaw.
        z_axis = data.oMf[torso].rotation[:, 2]
        assert z_axis[2] > np.cos(0.02)
        x_axis = data.oMf[torso].rotation[:, 0]
        assert np.arctan2(x_axis[1], x_axis[0]) == pytest.approx(0.3, abs=0.02)
    # The head camera looks ahead, pitched down by head_pitch.
    cam = data.oMf[rmodel.camera].rotation[:, 0]
    assert -np.arcsin(cam[2]) == pytest.approx(ctl.options.head_pitch, abs=0.05)


def test_closed_loop_weight_shift_in_physics(rmodel):
    robot = rmodel.robot
    ref, q0 = weight_shift(rmodel)
    scene = profile_scene(robot, lambda x: 0.0, (-1.0, 1.0), (LEFT, RIGHT))
    qpos = scene.start_qpos.copy()
    JointMap.build(scene.model, rmodel).to_mujoco(q0, qpos)
    sim = WalkSimulator(scene, rmodel, qpos=qpos)
    sim.feed(ref)
    errors = []
    while sim.ticks_left:
        state = sim.step()
        errors.append(np.linalg.norm(state.com - ref.com[state.tick]))
    assert max(errors) < 0.03
    assert np.mean(errors) < 0.015


def test_reference_from_gait_follows_plan(rmodel):
    plan = straight_plan(3)
    gait = generate_gait(plan, rmodel.robot)
    ref = reference_from_gait(gait, 0.01)
    assert ref.period == pytest.approx(0.01)
    assert ref.duration == pytest.approx(gait.time[-1], abs=0.01)
    np.testing.assert_allclose(ref.left[0], plan.poses()[1])
    np.testing.assert_allclose(ref.right[0], plan.poses()[0])
    # Step 0 swings the right foot, from footstep 0 to footstep 2.
    t_mid = gait.timeline.step_start(0) + 0.3
    k = int(round(t_mid / 0.01))
    assert ref.support[k] == 1  # left support
    assert ref.right[k, 2] > 0.02
    assert len(ref.swings) == plan.n_steps


def test_timeline_sample_feet_matches_the_per_time_methods(rmodel):
    plan = straight_plan(3)
    timeline = generate_gait(plan, rmodel.robot).timeline
    times = np.arange(0.0, timeline.duration, 0.01)
    left, right, contact, step = timeline.sample_feet(times)
    for k, t in enumerate(times):
        poses = timeline.foot_poses(float(t))
        for arr, foot in ((left, "left"), (right, "right")):
            np.testing.assert_array_equal(arr[k, :3], poses[foot][0])
            assert arr[k, 3] == poses[foot][1]
        touching = timeline.contact(float(t))
        assert (contact[k, 0], contact[k, 1]) == (touching["left"], touching["right"])
        assert step[k] == timeline.step_at(float(t))
    assert not contact.all()  # single supports were sampled


def test_tasks_view_matches_the_solved_rows(rmodel):
    """The inspection view of the tasks gives the step the controller takes."""
    from stairkit.robot.kinematics import solve_dls

    ref, q0 = weight_shift(rmodel)
    ctl = KinematicController(rmodel, ref, q0, ControllerOptions(feedback=False))
    dv = solve_dls(ctl.tasks(5, q0), rmodel.model.nv, rmodel.control.weights.damping)
    np.testing.assert_allclose(dv, ctl._solve(), atol=1e-10)


@pytest.mark.parametrize("rooted", [False, True])
def test_contact_rooted_step_keeps_the_loaded_sole_still(rmodel, rooted):
    """Closed loop on a body rolled 0.05 rad, the left sole alone loaded: with
    ``contact_root`` the step's base motion is the one the joints imply with that sole
    still (it does not move to first order); the free-floating step moves it (its
    correction is a base roll, which the next measurement throws away)."""
    ref, q0 = weight_shift(rmodel)
    options = ControllerOptions(feedback=True, contact_root=rooted)
    ctl = KinematicController(rmodel, ref, q0, options)
    q_meas = q0.copy()
    roll = pin.Quaternion(pin.utils.rpyToMatrix(0.05, 0.0, 0.0)).coeffs()  # x, y, z, w
    q_meas[3:7] = roll
    loaded = np.array([True, False])
    ctl.step(0, q_meas, None, loaded)
    # The step from the evaluation configuration (measured base, anchored) to the command.
    dv = pin.difference(rmodel.model, ctl._q_eval, ctl.q_cmd)
    jac = pin.getFrameJacobian(rmodel.model, ctl.data, rmodel.left_sole,
                               pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
    moved = np.abs(jac @ dv).max()  # the left sole's first-order motion [m, rad]
    assert ctl._roots == ((0,) if rooted else ())
    assert np.abs(dv[6:]).max() > 0.01  # the joints move in both
    if rooted:
        assert moved < 1e-9
    else:
        assert moved > 1e-3
