"""Reference validator of footstep plans: R1, R2, R3 and goal reach (paper §3.2.1).

Plain numpy, written to be read: it is the definition the compiled planner kernels are
tested against. Footsteps are checked in order; the first failing one is reported with
the requirement it violates:

* R1: the footstep's height equals the map height at its centre and every cell
  overlapping its enlarged footprint has that height;
* R2: feet alternate and eqs. (1)-(3) hold with respect to the previous footstep (the
  support foot's footstep; in the footsteps an on-line walk executed a foot may step twice
  in a row, its swing declaring so, and R2 is then judged against the other foot's last
  footstep, the one the robot stood on: :func:`~stairkit.planner.footsteps.step_origins`);
* R3: the swing that lands on it starts and ends on its footsteps, every interior sample
  is strictly above every cell under the enlarged sole (yaw interpolated by the sample's
  horizontal progress), and the body of the stance it closes is free: the paper's
  cylinder B, or B stretched along the stance heading by ``body_ahead`` and
  ``body_behind`` (:mod:`~stairkit.planner.kernels.body_volume`);
* goal: some support footstep lies in the goal disc.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from stairkit.planner.footsteps import FootstepPlan, step_origins
from stairkit.planner.kernels.grid_cells import rect_height_range_reference
from stairkit.planner.kernels.requirements import (
    HEIGHT_TOL,
    body_clear_reference,
    height_at_point_reference,
    r1_footstep_ok_reference,
    r2_violation_reference,
)
from stairkit.planner.kernels.swing import swing_timing
from stairkit.robot.params import PlannerParams

__all__ = ["CheckReport", "check_plan", "map_arrays"]

_END_TOL = 1e-6


@dataclass(frozen=True)
class CheckReport:
    """Outcome of :func:`check_plan`.

    Attributes:
        ok: Whether the plan satisfies every requirement.
        index: Index of the first failing footstep (None when ok).
        requirement: ``R1``, ``R2``, ``R3`` or ``goal`` (None when ok).
        message: One line describing the failure, or a summary when ok.
    """

    ok: bool
    index: int | None
    requirement: str | None
    message: str


def map_arrays(emap: Any) -> tuple[np.ndarray, float, float, float]:
    """(heights, x0, y0, resolution) of an ElevationMap or a (heights, origin, resolution) tuple."""
    if isinstance(emap, tuple):
        heights, origin, res = emap
    else:
        heights, origin, res = emap.heights, emap.origin, emap.resolution
    return (np.asarray(heights, dtype=np.float32), float(origin[0]), float(origin[1]),
            float(res))


def _swing_yaws(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Yaw of each swing sample, interpolated by its horizontal progress from a to b."""
    span = b[:2] - a[:2]
    length2 = float(span @ span)
    if length2 > 1e-12:
        progress = np.clip((points[:, :2] - a[:2]) @ span / length2, 0.0, 1.0)
    else:
        n = len(points)
        progress = np.array([swing_timing(i / (n - 1))[0] for i in range(n)])
    dyaw = (b[3] - a[3] + math.pi) % (2 * math.pi) - math.pi
    return a[3] + dyaw * progress


def _swing_violation(heights: np.ndarray, x0: float, y0: float, res: float,
                     points: np.ndarray, a: np.ndarray, b: np.ndarray, half_length: float,
                     half_width: float) -> str | None:
    """Why a swing from a to b collides, or None."""
    if np.abs(points[0] - a[:3]).max() > _END_TOL or np.abs(points[-1] - b[:3]).max() > _END_TOL:
        return "the swing does not start and end on its footsteps"
    yaws = _swing_yaws(points, a, b)
    for i in range(1, len(points) - 1):
        x, y, z = points[i]
        _, top = rect_height_range_reference(heights, x0, y0, res, x, y, yaws[i], half_length,
                                             half_width)
        if not top < z:
            return (f"swing sample {i} at ({x:.3f}, {y:.3f}, {z:.3f}) collides with terrain "
                    f"of height {top:.3f}")
    return None


def _body_name(params: PlannerParams) -> str:
    """R3's body as the checker's message names it: the paper's cylinder or the volume."""
    if params.body_ahead <= 0.0 and params.body_behind <= 0.0:
        return f"body cylinder (r_b {params.r_b:.3f} m)"
    return (f"body volume (r_b {params.r_b:.3f} m, {params.body_ahead:.3f} m ahead and "
            f"{params.body_behind:.3f} m behind along the stance heading)")


def check_plan(plan: FootstepPlan, emap: Any, params: PlannerParams,
               goal_center: tuple[float, float], goal_radius: float,
               foot_size: tuple[float, float]) -> CheckReport:
    """Validate a plan against R1-R3 and the goal.

    Args:
        plan: The plan.
        emap: Elevation map (``.heights``, ``.origin``, ``.resolution``) or a tuple of those.
        params: Planner parameters of the robot (bounds, footprint margin, cylinder).
        goal_center: Goal disc centre (x, y) [m].
        goal_radius: Goal disc radius [m].
        foot_size: Sole (length, width) [m].
    """
    heights, x0, y0, res = map_arrays(emap)
    poses = plan.poses()
    feet = [0 if f == "left" else 1 for f in plan.feet()]
    # The footsteps each step leaves and stands on (the first two: the initial stance).
    origins = step_origins(feet) if len(feet) < 2 or feet[0] != feet[1] else []
    half_length = 0.5 * foot_size[0] + params.footprint_margin
    half_width = 0.5 * foot_size[1] + params.footprint_margin
    bounds = np.array([params.dx_minus, params.dx_plus, params.dy_minus, params.dy_plus,
                       params.dz_minus, params.dz_plus, params.dtheta_minus,
                       params.dtheta_plus, params.ell])

    def fail(j: int, requirement: str, why: str) -> CheckReport:
        return CheckReport(False, j, requirement,
                           f"footstep {j} ({plan.footsteps[j].foot}): {requirement}: {why}")

    for j, pose in enumerate(poses):
        x, y, z, yaw = pose
        ground = height_at_point_reference(heights, x0, y0, res, x, y)
        if not abs(ground - z) <= HEIGHT_TOL:
            return fail(j, "R1", f"height {z:.6f} m differs from the map height {ground:.6f} m "
                                 f"by {abs(ground - z):.2g} m (tolerance {HEIGHT_TOL:g} m)")
        if not r1_footstep_ok_reference(heights, x0, y0, res, x, y, z, yaw, half_length,
                                        half_width):
            return fail(j, "R1", "the enlarged footprint does not lie on one patch")
        if j == 0:
            continue
        if j == 1:
            if feet[1] == feet[0]:
                return fail(1, "R2", "same foot as footstep 0: feet must alternate")
            continue
        left, support = origins[j - 2]
        if plan.swings[j - 2].from_index != left:
            return fail(j, "R2", f"same foot as footstep {j - 1}: feet must alternate "
                        f"(or its swing leave footstep {j - 1})")
        why = r2_violation_reference(feet[support], poses[support], pose, bounds)
        if why is not None:
            return fail(j, "R2", f"{why} with respect to footstep {support}")
        why = _swing_violation(heights, x0, y0, res, plan.swings[j - 2].points, poses[left],
                               pose, half_length, half_width)
        if why is not None:
            return fail(j, "R3", why)
        if not body_clear_reference(heights, x0, y0, res, poses[support], pose, params.z_b,
                                    params.r_b, params.body_ahead, params.body_behind):
            return fail(j, "R3", f"the {_body_name(params)} of stance ({support}, {j}) "
                        "collides")
    dist = np.hypot(poses[1:, 0] - goal_center[0], poses[1:, 1] - goal_center[1])
    inside = np.flatnonzero(dist <= goal_radius)
    if inside.size == 0:
        last = len(poses) - 1
        return fail(last, "goal", f"no support footstep in the goal disc (closest "
                    f"{dist.min():.3f} m from its centre, radius {goal_radius:.3f} m)")
    return CheckReport(True, None, None,
                       f"plan ok: {len(poses)} footsteps, {plan.n_steps} steps satisfy R1-R3; "
                       f"footstep {int(inside[0]) + 1} reaches the goal")
