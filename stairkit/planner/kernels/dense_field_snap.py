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

from stairkit.planner.kernels.dense_field import DenseField
from stairkit.planner.kernels.dense_field_edges import EPS, grid_yaws, step_rectangle
from stairkit.planner.kernels.dense_field_points import point_footing, point_grid, search_points
from stairkit.planner.kernels.requirements import BOUND_TOL, HEIGHT_TOL, LEFT

__all__ = ["SnapSlack", "snap_slack", "widened_r2", "build_snap_field", "first_step_hops",
           "snap_root_bound"]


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
    wide = widened_r2(r2, slack.position, slack.turn, 0.0)  # rises unchanged: dz as R2's
    return search_points(walk, zmin, zmax, heights, origin, res, q, quantum, points, (px, py),
                         wide, goal_center, goal_radius + slack.goal, body)


def snap_root_bound(field: DenseField, r2: np.ndarray, heights: np.ndarray,
                    origin: tuple[float, float], res: float, q: float, yaw_error: float,
                    half_footprint: tuple[float, float], foot: int, sup: np.ndarray) -> int:
    """Steps at least of every plan from the root ``sup`` (support ``foot``); -1: none.

    One more than :func:`build_snap_field`'s least value over the lattice poses the
    root's first step can snap to (:func:`first_step_hops` with R2 widened by the first
    step's slack and the rise by R1's tolerance).
    """
    slack = snap_slack(q, yaw_error, r2, half_footprint)
    first = widened_r2(r2, slack.first_position, slack.first_turn, HEIGHT_TOL)
    return first_step_hops(field, first, heights, origin, res, q, foot, sup)


def first_step_hops(field: DenseField, r2: np.ndarray, heights: np.ndarray,
                    origin: tuple[float, float], res: float, q: float, foot: int,
                    sup: np.ndarray) -> int:
    """Steps at least from a support footstep off the points (the root), by its first step.

    A plan's first step from ``sup`` (support ``foot``) lands on a lattice pose (x, y, yaw)
    passing R2 after ``sup`` (planar offset in R2's rectangle in the support's frame, the
    turn in R2's yaw bounds, the map heights' rise or fall within R2's: each with R2's
    tolerance and :data:`~stairkit.planner.kernels.dense_field_edges.EPS`): the bound is one
    more than the field's least value over those poses; -1 when none can reach the goal
    (a proof). The swing, R1 and the body are left out (only more poses count). Numpy only.

    Args:
        field: :func:`build_point_field` of the map.
        r2: R2 bounds (dx-, dx+, dy-, dy+, dz-, dz+, dtheta-, dtheta+, ell) [m, rad].
        heights: Elevation map (ny, nx) [m].
        origin: Map corner (x0, y0) [m].
        res: Cell side [m].
        q: The lattice's position quantum [m].
        foot: The support's foot (0 left, 1 right).
        sup: The support footstep (x, y, z, yaw) [m, rad].
    """
    xlo, xhi, ylo, yhi = step_rectangle(r2, foot)
    reach = max(abs(xlo), abs(xhi)) + max(abs(ylo), abs(yhi))
    n = int(math.ceil(reach / q)) + 2
    jx = np.arange(round(float(sup[0]) / q) - n, round(float(sup[0]) / q) + n + 1)
    iy = np.arange(round(float(sup[1]) / q) - n, round(float(sup[1]) / q) + n + 1)
    px = jx.astype(np.float64) * q
    py = iy.astype(np.float64) * q
    c, s = math.cos(float(sup[3])), math.sin(float(sup[3]))
    ex, ey = px[None, :] - float(sup[0]), py[:, None] - float(sup[1])
    lx = c * ex + s * ey
    ly = -s * ex + c * ey
    near = (lx >= xlo - EPS) & (lx <= xhi + EPS) & (ly >= ylo - EPS) & (ly <= yhi + EPS)
    cx = np.floor((px - origin[0]) / res).astype(np.int64)
    cy = np.floor((py - origin[1]) / res).astype(np.int64)
    ny, nx = heights.shape
    on_map = ((cy >= 0) & (cy < ny))[:, None] & ((cx >= 0) & (cx < nx))[None, :]
    z = heights[np.clip(cy, 0, ny - 1)[:, None], np.clip(cx, 0, nx - 1)[None, :]]
    with np.errstate(invalid="ignore"):
        dz = z - float(sup[2])
        near &= on_map & (dz >= -float(r2[4]) - HEIGHT_TOL) & (dz <= float(r2[5]) + HEIGHT_TOL)
    bx = np.floor((px - field.ox) / field.res).astype(np.int64)
    by = np.floor((py - field.oy) / field.res).astype(np.int64)
    npts, bny, bnx = field.dist.shape[1:]
    near &= ((by >= 0) & (by < bny))[:, None] & ((bx >= 0) & (bx < bnx))[None, :]
    rows, cols = np.nonzero(near)
    if rows.size == 0:
        return -1
    mirror = -1.0 if foot == LEFT else 1.0
    least = -1
    for b in range(npts):
        yaw = (b - field.offset) * field.quantum
        turn = mirror * ((yaw - float(sup[3]) + math.pi) % (2.0 * math.pi) - math.pi)
        if not -float(r2[6]) - BOUND_TOL - EPS <= turn <= float(r2[7]) + BOUND_TOL + EPS:
            continue
        d = field.dist[1 - foot, b, by[rows], bx[cols]]
        d = d[d >= 0]
        if d.size and (least < 0 or int(d.min()) < least):
            least = int(d.min())
    return -1 if least < 0 else least + 1
