"""The tube around a plan: the map walled outside a radius of its footsteps' polyline.

The plan refinement (:mod:`~stairkit.planner.offline.refine`) searches the dense lattice on
this copy of the map, cropped to the plan's surroundings, where every cell farther than
the radius from the polyline through the plan's footsteps is raised to :data:`TUBE_WALL`.
A wall is stricter than any terrain for each test (R1 cannot stand on it, the body cylinder
and the swing must clear it), so a plan of the tube is a plan of the world.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from stairkit.planner.kernels.body_volume import volume_radius
from stairkit.planner.problem import PlanningProblem, build_problem

__all__ = ["TUBE_WALL", "tube_mask", "tube_heights", "tube_problem"]

#: Height given to the cells outside the tube [m]: a wall no step, body or swing clears.
TUBE_WALL = 10.0
_ALIGN = 4  # the crop starts at a multiple of this many cells (the fields' 4 cm blocks)


def _polyline(points: np.ndarray, spacing: float) -> np.ndarray:
    """The points of the polyline through ``points`` (k, 2), at most ``spacing`` apart [m]."""
    out = [points[:1]]
    for a, b in zip(points[:-1], points[1:]):
        n = max(1, int(math.ceil(float(np.hypot(*(b - a))) / spacing)))
        t = np.arange(1, n + 1, dtype=np.float64)[:, None] / n
        out.append(a + t * (b - a))
    return np.concatenate(out)


def tube_mask(heights: np.ndarray, origin: tuple[float, float], resolution: float,
              poses: list[np.ndarray], radius: float) -> np.ndarray:
    """Cells whose centre lies within ``radius`` [m] of the polyline through the footsteps.

    Args:
        heights: The map (ny, nx) (only its shape is read).
        origin: Its corner (x, y) [m].
        resolution: Its cell side [m].
        poses: Footsteps (x, y, z, yaw), in plan order.
        radius: Tube radius [m].

    Returns:
        (ny, nx) bool.
    """
    ny, nx = heights.shape
    x0, y0 = origin
    mask = np.zeros((ny, nx), dtype=bool)
    pts = _polyline(np.asarray([p[:2] for p in poses], dtype=np.float64), 0.5 * resolution)
    reach = int(math.ceil(radius / resolution)) + 1
    di = np.arange(-reach, reach + 1)
    for px, py in pts:
        ci, cj = int((py - y0) / resolution), int((px - x0) / resolution)
        rows, cols = ci + di, cj + di
        rows, cols = rows[(rows >= 0) & (rows < ny)], cols[(cols >= 0) & (cols < nx)]
        if rows.size == 0 or cols.size == 0:
            continue
        yc = y0 + (rows + 0.5) * resolution - py
        xc = x0 + (cols + 0.5) * resolution - px
        near = yc[:, None] ** 2 + xc[None, :] ** 2 <= radius * radius
        mask[rows[0]:rows[-1] + 1, cols[0]:cols[-1] + 1] |= near
    return mask


def tube_heights(heights: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """The map with every cell outside ``mask`` raised to :data:`TUBE_WALL` (a copy)."""
    out = np.array(heights, dtype=np.float32, copy=True)
    out[~mask] = TUBE_WALL
    return out


def tube_problem(problem: PlanningProblem, poses: list[np.ndarray], radius: float,
                 max_states: int = 1_000_000) -> tuple[PlanningProblem, int]:
    """The problem on the tube around ``poses``, cropped to it (walls outside).

    The crop keeps a ring of walls one body radius (R3's body volume: ``volume_radius``)
    wide around the tube and starts at a multiple of :data:`_ALIGN` cells; the copy's
    planner block has no field guide (the tube search reads none) and ``max_states`` as
    its memory bound.

    Returns:
        (the tube's problem, its cell count).
    """
    res = problem.resolution
    mask = tube_mask(problem.heights, problem.origin, res, poses, radius)
    rows, cols = np.flatnonzero(mask.any(axis=1)), np.flatnonzero(mask.any(axis=0))
    body = volume_radius(problem.params.r_b, problem.params.body_ahead,
                         problem.params.body_behind)  # R3's body volume, B when 0 / 0
    ring = int(math.ceil(body / res)) + 2
    ny, nx = mask.shape
    i0 = max(0, (int(rows[0]) - ring) // _ALIGN * _ALIGN)
    j0 = max(0, (int(cols[0]) - ring) // _ALIGN * _ALIGN)
    i1, j1 = min(ny, int(rows[-1]) + ring + 1), min(nx, int(cols[-1]) + ring + 1)
    heights = tube_heights(problem.heights[i0:i1, j0:j1], mask[i0:i1, j0:j1])
    clearance = problem.clearance[i0:i1, j0:j1]
    origin = (problem.origin[0] + j0 * res, problem.origin[1] + i0 * res)
    params = replace(problem.params, extra={**problem.params.extra, "field_bias": 0.0,
                                            "max_states": max_states})
    swing, support = problem.start_swing, problem.start_support
    tube = build_problem(heights, origin, res, clearance, tuple(swing), tuple(support),
                         "right" if problem.support_foot == 1 else "left",
                         problem.goal_center, problem.goal_radius + problem.goal_margin,
                         params, problem.foot_size, problem.criterion,
                         swing_samples=int(problem.search.swing_samples))
    return tube, int(mask.sum())
