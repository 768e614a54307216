"""Free space along camera rays: height ceilings of unseen cells, stale heights (§4.2).

A depth ray from the camera to its first hit crosses the columns of the cells below it in
free space: each such cell's ground lies *below* the ray there. :func:`carve_rays` marches
every ray (samples at most half a cell apart horizontally) up to a stop length short of
its hit (the caller keeps a noise margin) and

* lowers the cell's ceiling (an upper bound of its height, for cells not seen directly:
  the ground in the shadow behind a step down lies below the ray that grazed the edge);
* forgets a stored height the ray passed below by more than ``tolerance``: that surface
  is gone (an obstacle moved or was removed); the cell becomes unknown again.

:func:`carve_rays_reference` is the readable numpy twin.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["carve_rays", "carve_rays_reference"]


@njit(cache=True)
def carve_rays(ceiling: np.ndarray, heights: np.ndarray, x0: float, y0: float, res: float,
               origin: np.ndarray, ends: np.ndarray, lengths: np.ndarray,
               tolerance: float) -> int:
    """March each ray ``origin -> ends[i]`` for ``lengths[i]`` metres (in place).

    Args:
        ceiling: (ny, nx) float32 upper bounds of the heights [m] (``inf``: none).
        heights: (ny, nx) float32 map [m] (NaN unknown, -inf hole).
        x0: Grid corner x [m].
        y0: Grid corner y [m].
        res: Cell side [m].
        origin: (3,) camera position [m].
        ends: (N, 3) a point on each ray beyond the origin [m].
        lengths: (N,) distance along each ray to carve [m].
        tolerance: A stored height this far above the ray is forgotten [m].

    Returns:
        The number of stored heights forgotten.
    """
    ny, nx = heights.shape
    forgotten = 0
    for i in range(ends.shape[0]):
        dx = ends[i, 0] - origin[0]
        dy = ends[i, 1] - origin[1]
        dz = ends[i, 2] - origin[2]
        norm = math.sqrt(dx * dx + dy * dy + dz * dz)
        if norm <= 0.0 or lengths[i] <= 0.0:
            continue
        ux, uy, uz = dx / norm, dy / norm, dz / norm
        horizontal = math.sqrt(ux * ux + uy * uy)
        step = 0.5 * res / horizontal if horizontal > 1e-9 else lengths[i]
        k = 0
        while (k + 0.5) * step <= lengths[i]:
            t = (k + 0.5) * step
            k += 1
            ix = int(math.floor((origin[0] + t * ux - x0) / res))
            iy = int(math.floor((origin[1] + t * uy - y0) / res))
            if 0 <= ix < nx and 0 <= iy < ny:
                z = origin[2] + t * uz
                if z < ceiling[iy, ix]:
                    ceiling[iy, ix] = z
                h = heights[iy, ix]
                if math.isfinite(h) and z < h - tolerance:
                    heights[iy, ix] = np.nan
                    forgotten += 1
    return forgotten


def carve_rays_reference(ceiling: np.ndarray, heights: np.ndarray, x0: float, y0: float,
                         res: float, origin: np.ndarray, ends: np.ndarray, lengths: np.ndarray,
                         tolerance: float) -> int:
    """Numpy twin of :func:`carve_rays`: all samples of a ray at once, rays in order."""
    forgotten = 0
    ny, nx = heights.shape
    origin = np.asarray(origin, dtype=np.float64)
    for end, length in zip(np.asarray(ends, dtype=np.float64), lengths):
        direction = end - origin
        norm = float(np.linalg.norm(direction))
        if norm <= 0.0 or length <= 0.0:
            continue
        unit = direction / norm
        horizontal = float(np.hypot(unit[0], unit[1]))
        step = 0.5 * res / horizontal if horizontal > 1e-9 else float(length)
        t = (np.arange(int(np.floor(length / step)) + 2) + 0.5) * step
        t = t[t <= length]
        samples = origin + t[:, None] * unit
        ix = np.floor((samples[:, 0] - x0) / res).astype(np.int64)
        iy = np.floor((samples[:, 1] - y0) / res).astype(np.int64)
        inside = (ix >= 0) & (iy >= 0) & (ix < nx) & (iy < ny)
        for cx, cy, z in zip(ix[inside], iy[inside], samples[inside, 2]):
            ceiling[cy, cx] = min(ceiling[cy, cx], np.float32(z))
            h = heights[cy, cx]
            if np.isfinite(h) and z < h - tolerance:
                heights[cy, cx] = np.nan
                forgotten += 1
    return forgotten
