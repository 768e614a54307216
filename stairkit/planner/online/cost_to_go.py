"""Terrain-aware cost to go on a partial map: the guide field with unknown ground free.

Eq. (24) scores a frontier vertex by c(v) + g(v); the paper's g is a distance to the goal.
The straight line ignores what the map already shows: in the Corridor (Fig. 15) it pulls
the frontier into the dead-end room behind the wall that separates it from the goal, and
in the Maze along walls already mapped. Here g counts steps on the off-line planner's
guide field (:func:`~stairkit.planner.kernels.guide_field.guide_bfs`: hops of at most
s_max between 4 cm blocks, R2's height bounds, the body test) on the snapshot, every
unknown cell counting as free ground at any height:

* a block is walkable when one of its known cells is footable (R1 with the on-line
  tolerance z-bar: every cell under the sole within 2 z-bar of the centre's) or when it
  holds an unknown cell; a block holding an unknown cell admits any height (its interval
  is (-inf, +inf)), so hops into and out of unseen ground are never refused by R2;
* the body test reads unknown cells as free (-inf).

Every relaxation only adds hops, so walls, crates and drops the map already holds are
what lengthens g; the unseen part of the map is as optimistic as the straight line.
Two kinds of unknown cells are not free (``faces``, ``blocked``, tenth session): an
unknown cell with a seen face (a wall's or crate's side whose top the camera never
imaged: the long wall of the Maze stalled the robot with the field, eighth session)
counts at its face bound, a lower bound of its height; a cell viewed from close by
``frontier_views`` times without being mapped
(:meth:`~stairkit.planner.online.unobservable.FrontierViews.hidden`) is an obstacle:
the camera cannot map it from the ground the field would send the robot to. A
vertex in a block the field does not reach (the goal walled off on the known map, or the
vertex on a crate's top) keeps the straight-line g plus the field's largest level, so
that it ranks after every vertex the field reaches without leaving V_fron.

:func:`cost_to_go_field` builds the field once per invocation; :func:`field_levels`
reads it at the support footsteps of the tree's vertices (numpy). Off by default
(``online.cost_to_go: line``; ``field`` turns it on): measured shorter on the doorway and
the bundled Corridor, but on both mazes the robot stalled or wandered with it
(docs/online.md, "Measured", eighth and tenth sessions).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from stairkit.planner.kernels.distance_field import (
    BLOCK_SIDE,
    coarse_blocks,
    disc_offsets,
    footable_kernel,
    hop_offsets,
)
from stairkit.planner.kernels.guide import FieldGuide, field_guide
from stairkit.planner.kernels.guide_field import body_top, goal_blocks, guide_bfs

__all__ = ["cost_to_go_field", "field_levels", "field_map", "planner_field", "steps_to_go"]

_HEIGHT_TOL = 1e-6  # R2's tolerance on float32 map heights [m]


def cost_to_go_field(heights: np.ndarray, origin: tuple[float, float], res: float,
                     half_width: float, tolerance: float, step: float, up: float,
                     down: float, z_b: float, r_b: float, goal_center: tuple[float, float],
                     goal_radius: float) -> FieldGuide:
    """The guide field of a partial map, unknown cells free (module docstring).

    Args:
        heights: Snapshot (ny, nx) [m] (NaN unknown, -inf hole).
        origin: Grid corner (x0, y0) [m].
        res: Cell side [m].
        half_width: Half width of the enlarged footprint [m].
        tolerance: R1's on-line height tolerance z-bar [m].
        step: Longest planar step of the catalogue s_max [m].
        up: Largest rise between consecutive footsteps, dz_plus [m].
        down: Largest descent, dz_minus [m].
        z_b: Height of the body cylinder's base above the stance [m].
        r_b: Radius of the body cylinder [m].
        goal_center: Goal disc centre (x, y) [m].
        goal_radius: Goal disc radius [m].

    Returns:
        The field as a :class:`~stairkit.planner.kernels.guide.FieldGuide` (its ``hops``:
        (bny, bnx) lower bounds on the steps left, -1 where the goal is not reached).
    """
    heights = np.ascontiguousarray(heights, dtype=np.float32)
    k = max(int(round(BLOCK_SIDE / res)), 1)
    side = k * res
    footable = footable_kernel(heights, disc_offsets(res, half_width), 2.0 * float(tolerance))
    walk, zmin, zmax = coarse_blocks(heights, footable, k)
    ny, nx = heights.shape
    bny, bnx = walk.shape
    pad = np.zeros((bny * k, bnx * k), dtype=bool)
    pad[:ny, :nx] = np.isnan(heights)
    unknown = pad.reshape(bny, k, bnx, k).any(axis=(1, 3))
    walk = walk | unknown
    zmin = np.where(unknown, -np.inf, zmin)
    zmax = np.where(unknown, np.inf, zmax)
    free = np.where(np.isnan(heights), -np.inf, heights)
    top = body_top(free, res, max(r_b - side / math.sqrt(2.0) - res, 0.0))
    seeds = goal_blocks(walk.shape, origin, side, goal_center, goal_radius)
    hops = guide_bfs(walk, zmin, zmax, seeds, hop_offsets(side, step), float(up) + _HEIGHT_TOL,
                     float(down) + _HEIGHT_TOL, top, k, float(z_b))
    return field_guide(hops, origin, side)


def field_map(heights: np.ndarray, faces: np.ndarray | None,
              blocked: np.ndarray | None) -> np.ndarray:
    """The map the field reads: unknown cells with a face at its bound, blocked ones +inf.

    Args:
        heights: (ny, nx) snapshot [m] (NaN unknown).
        faces: (ny, nx) face bounds [m] (NaN: none), or None.
        blocked: (ny, nx) bool, cells that count as obstacles when unknown, or None.

    Returns:
        (ny, nx) float32 copy (known cells unchanged).
    """
    out = np.array(heights, dtype=np.float32)
    unknown = np.isnan(out)
    if faces is not None:
        faces = np.asarray(faces, dtype=np.float32)
        seen = unknown & np.isfinite(faces)
        out[seen] = faces[seen]
    if blocked is not None:
        out[unknown & np.asarray(blocked, dtype=bool)] = np.inf
    return out


def planner_field(problem: Any, tolerance: float, heights: np.ndarray,
                  faces: np.ndarray | None = None,
                  blocked: np.ndarray | None = None) -> FieldGuide:
    """:func:`cost_to_go_field` of a :class:`~stairkit.planner.problem.PlanningProblem`.

    Args:
        problem: The on-line planner's problem (its grid, search numbers and goal).
        tolerance: R1's on-line height tolerance z-bar [m].
        heights: The snapshot as the footstep rule reads it (NaN unknown) [m].
        faces: Face bounds of the snapshot [m] (NaN: none); unknown cells with one count
            at it (:func:`field_map`).
        blocked: Unknown cells that count as obstacles (the hidden ones).
    """
    params, search = problem.params, problem.search
    heights = field_map(heights, faces, blocked)
    return cost_to_go_field(heights, tuple(problem.origin), float(problem.resolution),
                            float(search.half_width), tolerance, float(params.longest_step),
                            float(params.dz_plus), float(params.dz_minus), float(search.z_b),
                            float(search.r_b), tuple(problem.goal_center),
                            float(problem.goal_radius))


def field_levels(field: FieldGuide, xy: np.ndarray) -> np.ndarray:
    """(m,) level of the block holding each point ``xy`` (m, 2) [m]; -1 outside or unreached."""
    bny, bnx = field.hops.shape
    ix = np.floor((xy[:, 0] - field.x0) / field.side).astype(np.int64)
    iy = np.floor((xy[:, 1] - field.y0) / field.side).astype(np.int64)
    inside = (ix >= 0) & (iy >= 0) & (ix < bnx) & (iy < bny)
    out = np.full(len(xy), -1, dtype=np.int64)
    out[inside] = field.hops[iy[inside], ix[inside]]
    return out


def steps_to_go(field: FieldGuide | None, xy: np.ndarray, straight: np.ndarray) -> np.ndarray:
    """g(v) / w_steps of each support (x, y) (m, 2) [m]: the field's level (module docstring).

    Args:
        field: The cost-to-go field (None: the straight line alone).
        xy: (m, 2) support footsteps [m].
        straight: (m,) straight-line steps to the goal disc (distance / s_max).
    """
    if field is None or field.hops.size == 0:
        return straight
    levels = field_levels(field, xy).astype(np.float64)
    worst = float(field.hops.max()) + 1.0 if field.hops.size else 0.0
    return np.where(levels >= 0, levels, worst + straight)

