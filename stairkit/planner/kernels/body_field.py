"""Body-aware relaxation: where a step's body cylinder cannot be clear, whatever the footsteps.

R3 (ii) (:func:`~stairkit.planner.kernels.requirements.body_clear`) asks, of a step from a
support footstep ``s`` to a new footstep ``t``, that every cell overlapping the disc of
radius ``r_b`` around the midpoint ``m = (s + t) / 2`` be lower than
``(z_s + z_t) / 2 + z_b``. The stance field (:mod:`~stairkit.planner.kernels.stance_field`)
joins block ``j`` (of ``s``) to block ``i`` (of ``t``); whatever the points of the two
blocks, ``m`` lies in the square ``Q_ij`` of one block side whose corner is the mean of the
two blocks' corners: on the grid of half blocks, at index ``i + j``.

:func:`midpoint_floor` gives, per such square, a height ``L(Q)`` below the highest cell the
body disc overlaps from *every* midpoint of ``Q``: the highest cell lying wholly inside the
disc of radius ``r_b - d_Q - d_c`` around the centre of the map cell that holds ``Q``'s
centre (``d_Q``, ``d_c``: half diagonals of ``Q`` and of a cell), which every such body disc
contains. Unknown (NaN) cells count as +inf, as in the body test; cells off the map count
as nothing. A step whose two blocks' highest footable heights ``zmax`` give
``L(Q_ij) >= (zmax_i + zmax_j) / 2 + z_b`` fails the body test from every pose of the two
blocks, so the stance field may drop the edge and stay a lower bound.

R3's body may be the disc stretched along the stance heading (``body_ahead``,
``body_behind``: :mod:`~stairkit.planner.kernels.body_volume`). That volume holds the
disc, so a step whose disc is not clear has no clear volume either: every rule here (and
in the stance, dense, fine and guide fields that use it) tests the disc only and stays
sound, merely less tight.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage

__all__ = ["inner_offsets", "inner_max", "inner_max_reference", "midpoint_floor",
           "midpoint_floor_reference"]


def inner_offsets(res: float, radius: float) -> np.ndarray:
    """Cell offsets (di, dj) whose whole square lies within ``radius`` of the centre cell's centre.

    Args:
        res: Cell side [m].
        radius: Radius of the open disc [m].

    Returns:
        (n, 2) int64 offsets (rows, columns); empty when ``radius`` is below a half diagonal.
    """
    if radius <= 0.0:
        return np.zeros((0, 2), dtype=np.int64)
    n = int(math.ceil(radius / res)) + 1
    di, dj = np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1), indexing="ij")
    far = res * np.hypot(np.abs(di) + 0.5, np.abs(dj) + 0.5)
    keep = far < radius
    return np.stack([di[keep], dj[keep]], axis=1).astype(np.int64)


def inner_max(values: np.ndarray, res: float, radius: float) -> np.ndarray:
    """Per cell, the largest value over its :func:`inner_offsets` (off the grid: ignored).

    A sliding maximum along each row per interval width, then a maximum over the row
    offsets (the offsets are symmetric and an interval per row); -inf where none.
    """
    offsets = inner_offsets(res, radius)
    ny, nx = values.shape
    out = np.full((ny, nx), -np.inf)
    if offsets.shape[0] == 0:
        return out
    widths: dict[int, int] = {}
    for di, dj in offsets:
        widths[int(di)] = max(widths.get(int(di), 0), abs(int(dj)))
    n = max(abs(d) for d in widths)
    pad = np.full((ny + 2 * n, nx), -np.inf)
    rows: dict[int, np.ndarray] = {}
    for di, w in sorted(widths.items()):
        if w not in rows:
            rows[w] = ndimage.maximum_filter1d(values, size=2 * w + 1, axis=1,
                                               mode="constant", cval=-np.inf)
        pad[n:n + ny] = rows[w]
        np.maximum(out, pad[n + di:n + di + ny], out=out)
    return out


def inner_max_reference(values: np.ndarray, res: float, radius: float) -> np.ndarray:
    """Readable twin of :func:`inner_max` (a loop over cells and offsets)."""
    offsets = inner_offsets(res, radius)
    ny, nx = values.shape
    out = np.full((ny, nx), -np.inf)
    for iy in range(ny):
        for ix in range(nx):
            for di, dj in offsets:
                jy, jx = iy + int(di), ix + int(dj)
                if 0 <= jy < ny and 0 <= jx < nx:
                    out[iy, ix] = max(out[iy, ix], values[jy, jx])
    return out


def _square_cells(shape: tuple[int, int], map_shape: tuple[int, int], x0: float, y0: float,
                  side: float, origin: tuple[float, float], res: float
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Map cell (iy, ix) holding each half-block square's centre, and whether it is on the map."""
    qy, qx = np.meshgrid(np.arange(shape[0]), np.arange(shape[1]), indexing="ij")
    cx = x0 + 0.5 * side * qx + 0.5 * side
    cy = y0 + 0.5 * side * qy + 0.5 * side
    ix = np.floor((cx - origin[0]) / res).astype(np.int64)
    iy = np.floor((cy - origin[1]) / res).astype(np.int64)
    inside = (ix >= 0) & (iy >= 0) & (ix < map_shape[1]) & (iy < map_shape[0])
    return np.clip(iy, 0, map_shape[0] - 1), np.clip(ix, 0, map_shape[1] - 1), inside


def _radius(res: float, side: float, r_b: float) -> float:
    return r_b - side / math.sqrt(2.0) - res / math.sqrt(2.0)


def midpoint_floor(heights: np.ndarray, origin: tuple[float, float], res: float,
                   x0: float, y0: float, side: float, shape: tuple[int, int],
                   r_b: float) -> np.ndarray:
    """``L(Q)`` per half-block square (module docstring) [m].

    Args:
        heights: Elevation map (ny, nx) the body test reads [m] (NaN: unknown).
        origin: Map corner (x, y) [m].
        res: Cell side [m].
        x0: Corner x of the block grid [m].
        y0: Corner y [m].
        side: Block side [m].
        shape: (2 bny, 2 bnx): squares indexed by the sum of two blocks' indices.
        r_b: Radius of the body cylinder [m].

    Returns:
        (2 bny, 2 bnx) float64 heights; -inf where nothing is known.
    """
    high = np.where(np.isnan(heights), np.inf, np.asarray(heights, dtype=np.float64))
    top = inner_max(high, res, _radius(res, side, r_b))
    iy, ix, inside = _square_cells(shape, heights.shape, x0, y0, side, origin, res)
    return np.where(inside, top[iy, ix], -np.inf)


def midpoint_floor_reference(heights: np.ndarray, origin: tuple[float, float], res: float,
                             x0: float, y0: float, side: float, shape: tuple[int, int],
                             r_b: float) -> np.ndarray:
    """Readable twin of :func:`midpoint_floor` (per square, a scan of the map's cells)."""
    out = np.full(shape, -np.inf)
    radius = _radius(res, side, r_b)
    ny, nx = heights.shape
    for qy in range(shape[0]):
        for qx in range(shape[1]):
            cx = x0 + 0.5 * side * qx + 0.5 * side
            cy = y0 + 0.5 * side * qy + 0.5 * side
            ix, iy = math.floor((cx - origin[0]) / res), math.floor((cy - origin[1]) / res)
            if not (0 <= ix < nx and 0 <= iy < ny):
                continue
            px, py = origin[0] + (ix + 0.5) * res, origin[1] + (iy + 0.5) * res
            for jy in range(ny):
                for jx in range(nx):
                    far = math.hypot(abs(origin[0] + (jx + 0.5) * res - px) + 0.5 * res,
                                     abs(origin[1] + (jy + 0.5) * res - py) + 0.5 * res)
                    if far < radius:
                        h = heights[jy, jx]
                        out[qy, qx] = max(out[qy, qx], math.inf if math.isnan(h) else h)
    return out
