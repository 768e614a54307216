"""Why a plan was not found: a distance-field proof, or what stops the closest stance.

Two readings, each one sentence for ``stairkit plan``'s exit 3:

* :func:`unreachable_reason`: the R2 reachability field (:func:`r2_proof`, a relaxation
  of R1 and R2 that holds for every planner, see :mod:`stairkit.planner.kernels.r2_field`)
  shows that no chain of footsteps leads from the start to the goal. It names the cell of
  the region reachable from the start nearest the goal and what is in front of it: a hole
  with its width against the widest trench one step crosses, or a rise or drop against
  the R2 bounds.
* :func:`stance_reason`: for the stance of a search tree nearest the goal, the obstacle in
  front of it (the first cell on the way to the goal whose height differs from the support
  footstep's) and the requirement that rejects most of the catalogue's candidates from it
  (R1, R2, R3's body (the paper's cylinder, or the body volume when ``body_ahead`` or
  ``body_behind`` is set) or the swing, tested with the numpy twins).
"""

from __future__ import annotations

import hashlib
import math
from typing import Any

import numpy as np

from stairkit.planner.kernels.r2_field import R2Reach, build_r2_reach
from stairkit.planner.kernels.requirements import (
    apply_primitive_reference,
    body_clear_reference,
    r1_footstep_ok_reference,
    r2_stance_ok_reference,
)
from stairkit.planner.kernels.swing import swing_min_apex_reference
from stairkit.planner.problem import PlanningProblem, build_problem
from stairkit.robot.params import PlannerParams

__all__ = ["r2_proof", "unreachable_reason", "widest_crossing", "stance_reason",
           "primitive_verdicts", "obstacle_ahead", "ground_across", "warm_up"]

_FOOT = ("left", "right")
#: :func:`ground_across` looks this far from the support footstep [m].
ACROSS_RADIUS = 1.0
#: The last field of :func:`r2_proof`: [(key of its inputs, field)].
_LAST: list[tuple[Any, R2Reach]] = []


def _height_text(z: float) -> str:
    return "a hole" if not math.isfinite(z) else f"height {z:.2f} m"


def r2_proof(problem: PlanningProblem) -> R2Reach:
    """The R2 reachability field from the start support toward the world's goal disc.

    ``proved`` on the result is a proof for every planner (RRT*, A*, the optimal
    planner's lattices): :mod:`~stairkit.planner.kernels.r2_field`. The last field is
    kept: ``stairkit plan`` asks for it before building the clearance map, then the
    planner asks again for the same map, start and goal (one field per map).
    """
    sup = problem.start_support
    start = (float(sup[0]), float(sup[1]))
    radius = problem.goal_radius + problem.goal_margin
    heights = np.ascontiguousarray(problem.heights, dtype=np.float64)
    key = (hashlib.blake2b(heights.tobytes(), digest_size=16).digest(), heights.shape,
           tuple(map(float, problem.origin)), float(problem.resolution),
           tuple(map(float, problem.half_footprint)),
           tuple(float(v) for v in problem.r2_bounds), start,
           tuple(map(float, problem.goal_center)), float(radius))
    if _LAST and _LAST[0][0] == key:
        return _LAST[0][1]
    reach = build_r2_reach(heights, problem.origin, problem.resolution,
                           problem.half_footprint, problem.r2_bounds, start,
                           problem.goal_center, radius)
    _LAST[:] = [(key, reach)]
    return reach


def unreachable_reason(problem: PlanningProblem, reach: R2Reach) -> str:
    """Explain a start from which the R2 reachability field cannot reach the goal.

    Names the R2 bounds the proof rests on, the reachable cell nearest the goal centre
    and what lies in front of it on the way to the goal (:func:`obstacle_ahead`: a hole
    with its width against the widest crossing, or a rise or drop against the R2 bound).
    """
    r2 = problem.r2_bounds
    dxm, dxp, dym, dyp, dzm, dzp, dtm, dtp, ell = (float(v) for v in r2)
    gx, gy = problem.goal_center
    res, (x0, y0) = problem.resolution, problem.origin
    iy, ix = np.nonzero(reach.reached)
    cx, cy = x0 + (ix + 0.5) * res, y0 + (iy + 0.5) * res
    k = int(np.argmin(np.hypot(cx - gx, cy - gy)))
    near = np.array([cx[k], cy[k], float(problem.heights[iy[k], ix[k]]), 0.0])
    text = (f"proof by the distance field of R2 steps (the R2 reachability field: it holds "
            f"for every planner): no chain of footsteps, each with its enlarged sole on one "
            f"patch at its yaw (R1) and placed within R2 of the last ({dxm:.2f} m back to "
            f"{dxp:.2f} m forward, {ell - dym:.2f}-{ell + dyp:.2f} m across, turning at most "
            f"{max(dtm, dtp):.2f} rad, rising at most {dzp:.2f} m, falling at most "
            f"{dzm:.2f} m), leads from the start to the goal; the reachable region "
            f"({int(reach.reached.sum())} cells) ends at ({near[0]:.2f}, {near[1]:.2f}), "
            f"height {near[2]:.2f} m, {math.hypot(near[0] - gx, near[1] - gy):.2f} m from the "
            f"goal centre; in front of it: {obstacle_ahead(problem, near)}")
    rise = _first_change(problem, near)
    if rise is not None and rise > dzp:
        text += f" (a rise of {rise:.2f} m > dz_plus {dzp:.2f} m)"
    elif rise is not None and -rise > dzm:
        text += f" (a drop of {-rise:.2f} m > dz_minus {dzm:.2f} m)"
    return text


def _first_change(problem: PlanningProblem, support: np.ndarray, limit: float = 1.5
                  ) -> float | None:
    """Height difference [m] of the first finite change toward the goal (None: a hole first)."""
    heights, (x0, y0), res = problem.heights, problem.origin, problem.resolution
    gx, gy = problem.goal_center
    sx, sy, sz = float(support[0]), float(support[1]), float(support[2])
    d = math.hypot(gx - sx, gy - sy)
    ny, nx = heights.shape
    t = 0.0
    while d > 1e-9 and t < min(d, limit):
        ix = math.floor((sx + (gx - sx) / d * t - x0) / res)
        iy = math.floor((sy + (gy - sy) / d * t - y0) / res)
        z = float(heights[iy, ix]) if 0 <= iy < ny and 0 <= ix < nx else -math.inf
        if not abs(z - sz) <= 1e-6:
            return z - sz if math.isfinite(z) else None
        t += 0.5 * res
    return None


def widest_crossing(r2: np.ndarray, half_footprint: tuple[float, float],
                    samples: int = 721) -> float:
    """Widest straight trench one R2 step crosses, by a brute-force maximum [m].

    For a trench of normal n, a step from a support of yaw ``psi`` (to n) by the R2 box
    offset (dx, dy) and turn ``t`` crosses ``n . R(psi) (dx, dy)`` less the extents of the
    two enlarged soles along n (``l |cos| + w |sin|`` of their yaws to n). The projection
    is linear in (dx, dy), so its largest value is at a corner of the box; ``psi`` and
    ``t`` are sampled (``samples`` and 81 values).
    """
    dxm, dxp, dym, dyp = (float(v) for v in r2[:4])
    ell, turn = float(r2[8]), max(float(r2[6]), float(r2[7]))
    hl, hw = half_footprint
    psi = np.linspace(-math.pi, math.pi, samples)[:, None]
    t = np.linspace(-turn, turn, 81)[None, :]
    best = -math.inf
    for dx in (-dxm, dxp):
        for dy in (ell - dym, ell + dyp, -(ell - dym), -(ell + dyp)):
            reach = np.cos(psi) * dx - np.sin(psi) * dy  # along n = (1, 0)
            ext = (hl * np.abs(np.cos(psi)) + hw * np.abs(np.sin(psi))
                   + hl * np.abs(np.cos(psi + t)) + hw * np.abs(np.sin(psi + t)))
            best = max(best, float(np.max(reach - ext)))
    return best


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


def ground_across(problem: PlanningProblem, support: np.ndarray,
                  radius: float = ACROSS_RADIUS) -> str:
    """The nearest ground across a hole from the support footstep's, if the goal lies off it.

    The support footstep stands on one piece of ground: the finite cells joined to its cell
    (8-neighbours, any height). When the goal centre is not on that piece, the way to it
    crosses a hole, and the straight line to the goal (:func:`obstacle_ahead`) may cross
    the widest part of it. This names instead the cell of another piece, within ``radius``
    of the support and within the R2 rise and drop of it, that is nearest that piece's
    edge, with the gap: so that a gap a step could cross by width is told apart from one
    it cannot.

    Returns:
        ``"; across the hole, ..."`` or ``""`` (the goal is on the support's ground, or
        no other ground lies within ``radius``).
    """
    from scipy import ndimage  # here: the exit 3 of a proof loads no scipy

    heights, (x0, y0), res = problem.heights, problem.origin, problem.resolution
    params = problem.params
    sx, sy, sz = float(support[0]), float(support[1]), float(support[2])
    gx, gy = problem.goal_center
    ny, nx = heights.shape

    def cell(x: float, y: float) -> tuple[int, int]:
        return math.floor((y - y0) / res), math.floor((x - x0) / res)

    labels, _ = ndimage.label(np.isfinite(heights), structure=np.ones((3, 3), dtype=bool))
    (iy, ix), (jy, jx) = cell(sx, sy), cell(gx, gy)
    if not (0 <= iy < ny and 0 <= ix < nx) or labels[iy, ix] == 0:
        return ""
    own = labels[iy, ix]
    if 0 <= jy < ny and 0 <= jx < nx and labels[jy, jx] == own:
        return ""
    k = math.ceil(radius / res)
    rows, cols = slice(max(iy - k, 0), min(iy + k + 1, ny)), slice(max(ix - k, 0),
                                                                  min(ix + k + 1, nx))
    window, z = labels[rows, cols], heights[rows, cols]
    with np.errstate(invalid="ignore"):
        other = ((window > 0) & (window != own) & (z - sz >= -params.dz_minus)
                 & (z - sz <= params.dz_plus))
    if not other.any():
        return ""
    apart = ndimage.distance_transform_edt(window != own) * res  # to the nearest own cell
    cy, cx = np.nonzero(other)
    px = x0 + (cx + cols.start + 0.5) * res
    py = y0 + (cy + rows.start + 0.5) * res
    best = int(np.lexsort((np.hypot(px - sx, py - sy), apart[cy, cx]))[0])
    gap = max(float(apart[cy[best], cx[best]]) - res, 0.0)
    return (f"; across the hole, the nearest other ground within {radius:.1f} m is at "
            f"({px[best]:.2f}, {py[best]:.2f}), height {float(z[cy[best], cx[best]]):.2f} m, "
            f"about {gap:.2f} m from this ground's edge (one step crosses "
            f"{widest_crossing(problem.r2_bounds, problem.half_footprint):.2f} m at best)")


def _gap_text(problem: PlanningProblem, sx: float, sy: float, sz: float, ux: float,
              uy: float, t0: float, d: float) -> str:
    """The width of a hole along the way to the goal against the widest gap a step crosses.

    The hole starts ``t0`` [m] along the unit direction (ux, uy) from (sx, sy); it ends at
    the first cell of a height within the R2 rise and drop of ``sz``. A step crosses a gap
    at most as wide as its largest displacement less the enlarged sole's extent along it:
    sideways, ``ell + dy_plus`` less the sole's width; facing it, ``dx_plus`` less its
    length (negative for HRP-4: no gap at all); at best :func:`widest_crossing`.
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
            + (f"{ahead:.2f} m facing it" if ahead > 0 else "none facing it")
            + f"; {widest_crossing(problem.r2_bounds, (hl, hw)):.2f} m at best, diagonally "
            f"with the soles turned)")


def primitive_verdicts(problem: PlanningProblem, swing: np.ndarray, support: np.ndarray,
                       foot: int) -> dict[str, int]:
    """How many catalogue candidates from stance (swing, support) each requirement rejects.

    Requirements are tested in the planners' order (R1, R2, R3's body, swing); the
    first failing one is counted; ``ok`` counts the candidates that pass them all.
    """
    (x0, y0), res = problem.origin, problem.resolution
    params, heights = problem.params, problem.heights
    hl, hw = problem.half_footprint
    counts = {"R1": 0, "R2": 0, "body": 0, "swing": 0, "ok": 0}
    prims = problem.prim_right if foot == 1 else problem.prim_left
    for dx, dy, dth in prims:
        cand = np.array(apply_primitive_reference(heights, x0, y0, res, support[0], support[1],
                                                  support[3], dx, dy, dth))
        if not r1_footstep_ok_reference(heights, x0, y0, res, cand[0], cand[1], cand[2],
                                        cand[3], hl, hw):
            counts["R1"] += 1
        elif not r2_stance_ok_reference(foot, support, cand, problem.r2_bounds):
            counts["R2"] += 1
        elif not body_clear_reference(heights, x0, y0, res, support, cand, params.z_b,
                                      params.r_b, params.body_ahead, params.body_behind):
            counts["body"] += 1
        elif swing_min_apex_reference(heights, x0, y0, res, swing, cand, hl, hw, params.h_min,
                                      params.h_max, params.dh) < 0.0:
            counts["swing"] += 1
        else:
            counts["ok"] += 1
    return counts


_WHAT = {"R1": "R1 (the enlarged sole overlaps cells of another height)",
         "R2": "R2 (the kinematic bounds)",
         "body": "the body {body} (it meets an obstacle)",
         "swing": "the swing (no apex up to h_max clears the terrain)"}


def stance_reason(problem: PlanningProblem, swing: np.ndarray, support: np.ndarray,
                  foot: int, across: bool = True) -> str:
    """Closest stance, the obstacle in front of it, the requirement that stops it most.

    Args:
        problem: The planning problem.
        swing: The stance's swing footstep (x, y, z, yaw).
        support: Its support footstep.
        foot: The support foot (0 left, 1 right).
        across: Also name the ground across a hole (:func:`ground_across`; it loads scipy,
            which the exit 3 of a proof does without).
    """
    gx, gy = problem.goal_center
    verdicts = primitive_verdicts(problem, swing, support, foot)
    total = sum(verdicts.values())
    worst = max(("R1", "R2", "body", "swing"), key=lambda k: verdicts[k])
    return (f"closest stance: {_FOOT[foot]} support at ({support[0]:.2f}, {support[1]:.2f}, "
            f"{support[2]:.2f}) yaw {support[3]:.2f} rad, "
            f"{math.hypot(support[0] - gx, support[1] - gy):.2f} m from the goal centre; in "
            f"front of it: {obstacle_ahead(problem, support)}"
            f"{ground_across(problem, support) if across else ''}; from it {verdicts[worst]} of "
            f"{total} catalogue candidates fail {_what(worst, problem.params)}, "
            f"{verdicts['ok']} pass R1-R3")


def _what(requirement: str, params: PlannerParams) -> str:
    """The requirement as :func:`stance_reason` names it (R3's body: cylinder or volume)."""
    volume = params.body_ahead > 0.0 or params.body_behind > 0.0
    return _WHAT[requirement].format(body="volume" if volume else "cylinder")


def warm_up(params: PlannerParams, foot_size: tuple[float, float]) -> None:
    """Compile (or load) the kernels of a proof and its reason on a small map.

    A 1.0 x 0.5 m floor at 0.02 m cells cut by a 0.4 m trench, the goal beyond it: the
    field proves it unreachable, so the reason's kernels run too.

    Args:
        params: The robot's planner parameters (its R2 bounds and sole enlargement).
        foot_size: Sole (length, width) [m].
    """
    heights = np.zeros((25, 50))
    heights[:, 20:40] = -np.inf
    problem = build_problem(heights, (0.0, 0.0), 0.02, None, (0.2, 0.14, 0.0, 0.0),
                            (0.2, 0.36, 0.0, 0.0), "left", (0.9, 0.25), 0.05, params,
                            foot_size, "steps")
    reach = r2_proof(problem)
    if reach.proved:
        unreachable_reason(problem, reach)
        stance_reason(problem, problem.start_swing, problem.start_support,
                      problem.support_foot)
