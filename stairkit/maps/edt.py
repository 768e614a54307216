"""Exact Euclidean distance transform of a boolean grid (numba, with a scipy twin).

:func:`distance_to_obstacles` returns, for every cell, the distance [m] from its centre to
the nearest obstacle cell centre (``free == False``), ``+inf`` where there is none. The
kernel (:mod:`~stairkit.maps.edt_kernels`, imported with numba only when used) is the
separable algorithm of Felzenszwalb and Huttenlocher ("Distance Transforms of Sampled
Functions", Theory of Computing 8, 2012): a two-sweep 1D distance along y, then the lower
envelope of parabolas along x. :func:`distance_to_obstacles_reference` computes the
same with :func:`scipy.ndimage.distance_transform_edt`; tests compare the two. Grids below
:data:`PARALLEL_MIN_CELLS` go to scipy's transform (compiled C, as fast there on one
thread) unless ``kernel=True``: a command on an ordinary map then never compiles the
parallel kernels (about 8 s of CPU on a cold numba cache).
"""

from __future__ import annotations

import numpy as np

__all__ = ["PARALLEL_MIN_CELLS", "distance_to_obstacles", "distance_to_obstacles_reference"]

#: Grids smaller than this run on one thread: starting a parallel region costs more than it
#: saves there, and on a busy machine it waits for a free core (measured 9-30 ms a call on
#: 2 shared cores, against 0.16 ms on one thread for 8000 cells).
PARALLEL_MIN_CELLS = 1 << 20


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
    import numba  # the kernels' own module: a command that never gets here never imports numba

    from stairkit.maps.edt_kernels import column_distances, row_envelopes

    row0, row1, _ = (rows or slice(None)).indices(grid.shape[0])
    col0, col1, _ = (cols or slice(None)).indices(grid.shape[1])
    threads = numba.get_num_threads()
    if grid.size < PARALLEL_MIN_CELLS:
        numba.set_num_threads(1)
    try:
        g = column_distances(grid)
        return row_envelopes(g, float(resolution), row0, max(row1, row0), col0,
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
