"""How the walking robot of an on-line walk stops when it has no step to take.

When the plan of an invocation has no step (the §4.5 fallback found nothing valid), or
IS-MPC cannot realize the next plan, the robot is walking: it needs one more step to come
to rest. :func:`stop_step` picks it on the robot's own map, by
:func:`~stairkit.sim.online.checks.step_ok_on_map` (R1-R3 with unknown cells as
obstacles), from these candidates in order:

(with the lowest swing apex of the catalogue's range that clears the map):

1. the swing foot beside the support foot at the nominal width ``ell``, parallel to it,
   shifted along it by 0, +5, -5 or +10 cm (R2's longitudinal range is [-8, +24] cm);
2. every displacement of the catalogue U, the shortest first.

Each candidate is checked with the body cylinder widened by the planner's ``body_margin``, as
the on-line planner checks its stances (the walking robot's thighs and arms reach beyond
r_b from the stance midpoint; a stop with the paper's r_b was measured to leave the robot
in a stance from which no step keeps the margin: Corridor, stalled). If none passes, the
swing foot is lifted and put back where it was (:func:`~stairkit.sim.online.gait.
in_place`): the robot stays in the stance the planner checked; after a step forward this
breaks R2 (the landing check reports it).

Measured before the catalogue was added: on ``online_block`` (kinematic), ``doorway`` and
``corridor_online`` (physics) every stop was the step in place, the cells beside the
support foot being unseen (the camera looks ahead at the subgoal).
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np

from stairkit.planner.online import OnlinePlan, OnlinePlanner, Stance
from stairkit.sim.online.checks import step_ok_on_map
from stairkit.sim.online.gait import closing_step, in_place

__all__ = ["CLOSING_SHIFTS", "LOOK_AHEAD", "look_ahead", "stop_candidates", "stop_step"]

#: Shifts along the support foot of the step beside it [m].
CLOSING_SHIFTS = (0.0, 0.05, -0.05, 0.1)
#: Distance towards the goal of the ground the camera looks at while standing [m].
LOOK_AHEAD = 1.0


def look_ahead(support: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """The ground point ``LOOK_AHEAD`` from ``support`` towards ``goal`` (world, [m])."""
    way = np.asarray(goal[:2], dtype=np.float64) - support[:2]
    length = float(np.hypot(*way))
    ahead = support[:2] + way * min(1.0, LOOK_AHEAD / length) if length > 1e-9 else support[:2]
    return np.array([ahead[0], ahead[1], support[2]])


def _displaced(stance: Stance, dx: float, dy: float, dtheta: float, apex: float) -> OnlinePlan:
    """The step of the swing foot to ``(dx, dy, dtheta)`` in the support sole's frame."""
    support = np.asarray(stance.support, dtype=np.float64)
    c, s = math.cos(float(support[3])), math.sin(float(support[3]))
    land = support.copy()
    land[0] += c * dx - s * dy
    land[1] += s * dx + c * dy
    land[3] = math.remainder(float(support[3]) + dtheta, 2.0 * math.pi)
    poses = np.array([stance.swing, support, land], dtype=np.float64)
    return OnlinePlan(poses, 1 - int(stance.support_foot), np.array([float(apex)]), "stance",
                      0.0, 0.0, 0, 0, 0, 0, 0)


def stop_candidates(planner: OnlinePlanner, stance: Stance) -> list[OnlinePlan]:
    """The steps that may stop the robot, in the order they are tried."""
    problem = planner.problem
    params = problem.params
    apex = float(params.h_min)
    ell = float(params.ell)
    plans = [closing_step(stance, ell, apex, shift) for shift in CLOSING_SHIFTS]
    catalogue = problem.prim_right if int(stance.support_foot) == 1 else problem.prim_left
    order = sorted(range(len(catalogue)), key=lambda i: (
        abs(float(catalogue[i, 0])) + abs(abs(float(catalogue[i, 1])) - ell)
        + 0.25 * abs(float(catalogue[i, 2])), i))
    plans += [_displaced(stance, float(catalogue[i, 0]), float(catalogue[i, 1]),
                          float(catalogue[i, 2]), apex) for i in order]
    return plans


def stop_step(planner: OnlinePlanner, snapshot: Any, stance: Stance) -> OnlinePlan:
    """The step that stops the walking robot (see the module docstring).

    Args:
        planner: The on-line planner (robot numbers, catalogue, ``body_margin``).
        snapshot: The robot's map now (``heights``, ``ceiling``, ``origin``, ``resolution``).
        stance: The stance the robot stands in at the end of its last step.
    """
    params = planner.problem.params
    tolerance = float(planner.search.height_tolerance)
    margin = float(planner.body_margin)
    ratio = float(planner.online.known_ratio)
    apexes = np.arange(float(params.h_min), float(params.h_max) + 1e-9, float(params.dh))
    def ok(plan: OnlinePlan, apex: float) -> bool:
        return step_ok_on_map(planner.problem, snapshot, plan.poses, plan.first_foot, apex,
                              tolerance, margin, ratio)

    for plan in stop_candidates(planner, stance):
        if not ok(plan, float(apexes[0])):
            if not ok(plan, float(apexes[-1])):
                continue  # fails whatever the apex (R1, R2, the body)
            # The lowest apex whose swing clears the map, as the planner picks it.
            apex = next(float(h) for h in apexes[1:] if ok(plan, float(h)))
            return replace(plan, apexes=np.array([apex]))
        return plan
    return in_place(stance, float(params.h_min))
