import dataclasses

import numpy as np
import pytest

from stairkit.errors import GaitError, InputError
from stairkit.gait.gait import generate_gait
from stairkit.gait.ismpc import IsMpc, MpcState
from tests.fixtures.gait_plans import stair_walk, straight_walk, wide_walk


def _with_gait(robot, **changes):
    return dataclasses.replace(robot, gait=dataclasses.replace(robot.gait, **changes))


@pytest.mark.parametrize("beta", [None, 10.0], ids=["paper-beta", "beta10-active-box"])
def test_fast_and_cvxpy_paths_agree_over_a_whole_plan(robot, beta):
    plan = straight_walk(n_steps=3) if beta is None else wide_walk(3)
    if beta is not None:  # a small beta lets the ZMP reach the box edges: (19) active
        robot = _with_gait(robot, beta=beta)
        mpc, active = IsMpc(plan, robot), 0
        state = mpc.initial_state()
        for _ in range(mpc.n_ticks + 1):
            state = mpc.step(state).next_state
            active += mpc._fast.last_iterations > 0
        assert active > 100
    fast = generate_gait(plan, robot, method="fast")
    ref = generate_gait(plan, robot, method="cvxpy")
    assert fast.time.shape == ref.time.shape
    assert np.max(np.abs(fast.zmp_vel - ref.zmp_vel)) < 1e-6
    np.testing.assert_allclose(fast.com, ref.com, atol=1e-6)


def test_gait_arrays_and_final_rest(robot):
    plan = stair_walk(n_up=2, n_down=1)
    gait = generate_gait(plan, robot)
    n = len(gait.time)
    assert n == round(gait.timeline.duration / robot.gait.delta) + 1
    for name in ("com", "com_vel", "com_acc", "zmp", "zmp_vel", "box_center"):
        assert getattr(gait, name).shape == (n, 3)
    assert gait.box_yaw.shape == gait.qp_solve_s.shape == (n,)
    assert np.all(gait.qp_solve_s > 0)
    # ZMP integrates its own input.
    np.testing.assert_allclose(np.diff(gait.zmp, axis=0), robot.gait.delta * gait.zmp_vel[:-1],
                               atol=1e-12)
    rest = gait.timeline.final_point + [0, 0, robot.gait.com_height]
    assert np.linalg.norm(gait.com[-1] - rest) < 1e-3
    assert np.linalg.norm(gait.com_vel[-1]) < 1e-3
    assert gait.com[:, 2].max() > rest[2]  # the CoM climbed


def test_step_too_long_for_v_max_names_the_step(robot):
    plan = straight_walk(n_steps=4, length=0.65)  # box slides 0.65 m in 0.4 s after step 0
    with pytest.raises(GaitError, match=r"step 0 at t = 1\.60 s: .* 1\.625 m/s along x, .*"
                       r"v_max = 1\.497"):
        generate_gait(plan, robot)


def test_infeasible_start_names_time(robot):
    hurried = _with_gait(robot, initial_rest=0.0)
    with pytest.raises(GaitError, match=r"initial double support at t = 0\.00 s: IS-MPC QP "
                       "infeasible"):
        generate_gait(straight_walk(), hurried)


def test_unknown_method_lists_choices(robot):
    with pytest.raises(InputError, match="fast, cvxpy"):
        generate_gait(straight_walk(), robot, method="osqp")


def test_incremental_mpc_closed_loop_with_measurement_noise(robot):
    plan = straight_walk(n_steps=3)
    mpc = IsMpc(plan, robot)
    rng = np.random.default_rng(3)
    state = mpc.initial_state()
    for _ in range(mpc.n_ticks):
        out = mpc.step(state)
        nxt = out.next_state
        state = MpcState(nxt.com + rng.normal(0, 2e-4, 3), nxt.com_vel + rng.normal(0, 1e-3, 3),
                         nxt.zmp)
    assert mpc.tick == mpc.n_ticks
    assert out.zmp_vel_plan.shape == (robot.gait.horizon, 3)
    assert np.linalg.norm(state.com[:2] - mpc.timeline.final_point[:2]) < 0.01
