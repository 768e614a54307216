"""Physics pieces: ground reaction of a standing robot, fall detection, falls on a push."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from stairkit.control.reference import reference_from_gait
from stairkit.errors import FallError
from stairkit.gait import generate_gait
from stairkit.robot import load_robot
from stairkit.robot.control_params import FallParams
from stairkit.robot.model import load_robot_model, sole_geom_name
from stairkit.robot.stance import stance_qpos
from stairkit.sim.contacts import ContactModel, ground_forces
from stairkit.sim.demo_plans import profile_scene, straight_plan
from stairkit.sim.falls import FallCheck, check_fall
from stairkit.sim.simulate import SimOptions, WalkFall, simulate_walk


@pytest.fixture(scope="module")
def rmodel():
    return load_robot_model(load_robot("hrp4"))


@pytest.fixture(scope="module")
def flat_walk(rmodel):
    plan = straight_plan(3)
    gait = generate_gait(plan, rmodel.robot)
    ref = reference_from_gait(gait, rmodel.control.control_period)
    model = profile_scene(rmodel.robot, lambda x: 0.0, (-1.0, 2.0)).compile()
    qpos = stance_qpos(rmodel.robot, ref.left[0], ref.right[0])
    return model, qpos, ref, gait


def test_standing_ground_reaction_carries_the_weight(rmodel, flat_walk):
    model, qpos, _, _ = flat_walk
    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    for i in range(model.nu):  # servos hold the stance
        data.ctrl[i] = data.qpos[model.jnt_qposadr[model.actuator_trnid[i, 0]]]
    for _ in range(500):
        mujoco.mj_step(model, data)
    contacts = ContactModel.build(model, rmodel.base_link,
                                  (sole_geom_name(rmodel, "left"), sole_geom_name(rmodel, "right")))
    forces = ground_forces(model, data, contacts)
    weight = rmodel.mass * 9.81
    assert forces.force[2] == pytest.approx(weight, rel=0.02)
    assert abs(forces.force[0]) < 0.02 * weight and abs(forces.force[1]) < 0.02 * weight
    assert forces.foot_force[0, 2] == pytest.approx(weight / 2, rel=0.2)
    assert not forces.other_contact
    # The centre of pressure lies between the feet, on the ground.
    assert abs(forces.cop[1]) < 0.03 and abs(forces.cop[2]) < 1e-3


def test_fall_checks_name_time_and_cause():
    params = FallParams(base_drop=0.25, max_tilt=0.8, landing_tolerance=0.06, contact_force=40.0)
    up = np.array([0.0, 0.0, 1.0])
    ok = FallCheck(1.0, np.array([0, 0, 0.75]), np.array([0, 0, 0.757]), up, None, ())
    check_fall(ok, params)
    heel_off = FallCheck(1.0, np.array([0, 0, 0.75]), np.array([0, 0, 0.757]), up, None,
                         (("left", np.array([0.0, 0.0, 0.03]), np.zeros(3), 4, 0.001),))
    check_fall(heel_off, params)
    cases = [
        (FallCheck(2.5, np.array([0, 0, 0.4]), np.array([0, 0, 0.757]), up, None, ()), "CoM"),
        (FallCheck(2.5, np.zeros(3) + [0, 0, 0.75], np.array([0, 0, 0.757]),
                   np.array([0.0, np.sin(1.0), np.cos(1.0)]), None, ()), "tilted"),
        (FallCheck(2.5, np.array([0, 0, 0.75]), np.array([0, 0, 0.757]), up, "l_thigh", ()),
         "l_thigh"),
        (FallCheck(2.5, np.array([0, 0, 0.75]), np.array([0, 0, 0.757]), up, None,
                   (("left", np.array([0.1, 0.0, 0.08]), np.zeros(3), 4, 0.08),)),
         "wrong patch"),
        (FallCheck(2.5, np.array([0, 0, 0.75]), np.array([0, 0, 0.757]), up, None,
                   (("left", np.array([0.0, 0.0, 0.1]), np.zeros(3), 4, 0.05),)),
         "wrong patch"),
    ]
    for check, cause in cases:
        with pytest.raises(FallError, match=rf"t = 2\.50 s.*{cause}"):
            check_fall(check, params)


def test_walk_without_push_and_fall_on_push(rmodel, flat_walk):
    model, qpos, ref, gait = flat_walk
    result = simulate_walk(model, qpos, rmodel, ref, gait.timeline, rmodel.base_link)
    assert result.steps_done == 3
    assert np.nanmax(result.landing_errors) < 0.02
    assert 0.0 < result.force_ratio_peak < 0.5
    assert result.qpos.shape == (len(result.time), model.nq)
    push = SimOptions(push=(1.5, 0.2, 0.0, 600.0, 0.0))  # 120 N s sideways on the pelvis
    with pytest.raises(WalkFall, match=r"robot fell at t = \d+\.\d\d s") as info:
        simulate_walk(model, qpos, rmodel, ref, gait.timeline, rmodel.base_link, push)
    fallen = info.value.result
    assert fallen.time[-1] < ref.duration
    assert info.value.exit_code == 3


def test_kinematic_mode_follows_the_plan(rmodel, flat_walk):
    model, qpos, ref, gait = flat_walk
    result = simulate_walk(model, qpos, rmodel, ref, gait.timeline, rmodel.base_link,
                           SimOptions(mode="kinematic"))
    assert result.mode == "kinematic"
    assert np.nanmax(result.landing_errors) < 1e-3
    assert result.com_error_max < 0.01
    assert np.isnan(result.force_ratio_peak)


def test_walk_with_localization_noise(rmodel, flat_walk):
    model, qpos, ref, gait = flat_walk
    noisy = simulate_walk(model, qpos, rmodel, ref, gait.timeline, rmodel.base_link,
                          SimOptions(base_noise=0.002, seed=1))
    assert noisy.steps_done == 3
    assert np.nanmax(noisy.landing_errors) < 0.03
