"""Why a plan was not found: a distance-field proof, or what stops the closest stance.

Two readings, each one sentence for ``stairkit plan``'s exit 3:

* :func:`unreachable_reason`: the distance field (a relaxation of R1 and R2, see
  :mod:`stairkit.planner.kernels.distance_field`) shows that no chain of footsteps leads
  from the start to the goal. It names the point of the region reachable from the start
  nearest the goal, and the footable ground beyond it nearest that point: the gap to it
  against the longest step, its height against the R2 rise.
* :func:`stance_reason`: for the stance of a search tree nearest the goal, the obstacle in
  front of it (the first cell on the way to the goal whose height differs from the support
  footstep's) and the requirement that rejects most of the catalogue's candidates from it
  (R1, R2, the body cylinder or the swing, tested with the numpy twins).
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.distance_field import DistanceField, block_of, reach_from
from stairkit.planner.kernels.requirements import (
    apply_primitive,
    body_clear_reference,
    r1_footstep_ok_reference,
    r2_stance_ok_reference,
)
from stairkit.planner.kernels.swing import swing_min_apex_reference
from stairkit.planner.problem import PlanningProblem

__all__ = ["unreachable_reason", "stance_reason", "primitive_verdicts", "obstacle_ahead",
           "start_block_hops"]

_FOOT = ("left", "right")


def _height_text(z: float) -> str:
    return "a hole" if not math.isfinite(z) else f"height {z:.2f} m"


def unreachable_reason(problem: PlanningProblem, field: DistanceField) -> str:
    """Explain a start from which the distance field cannot reach the goal."""
    params = problem.params
    sx, sy = float(problem.start_support[0]), float(problem.start_support[1])
    reach = reach_from(field, sx, sy, params.dz_plus, params.dz_minus)
    gx, gy = problem.goal_center
    side = field.side
    iy, ix = np.nonzero(reach >= 0)
    cx = field.x0 + (ix + 0.5) * side
    cy = field.y0 + (iy + 0.5) * side
    k = int(np.argmin(np.hypot(cx - gx, cy - gy)))
    near = (float(cx[k]), float(cy[k]))
    z_near = float(field.zmax[iy[k], ix[k]])
    text = (f"proof by the distance field: no chain of footsteps (each at most "
            f"{field.step:.3f} m from the last, rising at most {params.dz_plus:.2f} m and "
            f"falling at most {params.dz_minus:.2f} m, on cells where the enlarged sole fits) "
            f"leads from the start to the goal; the reachable region ends at "
            f"({near[0]:.2f}, {near[1]:.2f}), {math.hypot(near[0] - gx, near[1] - gy):.2f} m "
            f"from the goal centre")
    other = field.walk & (reach < 0)
    if other.any():
        jy, jx = np.nonzero(other)
        ox = field.x0 + (jx + 0.5) * side
        oy = field.y0 + (jy + 0.5) * side
        gap = np.hypot(ox - near[0], oy - near[1])
        toward = np.hypot(ox - gx, oy - gy) < math.hypot(near[0] - gx, near[1] - gy)
        if toward.any():
            gap = np.where(toward, gap, np.inf)
        m = int(np.argmin(gap))
        rise = float(field.zmin[jy[m], jx[m]]) - z_near
        why = []
        if gap[m] - side * math.sqrt(2) > field.step:
            why.append(f"{gap[m]:.2f} m away, farther than the longest step")
        if rise > params.dz_plus:
            why.append(f"a rise of {rise:.2f} m > dz_plus {params.dz_plus:.2f} m")
        elif -rise > params.dz_minus:
            why.append(f"a drop of {-rise:.2f} m > dz_minus {params.dz_minus:.2f} m")
        text += (f"; the nearest footable ground beyond is at ({ox[m]:.2f}, {oy[m]:.2f}), "
                 f"height {float(field.zmin[jy[m], jx[m]]):.2f} m"
                 + (f" ({'; '.join(why)})" if why else ""))
    return text


def obstacle_ahead(problem: PlanningProblem, support: np.ndarray, limit: float = 1.5
                   ) -> str:
    """The first cell from the support footstep toward the goal whose height differs."""
    heights, (x0, y0), res = problem.heights, problem.origin, problem.resolution
    gx, gy = problem.goal_center
    sx, sy, sz = float(support[0]), float(support[1]), float(support[2])
    d = math.hypot(gx - sx, gy - sy)
    if d < 1e-9:
        return "nothing: the support footstep is at the goal centre"
    ux, uy = (gx - sx) / d, (gy - sy) / d
    ny, nx = heights.shape
    t = 0.0
    while t < min(d, limit):
        x, y = sx + ux * t, sy + uy * t
        ix, iy = math.floor((x - x0) / res), math.floor((y - y0) / res)
        z = float(heights[iy, ix]) if 0 <= iy < ny and 0 <= ix < nx else -math.inf
        if not (abs(z - sz) <= 1e-6):
            if math.isfinite(z):
                kind = f"a step {'up' if z > sz else 'down'} of {abs(z - sz):.2f} m"
            else:
                kind = "a hole" if not math.isnan(z) else "unknown ground"
            text = (f"{kind} at ({x:.2f}, {y:.2f}), {t:.2f} m ahead toward the goal "
                    f"({_height_text(z)})")
            if math.isinf(z):
                text += _gap_text(problem, sx, sy, sz, ux, uy, t, d)
            return text
        t += 0.5 * res
    return f"no change of height within {min(d, limit):.2f} m toward the goal"


def _gap_text(problem: PlanningProblem, sx: float, sy: float, sz: float, ux: float,
              uy: float, t0: float, d: float) -> str:
    """The width of a hole along the way to the goal against the widest gap a step crosses.

    The hole starts ``t0`` [m] along the unit direction (ux, uy) from (sx, sy); it ends at
    the first cell of a height within the R2 rise and drop of ``sz``. A step crosses a gap
    at most as wide as its largest displacement less the enlarged sole's extent along it:
    sideways, ``ell + dy_plus`` less the sole's width; facing it, ``dx_plus`` less its
    length (negative for HRP-4: no gap at all).
    """
    heights, (x0, y0), res = problem.heights, problem.origin, problem.resolution
    params = problem.params
    hl, hw = problem.half_footprint
    ny, nx = heights.shape
    t = t0
    while t < d:
        ix = math.floor((sx + ux * t - x0) / res)
        iy = math.floor((sy + uy * t - y0) / res)
        if not (0 <= iy < ny and 0 <= ix < nx):
            return ""
        z = float(heights[iy, ix])
        if math.isfinite(z) and -params.dz_minus <= z - sz <= params.dz_plus:
            break
        t += 0.5 * res
    else:
        return ""
    side = params.ell + params.dy_plus - 2.0 * hw
    ahead = params.dx_plus - 2.0 * hl
    return (f", {t - t0:.2f} m wide on the way to the goal (the widest gap one step crosses: "
            f"{max(side, 0.0):.2f} m sideways, ell + dy_plus {params.ell + params.dy_plus:.2f} m "
            f"less the enlarged sole's width {2.0 * hw:.2f} m; "
            + (f"{ahead:.2f} m facing it)" if ahead > 0 else "none facing it)"))


def primitive_verdicts(problem: PlanningProblem, swing: np.ndarray, support: np.ndarray,
                       foot: int) -> dict[str, int]:
    """How many catalogue candidates from stance (swing, support) each requirement rejects.

    Requirements are tested in the planners' order (R1, R2, body cylinder, swing); the
    first failing one is counted; ``ok`` counts the candidates that pass them all.
    """
    (x0, y0), res = problem.origin, problem.resolution
    params, heights = problem.params, problem.heights
    hl, hw = problem.half_footprint
    counts = {"R1": 0, "R2": 0, "body": 0, "swing": 0, "ok": 0}
    prims = problem.prim_right if foot == 1 else problem.prim_left
    for dx, dy, dth in prims:
        cand = np.array(apply_primitive(heights, x0, y0, res, support[0], support[1],
                                        support[3], dx, dy, dth))
        if not r1_footstep_ok_reference(heights, x0, y0, res, cand[0], cand[1], cand[2],
                                        cand[3], hl, hw):
            counts["R1"] += 1
        elif not r2_stance_ok_reference(foot, support, cand, problem.r2_bounds):
            counts["R2"] += 1
        elif not body_clear_reference(heights, x0, y0, res, support, cand, params.z_b,
                                      params.r_b):
            counts["body"] += 1
        elif swing_min_apex_reference(heights, x0, y0, res, swing, cand, hl, hw, params.h_min,
                                      params.h_max, params.dh) < 0.0:
            counts["swing"] += 1
        else:
            counts["ok"] += 1
    return counts


_WHAT = {"R1": "R1 (the enlarged sole overlaps cells of another height)",
         "R2": "R2 (the kinematic bounds)",
         "body": "the body cylinder (it meets an obstacle)",
         "swing": "the swing (no apex up to h_max clears the terrain)"}


def stance_reason(problem: PlanningProblem, swing: np.ndarray, support: np.ndarray,
                  foot: int) -> str:
    """Closest stance, the obstacle in front of it, the requirement that stops it most."""
    gx, gy = problem.goal_center
    verdicts = primitive_verdicts(problem, swing, support, foot)
    total = sum(verdicts.values())
    worst = max(("R1", "R2", "body", "swing"), key=lambda k: verdicts[k])
    return (f"closest stance: {_FOOT[foot]} support at ({support[0]:.2f}, {support[1]:.2f}, "
            f"{support[2]:.2f}) yaw {support[3]:.2f} rad, "
            f"{math.hypot(support[0] - gx, support[1] - gy):.2f} m from the goal centre; in "
            f"front of it: {obstacle_ahead(problem, support)}; from it {verdicts[worst]} of "
            f"{total} catalogue candidates fail {_WHAT[worst]}, {verdicts['ok']} pass R1-R3")


def start_block_hops(field: DistanceField, problem: PlanningProblem) -> int:
    """Field value at the start support footstep (-1: unreachable goal)."""
    return int(field.hops[block_of(field, float(problem.start_support[0]),
                                   float(problem.start_support[1]))])
