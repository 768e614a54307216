import numpy as np
import pytest

from stairkit.errors import GaitError
from stairkit.gait.gait import generate_gait
from stairkit.gait.mpc_cvxpy import build_mpc, solve_mpc
from stairkit.gait.mpc_fast import FastMpc, _solve_tick, condensed_matrices
from stairkit.gait.schedule import MpcSchedule
from tests.fixtures.gait_plans import wide_walk


@pytest.fixture(scope="module")
def setup(robot):
    sched = MpcSchedule.from_plan(wide_walk(n_steps=3), robot)
    return sched, FastMpc(sched), build_mpc(sched)


def test_condensed_matrices_reproduce_lifted_cost(setup):
    sched, _, mpc = setup
    assert mpc.problem.is_dpp()  # compiled once, parameters only change
    mats = condensed_matrices(sched)
    rng = np.random.default_rng(1)
    u, p, z0 = rng.normal(size=sched.horizon), rng.normal(size=sched.horizon), 0.3
    zmp = z0 + sched.delta * np.cumsum(u)
    cost = 0.5 * (u @ u + sched.beta * np.sum((zmp - p) ** 2))
    q = sched.beta * sched.delta * mats["L"].T @ (z0 - p)
    const = 0.5 * sched.beta * np.sum((z0 - p) ** 2)
    assert 0.5 * u @ mats["H"] @ u + q @ u + const == pytest.approx(cost, rel=1e-12)
    lhs = sched.stability_row @ np.concatenate([[z0], zmp])
    assert float(mats["a0"]) * z0 + mats["a"] @ u == pytest.approx(lhs, rel=1e-12)


def test_active_constraints_match_clarabel(setup, robot):
    """Perturbed states force box and velocity constraints active; both solvers agree."""
    sched, fast, mpc = setup
    rng = np.random.default_rng(2)
    gait = generate_gait(wide_walk(n_steps=3), robot)
    active = infeasible = 0
    for k in rng.integers(60, sched.n_ticks - 150, size=16):
        shift = rng.uniform(-0.015, 0.015, 3)
        zmp, com = gait.zmp[k] + shift, gait.com[k] + shift
        vel = gait.com_vel[k] + rng.uniform(-0.06, 0.06, 3)
        try:
            u_fast = fast.solve(int(k), com, vel, zmp)
        except GaitError:
            infeasible += 1
            with pytest.raises(GaitError):
                solve_mpc(mpc, sched, int(k), com, vel, zmp)
            continue
        active += fast.last_iterations > 0
        u_ref = solve_mpc(mpc, sched, int(k), com, vel, zmp)
        np.testing.assert_allclose(u_fast, u_ref, atol=1e-6)
    # The test exercises the active set, not only the equality-constrained solve.
    assert active >= 5, (active, infeasible)


def test_python_twin_matches_compiled_kernel(setup):
    sched, fast, _ = setup
    k = 200
    zmp = sched.box_center[k] + [0.015, -0.02, 0.01]
    com = zmp + [0.01, 0.0, sched.model.com_offset]
    data = sched.tick(k)
    from stairkit.gait.mpc_cvxpy import stability_rhs
    args = (fast._hinv, fast._g, fast._m, fast._a, fast._h_a, fast._g_a, fast._a_h_a,
            fast._a0, sched.beta, zmp, stability_rhs(sched, data, com, np.array([0.05, 0, 0])),
            np.ascontiguousarray(data.box_center), np.ascontiguousarray(data.box_yaw),
            fast._half, sched.v_max, sched.delta, 1e-10, 2000)
    u_jit, status_jit, it_jit = _solve_tick(*args)
    u_py, status_py, it_py = _solve_tick.py_func(*args)
    assert (status_jit, it_jit) == (status_py, it_py) and it_jit > 0
    np.testing.assert_allclose(u_jit, u_py, atol=1e-12)


def test_infeasible_tick_raises_gait_error_in_both_paths(setup):
    sched, fast, mpc = setup
    k = 300
    zmp = sched.box_center[k]
    com = zmp + [0, 0, sched.model.com_offset]
    vel = np.array([0.0, 1.5, 0.0])  # a push no ZMP in the box can recover
    with pytest.raises(GaitError, match=r"step \d+ at t = 3.00 s: IS-MPC QP infeasible"):
        fast.solve(k, com, vel, zmp)
    with pytest.raises(GaitError, match=r"step \d+ at t = 3.00 s"):
        solve_mpc(mpc, sched, k, com, vel, zmp)
