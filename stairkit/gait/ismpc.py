"""Incremental IS-MPC: one QP per tick from a (measured or predicted) state.

The simulator runs it closed loop: at each tick it passes the measured CoM position and
velocity (and, typically, the ZMP of the previous tick's prediction rather than a noisy
measured one), gets the first ZMP velocity of the optimal plan and the state that model
(10) predicts after delta. Feet come from :attr:`IsMpc.timeline` (``foot_poses``,
``contact``) at the same time ``tick * delta``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from stairkit.errors import InputError
from stairkit.gait.mpc_cvxpy import build_mpc, solve_mpc
from stairkit.gait.mpc_fast import FastMpc
from stairkit.gait.schedule import MpcSchedule
from stairkit.gait.timeline import Timeline
from stairkit.planner.footsteps import FootstepPlan
from stairkit.robot.params import Robot

__all__ = ["METHODS", "MpcState", "MpcInput", "IsMpc"]

#: Solve paths of one and the same QP.
METHODS = ("fast", "cvxpy")


@dataclass(frozen=True)
class MpcState:
    """State of model (10) in the world frame.

    Attributes:
        com: (3,) CoM position [m].
        com_vel: (3,) CoM velocity [m/s].
        zmp: (3,) ZMP position [m].
    """

    com: np.ndarray
    com_vel: np.ndarray
    zmp: np.ndarray

    def com_acc(self, eta: float, gravity: float) -> np.ndarray:
        """CoM acceleration of (10), ``eta^2 (c - p_z) - g`` [m/s^2]."""
        return eta**2 * (self.com - self.zmp) - np.array([0.0, 0.0, gravity])


@dataclass(frozen=True)
class MpcInput:
    """Result of one tick.

    Attributes:
        tick: Tick index k (time ``k * delta``).
        zmp_vel: (3,) first ZMP velocity of the optimal plan, applied over delta [m/s].
        next_state: State after delta by model (10) with that input.
        zmp_vel_plan: (C, 3) whole optimal input sequence [m/s].
        solve_s: Wall time of the tick, data update plus solve [s].
    """

    tick: int
    zmp_vel: np.ndarray
    next_state: MpcState
    zmp_vel_plan: np.ndarray
    solve_s: float


class IsMpc:
    """IS-MPC of §3.3 over a whole footstep plan.

    Args:
        plan: The footstep plan.
        robot: Robot (gait parameters, sole size).
        method: ``"fast"`` (condensed dual active set) or ``"cvxpy"`` (Clarabel).
        max_iter: Active-set iteration limit of the fast path per axis group (a closed
            loop lowers it: a measured state without a feasible plan is then given up
            quickly).
        lift_z: Box height at the first lift-off [m] (a walk that goes on from a step of
            another plan: :class:`~stairkit.gait.timeline.Timeline`); default the support
            footstep's.
        touch_z: Box height at the first touchdown [m] (:class:`Timeline`); default from
            the footsteps.

    Raises:
        InputError: On an unknown method.
        GaitError: If the plan cannot be sampled (durations, a step too fast for v_max).
    """

    def __init__(self, plan: FootstepPlan, robot: Robot, method: str = "fast",
                 max_iter: int = 2000, lift_z: float | None = None,
                 touch_z: float | None = None) -> None:
        if method not in METHODS:
            raise InputError(f"gait method {method!r}: expected one of {', '.join(METHODS)}")
        self.method = method
        self.schedule = MpcSchedule.from_plan(plan, robot, lift_z, touch_z)
        self._fast = FastMpc(self.schedule, max_iter) if method == "fast" else None
        self._cvxpy = build_mpc(self.schedule) if method == "cvxpy" else None
        self.tick = 0

    @property
    def timeline(self) -> Timeline:
        """Phases of the walk."""
        return self.schedule.timeline

    @property
    def n_ticks(self) -> int:
        """Ticks of the walk: the last one is at ``n_ticks * delta`` = the duration."""
        return self.schedule.n_ticks

    def initial_state(self) -> MpcState:
        """Static equilibrium over the initial stance (the walk starts at rest)."""
        com, com_vel, zmp = self.schedule.initial_state()
        return MpcState(com, com_vel, zmp)

    def reset(self, tick: int = 0) -> None:
        """Set the tick of the next :meth:`step`."""
        self.tick = int(tick)

    def step(self, state: MpcState, tick: int | None = None) -> MpcInput:
        """Solve the QP of one tick and integrate (10) with its first input.

        Args:
            state: Current CoM position and velocity and ZMP (measured or predicted).
            tick: Tick index; default: the one after the previous call.

        Returns:
            The first input, the predicted next state, and the tick's wall time.

        Raises:
            GaitError: If the QP is infeasible (step index and time named).
        """
        k = self.tick if tick is None else int(tick)
        start = time.perf_counter()
        com = np.asarray(state.com, dtype=np.float64)
        com_vel = np.asarray(state.com_vel, dtype=np.float64)
        zmp = np.asarray(state.zmp, dtype=np.float64)
        if self._fast is not None:
            plan_u = self._fast.solve(k, com, com_vel, zmp)
        else:
            assert self._cvxpy is not None
            plan_u = solve_mpc(self._cvxpy, self.schedule, k, com, com_vel, zmp)
        u = plan_u[0].copy()
        nxt = self.schedule.model.integrate(com, com_vel, zmp, u)
        elapsed = time.perf_counter() - start
        self.tick = k + 1
        return MpcInput(k, u, MpcState(*nxt), plan_u, elapsed)
