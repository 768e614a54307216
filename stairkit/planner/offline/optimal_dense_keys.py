"""The dense lattice's poses, keys, successors and bound (the A*'s per-candidate pieces).

Split from :mod:`~stairkit.planner.offline.optimal_dense_kernel` (the loop), whose module
docstring describes the lattice: :func:`snap_pose` puts a footstep on the 2 cm / 0.1 rad
grid, :func:`dense_key` packs a stance's key (the swing as its grid offset, or a code
where the support is calm or the root's), :func:`dense_successor` is a step's landing (R1,
the footstep adjustment) and :func:`dense_bound` the heuristic.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from stairkit.planner.kernels.dense_field import DenseField, dense_field_hops
from stairkit.planner.kernels.grid_cells import height_at_point, wrap_angle
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.requirements import apply_primitive
from stairkit.planner.offline.dense_steps import footstep_fits, place_footstep
from stairkit.planner.offline.optimal_checks import Shortcuts, is_calm
from stairkit.planner.offline.optimal_heuristic import Bounds, lower_bound
from stairkit.planner.offline.stance_arrays import StanceArrays

__all__ = ["POS_QUANTUM", "YAW_QUANTUM", "REJECT_R1", "snap_pose", "dense_key", "swing_code",
           "dense_successor", "state_key", "dense_bound"]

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
