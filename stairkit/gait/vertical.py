"""The box height that catches the CoM's vertical motion when a walk goes on.

A walk that goes on from a step of another plan (the on-line walk: each step previews the
plan of its own invocation) starts from the CoM state that step ended in. That state was
planned for the other plan's next footstep: before a step down IS-MPC lowers the box during
the single support (:func:`~stairkit.gait.box_heights.vertical_box`), so at the lift-off the
CoM already moves down. If the new plan's first step stays on the tread, its box holds the
tread's height and the vertical divergent component of the CoM,
``xi_z = c_z + c_z' / eta``, lies below what any ZMP in that box can hold: the stability
constraint (14) has no solution and the QP is infeasible at its first tick, whatever the
footsteps (``descend_bridge``, physics, online18: at t = 74.01 s on the second tread, the
previous step's IS-MPC having previewed the step down to the third, ``xi_z - g / eta^2``
= 0.115 m under a box at 0.148-0.15 m, 2.5 cm high: neither the step beside the support
foot nor the step in place was realizable, and the walk ended).

:func:`catching_touch_z` gives the first step's touchdown box height that holds that
motion: the one whose box centre, discounted as in (15),
``S = eta int_0^inf exp(-eta s) p_mc(t_lift + s) ds``, comes to ``xi_z - g / eta^2`` (the
CoM then dips, or rises, and comes back to the footsteps' height in the double support
and rest that follow) within a quarter of the box's height: the least change that leaves
the ZMP that much room. It changes nothing where the footsteps' own box already holds it:
only where ``|xi_z - g / eta^2 - S|`` exceeds half the box's vertical size, where no ZMP
in the box satisfies (14).
"""

from __future__ import annotations

import numpy as np

from stairkit.gait.model import tail_integrals
from stairkit.gait.timeline import Timeline
from stairkit.planner.footsteps import FootstepPlan
from stairkit.robot.params import GaitParams

__all__ = ["PROBE", "catching_touch_z", "discounted_box_z"]

#: Change of the touchdown height by which the box's discounted height is differentiated
#: [m] (it is affine in the touchdown height: any non-zero value gives the same slope).
PROBE = 0.1


def discounted_box_z(timeline: Timeline, gait: GaitParams) -> float:
    """``S``: the box centre's height discounted from the first lift-off, as in (15) [m].

    ``eta int_0^inf exp(-eta s) p_mc,z(t_0 + s) ds`` at the lift-off ``t_0`` of step 0,
    the box constant after the walk's end, sampled every delta.
    """
    delta = float(gait.delta)
    start = timeline.step_start(0)
    count = int(round((timeline.duration - start) / delta)) + int(gait.horizon) + 1
    times = start + np.arange(count) * delta
    heights = timeline.box_center(times)[:, 2:3]
    return float(tail_integrals(heights, float(gait.eta), delta)[0, 0])


def catching_touch_z(plan: FootstepPlan, gait: GaitParams, lift_z: float | None,
                     com_z: float, com_vel_z: float) -> float | None:
    """The first touchdown's box height that holds the CoM's vertical motion, or None.

    Args:
        plan: The plan the walk goes on with (at least one step).
        gait: Gait parameters (eta, g, delta, horizon, box size, durations).
        lift_z: Box height at the first lift-off [m] (the state's ZMP height), or None.
        com_z: CoM height at the lift-off [m].
        com_vel_z: Vertical CoM velocity there [m/s].

    Returns:
        None when the footsteps' own box holds ``xi_z - g / eta^2`` within half the box's
        vertical size; else the touchdown height whose discounted box height is a quarter
        of the box's height from it, on the footsteps' side [m].
    """
    if plan.n_steps < 1:
        return None
    eta = float(gait.eta)
    held = com_z + com_vel_z / eta - float(gait.gravity) / eta**2
    own = Timeline.from_plan(plan, gait, lift_z)
    s_own = discounted_box_z(own, gait)
    half = 0.5 * float(gait.box_size[2])
    if abs(held - s_own) <= half:
        return None
    # The least change that brings it half way into the box (the ZMP then keeps a
    # quarter of the box's height from its edge).
    target = held + (0.5 * half if held < s_own else -0.5 * half)
    # The touchdown height of the footsteps' box: where step 0's single support ends.
    z_own = float(own.box_center(np.array([own.step_start(0) + own.single_support]))[0, 2])
    probe = Timeline.from_plan(plan, gait, lift_z, z_own - PROBE)
    slope = (s_own - discounted_box_z(probe, gait)) / PROBE
    if slope <= 1e-9:
        return None
    return z_own + (target - s_own) / slope
