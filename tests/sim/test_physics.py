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
from stairkit.sim import Push, SimOptions, WalkFall, WalkSimulator, simulate_walk
from stairkit.sim.contacts import ContactModel, ground_forces, ground_forces_reference
from stairkit.sim.falls import FallCheck, LastLanding, check_fall, support_hull_distance
from tests.fixtures.walks import profile_scene, straight_plan


@pytest.fixture(scope="module")
def rmodel():
    return load_robot_model(load_robot("hrp4"))


@pytest.fixture(scope="module")
def flat_walk(rmodel):
    plan = straight_plan(3)
    gait = generate_gait(plan, rmodel.robot)
    ref = reference_from_gait(gait, rmodel.control.control_period)
    scene = profile_scene(rmodel.robot, lambda x: 0.0, (-1.0, 2.0), (ref.left[0], ref.right[0]))
    return scene, ref, gait


def test_standing_ground_reaction_carries_the_weight(rmodel, flat_walk):
    scene, _, _ = flat_walk
    model = scene.model
    data = mujoco.MjData(model)
    data.qpos[:] = scene.start_qpos
    for i in range(model.nu):  # servos hold the stance
        data.ctrl[i] = data.qpos[model.jnt_qposadr[model.actuator_trnid[i, 0]]]
    for _ in range(500):
        mujoco.mj_step(model, data)
    contacts = ContactModel.build(model, scene.root_body,
                                  (sole_geom_name(rmodel, "left"), sole_geom_name(rmodel, "right")))
    forces = ground_forces(model, data, contacts)
    weight = rmodel.mass * 9.81
    assert forces.force[2] == pytest.approx(weight, rel=0.02)
    assert abs(forces.force[0]) < 0.02 * weight and abs(forces.force[1]) < 0.02 * weight
    assert forces.foot_force[0, 2] == pytest.approx(weight / 2, rel=0.2)
    assert not forces.other_contact
    # The centre of pressure lies between the feet, on the ground.
    assert abs(forces.cop[1]) < 0.03 and abs(forces.cop[2]) < 1e-3
    # The kernel sums what mj_contactForce gives, contact by contact.
    twin = ground_forces_reference(model, data, contacts)
    assert data.ncon >= 8
    np.testing.assert_allclose(forces.foot_force, twin.foot_force, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(forces.cop, twin.cop, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(forces.foot_cop, twin.foot_cop, rtol=1e-12, atol=1e-12)
    # Each sole's own centre of pressure lies under that sole (the feet 0.2 m apart).
    soles = [data.geom_xpos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM,
                                              sole_geom_name(rmodel, side))]
             for side in ("left", "right")]
    for foot in (0, 1):
        assert np.linalg.norm(forces.foot_cop[foot, :2] - soles[foot][:2]) < 0.05
    assert (forces.other_geom, forces.other_force) == (twin.other_geom, twin.other_force)


def test_contact_kernel_compiles_once_for_every_contact_count(rmodel, flat_walk):
    """MuJoCo's contact views are C-contiguous with one contact and strided with more: one
    compiled kernel serves both (a lazily typed one compiled a second time mid-walk)."""
    from stairkit.sim.contacts import CONTACT_FIELDS, _sum_elliptic, contact_arrays

    scene, _, _ = flat_walk
    model = scene.model
    data = mujoco.MjData(model)
    data.qpos[:] = scene.start_qpos
    for i in range(model.nu):
        data.ctrl[i] = data.qpos[model.jnt_qposadr[model.actuator_trnid[i, 0]]]
    for _ in range(200):
        mujoco.mj_step(model, data)
    contacts = ContactModel.build(model, scene.root_body,
                                  (sole_geom_name(rmodel, "left"), sole_geom_name(rmodel, "right")))
    con = data.contact
    assert data.ncon >= 2 and not con.geom.flags["C_CONTIGUOUS"]  # strided views
    sums = []
    for rows in (slice(0, 1), slice(0, data.ncon)):  # MuJoCo's views of 1 and of n contacts
        views = type("Contacts", (), {f: getattr(con, f)[rows] for f in CONTACT_FIELDS})
        feet, cop, other = np.zeros((2, 3)), np.full(3, np.nan), np.array([-1, -1])
        _sum_elliptic(*contact_arrays(views), data.efc_force, contacts.robot_geom,
                      contacts.sole_of_geom, feet, cop, np.full((2, 3), np.nan), other)
        sums.append(feet)
    np.testing.assert_array_equal(sums[1], ground_forces(model, data, contacts).foot_force)
    assert len(_sum_elliptic.signatures) == 1  # ground_forces passes the same arrays
    assert sums[1][:, 2].sum() > sums[0][:, 2].sum() > 0.0


def test_fall_checks_name_time_cause_and_footstep():
    params = FallParams(base_drop=0.25, max_tilt=0.8, landing_tolerance=0.06, contact_force=40.0)
    up = np.array([0.0, 0.0, 1.0])
    ok = FallCheck(1.0, np.array([0, 0, 0.75]), np.array([0, 0, 0.757]), up, None)
    check_fall(ok, params)
    last = LastLanding(7, "right", 0.021, 0.004)
    cases = [
        (FallCheck(2.5, np.array([0, 0, 0.4]), np.array([0, 0, 0.757]), up, None,
                   last_landing=last), "drop"),
        (FallCheck(2.5, np.zeros(3) + [0, 0, 0.75], np.array([0, 0, 0.757]),
                   np.array([0.0, np.sin(1.0), np.cos(1.0)]), None, last_landing=last), "tilt"),
        (FallCheck(2.5, np.array([0, 0, 0.75]), np.array([0, 0, 0.757]), up, "l_thigh",
                   last_landing=last), "contact"),
        (FallCheck(2.5, np.array([0, 0, 0.75]), np.array([0, 0, 0.757]), up, None, 0.3, 0.2,
                   last_landing=last), "tipping"),
    ]
    for check, cause in cases:
        with pytest.raises(FallError, match=rf"t = 2\.50 s \({cause}\).*footstep 7 "
                           r"\(right sole 0\.021 m off") as info:
            check_fall(check, params)
        assert info.value.cause == cause


def test_support_hull_distance():
    soles = np.array([[0.0, 0.125, 0.0, 0.0], [0.0, -0.125, 0.0, 0.0]])
    half = np.array([0.125, 0.065])
    both, left = np.array([True, True]), np.array([True, False])
    assert support_hull_distance(np.array([0.0, 0.0]), soles, both, half) == 0.0
    assert support_hull_distance(np.array([0.0, 0.0]), soles, left, half) == pytest.approx(0.06)
    assert support_hull_distance(np.array([0.325, 0.0]), soles, both, half) == pytest.approx(0.2)
    assert support_hull_distance(np.zeros(2), soles, np.zeros(2, bool), half) == np.inf


def test_walk_without_push_and_fall_on_push(rmodel, flat_walk):
    scene, ref, _ = flat_walk
    result = simulate_walk(scene, rmodel, ref)
    m = result.metrics
    assert m.steps_done == 3 and result.fall is None
    assert m.landing_error_max_m < 0.015 and m.landing_yaw_error_max_rad < 0.03
    assert 0.0 < m.force_ratio_peak < 0.5
    assert result.recording.qpos.shape == (len(result.recording.time), scene.model.nq)
    push = SimOptions(pushes=(Push(1.5, 0.2, (0.0, 600.0, 0.0)),))  # 120 N s sideways
    with pytest.raises(WalkFall, match=r"robot fell at t = \d+\.\d\d s \((tilt|contact|drop|"
                       r"tipping)\)") as info:
        simulate_walk(scene, rmodel, ref, push)
    fallen = info.value.result
    assert fallen.recording.time[-1] < ref.duration
    assert fallen.fall_cause in ("tilt", "contact", "drop", "tipping")
    assert info.value.exit_code == 3


def test_simulator_steps_and_appends_while_walking(rmodel, flat_walk):
    """The on-line use: start on a first part of the reference, append the rest while
    walking, read the state every tick."""
    scene, ref, _ = flat_walk
    cut = int(np.flatnonzero(np.diff(ref.support.astype(int)) != 0)[2]) + 1  # a phase start
    first = type(ref)(ref.time[:cut], ref.com[:cut].copy(), ref.com_vel[:cut].copy(),
                      ref.zmp[:cut].copy(), ref.left[:cut], ref.right[:cut],
                      ref.support[:cut], ref.step[:cut], ref.swings)
    rest = type(ref)(ref.time[cut:] - ref.time[cut], ref.com[cut:].copy(),
                     ref.com_vel[cut:].copy(), ref.zmp[cut:].copy(), ref.left[cut:],
                     ref.right[cut:], ref.support[cut:], ref.step[cut:], ())
    sim = WalkSimulator(scene, rmodel)
    sim.feed(first)
    assert sim.ticks_left == cut
    states = [sim.step() for _ in range(cut - 5)]
    sim.feed(rest)
    assert sim.ticks_left == len(ref) - (cut - 5)
    while sim.ticks_left:
        states.append(sim.step())
    sim.hold(20)
    for _ in range(20):
        states.append(sim.step())
    assert [s.tick for s in states] == list(range(len(ref) + 20))
    last = states[-1]
    assert last.loaded.all() and np.isfinite(last.zmp).all()
    assert np.linalg.norm(last.com[:2] - ref.com[-1, :2]) < 0.03
    assert sorted(set(last.footstep)) == [3, 4]
    result = sim.result()
    assert result.metrics.steps_done == 3
    assert result.metrics.landing_error_max_m < 0.015
    whole = simulate_walk(scene, rmodel, ref)
    assert abs(whole.metrics.landing_error_max_m - result.metrics.landing_error_max_m) < 0.003


def test_kinematic_mode_follows_the_plan(rmodel, flat_walk):
    scene, ref, _ = flat_walk
    result = simulate_walk(scene, rmodel, ref, SimOptions(mode="kinematic"))
    assert result.recording.mode == "kinematic"
    assert result.metrics.landing_error_max_m < 1e-3
    assert result.metrics.com_error_max_m < 0.01
    assert np.isnan(result.metrics.force_ratio_peak)


def test_walk_with_localization_and_encoder_noise(rmodel, flat_walk):
    scene, ref, _ = flat_walk
    noisy = simulate_walk(scene, rmodel, ref, SimOptions(base_noise=0.002, joint_noise=0.002,
                                                        seed=1))
    assert noisy.metrics.steps_done == 3 and noisy.fall is None
    assert noisy.metrics.landing_error_max_m < 0.03
