"""The dense lattice's poses, keys, successors and bound (the A*'s per-candidate pieces).

Split from :mod:`~stairkit.planner.offline.optimal_dense_kernel` (the loop), whose module
docstring describes the lattice: :func:`snap_pose` puts a footstep on the 2 cm / 0.1 rad
grid, :func:`dense_key` packs a stance's key (the swing as its grid offset, or a code
where the support is calm or the root's), :func:`dense_successor` is a step's landing (R1,
the footstep adjustment) and :func:`dense_bound` the heuristic.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from stairkit.planner.kernels.dense_field import DenseField, dense_field_hops
from stairkit.planner.kernels.dense_field_points import point_grid
from stairkit.planner.kernels.grid_cells import height_at_point, wrap_angle
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.requirements import apply_primitive
from stairkit.planner.offline.dense_steps import footstep_fits, place_footstep
from stairkit.planner.offline.optimal_checks import Shortcuts, is_calm
from stairkit.planner.offline.optimal_heuristic import Bounds, lower_bound
from stairkit.planner.offline.stance_arrays import StanceArrays
from stairkit.planner.problem import PlanningProblem

__all__ = ["POS_QUANTUM", "YAW_QUANTUM", "REJECT_R1", "snap_pose", "dense_key", "swing_code",
           "dense_successor", "state_key", "dense_bound", "PointBound", "NO_POINT_BOUND",
           "point_bound_table", "landing_table", "swing_odd", "grid_bound", "OFF_POINTS"]

#: Grid of the lattice's footsteps in x and y [m].
POS_QUANTUM = 0.02
#: ... and in yaw [rad].
YAW_QUANTUM = 0.1
#: :func:`dense_successor`'s code of an R1 rejection (R2, body, swing: -1, -2, -3).
REJECT_R1 = -4.0
_HALF = 1 << 17  # offset of the 18-bit grid coordinates
# swing codes: calm support (0), the grid offset (1 .. 2^16), the swing is the start's
# support, the root itself
_CALM, _ROOT, _ROOT_SELF = 0, (1 << 16) + 1, (1 << 16) + 2


@njit(cache=True)
def snap_pose(heights: np.ndarray, x0: float, y0: float, res: float, x: float, y: float,
              yaw: float) -> tuple[float, float, float, float]:
    """The grid pose nearest (x, y, yaw) and the map height at it: (x, y, z, yaw)."""
    sx = round(x / POS_QUANTUM) * POS_QUANTUM
    sy = round(y / POS_QUANTUM) * POS_QUANTUM
    sa = round(wrap_angle(yaw) / YAW_QUANTUM) * YAW_QUANTUM
    return sx, sy, height_at_point(heights, x0, y0, res, sx, sy), sa


@njit(cache=True)
def dense_key(sup_x: float, sup_y: float, sup_yaw: float, foot: int | np.int64, swg: np.ndarray,
              swing_code: int) -> np.int64:
    """Packed key of a stance: 18 bits each of grid x and y, 7 of yaw, the foot, 17 of swing.

    Args:
        sup_x: Support x on the grid [m].
        sup_y: Support y [m].
        sup_yaw: Support yaw [rad].
        foot: Support foot (0 left, 1 right).
        swg: The swing footstep (x, y, z, yaw).
        swing_code: -1: the swing's grid offset; else that code (calm, root).
    """
    qx = np.int64(round(sup_x / POS_QUANTUM)) + _HALF
    qy = np.int64(round(sup_y / POS_QUANTUM)) + _HALF
    qa = np.int64(round(wrap_angle(sup_yaw) / YAW_QUANTUM)) + 64
    code = np.int64(swing_code)
    if swing_code < 0:
        di = np.int64(round((swg[0] - sup_x) / POS_QUANTUM)) + 32
        dj = np.int64(round((swg[1] - sup_y) / POS_QUANTUM)) + 32
        da = np.int64(round(wrap_angle(swg[3] - sup_yaw) / YAW_QUANTUM)) + 8
        code = (((di << 6) | dj) << 4 | da) + 1
    return ((((qx << 18) | qy) << 7 | qa) << 1 | np.int64(foot)) << 17 | code


@njit(cache=True)
def swing_code(cuts: Shortcuts, terrain: Terrain, x: float, y: float, root: bool) -> int:
    """The swing code of a stance of support (x, y) whose swing is its parent's support."""
    if is_calm(cuts, terrain, x, y):
        return _CALM
    return _ROOT if root else -1


@njit(cache=True)
def dense_successor(terrain: Terrain, params: SearchParams, sv: np.ndarray, foot: int,
                    prim: np.ndarray) -> tuple[bool, bool, float, float, float, float]:
    """The support footstep a dense step places from support ``sv`` (R1 only).

    Returns:
        (ok, raw, x, y, z, yaw): ok False when R1 fails on the snapped landing and on its
        snapped adjustment; raw True when the snapped landing itself holds (no adjustment).
    """
    heights, x0, y0, res = terrain.heights, terrain.x0, terrain.y0, terrain.res
    ax, ay, _, ayaw = apply_primitive(heights, x0, y0, res, sv[0], sv[1], sv[3], prim[0],
                                      prim[1], prim[2])
    cx, cy, cz, cyaw = snap_pose(heights, x0, y0, res, ax, ay, ayaw)
    if math.isfinite(cz) and footstep_fits(terrain, params, cx, cy, cz, cyaw):
        return True, True, cx, cy, cz, cyaw
    if params.adjust.shape[0] == 0 or not math.isfinite(cz):
        return False, False, cx, cy, cz, cyaw
    ok, bx, by, _, byaw = place_footstep(terrain, params, sv, foot, cx, cy, cz, cyaw)
    if not ok:
        return False, False, cx, cy, cz, cyaw
    cx, cy, cz, cyaw = snap_pose(heights, x0, y0, res, bx, by, byaw)
    ok = math.isfinite(cz) and footstep_fits(terrain, params, cx, cy, cz, cyaw)
    return ok, False, cx, cy, cz, cyaw


@njit(cache=True)
def state_key(arr: StanceArrays, cuts: Shortcuts, terrain: Terrain, v: int) -> np.int64:
    """The key state ``v`` was stored under."""
    sv = arr.sup[v]
    p = arr.parent[v]
    if p < 0:
        return dense_key(sv[0], sv[1], sv[3], np.int64(arr.foot[v]), arr.start_swing,
                         _ROOT_SELF)
    return dense_key(sv[0], sv[1], sv[3], np.int64(arr.foot[v]), arr.sup[p],
                     swing_code(cuts, terrain, sv[0], sv[1], p == 0))


@njit(cache=True)
def dense_bound(bounds: Bounds, dense: DenseField, x: float, y: float, yaw: float, foot: int,
                sv: np.ndarray) -> int:
    """Steps left from the stance (support (x, y, yaw) of ``foot``, swing ``sv``); -1: none.

    The larger of the distance field's :func:`~stairkit.planner.offline.optimal_heuristic.
    lower_bound` and the dense stance field's
    :func:`~stairkit.planner.kernels.dense_field.dense_field_hops`.
    """
    h = lower_bound(bounds, x, y, yaw, foot, sv[0], sv[1], sv[3], True)
    if h < 0:
        return -1
    d = dense_field_hops(dense, x, y, yaw, foot)
    if d < 0:
        return -1
    return max(h, d)


class PointBound(NamedTuple):
    """:func:`dense_bound` on the lattice's points by integer indices (planner20).

    On the dense stance field's points (:mod:`~stairkit.planner.kernels.dense_field_points`),
    where the lattice's heuristic reads only the distance field's ``hops`` and ``hops2``
    (its stance, fine and double-step terms neutral): the block value of each at each
    point, and for the grid steps (:func:`~stairkit.planner.offline.dense_steps.
    grid_steps`) each step's landing as integer grid offsets, so the bound of a step from a
    lattice support is three array reads (:func:`grid_bound`), not the block lookups and
    the trigonometry of :func:`dense_bound` after ``apply_primitive`` and :func:`snap_pose`
    (about 0.4-2.5 us a step, most of the dense A*'s time with about 1 000 steps a support).

    Attributes:
        hops: (bny, bnx) int32 ``hops`` of the block holding each point (the dense field's
            ``dist[f, a]`` grid).
        hops2: (bny, bnx) int32 ``hops2`` there.
        i0: Grid index (``round(y / q)``) of the points' first row.
        j0: Grid index of their first column.
        land_right: (m, 3) int32 per step row of the right support's grid steps: the
            landing's grid x and y offsets from the support and its grid yaw index
            (``round(yaw / YAW_QUANTUM)``), as ``apply_primitive`` then :func:`snap_pose`
            give them from a support of the row's yaw point (:func:`landing_table`).
        land_left: The same for the left support's steps.
    """

    hops: np.ndarray
    hops2: np.ndarray
    i0: int
    j0: int
    land_right: np.ndarray
    land_left: np.ndarray


#: No table: :func:`grid_bound` always answers :data:`OFF_POINTS`.
NO_POINT_BOUND = PointBound(hops=np.zeros((0, 0), np.int32), hops2=np.zeros((0, 0), np.int32),
                            i0=0, j0=0, land_right=np.zeros((0, 3), np.int32),
                            land_left=np.zeros((0, 3), np.int32))
#: :func:`grid_bound`'s answer where it does not apply (use :func:`dense_bound`).
OFF_POINTS = -2


@njit(cache=True)
def landing_table(terrain: Terrain, prims: np.ndarray, starts: np.ndarray) -> np.ndarray:
    """The grid landing of every grid step row (:class:`PointBound`'s ``land_right``).

    Row k of yaw point a (``starts[a] <= k < starts[a + 1]``; the root's last rows are left
    0): ``apply_primitive`` from the support (0, 0) of yaw ``(a - offset) * YAW_QUANTUM``,
    then :func:`snap_pose`, as grid indices. A grid step's landing lies on the lattice
    (an integer offset, :func:`~stairkit.planner.offline.dense_steps.grid_steps`), so the
    offsets are those from any lattice support of that yaw point.
    """
    out = np.zeros((prims.shape[0], 3), dtype=np.int32)
    off = (starts.shape[0] - 2) // 2
    for a in range(starts.shape[0] - 2):
        yaw = float(a - off) * YAW_QUANTUM
        for k in range(starts[a], starts[a + 1]):
            ax, ay, _, ayaw = apply_primitive(terrain.heights, terrain.x0, terrain.y0,
                                              terrain.res, 0.0, 0.0, yaw, prims[k, 0],
                                              prims[k, 1], prims[k, 2])
            out[k, 0] = round(ax / POS_QUANTUM)
            out[k, 1] = round(ay / POS_QUANTUM)
            out[k, 2] = round(wrap_angle(ayaw) / YAW_QUANTUM)
    return out


def point_bound_table(bounds: Bounds, problem: PlanningProblem, terrain: Terrain,
                      steps: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]
                      ) -> PointBound:
    """:class:`PointBound` of ``bounds`` at the lattice points of a problem's map.

    The points are the dense stance field's (:func:`~stairkit.planner.kernels.
    dense_field_points.point_grid`); the block of a point is the compiled lookup's
    (``floor((x - x0) / side)``, clamped to the grid), on the same float64 values, so each
    entry is the value that lookup reads. ``steps``: (prim_right, starts_right, prim_left,
    starts_left) of the grid steps.
    """
    px, py, _, _ = point_grid(problem.origin, problem.resolution, problem.heights.shape,
                              POS_QUANTUM)
    bny, bnx = bounds.hops.shape
    ix = np.clip(np.floor((px - bounds.x0) / bounds.side).astype(np.int64), 0, bnx - 1)
    iy = np.clip(np.floor((py - bounds.y0) / bounds.side).astype(np.int64), 0, bny - 1)
    prim_right, starts_right, prim_left, starts_left = steps
    return PointBound(hops=np.ascontiguousarray(bounds.hops[iy[:, None], ix[None, :]],
                                                dtype=np.int32),
                      hops2=np.ascontiguousarray(bounds.hops2[iy[:, None], ix[None, :]],
                                                 dtype=np.int32),
                      i0=int(round(float(py[0]) / POS_QUANTUM)),
                      j0=int(round(float(px[0]) / POS_QUANTUM)),
                      land_right=landing_table(terrain, prim_right, starts_right),
                      land_left=landing_table(terrain, prim_left, starts_left))


@njit(cache=True, inline="always")
def swing_odd(bounds: Bounds, sv: np.ndarray) -> int:
    """The odd-count term of ``lower_bound``'s double steps with swing ``sv`` (-1: none)."""
    bny, bnx = bounds.hops2.shape
    bx = min(max(int(math.floor((sv[0] - bounds.x0) / bounds.side)), 0), bnx - 1)
    by = min(max(int(math.floor((sv[1] - bounds.y0) / bounds.side)), 0), bny - 1)
    b2 = int(bounds.hops2[by, bx])
    return max(2 * b2 - 1, 1) if b2 >= 0 else -1


@njit(cache=True, inline="always")
def grid_bound(table: PointBound, dense: DenseField, lx: int, ly: int, la: int, foot: int,
               odd: int) -> int:
    """:func:`dense_bound` at lattice pose (lx q, ly q, la YAW_QUANTUM) of ``foot``.

    ``odd``: :func:`swing_odd` of the stance's swing. Exact where ``bounds``' stance, fine
    and double-step terms are neutral (the dense lattice's, :func:`~stairkit.planner.
    offline.optimal_dense.dense_lattice`) and ``dense`` is the field on the points that
    ``table`` was built on: -1 off the points' grid (as the field's lookup),
    :data:`OFF_POINTS` for a yaw off the field's points.
    """
    a = la + dense.offset
    npts, bny, bnx = dense.dist.shape[1], dense.dist.shape[2], dense.dist.shape[3]
    if a < 0 or a >= npts:
        return OFF_POINTS
    cx = lx - table.j0
    cy = ly - table.i0
    if cx < 0 or cy < 0 or cx >= bnx or cy >= bny:
        return -1
    d = int(dense.dist[foot, a, cy, cx])
    h1 = int(table.hops[cy, cx])
    if d < 0 or h1 < 0:
        return -1
    a2 = int(table.hops2[cy, cx])
    h2 = 2 * a2 if a2 >= 0 else -1
    if odd >= 0 and (h2 < 0 or odd < h2):
        h2 = odd
    if h2 < 0:
        return -1
    return max(h1, h2, d)
