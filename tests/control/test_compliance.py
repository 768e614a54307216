"""Force-level compliance of the soles: the ZMP split and the three admittance laws."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from stairkit.control.compliance import SoleCompliance, distribute_zmp, sole_support_point
from stairkit.control.controller import ControllerOptions, KinematicController
from stairkit.control.reference import SUPPORT_DOUBLE, WalkReference
from stairkit.robot import load_robot
from stairkit.robot.control_params import ComplianceParams
from stairkit.robot.model import load_robot_model
from stairkit.robot.stance import stance_configuration

HALF = np.array([0.125, 0.065])
LEFT = np.array([0.0, 0.1, 0.0, 0.0])
RIGHT = np.array([0.0, -0.1, 0.0, 0.0])
BOTH = np.array([True, True])
FLAT = np.array([False, False])


def test_zmp_between_the_soles_is_split_by_distance():
    soles = np.stack([LEFT, RIGHT])
    share = distribute_zmp(np.array([0.0, 0.0]), soles, BOTH, FLAT, HALF)
    np.testing.assert_allclose(share.ratio, [0.5, 0.5])
    # Between the soles: the least ankle torques, each CoP at its sole's centre ...
    np.testing.assert_allclose(share.cop, np.zeros((2, 2)))
    # ... and the weight split by distance.
    share = distribute_zmp(np.array([0.0, 0.05]), soles, BOTH, FLAT, HALF)
    np.testing.assert_allclose(share.ratio, [0.75, 0.25])
    # Off the line between the centres: both CoPs move by that much.
    share = distribute_zmp(np.array([0.03, 0.0]), soles, BOTH, FLAT, HALF)
    np.testing.assert_allclose(share.cop, [[0.03, 0.0], [0.03, 0.0]])
    # On the left sole: all of it there, the CoP where the ZMP is.
    share = distribute_zmp(np.array([0.05, 0.12, 0.3]), soles, BOTH, FLAT, HALF)
    np.testing.assert_allclose(share.ratio, [1.0, 0.0])
    np.testing.assert_allclose(share.cop[0], [0.05, 0.02])


def test_single_support_and_heel_lift_and_yaw():
    soles = np.stack([LEFT, RIGHT])
    share = distribute_zmp(np.array([0.3, -0.1]), soles, np.array([False, True]), FLAT, HALF)
    np.testing.assert_allclose(share.ratio, [0.0, 1.0])
    np.testing.assert_allclose(share.cop[1], [0.125, 0.0])  # clipped into the sole
    # A lifted heel bears on its toe edge only: its support centre is the toe edge's.
    share = distribute_zmp(np.array([-0.3, -0.1]), soles, np.array([False, True]),
                           np.array([False, True]), HALF)
    np.testing.assert_allclose(share.cop[1], [0.125, 0.0])
    point = sole_support_point(np.array([-0.3, -0.1]), RIGHT, HALF, heel_lift=True)
    np.testing.assert_allclose(point, [0.125, 0.0])
    # In the sole's own frame: a sole turned by 90 degrees.
    turned = np.array([0.0, 0.0, 0.0, np.pi / 2])
    point = sole_support_point(np.array([0.0, 0.05]), turned, HALF, heel_lift=False)
    np.testing.assert_allclose(point, [0.05, 0.0], atol=1e-12)


def _update(comply, cop_local, normal=(200.0, 200.0), contact=BOTH, zmp=(0.0, 0.0)):
    soles = np.stack([LEFT, RIGHT])
    rotations = np.tile(np.eye(3), (2, 1, 1))
    force = np.zeros((2, 3))
    force[:, 2] = normal
    cop = np.zeros((2, 3))
    cop[:, :2] = soles[:, :2] + np.asarray(cop_local)
    comply.update(np.asarray(zmp), soles[:, :3], soles[:, 3], rotations, np.asarray(contact),
                  FLAT, force, cop)


def test_foot_damping_yields_toward_the_reference_cop():
    params = ComplianceParams(cop_admittance=0.01)
    comply = SoleCompliance(params, HALF, 0.01)
    # Left sole bearing on its outer (+y) edge, right on its toe; references: the centres.
    _update(comply, [[0.0, 0.065], [0.125, 0.0]])
    # +y edge loaded: roll positive (that edge goes up); toe loaded: pitch negative (toe up).
    assert comply.tilt[0, 0] == pytest.approx(0.01 * 0.01 * 200.0 * 0.065)
    assert comply.tilt[0, 1] == pytest.approx(0.0)
    assert comply.tilt[1, 1] == pytest.approx(-0.01 * 0.01 * 200.0 * 0.125)
    # At the reference CoP nothing moves but the leak back to zero.
    before = comply.tilt.copy()
    _update(comply, [[0.0, 0.0], [0.0, 0.0]])
    np.testing.assert_allclose(comply.tilt, before * (1.0 - 0.01 / params.leak))
    # In the single support the CoP is the balance's: no damping, the offsets leak.
    before = comply.tilt.copy()
    _update(comply, [[0.0, 0.065], [0.125, 0.0]], contact=np.array([True, False]))
    np.testing.assert_allclose(comply.tilt[0], before[0] * (1.0 - 0.01 / params.leak))
    # Clipped to the limit.
    for _ in range(2000):
        _update(comply, [[0.0, 0.065], [0.125, 0.0]], normal=(2000.0, 2000.0))
    assert np.abs(comply.tilt).max() == pytest.approx(params.tilt_limit)


def test_force_difference_lifts_the_overloaded_sole():
    comply = SoleCompliance(ComplianceParams(dfz_admittance=1e-4), HALF, 0.01)
    # ZMP midway (half each), the left sole bears 300 N of 400.
    _update(comply, [[0.0, 0.0], [0.0, 0.0]], normal=(300.0, 100.0))
    assert comply.height[0] == pytest.approx(0.5 * 1e-4 * 200.0 * 0.01)
    assert comply.height[1] == pytest.approx(-comply.height[0])
    np.testing.assert_allclose(comply.rate[:, 2], comply.height)
    # Single support: no difference to control, the offsets leak away.
    _update(comply, [[0.0, 0.0], [0.0, 0.0]], normal=(400.0, 0.0),
            contact=np.array([True, False]))
    assert 0.0 < comply.height[0] < 0.5 * 1e-4 * 200.0 * 0.01


def test_horizontal_admittance_relaxes_the_internal_force():
    comply = SoleCompliance(ComplianceParams(horizontal_admittance=1e-4), HALF, 0.01)
    soles = np.stack([LEFT, RIGHT])
    force = np.array([[0.0, -60.0, 200.0], [0.0, 60.0, 200.0]])  # the legs push outward
    cop = np.concatenate([soles[:, :2], np.zeros((2, 1))], axis=1)
    comply.update(np.zeros(2), soles[:, :3], soles[:, 3], np.tile(np.eye(3), (2, 1, 1)), BOTH,
                  FLAT, force, cop)
    # Each sole yields along the ground's push on it: the soles move together.
    assert comply.shift[0, 1] == pytest.approx(-60.0 * 1e-4 * 0.01)
    assert comply.shift[1, 1] == pytest.approx(60.0 * 1e-4 * 0.01)


def test_controller_tilts_the_commanded_sole_by_the_offset():
    """Closed loop, both soles down, the left one bearing on its outer edge: with foot
    damping its commanded sole rolls that edge up; without, it stays flat."""
    rmodel = load_robot_model(load_robot("hrp4"))
    left, right = np.array([0.0, 0.1, 0.0, 0.0]), np.array([0.0, -0.1, 0.0, 0.0])
    q0 = stance_configuration(rmodel, left, right)
    com = pin.centerOfMass(rmodel.model, rmodel.model.createData(), q0)
    n = 40
    t = np.arange(n) * 0.01
    zmp = np.tile([com[0], com[1], 0.0], (n, 1))
    ref = WalkReference(t, np.tile(com, (n, 1)), np.zeros((n, 3)), zmp,
                        np.tile(left, (n, 1)), np.tile(right, (n, 1)),
                        np.full(n, SUPPORT_DOUBLE, dtype=np.int8), np.full(n, -1))
    force = np.array([[0.0, 0.0, 200.0], [0.0, 0.0, 200.0]])
    cop = np.array([[0.0, 0.165, 0.0], [0.0, -0.1, 0.0]])  # left: outer edge
    rolls = []
    for gain in (0.0, 0.05):
        options = ControllerOptions(feedback=True,
                                    compliance=ComplianceParams(cop_admittance=gain))
        ctl = KinematicController(rmodel, ref, q0, options)
        for k in range(n):
            q = ctl.step(k, q0, zmp[k], BOTH, force, cop)
        data = rmodel.model.createData()
        pin.framesForwardKinematics(rmodel.model, data, q)
        rot = data.oMf[rmodel.left_sole].rotation
        rolls.append(float(np.arctan2(rot[2, 1], rot[2, 2])))
    assert abs(rolls[0]) < 1e-3
    assert rolls[1] > 0.02
