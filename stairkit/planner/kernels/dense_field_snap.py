"""The snapped-plan field: a lower bound on the steps of every plan, not only the lattice's.

The dense lattice's footsteps lie on a 2 cm / 0.1 rad grid, so its fewest steps bound
only plans on that grid; RRT*'s plans, whose footsteps lie anywhere, are shorter on some
hard worlds (docs/results.md, planner19: snapping them to the grid breaks R2 on 5-12
steps per plan, R1 on 0-7). This field is a relaxation proven for **continuous** poses.
Snap every footstep of a plan after the root, p, to its nearest lattice pose P (position
error at most q/2 per axis, yaw error at most ``yaw_error``, q/2 ... the yaw quantum's
half for any plan). Then, for every plan ``stairkit check`` accepts:

1. **R2** between two snapped footsteps holds with the rectangle widened by
   ``sqrt(2) q + reach * yaw_error`` on every side (the two position errors differ by at
   most q per axis; turning the displacement, at most R2's reach long, by the support's
   yaw error moves it by at most reach times that error) and the turn bounds by twice
   ``yaw_error``; the map heights at the points' cells lie within R1's tolerance of the
   footsteps' heights (below), so the rise bounds keep one tolerance more.
2. **R1** of p implies that the cells a sole shrunk by ``q / sqrt(2) + yaw_error *
   hypot(half_length, half_width)`` centred exactly on P at P's yaw overlaps are level
   within twice R1's tolerance (that shrunk sole lies inside p's sole, whose cells R1
   holds within the tolerance of p's height); the shrunk sole still covers the four
   cells around P, so the height of the cell holding P is within the tolerance of p's.
3. The **body rule** of the point field holds unchanged: its squares of one grid step
   centred on the points hold every pose that snaps to them.
4. The **goal**: P lies within the checker's goal radius plus ``q / sqrt(2)``.

So the snapped plan is a path of this field's graph (the same breadth-first search,
:func:`~stairkit.planner.kernels.dense_field.dense_bfs`, on the lattice's points) and the
field bounds the steps left from P; the root (exact) reaches its first snapped footstep
within R2 widened by ``q / sqrt(2)`` and ``yaw_error`` (:func:`snap_root_bound`). The
swing is left out. The bound is weaker than the point field's
(:mod:`~stairkit.planner.kernels.dense_field_points`, which is exact for lattice poses)
by the slack: it is what "no plan has fewer steps" can be said with.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from stairkit.planner.kernels.dense_field import DenseField, body_rule, dense_bfs
from stairkit.planner.kernels.dense_field_edges import EPS, grid_yaws, turn_sources
from stairkit.planner.kernels.dense_field_points import (
    first_step_hops,
    point_footing,
    point_grid,
    point_table,
)
from stairkit.planner.kernels.requirements import BOUND_TOL, HEIGHT_TOL

__all__ = ["SnapSlack", "snap_slack", "widened_r2", "build_snap_field", "snap_root_bound"]


class SnapSlack(NamedTuple):
    """How far snapping a plan to the lattice can move each rule (module docstring).

    Attributes:
        position: R2's rectangle widened on every side, between snapped footsteps [m].
        turn: R2's turn bounds widened, between snapped footsteps [rad].
        sole: The sole shrunk on every side [m].
        goal: The goal radius widened [m].
        first_position: R2's rectangle widened for the root's first step [m].
        first_turn: R2's turn bounds widened for the root's first step [rad].
    """

    position: float
    turn: float
    sole: float
    goal: float
    first_position: float
    first_turn: float


def snap_slack(q: float, yaw_error: float, r2: np.ndarray,
               half_footprint: tuple[float, float]) -> SnapSlack:
    """The slack of snapping to a grid of ``q`` [m] with yaws off by ``yaw_error`` [rad].

    Args:
        q: The lattice's position quantum [m].
        yaw_error: Largest yaw error of a snapped footstep (half the yaw quantum for any
            plan) [rad].
        r2: R2 bounds (dx-, dx+, dy-, dy+, dz-, dz+, dtheta-, dtheta+, ell) [m, rad].
        half_footprint: Half length and half width of the enlarged sole [m].
    """
    reach = math.hypot(max(float(r2[0]), float(r2[1])) + BOUND_TOL,
                       float(r2[8]) + float(r2[3]) + BOUND_TOL)
    half = q / math.sqrt(2.0)
    return SnapSlack(position=math.sqrt(2.0) * q + reach * yaw_error, turn=2.0 * yaw_error,
                     sole=half + yaw_error * math.hypot(*half_footprint), goal=half,
                     first_position=half, first_turn=yaw_error)


def widened_r2(r2: np.ndarray, position: float, turn: float, rise: float) -> np.ndarray:
    """R2's bounds widened by ``position`` [m] (dx, dy), ``turn`` [rad] and ``rise`` [m] (dz)."""
    out = np.asarray(r2, dtype=np.float64).copy()
    out[[0, 1, 2, 3]] += position
    out[[4, 5]] += rise
    out[[6, 7]] += turn
    return out


def build_snap_field(heights: np.ndarray, origin: tuple[float, float], res: float, q: float,
                     quantum: float, r2: np.ndarray, half_footprint: tuple[float, float],
                     goal_center: tuple[float, float], goal_radius: float,
                     yaw_error: float, body: tuple[float, float] | None = None
                     ) -> DenseField | None:
    """The snapped-plan field of a map (module docstring), or None off the cell corners.

    Args:
        heights: Elevation map (ny, nx) [m].
        origin: Map corner (x0, y0) [m].
        res: Cell side [m].
        q: The lattice's position quantum [m].
        quantum: Its yaw quantum [rad].
        r2: R2 bounds (dx-, dx+, dy-, dy+, dz-, dz+, dtheta-, dtheta+, ell) [m, rad].
        half_footprint: Half length and half width of the enlarged sole [m].
        goal_center: Goal disc centre [m].
        goal_radius: The checker's goal radius [m] (the world's, no margin).
        yaw_error: Largest yaw error of a snapped footstep [rad].
        body: (r_b, z_b) of the body cylinder [m]; None: no body rule.

    Returns:
        A :class:`~stairkit.planner.kernels.dense_field.DenseField` on the points, read
        at lattice poses only; None where the points are not the map's cell corners (the
        footing rule needs them) or the shrunk sole is empty.
    """
    slack = snap_slack(q, yaw_error, r2, half_footprint)
    hl, hw = half_footprint[0] - slack.sole, half_footprint[1] - slack.sole
    if hl <= 0.0 or hw <= 0.0:
        return None
    ny, nx = heights.shape
    px, py, cx, cy = point_grid(origin, res, heights.shape, q)
    points = grid_yaws(quantum)
    level = point_footing(heights, origin, res, q, points, (hl, hw), px, py)
    if level is None:
        return None
    inside = ((cy >= 0) & (cy < ny))[:, None] & ((cx >= 0) & (cx < nx))[None, :]
    z = heights[np.clip(cy, 0, ny - 1)[:, None], np.clip(cx, 0, nx - 1)[None, :]]
    here = inside & np.isfinite(z)
    walk = np.ascontiguousarray(level & here[None])
    zmin = np.where(here, z - HEIGHT_TOL, np.inf).astype(np.float64)
    zmax = np.where(here, z + HEIGHT_TOL, -np.inf).astype(np.float64)
    gx, gy = goal_center
    seeds = np.hypot(py[:, None] - gy, px[None, :] - gx) <= goal_radius + slack.goal + EPS
    wide = widened_r2(r2, slack.position, slack.turn, 0.0)
    rows, starts = point_table(points, wide, q)
    bx0, by0 = float(px[0]) - 0.5 * q, float(py[0]) - 0.5 * q
    mid_top, z_b = body_rule(heights, origin, res, (bx0, by0), q, zmin.shape, body)
    dist = dense_bfs(walk, zmin, zmax, seeds, turn_sources(points, wide), rows, starts,
                     float(r2[5]) + HEIGHT_TOL, float(r2[4]) + HEIGHT_TOL, mid_top, z_b)
    offset = int(round(-float(points[0]) / quantum))
    return DenseField(dist=dist, quantum=float(quantum), offset=offset, ox=bx0, oy=by0,
                      res=float(q), k=1, sx=0, sy=0)


def snap_root_bound(field: DenseField, r2: np.ndarray, heights: np.ndarray,
                    origin: tuple[float, float], res: float, q: float, yaw_error: float,
                    half_footprint: tuple[float, float], foot: int, sup: np.ndarray) -> int:
    """Steps at least of every plan from the root ``sup`` (support ``foot``); -1: none.

    One more than :func:`build_snap_field`'s least value over the lattice poses the
    root's first step can snap to (:func:`~stairkit.planner.kernels.dense_field_points.
    first_step_hops` with R2 widened by the first step's slack and the rise by R1's
    tolerance).
    """
    slack = snap_slack(q, yaw_error, r2, half_footprint)
    first = widened_r2(r2, slack.first_position, slack.first_turn, HEIGHT_TOL)
    return first_step_hops(field, first, heights, origin, res, q, foot, sup)
