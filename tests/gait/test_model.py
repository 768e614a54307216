import math

import numpy as np
import pytest
from scipy.integrate import quad, solve_ivp

from stairkit.gait.model import LipModel, max_zmp_velocity, stability_weights, tail_integrals
from stairkit.gait.mpc_cvxpy import stability_rhs
from stairkit.gait.schedule import MpcSchedule
from tests.fixtures.gait_plans import straight_walk


def test_discrete_model_matches_ode(robot):
    model = LipModel.from_params(robot.gait)
    eta, g = model.eta, model.gravity
    com, vel, zmp, u = np.array([0.1, -0.2, 0.8]), np.array([0.3, 0.1, -0.05]), \
        np.array([0.05, -0.1, 0.02]), np.array([0.4, -0.7, 0.2])

    def rhs(t, s):
        c, cd = s[:3], s[3:]
        return np.concatenate([cd, eta**2 * (c - (zmp + u * t)) - np.array([0, 0, g])])

    sol = solve_ivp(rhs, (0.0, model.delta), np.concatenate([com, vel]), rtol=1e-12, atol=1e-12)
    c1, v1, z1 = model.integrate(com, vel, zmp, u)
    np.testing.assert_allclose(c1, sol.y[:3, -1], atol=1e-10)
    np.testing.assert_allclose(v1, sol.y[3:, -1], atol=1e-9)
    np.testing.assert_allclose(z1, zmp + model.delta * u)


def test_stability_weights_and_tail_against_quadrature():
    eta, delta = 3.6, 0.01
    w0, w1 = stability_weights(eta, delta)
    assert w0 == pytest.approx(quad(lambda s: eta * math.exp(-eta * s) * (1 - s / delta), 0,
                                    delta)[0], rel=1e-10)
    assert w1 == pytest.approx(quad(lambda s: eta * math.exp(-eta * s) * s / delta, 0,
                                    delta)[0], rel=1e-10)
    rng = np.random.default_rng(0)
    samples = rng.normal(size=(60, 1))
    times = np.arange(60) * delta
    end = times[-1]
    ref = sum(quad(lambda t: eta * math.exp(-eta * t) * np.interp(t, times, samples[:, 0]),
                   a, b)[0] for a, b in zip(times[:-1], times[1:]))
    ref += math.exp(-eta * end) * samples[-1, 0]
    assert tail_integrals(samples, eta, delta)[0, 0] == pytest.approx(ref, abs=1e-9)


def test_v_max_satisfies_slope_condition_22(robot):
    gait = robot.gait
    v = max_zmp_velocity(gait, robot.foot_size)
    dz = gait.box_size[2]
    slack = []
    for d, dt in zip(robot.foot_size, gait.box_size[:2]):
        lhs = (dz / 2) / (d / 2 - dt / 2)
        rhs = (gait.com_height - dz / 2 - v / gait.eta) / (d / 2 + dt / 2 + v / gait.eta)
        slack.append(rhs - lhs)
    assert min(slack) == pytest.approx(0.0, abs=1e-12)  # (22) holds, tight on one axis
    assert max(slack) >= 0.0
    assert v == pytest.approx(1.4969, abs=1e-4)  # paper values, HRP-4 sole 0.25 x 0.13


def test_rest_state_satisfies_stability_constraint(robot):
    sched = MpcSchedule.from_plan(straight_walk(n_steps=2), robot)
    k = sched.n_ticks
    com, vel, zmp = sched.box_center[k] + [0.0, 0.0, sched.model.com_offset], np.zeros(3), \
        sched.box_center[k]
    rhs = stability_rhs(sched, sched.tick(k), com, vel)
    np.testing.assert_allclose(sched.stability_row.sum() * zmp, rhs, atol=1e-12)
