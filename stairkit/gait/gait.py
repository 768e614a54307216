"""Open-loop gait generation: IS-MPC run over the whole plan (``stairkit gait``)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stairkit.gait.ismpc import IsMpc
from stairkit.gait.timeline import Timeline
from stairkit.planner.footsteps import FootstepPlan
from stairkit.robot.params import Robot

__all__ = ["Gait", "generate_gait"]


@dataclass(frozen=True)
class Gait:
    """CoM and ZMP trajectories of a plan, sampled every delta (``T = n_ticks + 1``).

    Attributes:
        time: (T,) sample times ``k * delta`` [s].
        com: (T, 3) CoM position [m].
        com_vel: (T, 3) CoM velocity [m/s].
        com_acc: (T, 3) CoM acceleration from (10) [m/s^2].
        zmp: (T, 3) ZMP position [m].
        zmp_vel: (T, 3) ZMP velocity input applied from each sample [m/s].
        box_center: (T, 3) moving box centre p_mc [m].
        box_yaw: (T,) moving box yaw theta_mc [rad].
        box_size: (3,) moving box size d~ [m].
        eta: Pendulum constant [1/s].
        qp_solve_s: (T,) wall time of each tick, data update plus solve [s].
        v_max: ZMP velocity bound of (16) [m/s].
        timeline: Phases of the walk.
        gravity: g [m/s^2].
        method: Solve path that produced it.
    """

    time: np.ndarray
    com: np.ndarray
    com_vel: np.ndarray
    com_acc: np.ndarray
    zmp: np.ndarray
    zmp_vel: np.ndarray
    box_center: np.ndarray
    box_yaw: np.ndarray
    box_size: np.ndarray
    eta: float
    qp_solve_s: np.ndarray
    v_max: float
    timeline: Timeline
    gravity: float = 9.81
    method: str = "fast"

    @property
    def delta(self) -> float:
        """Sampling time [s]."""
        return float(self.time[1] - self.time[0]) if len(self.time) > 1 else 0.0


def generate_gait(plan: FootstepPlan, robot: Robot, method: str = "fast") -> Gait:
    """Run IS-MPC from rest over the whole plan, integrating (10) with each first input.

    Args:
        plan: Footstep plan.
        robot: Robot (gait parameters and sole size).
        method: ``"fast"`` or ``"cvxpy"`` (same QP, two solvers).

    Returns:
        The gait, one sample per tick, the last at the end of the rest tail.

    Raises:
        GaitError: If a QP is infeasible or a step is too long for v_max (the step index
            and the time are named).
        InputError: On an unknown method.
    """
    mpc = IsMpc(plan, robot, method)
    sched = mpc.schedule
    n = sched.n_ticks + 1
    com, com_vel = np.empty((n, 3)), np.empty((n, 3))
    zmp, zmp_vel = np.empty((n, 3)), np.empty((n, 3))
    solve_s = np.empty(n)
    state = mpc.initial_state()
    for k in range(n):
        com[k], com_vel[k], zmp[k] = state.com, state.com_vel, state.zmp
        out = mpc.step(state, k)
        zmp_vel[k] = out.zmp_vel
        solve_s[k] = out.solve_s
        state = out.next_state
    model = sched.model
    return Gait(
        time=np.arange(n) * sched.delta, com=com, com_vel=com_vel,
        com_acc=model.eta**2 * (com - zmp) - model.gravity_vector, zmp=zmp, zmp_vel=zmp_vel,
        box_center=sched.box_center[:n].copy(), box_yaw=sched.box_yaw[:n].copy(),
        box_size=sched.box_size.copy(), eta=model.eta, qp_solve_s=solve_s, v_max=sched.v_max,
        timeline=sched.timeline, gravity=model.gravity, method=method,
    )
