"""The numba kernels of the exact Euclidean distance transform (:mod:`stairkit.maps.edt`).

Their own module so that importing :mod:`stairkit.maps` (and ``stairkit plan``'s early
proof) does not import numba: :func:`~stairkit.maps.edt.distance_to_obstacles` imports
this one only for a grid that goes to the kernels.
"""

from __future__ import annotations

import math

import numba
import numpy as np

__all__ = ["COLUMN_CHUNK", "column_distances", "row_envelopes"]

#: Columns per parallel chunk of :func:`column_distances`.
COLUMN_CHUNK = 512


@numba.njit(cache=True, parallel=True)
def column_distances(free: np.ndarray) -> np.ndarray:  # pragma: no cover - numba
    """Squared distance [cells^2] to the nearest obstacle in the same column."""
    ny, nx = free.shape
    g = np.empty((ny, nx), dtype=np.float64)
    n_chunks = (nx + COLUMN_CHUNK - 1) // COLUMN_CHUNK
    for chunk in numba.prange(n_chunks):
        x0 = chunk * COLUMN_CHUNK
        x1 = min(x0 + COLUMN_CHUNK, nx)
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
def row_envelopes(g: np.ndarray, resolution: float, row0: int, row1: int, col0: int,
                   col1: int) -> np.ndarray:  # pragma: no cover - numba
    """Distance [m] of cells [row0:row1, col0:col1] by lower envelopes of parabolas."""
    nx = g.shape[1]
    out = np.empty((row1 - row0, col1 - col0), dtype=np.float32)
    for y in numba.prange(row0, row1):
        f = g[y]
        v = np.empty(nx, dtype=np.int64)  # parabola apexes of the envelope
        z = np.empty(nx + 1, dtype=np.float64)  # their boundaries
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
            for q in range(col0, col1):
                out[y - row0, q - col0] = np.inf
            continue
        k = 0
        for q in range(col0, col1):
            while z[k + 1] < q:
                k += 1
            dq = q - v[k]
            out[y - row0, q - col0] = math.sqrt(dq * dq + f[v[k]]) * resolution
    return out
