"""Exact Euclidean distance transform of a boolean grid (numba, with a scipy twin).

:func:`distance_to_obstacles` returns, for every cell, the distance [m] from its centre to
the nearest obstacle cell centre (``free == False``), ``+inf`` where there is none. The
kernel is the separable algorithm of Felzenszwalb and Huttenlocher ("Distance Transforms of
Sampled Functions", Theory of Computing 8, 2012): a two-sweep 1D distance along y, then the
lower envelope of parabolas along x. :func:`distance_to_obstacles_reference` computes the
same with :func:`scipy.ndimage.distance_transform_edt`; tests compare the two.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from scipy import ndimage

__all__ = ["distance_to_obstacles", "distance_to_obstacles_reference"]

_COLUMN_CHUNK = 512


@numba.njit(cache=True, parallel=True)
def _column_distances(free: np.ndarray) -> np.ndarray:  # pragma: no cover - numba
    """Squared distance [cells^2] to the nearest obstacle in the same column."""
    ny, nx = free.shape
    g = np.empty((ny, nx), dtype=np.float64)
    n_chunks = (nx + _COLUMN_CHUNK - 1) // _COLUMN_CHUNK
    for chunk in numba.prange(n_chunks):
        x0 = chunk * _COLUMN_CHUNK
        x1 = min(x0 + _COLUMN_CHUNK, nx)
        for x in range(x0, x1):
            g[0, x] = np.inf if free[0, x] else 0.0
        for y in range(1, ny):
            for x in range(x0, x1):
                g[y, x] = g[y - 1, x] + 1.0 if free[y, x] else 0.0
        for y in range(ny - 2, -1, -1):
            for x in range(x0, x1):
                below = g[y + 1, x] + 1.0
                if below < g[y, x]:
                    g[y, x] = below
        for y in range(ny):
            for x in range(x0, x1):
                g[y, x] = g[y, x] * g[y, x]
    return g


@numba.njit(cache=True, parallel=True)
def _row_envelopes(g: np.ndarray, resolution: float) -> np.ndarray:  # pragma: no cover
    """Distance [m] per cell from the column distances, by lower envelopes along rows."""
    ny, nx = g.shape
    out = np.empty((ny, nx), dtype=np.float32)
    for y in numba.prange(ny):
        f = g[y]
        v = np.empty(nx, dtype=np.int64)
        z = np.empty(nx + 1, dtype=np.float64)
        k = -1
        for q in range(nx):
            if f[q] == np.inf:
                continue
            if k < 0:
                k = 0
                v[0] = q
                z[0] = -np.inf
                z[1] = np.inf
                continue
            s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * (q - v[k]))
            while s <= z[k]:
                k -= 1
                s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * (q - v[k]))
            k += 1
            v[k] = q
            z[k] = s
            z[k + 1] = np.inf
        if k < 0:
            for q in range(nx):
                out[y, q] = np.inf
            continue
        k = 0
        for q in range(nx):
            while z[k + 1] < q:
                k += 1
            dq = q - v[k]
            out[y, q] = math.sqrt(dq * dq + f[v[k]]) * resolution
    return out


def distance_to_obstacles(free: np.ndarray, resolution: float) -> np.ndarray:
    """Distance [m] from each cell centre to the nearest obstacle (``free`` False) centre.

    Args:
        free: Boolean grid (ny, nx); False marks obstacles.
        resolution: Cell side [m].

    Returns:
        float32 (ny, nx); 0 on obstacles, ``+inf`` everywhere if there is no obstacle.
    """
    grid = np.ascontiguousarray(free, dtype=np.bool_)
    return _row_envelopes(_column_distances(grid), float(resolution))


def distance_to_obstacles_reference(free: np.ndarray, resolution: float) -> np.ndarray:
    """Readable twin of :func:`distance_to_obstacles` using scipy's exact transform."""
    grid = np.asarray(free, dtype=bool)
    if grid.all():
        return np.full(grid.shape, np.inf, dtype=np.float32)
    distances = ndimage.distance_transform_edt(grid, sampling=resolution)
    return np.asarray(distances, dtype=np.float32)
