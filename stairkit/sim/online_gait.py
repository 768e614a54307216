"""The gait of one on-line step: IS-MPC on the footsteps of the current and next plans.

The gait of step j is IS-MPC (:class:`~stairkit.gait.ismpc.IsMpc`, unchanged from the
off-line case) on step j of the current plan P^j followed by the plan P^{j+1} (whose first
stance is the one step j reaches): :func:`gait_plan` joins them, :func:`step_gait` runs
IS-MPC over the ticks of step j from the CoM state the previous step ended in, and
:func:`reference` turns those ticks into the controller's :class:`WalkReference`.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from stairkit.control.reference import SUPPORT_DOUBLE, SUPPORT_LEFT, SUPPORT_RIGHT, WalkReference
from stairkit.gait.ismpc import IsMpc, MpcState
from stairkit.planner.footsteps import FootstepPlan
from stairkit.planner.online import OnlinePlan, OnlinePlanner, Stance
from stairkit.planner.outcome import build_plan

__all__ = ["bare_stance", "gait_plan", "reference", "stance_after", "step_gait"]


def reference(mpc: IsMpc, plan: FootstepPlan, ticks: range, states: list[MpcState],
               period: float) -> WalkReference:
    """Controller reference over ``ticks`` of ``mpc``'s timeline (local time from 0)."""
    tl = mpc.timeline
    n = len(ticks)
    left, right = np.empty((n, 4)), np.empty((n, 4))
    support, step = np.empty(n, dtype=np.int8), np.empty(n, dtype=np.int64)
    for i, k in enumerate(ticks):
        t = k * mpc.schedule.delta
        poses, contact = tl.foot_poses(t), tl.contact(t)
        for arr, foot in ((left, "left"), (right, "right")):
            arr[i, :3], arr[i, 3] = poses[foot]
        both = contact["left"] and contact["right"]
        support[i] = SUPPORT_DOUBLE if both else (SUPPORT_LEFT if contact["left"]
                                                  else SUPPORT_RIGHT)
        step[i] = tl.step_at(t)
    return WalkReference(
        time=np.arange(n) * period, com=np.array([s.com for s in states]),
        com_vel=np.array([s.com_vel for s in states]), zmp=np.array([s.zmp for s in states]),
        left=left, right=right, support=support, step=step,
        swings=tuple(np.asarray(sw.points) for sw in plan.swings))


def stance_after(plan: OnlinePlan) -> Stance:
    """The stance after the plan's first step: (poses[1], poses[2])."""
    return Stance(plan.poses[1].copy(), plan.poses[2].copy(), plan.first_foot)


def gait_plan(planner: OnlinePlanner, plan: OnlinePlan, following: OnlinePlan,
               timing: tuple[float, float]) -> FootstepPlan:
    """Step 1 of ``plan`` followed by ``following`` (which starts at its stance)."""
    poses = [plan.poses[0]] + [p for p in following.poses]
    apexes = [float(plan.apexes[0])] + [float(h) for h in following.apexes]
    return build_plan(planner.problem, poses, plan.first_foot, apexes, timing, {}, {})


def bare_stance(plan: OnlinePlan) -> OnlinePlan:
    """A plan of no step standing on the stance after ``plan``'s first step."""
    return OnlinePlan(plan.poses[1:3].copy(), plan.first_foot ^ 1, np.zeros(0), "stance",
                      0.0, 0.0, 0, 0, 0, 0, 0)


def _no_initial_rest(gait: Any) -> Any:
    """The gait parameters with no rest before the first step.

    ``initial_rest`` is a field of :class:`~stairkit.robot.params.GaitParams` (older
    parameter files kept it in ``gait.extra``: both are handled).
    """
    if hasattr(gait, "initial_rest"):
        return replace(gait, initial_rest=0.0)
    return replace(gait, extra={**gait.extra, "initial_rest": 0.0})


def step_gait(fplan: FootstepPlan, robot: Any, at_rest: bool, state: MpcState | None,
               stopping: bool) -> tuple[FootstepPlan, IsMpc, int, int, list[MpcState],
                                        MpcState]:
    """IS-MPC over step 0 of ``fplan`` (and the rest tail when ``stopping``).

    From rest the walk starts with the robot's initial rest; otherwise at the lift-off of
    step 0 (its initial double support was the previous step's) from ``state``.

    Returns:
        (plan, mpc, first tick, end tick, states of the ticks, state after the last).

    Raises:
        GaitError: If a QP is infeasible.
    """
    mpc = IsMpc(fplan, robot if at_rest else replace(robot, gait=_no_initial_rest(robot.gait)))
    delta = mpc.schedule.delta
    k0 = 0 if at_rest else round(robot.gait.double_support / delta)
    k1 = mpc.n_ticks + 1 if stopping else round(mpc.timeline.step_start(1) / delta)
    current = mpc.initial_state() if at_rest or state is None else state
    states = []
    for k in range(k0, k1):
        states.append(current)
        current = mpc.step(current, k).next_state
    return fplan, mpc, k0, k1, states, current
