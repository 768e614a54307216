"""The gait of one on-line step: IS-MPC on the footsteps of the current plan.

The gait of step j is IS-MPC (:class:`~stairkit.gait.ismpc.IsMpc`, unchanged from the
off-line case) previewing the current plan P^j (§4.1; :func:`own_plan`, which ends a plan
of one step with a step in place so that the robot walks on into the next plan):
:func:`step_gait` runs IS-MPC over the ticks of step j from the CoM state the previous
step ended in, and :func:`reference` turns those ticks into the controller's
:class:`WalkReference`. :func:`remainder` is the part of P^j after its first step (walked
when IS-MPC cannot realize P^{j+1}); :func:`closing_step` and :func:`in_place` are the
steps that stop a walking robot; :func:`resting` turns the step in place into a stop in
the double support of the stance the robot is in (no footstep).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from stairkit.control.reference import SUPPORT_DOUBLE, SUPPORT_LEFT, SUPPORT_RIGHT, WalkReference
from stairkit.gait.ismpc import IsMpc, MpcState
from stairkit.gait.vertical import catching_touch_z
from stairkit.planner.footsteps import FootstepPlan
from stairkit.planner.online import OnlinePlan, OnlinePlanner, Stance
from stairkit.planner.outcome import build_plan

__all__ = ["SLIP_DISTANCE", "closing_step", "in_place", "is_in_place", "own_plan", "reference",
           "remainder", "resting", "stance_after", "stance_where_the_soles_are", "step_gait"]

#: A sole whose centre is farther than this from its footstep while the robot stands has
#: slipped [m]: the largest landing error measured on ``descend_bridge`` (physics, 115
#: landings) was 1.4 cm, a held foot unloaded at rest slid up to 8 cm.
SLIP_DISTANCE = 0.02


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


def stance_where_the_soles_are(stance: Stance, soles: np.ndarray,
                               slip: float = SLIP_DISTANCE) -> Stance:
    """``stance`` with each footstep whose sole slipped moved to where the sole is.

    How the standing robot plans from the feet it stands on: a sole more than ``slip``
    [m] from its footstep (x, y) takes the measured sole's x, y and yaw (its z stays the
    footstep's), so that the next plan's R2, IS-MPC's box and initial CoM and the swing's
    start are at the real feet. A foot held down but unloaded (the ZMP on the other foot
    in :func:`resting`) can slide on its tread: ``descend_bridge`` (physics) fell when the
    left sole, 8.5 cm from its footstep after four rests, was the support of the next step
    and the ZMP reference stayed at the footstep, beside the real sole.

    Args:
        stance: The stance the robot stands in (planned footsteps).
        soles: (2, 4) measured left and right sole (x, y, z, yaw) [m, rad].
        slip: Distance beyond which a sole has slipped [m].
    """
    poses = {1 - int(stance.support_foot): np.array(stance.swing, dtype=np.float64),
             int(stance.support_foot): np.array(stance.support, dtype=np.float64)}
    for foot, pose in poses.items():
        sole = np.asarray(soles[foot], dtype=np.float64)
        if np.hypot(*(sole[:2] - pose[:2])) > slip:
            pose[0], pose[1], pose[3] = sole[0], sole[1], sole[3]
    return Stance(poses[1 - int(stance.support_foot)], poses[int(stance.support_foot)],
                  int(stance.support_foot))


def own_plan(planner: OnlinePlanner, plan: OnlinePlan, timing: tuple[float, float],
             walking_on: bool = False) -> FootstepPlan:
    """``plan`` as the IS-MPC preview of its first step (§4.1: step j previews P^j).

    ``walking_on``: the robot walks on after a plan of one step (the next plan comes
    during the step). The preview then ends with a step in place of the foot the step
    stands on, so that the double support after the step shifts the ZMP onto the landed
    foot, where the next step's single support needs it (after a plan's last step IS-MPC
    shifts it to the midpoint of the feet, to stop, and the next plan's QP is infeasible
    from there: measured on ``flat_small``).
    """
    poses, apexes = list(plan.poses), [float(h) for h in plan.apexes]
    if walking_on and plan.n_steps == 1:
        after = in_place(stance_after(plan), float(planner.problem.params.h_min))
        poses.append(after.poses[2])
        apexes.append(float(after.apexes[0]))
    return build_plan(planner.problem, poses, plan.first_foot, apexes, timing, {}, {})


def in_place(stance: Stance, apex: float) -> OnlinePlan:
    """A plan of one step in place: the swing foot of ``stance`` lifted and put back.

    The preview that ends a plan of one step while the robot walks on (:func:`own_plan`),
    and the last resort to stop a walking robot (it breaks R2 after a step forward).
    """
    poses = np.array([stance.swing, stance.support, stance.swing], dtype=np.float64)
    return OnlinePlan(poses, 1 - int(stance.support_foot), np.array([float(apex)]), "stance",
                      0.0, 0.0, 0, 0, 0, 0, 0)


def is_in_place(plan: OnlinePlan) -> bool:
    """Whether ``plan``'s first step lands where its swing foot was (:func:`in_place`)."""
    return bool(np.array_equal(plan.poses[2], plan.poses[0]))


def resting(ref: WalkReference) -> WalkReference:
    """The reference ``ref`` of a step in place with both soles held where they are.

    How the walking robot stops when no step that stops it is valid on its map: the CoM
    and ZMP of IS-MPC's step in place (the ZMP on the support foot while the other foot
    would swing, then to the midpoint of the feet in the double support, then the rest
    tail), with the other foot kept on the ground at its footstep instead of lifted and
    put back: the robot comes to rest in the double support of the stance it is in. The
    ZMP stays in the support polygon of the two feet (the support sole is part of it), and
    no footstep is taken: the stance is the one the planner checked, whose footsteps were
    each judged at their own landings. (Lifted and put back, the foot's landing was judged
    as a new footstep behind the support foot: R2 broken after every step forward.)
    """
    n = len(ref)
    return replace(ref, left=np.repeat(ref.left[:1], n, axis=0),
                   right=np.repeat(ref.right[:1], n, axis=0),
                   support=np.full(n, SUPPORT_DOUBLE, dtype=np.int8),
                   step=np.full(n, -1, dtype=np.int64), swings=(), floors=())


def closing_step(stance: Stance, ell: float, apex: float, shift: float = 0.0) -> OnlinePlan:
    """A plan of one step that puts the swing foot beside the support foot.

    How the walking robot stops when it has no step to take: the swing foot lands at the
    nominal lateral distance ``ell`` [m] from the support foot, parallel to it (R2's
    nominal stance), ``shift`` [m] ahead of it along its heading; the step's double
    support shifts the ZMP to the midpoint of the feet and IS-MPC's rest tail follows.
    """
    support = np.asarray(stance.support, dtype=np.float64)
    side = 1.0 if stance.support_foot == 1 else -1.0  # the left foot lands to the left
    yaw = float(support[3])
    land = support.copy()
    land[0] += shift * np.cos(yaw) - side * ell * np.sin(yaw)
    land[1] += shift * np.sin(yaw) + side * ell * np.cos(yaw)
    poses = np.array([stance.swing, support, land], dtype=np.float64)
    return OnlinePlan(poses, 1 - int(stance.support_foot), np.array([float(apex)]), "stance",
                      0.0, 0.0, 0, 0, 0, 0, 0)


def remainder(plan: OnlinePlan, steps: int) -> OnlinePlan:
    """``plan`` after its first step, at most ``steps`` steps long (kind ``fallback``).

    The part of P^j that step j's IS-MPC previewed, walked when the new plan cannot be.
    """
    n = max(0, min(int(steps), plan.n_steps - 1))
    return OnlinePlan(plan.poses[1:n + 3].copy(), plan.first_foot ^ 1,
                      plan.apexes[1:n + 1].copy(), "fallback" if n else "stance", 0.0, 0.0,
                      0, 0, 0, 0, 0)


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
    step 0 (its initial double support was the previous step's) from ``state``, with the
    moving box at ``state``'s ZMP height there (where the previous plan's step left it:
    after a step up, at the mean of the two treads when that plan's next footstep did not
    climb; from the new support footstep's height the box jumps by half the riser, beyond
    its vertical size, and the QP is infeasible: every staircase's first tread on-line),
    and its first touchdown height the one that holds the CoM's vertical motion where the
    footsteps' own does not (:func:`~stairkit.gait.vertical.catching_touch_z`: the previous
    plan previewed a step down, this one stays on the tread).

    Returns:
        (plan, mpc, first tick, end tick, states of the ticks, state after the last).

    Raises:
        GaitError: If a QP is infeasible.
    """
    going_on = not at_rest and state is not None
    gait = robot.gait if at_rest else _no_initial_rest(robot.gait)
    lift_z = touch_z = None
    if going_on and state is not None:
        # The box goes on from the state's ZMP height and, where the CoM already moves
        # vertically for the previous plan's next footstep, first holds that motion.
        lift_z = float(state.zmp[2])
        touch_z = catching_touch_z(fplan, gait, lift_z, float(state.com[2]),
                                   float(state.com_vel[2]))
    mpc = IsMpc(fplan, robot if at_rest else replace(robot, gait=gait), lift_z=lift_z,
                touch_z=touch_z)
    delta = mpc.schedule.delta
    k0 = 0 if at_rest else round(robot.gait.double_support / delta)
    k1 = mpc.n_ticks + 1 if stopping else round(mpc.timeline.step_start(1) / delta)
    current = state if going_on and state is not None else mpc.initial_state()
    states = []
    for k in range(k0, k1):
        states.append(current)
        current = mpc.step(current, k).next_state
    return fplan, mpc, k0, k1, states, current
