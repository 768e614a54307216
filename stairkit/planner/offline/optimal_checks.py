"""The optimal planner's step test: R1, R2, body volume and swing, most of them at a lookup.

Per map cell, precomputed once per problem (max / min over the cells within reach of the
cell, which over-cover the shapes they stand for, so each bound is safe):

* ``flat``: every cell a sole centred anywhere in the cell can overlap, at any yaw, has
  the cell's (finite) height: R1 holds without a scan;
* ``foot``: (per yaw bin) the necessary condition of
  :mod:`~stairkit.planner.kernels.yaw_footing`: where it fails, R1 fails;
* ``body_top``: at least the highest cell R3's body volume of a stance whose midpoint is
  in the cell can overlap (it lies within ``r_b + max(ahead, behind)`` of the midpoint:
  :func:`~stairkit.planner.kernels.body_volume.volume_radius`): below the volume's base,
  the body test passes without a scan;
* ``sweep_top``: at least the highest cell a sole centred within half a cell of the
  cell's centre can overlap: if it is at most the lower end of a swing all along the
  swing's segment, the swing is free at ``h_min`` (the shortcut of
  :func:`~stairkit.planner.kernels.swing.swing_min_apex`, on a capsule instead of a box);
* ``calm``: every cell within ``s_max`` plus a sole of the cell has the cell's height.
  From a support footstep there, every swing (its start and its end are support
  footsteps one step from it) is free at ``h_min``, whatever foot pose it starts from:
  the stances of that support differ only in the swing foot and have the same futures,
  so the search keys them as one (:data:`~stairkit.planner.offline.optimal_kernel.
  CALM_PRIM`).

Every undecided test runs the exact kernel, so :func:`step_check` returns what R1 and
:func:`~stairkit.planner.kernels.tree_edit.step_apex` return, in the same order of
requirements.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit
from scipy import ndimage

from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.requirements import body_clear, r1_footstep_ok, r2_stance_ok
from stairkit.planner.kernels.swing import swing_min_apex
from stairkit.planner.kernels.yaw_bins import bin_of

__all__ = ["Shortcuts", "build_shortcuts", "step_check", "REJECT_R1", "square_reach",
           "offsets_max", "reach_max", "is_calm"]

#: :func:`step_check`'s code of an R1 rejection (R2, body, swing: -1, -2, -3 as step_apex).
REJECT_R1 = -4.0


class Shortcuts(NamedTuple):
    """Per-cell bounds of one problem (module docstring); the yaw bins of ``foot``.

    Attributes:
        flat: (ny, nx) bool.
        foot: (nbins, ny, nx) bool.
        body_top: (ny, nx) float64 [m].
        sweep_top: (ny, nx) float64 [m].
        calm: (ny, nx) bool.
        points: Point yaws of the yaw bins of ``foot`` [rad].
    """

    flat: np.ndarray
    foot: np.ndarray
    body_top: np.ndarray
    sweep_top: np.ndarray
    calm: np.ndarray
    points: np.ndarray


def square_reach(res: float, radius: float) -> np.ndarray:
    """Cell offsets (di, dj) whose square lies within ``radius`` of the centre cell's centre."""
    n = int(math.ceil(radius / res)) + 1
    di, dj = np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1), indexing="ij")
    gap = res * np.hypot(np.maximum(np.abs(di) - 0.5, 0.0), np.maximum(np.abs(dj) - 0.5, 0.0))
    keep = gap < radius
    return np.stack([di[keep], dj[keep]], axis=1).astype(np.int64)


def reach_max(values: np.ndarray, res: float, radius: float, outside: float) -> np.ndarray:
    """Per cell, the largest value over the cells of :func:`square_reach` (``outside``: off grid).

    The reach is symmetric and a row interval per row offset: a sliding maximum along each
    row per interval width (:func:`scipy.ndimage.maximum_filter1d`), then a maximum over
    the row offsets. Same result as :func:`offsets_max`, its readable twin.
    """
    widths: dict[int, int] = {}
    for di, dj in square_reach(res, radius):
        widths[int(di)] = max(widths.get(int(di), 0), abs(int(dj)))
    ny, nx = values.shape
    n = max(abs(d) for d in widths)
    pad = np.full((ny + 2 * n, nx), outside, dtype=np.float64)
    out = np.full((ny, nx), -np.inf)
    rows: dict[int, np.ndarray] = {}
    for di, w in sorted(widths.items()):
        if w not in rows:
            rows[w] = ndimage.maximum_filter1d(values, size=2 * w + 1, axis=1, mode="constant",
                                               cval=outside)
        pad[n:n + ny] = rows[w]
        np.maximum(out, pad[n + di:n + di + ny], out=out)
    return out


@njit(cache=True)
def offsets_max(values: np.ndarray, offsets: np.ndarray, outside: float) -> np.ndarray:
    """Per cell, the largest value over the cells at ``offsets`` (``outside`` off the grid)."""
    ny, nx = values.shape
    out = np.empty((ny, nx))
    for iy in range(ny):
        for ix in range(nx):
            best = -np.inf
            for r in range(offsets.shape[0]):
                jy = iy + offsets[r, 0]
                jx = ix + offsets[r, 1]
                v = values[jy, jx] if 0 <= jy < ny and 0 <= jx < nx else outside
                if v > best:
                    best = v
            out[iy, ix] = best
    return out


def build_shortcuts(heights: np.ndarray, res: float, half_length: float, half_width: float,
                    body_radius: float, step: float, foot: np.ndarray, points: np.ndarray
                    ) -> Shortcuts:
    """The bounds of a map (module docstring).

    A shape centred anywhere in a cell lies within its radius plus ``res / sqrt(2)`` of the
    cell's centre: the cells whose squares lie that close (:func:`square_reach`) hold every
    cell it overlaps (maxima by :func:`reach_max`).

    Args:
        heights: Elevation map (ny, nx) [m] (-inf hole, NaN unknown).
        res: Cell side [m].
        half_length: Half length of the enlarged footprint [m].
        half_width: Half width of the enlarged footprint [m].
        body_radius: Radius of a disc around the stance midpoint that holds R3's body
            volume, ``volume_radius(r_b, ahead, behind)`` [m].
        step: Longest planar step of the catalogue, s_max [m].
        foot: (nbins, ny, nx) bool cells of :func:`~stairkit.planner.kernels.yaw_footing.
            yaw_footable`.
        points: The point yaws of its bins [rad].
    """
    h = np.ascontiguousarray(heights, dtype=np.float64)
    high = np.where(np.isnan(h), np.inf, h)  # unknown cells block, holes do not
    low = np.where(np.isnan(h), -np.inf, h)
    diag = math.hypot(half_length, half_width)  # the sole within its circumscribed disc
    corner = res / math.sqrt(2.0)
    sole = diag + corner
    lo = -reach_max(-low, res, sole, np.inf)  # off the grid: a hole (R1 fails)
    hi = reach_max(high, res, sole, -np.inf)
    flat = np.isfinite(h) & (lo == h) & (hi == h)
    body_top = reach_max(high, res, body_radius + corner, -np.inf)
    # soles centred within half a cell of a sample point in the cell
    sweep_top = reach_max(high, res, diag + 0.5 * res + corner, -np.inf)
    near = step + diag + corner
    calm = (np.isfinite(h) & (-reach_max(-low, res, near, np.inf) == h)
            & (reach_max(high, res, near, -np.inf) == h))
    return Shortcuts(flat=flat, foot=foot, body_top=body_top, sweep_top=sweep_top, calm=calm,
                     points=points)


@njit(cache=True)
def _cell_value(grid: np.ndarray, x0: float, y0: float, res: float, x: float, y: float,
                default: float) -> float:
    ix = int(math.floor((x - x0) / res))
    iy = int(math.floor((y - y0) / res))
    if ix < 0 or iy < 0 or iy >= grid.shape[0] or ix >= grid.shape[1]:
        return default
    return grid[iy, ix]


@njit(cache=True)
def is_calm(cuts: Shortcuts, terrain: Terrain, x: float, y: float) -> bool:
    """Is a support footstep at (x, y) [m] in a ``calm`` cell (module docstring)?"""
    ix = int(math.floor((x - terrain.x0) / terrain.res))
    iy = int(math.floor((y - terrain.y0) / terrain.res))
    if ix < 0 or iy < 0 or iy >= cuts.calm.shape[0] or ix >= cuts.calm.shape[1]:
        return False
    return bool(cuts.calm[iy, ix])


@njit(cache=True)
def _r1(cuts: Shortcuts, terrain: Terrain, params: SearchParams, x: float, y: float,
        z: float, yaw: float) -> bool:
    ix = int(math.floor((x - terrain.x0) / terrain.res))
    iy = int(math.floor((y - terrain.y0) / terrain.res))
    if ix < 0 or iy < 0 or iy >= cuts.flat.shape[0] or ix >= cuts.flat.shape[1]:
        return False
    if not cuts.foot[bin_of(cuts.points, yaw), iy, ix]:
        return False
    if cuts.flat[iy, ix]:
        return True
    return r1_footstep_ok(terrain.heights, terrain.x0, terrain.y0, terrain.res, x, y, z, yaw,
                          params.half_length, params.half_width)


@njit(cache=True)
def _swing_free_low(cuts: Shortcuts, terrain: Terrain, ax: float, ay: float, az: float,
                    bx: float, by: float, bz: float) -> bool:
    """Every cell a sole on segment ab can overlap is at most min(az, bz) (sweep_top)."""
    res = terrain.res
    n = int(math.ceil(math.hypot(bx - ax, by - ay) / res)) + 1
    low = min(az, bz)
    for i in range(n + 1):
        t = i / n
        top = _cell_value(cuts.sweep_top, terrain.x0, terrain.y0, res, ax + (bx - ax) * t,
                          ay + (by - ay) * t, np.inf)
        if top > low:
            return False
    return True


@njit(cache=True)
def step_check(cuts: Shortcuts, terrain: Terrain, params: SearchParams, swg: np.ndarray,
               sup: np.ndarray, support_foot: int, x: float, y: float, z: float,
               yaw: float) -> float:
    """R1 of footstep (x, y, z, yaw), then R2, body and swing of the step to it from (swg, sup).

    Returns:
        The swing apex h >= 0 [m], or :data:`REJECT_R1`, -1 (R2), -2 (body), -3 (swing).
    """
    if not _r1(cuts, terrain, params, x, y, z, yaw):
        return REJECT_R1
    if not r2_stance_ok(support_foot, sup[0], sup[1], sup[2], sup[3], x, y, z, yaw,
                        params.r2):
        return -1.0
    mx, my = 0.5 * (sup[0] + x), 0.5 * (sup[1] + y)
    base = 0.5 * (sup[2] + z) + params.z_b
    strict = terrain.strict
    if not _cell_value(cuts.body_top, terrain.x0, terrain.y0, terrain.res, mx, my,
                       np.inf) < base:
        if not body_clear(strict, terrain.x0, terrain.y0, terrain.res, sup[0], sup[1], sup[2],
                          sup[3], x, y, z, yaw, params.z_b, params.r_b, params.body_ahead,
                          params.body_behind):
            return -2.0
    # the step's swing is from the swing footstep swg to the new footstep
    if _swing_free_low(cuts, terrain, swg[0], swg[1], swg[2], x, y, z):
        return params.h_min
    h = swing_min_apex(strict, terrain.x0, terrain.y0, terrain.res, swg[0], swg[1], swg[2],
                       swg[3], x, y, z, yaw, params.half_length, params.half_width,
                       params.h_min, params.h_max, params.dh, params.swing_samples)
    return h if h >= 0.0 else -3.0
