"""Exact Euclidean distance transform of a boolean grid (numba, with a scipy twin).

:func:`distance_to_obstacles` returns, for every cell, the distance [m] from its centre to
the nearest obstacle cell centre (``free == False``), ``+inf`` where there is none. The
kernel is the separable algorithm of Felzenszwalb and Huttenlocher ("Distance Transforms of
Sampled Functions", Theory of Computing 8, 2012): a two-sweep 1D distance along y, then the
lower envelope of parabolas along x. :func:`distance_to_obstacles_reference` computes the
same with :func:`scipy.ndimage.distance_transform_edt`; tests compare the two. Grids below
:data:`PARALLEL_MIN_CELLS` go to scipy's transform (compiled C, as fast there on one
thread) unless ``kernel=True``: a command on an ordinary map then never compiles the
parallel kernels (about 8 s of CPU on a cold numba cache).
"""

from __future__ import annotations

import math

import numba
import numpy as np

__all__ = ["PARALLEL_MIN_CELLS", "distance_to_obstacles", "distance_to_obstacles_reference"]

_COLUMN_CHUNK = 512
#: Grids smaller than this run on one thread: starting a parallel region costs more than it
#: saves there, and on a busy machine it waits for a free core (measured 9-30 ms a call on
#: 2 shared cores, against 0.16 ms on one thread for 8000 cells).
PARALLEL_MIN_CELLS = 1 << 20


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
def _row_envelopes(g: np.ndarray, resolution: float, row0: int, row1: int, col0: int,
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


def distance_to_obstacles(free: np.ndarray, resolution: float, rows: slice | None = None,
                          cols: slice | None = None, kernel: bool | None = None) -> np.ndarray:
    """Distance [m] from each cell centre to the nearest obstacle (``free`` False) centre.

    Args:
        free: Boolean grid (ny, nx); False marks obstacles.
        resolution: Cell side [m].
        rows: Rows of the result wanted (default all); obstacles anywhere in ``free`` count.
        cols: Columns of the result wanted (default all).
        kernel: Use the numba kernel (True), scipy's transform (False), or the kernel only
            for grids of at least :data:`PARALLEL_MIN_CELLS` cells (None).

    Returns:
        float32 ``[rows, cols]`` block; 0 on obstacles, ``+inf`` if there is no obstacle.
    """
    grid = np.ascontiguousarray(free, dtype=np.bool_)
    if kernel is False or (kernel is None and grid.size < PARALLEL_MIN_CELLS):
        return distance_to_obstacles_reference(grid, resolution, rows, cols)
    row0, row1, _ = (rows or slice(None)).indices(grid.shape[0])
    col0, col1, _ = (cols or slice(None)).indices(grid.shape[1])
    threads = numba.get_num_threads()
    if grid.size < PARALLEL_MIN_CELLS:
        numba.set_num_threads(1)
    try:
        g = _column_distances(grid)
        return _row_envelopes(g, float(resolution), row0, max(row1, row0), col0,
                              max(col1, col0))
    finally:
        numba.set_num_threads(threads)


def distance_to_obstacles_reference(free: np.ndarray, resolution: float,
                                    rows: slice | None = None,
                                    cols: slice | None = None) -> np.ndarray:
    """Readable twin of :func:`distance_to_obstacles` using scipy's exact transform."""
    grid = np.asarray(free, dtype=bool)
    if grid.all():
        distances = np.full(grid.shape, np.inf)
    else:
        from scipy import ndimage  # on first use: ``stairkit plan``'s early exit needs none

        distances = ndimage.distance_transform_edt(grid, sampling=resolution)
    block = distances[rows or slice(None), cols or slice(None)]
    return np.asarray(block, dtype=np.float32)
