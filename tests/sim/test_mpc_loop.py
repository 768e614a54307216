"""Closed-loop IS-MPC: one QP per tick, the measured correction scaled to a feasible one."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.control.reference import reference_from_gait
from stairkit.errors import GaitError, SimulationError
from stairkit.gait import generate_gait
from stairkit.gait.ismpc import IsMpc, MpcState
from stairkit.gait.mpc_fast import FastMpc
from stairkit.robot import load_robot
from stairkit.robot.model import load_robot_model
from stairkit.sim import PhysicsScene, SimOptions, WalkSimulator, landings
from stairkit.sim.mpc_loop import BOX_MARGIN, MAX_ITER, MpcLoop, estimate_gain, feasible_fraction
from tests.fixtures.walks import grid_plan, random_walk


@pytest.fixture(scope="module")
def rmodel():
    return load_robot_model(load_robot("hrp4"))


@pytest.fixture(scope="module")
def walk(rmodel):
    robot = rmodel.robot
    poses, grid = random_walk(robot, np.random.default_rng(0), 3, "rises")
    return poses, grid, grid_plan(poses, grid)


def _fraction(mpc: IsMpc, k: int, state: MpcState, error: np.ndarray, margin: float) -> float:
    sched = mpc.schedule
    data = sched.tick(k)
    eta = sched.model.eta
    return feasible_fraction(error, state.com[:2] + state.com_vel[:2] / eta,
                             sched.stability_row, state.zmp[:2], data.box_center[:, :2],
                             data.box_yaw, data.tail[:2], 0.5 * sched.box_size[:2], margin)


def test_feasible_fraction_keeps_small_errors_and_cuts_large_ones(rmodel, walk):
    mpc = IsMpc(walk[2], rmodel.robot, max_iter=2000)
    state = mpc.initial_state()
    for k in range(150):  # into the first step
        state = mpc.step(state, k).next_state
    k = 150
    assert _fraction(mpc, k, state, np.zeros(2), BOX_MARGIN) == 1.0
    assert _fraction(mpc, k, state, np.array([1e-4, 0.0]), 1.0) == 1.0
    rng = np.random.default_rng(1)
    cut = 0
    for _ in range(20):
        error = rng.normal(size=2)
        error *= 0.10 / np.linalg.norm(error)  # 10 cm off in p_u: beyond any box
        s = _fraction(mpc, k, state, error, BOX_MARGIN)
        s_full = _fraction(mpc, k, state, error, 1.0)
        assert 0.0 <= s < s_full < 1.0
        cut += 1
        # Within the shrunk boxes' reach the QP has a plan; beyond the whole boxes' none
        # (the bound of the whole boxes is necessary: the ZMP velocity bound only cuts).
        for scale, feasible in ((s, True), (1.02 * s_full, False)):
            com = state.com.copy()
            com[:2] += scale * error  # the whole error on the position: p_u moves by it
            trial = MpcState(com, state.com_vel.copy(), state.zmp.copy())
            if feasible:
                mpc.step(trial, k)
            else:
                with pytest.raises(GaitError):
                    mpc.step(trial, k)
    assert cut == 20


def test_feasible_fraction_from_the_loops_cached_trigonometry(rmodel, walk):
    """The loop's estimate (box yaw cos/sin taken once per walk) is the function's own."""
    mpc = IsMpc(walk[2], rmodel.robot, max_iter=2000)
    state = mpc.initial_state()
    for k in range(150):
        state = mpc.step(state, k).next_state
    loop = MpcLoop(1.0)
    sched, eta = mpc.schedule, mpc.schedule.model.eta
    rng = np.random.default_rng(2)
    for k in (150, 151, sched.n_ticks + 5):  # the last one is clamped to the walk's end
        com = state.com + np.r_[0.1 * rng.normal(size=2), 0.0]
        vel = state.com_vel + np.r_[0.1 * rng.normal(size=2), 0.0]
        got = loop._estimate(mpc, k, state, com, vel)
        s = _fraction(mpc, k, state, (com - state.com)[:2] + (vel - state.com_vel)[:2] / eta,
                      BOX_MARGIN)
        assert 0.0 <= s <= 1.0
        np.testing.assert_allclose(got.com[:2], state.com[:2] + s * (com - state.com)[:2],
                                   rtol=0, atol=1e-12)
        np.testing.assert_array_equal(got.com[2], state.com[2])


def test_closed_loop_solves_one_qp_per_tick(rmodel, walk, monkeypatch):
    poses, grid, plan = walk
    robot = rmodel.robot
    ref = reference_from_gait(generate_gait(plan, robot), rmodel.control.control_period)
    start = type("Start", (), {"left": tuple(poses[1, [0, 1, 3]]),
                               "right": tuple(poses[0, [0, 1, 3]]), "support": "left"})()
    scene = PhysicsScene.from_grid(grid, robot, start, rmodel.control)
    calls = []
    solve = FastMpc.solve

    def counted(self, k, *args):
        calls.append(k)
        return solve(self, k, *args)

    monkeypatch.setattr(FastMpc, "solve", counted)
    sim = WalkSimulator(scene, rmodel, SimOptions(mpc_loop="closed"))
    sim.feed(ref, mpc=IsMpc(plan, robot, max_iter=MAX_ITER))
    loop: MpcLoop = sim._mpc
    result = sim.run()
    assert result.fall is None and result.metrics.steps_done == plan.n_steps
    # One QP per tick, every tick closed loop (the correction scaled, never given up).
    assert calls == list(range(len(ref)))
    assert loop.solves == len(ref)
    assert result.mpc_fallbacks == 0
    assert loop.scaled > 0  # the measured error is larger than the boxes absorb somewhere
    # The CoM reference is IS-MPC's re-solved one: not the open-loop reference.
    assert np.max(np.abs(result.recording.com_ref - ref.com)) > 1e-4
    land = landings(result.recording)
    assert np.all(land.error <= 0.015) and np.all(land.yaw_error <= 0.03)


def test_estimate_gain_is_a_first_order_filter_with_the_robots_lag(rmodel):
    period = rmodel.control.control_period
    assert estimate_gain(0.0, period) == 1.0
    assert estimate_gain(0.04, 0.01) == pytest.approx(0.2)
    assert estimate_gain(0.08, 0.01) < estimate_gain(0.04, 0.01)
    with pytest.raises(ValueError):
        estimate_gain(-0.01, period)
    with pytest.raises(ValueError):
        estimate_gain(0.04, 0.0)
    assert rmodel.control.feedback.com_lag == pytest.approx(0.04)  # benchmarks/com_lag.py


def test_closed_loop_weight_is_the_robots_unless_given(rmodel, walk):
    poses, grid, _ = walk
    start = type("Start", (), {"left": tuple(poses[1, [0, 1, 3]]),
                               "right": tuple(poses[0, [0, 1, 3]]), "support": "left"})()
    scene = PhysicsScene.from_grid(grid, rmodel.robot, start, rmodel.control)
    control = rmodel.control
    default = WalkSimulator(scene, rmodel, SimOptions(mpc_loop="closed"))
    assert default._mpc.feedback == pytest.approx(
        estimate_gain(control.feedback.com_lag, control.control_period))
    given = WalkSimulator(scene, rmodel, SimOptions(mpc_loop="closed", mpc_feedback=1.0))
    assert given._mpc.feedback == 1.0
    with pytest.raises(SimulationError):
        SimOptions(mpc_feedback=1.5)
