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
last candidate is the step in place (:func:`~stairkit.sim.online.gait.in_place`), which the
walk walks with both soles held down (:func:`~stairkit.sim.online.gait.resting`): the
robot comes to rest in the double support of the stance the planner checked, with no
footstep. (Lifted and put back, the foot's landing broke R2 after every step forward:
the stop of ``online_door`` with the on-line adjustment on, the door mapped one cell
nearer than it is, 5 mm inside the body cylinder of every valid stop.)

Measured before the catalogue was added: on ``online_block`` (kinematic), ``doorway`` and
``corridor_online`` (physics) every stop was the step in place, the cells beside the
support foot being unseen (the camera looks ahead at the subgoal).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import replace
from typing import Any

import numpy as np

from stairkit.planner.online import OnlinePlan, OnlinePlanner, Stance
from stairkit.sim.online.checks import step_ok_on_map
from stairkit.sim.online.gait import closing_step, in_place

__all__ = ["CLOSING_SHIFTS", "LOOK_AHEAD", "NECK_REACH", "displaced_step", "look_ahead",
           "stop_candidates", "stop_step", "stop_steps", "bearing", "view_turn"]

#: Shifts along the support foot of the step beside it [m].
CLOSING_SHIFTS = (0.0, 0.05, -0.05, 0.1)
#: Distance towards the goal of the ground the camera looks at while standing [m].
LOOK_AHEAD = 1.0
#: Largest bearing of a target from the stance's heading the camera looks at without
#: the robot turning [rad]: the HRP-4 neck's yaw range (neck_y, +-1.2 rad in the URDF).
NECK_REACH = 1.2


def look_ahead(support: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """The ground point ``LOOK_AHEAD`` from ``support`` towards ``goal`` (world, [m])."""
    way = np.asarray(goal[:2], dtype=np.float64) - support[:2]
    length = float(np.hypot(*way))
    ahead = support[:2] + way * min(1.0, LOOK_AHEAD / length) if length > 1e-9 else support[:2]
    return np.array([ahead[0], ahead[1], support[2]])


def displaced_step(stance: Stance, dx: float, dy: float, dtheta: float,
                   apex: float) -> OnlinePlan:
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
    plans += [displaced_step(stance, float(catalogue[i, 0]), float(catalogue[i, 1]),
                          float(catalogue[i, 2]), apex) for i in order]
    return plans


def stop_steps(planner: OnlinePlanner, snapshot: Any, stance: Stance) -> Iterator[OnlinePlan]:
    """The steps that may stop the walking robot, in order (see the module docstring).

    Every candidate that satisfies R1-R3 on the robot's map (with the lowest apex that
    clears it), then the step in place: the walk takes the first one IS-MPC realizes
    from the state the robot is in.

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
                              tolerance, margin, ratio, int(planner.online.edge_cells),
                              drop_noise=float(planner.online.swing_tolerance))

    for plan in stop_candidates(planner, stance):
        if not ok(plan, float(apexes[0])):
            if not ok(plan, float(apexes[-1])):
                continue  # fails whatever the apex (R1, R2, the body)
            # The lowest apex whose swing clears the map, as the planner picks it.
            apex = next(float(h) for h in apexes[1:] if ok(plan, float(h)))
            yield replace(plan, apexes=np.array([apex]))
        else:
            yield plan
    yield in_place(stance, float(params.h_min))


def stop_step(planner: OnlinePlanner, snapshot: Any, stance: Stance) -> OnlinePlan:
    """The first of :func:`stop_steps`: the step that stops the walking robot."""
    return next(stop_steps(planner, snapshot, stance))


def bearing(stance: Stance, target: np.ndarray) -> float:
    """Angle from the stance's heading (mean yaw of its feet) to ``target`` [rad], in (-pi, pi]."""
    swing, support = np.asarray(stance.swing), np.asarray(stance.support)
    heading = float(support[3]) + 0.5 * math.remainder(float(swing[3] - support[3]),
                                                       2.0 * math.pi)
    mid = 0.5 * (swing[:2] + support[:2])
    way = np.asarray(target[:2], dtype=np.float64) - mid
    return math.remainder(math.atan2(float(way[1]), float(way[0])) - heading, 2.0 * math.pi)


def view_turn(planner: OnlinePlanner, snapshot: Any, stance: Stance,
              target: np.ndarray) -> OnlinePlan | None:
    """A step that turns the standing robot towards ``target`` to look at it, or None.

    While the robot searches standing still (§4.5) the camera looks towards the goal;
    when that lies beyond the neck's reach (:data:`NECK_REACH` from the stance's
    heading) it sees only the ground beside the robot, and an obstacle removed behind it
    is never seen gone (measured: ``maze_stall``, the robot stood 30 s facing away from
    the door that had opened). The step is the catalogue displacement that turns the
    stance's heading most towards ``target`` (then the shortest), with the lowest apex,
    that satisfies R1-R3 on the robot's map as the stopping step does; None when the
    target is within reach or no displacement turns the robot towards it.
    """
    before = bearing(stance, target)
    if abs(before) <= NECK_REACH:
        return None
    problem = planner.problem
    params = problem.params
    catalogue = problem.prim_right if int(stance.support_foot) == 1 else problem.prim_left
    apex = float(params.h_min)
    tolerance = float(planner.search.height_tolerance)
    ratio = float(planner.online.known_ratio)
    scored = []
    for i in range(len(catalogue)):
        dx, dy, dtheta = (float(v) for v in catalogue[i, :3])
        plan = displaced_step(stance, dx, dy, dtheta, apex)
        after = bearing(Stance(plan.poses[1], plan.poses[2], plan.first_foot), target)
        gain = abs(before) - abs(after)
        if gain > 1e-3:
            scored.append((-round(gain, 3), abs(dx) + abs(abs(dy) - float(params.ell)), i, plan))
    for *_, plan in sorted(scored, key=lambda item: item[:3]):
        if step_ok_on_map(problem, snapshot, plan.poses, plan.first_foot, apex, tolerance,
                          float(planner.body_margin), ratio, int(planner.online.edge_cells),
                          drop_noise=float(planner.online.swing_tolerance)):
            return plan
    return None
