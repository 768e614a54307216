"""Rasterization of world patches into an :class:`~stairkit.maps.elevation.ElevationMap`.

Rule (contract §1): a cell takes the height of the last patch, in list order, that contains
the cell's centre (boundary included), otherwise ``map.base``. Each patch is evaluated with
numpy only over the cells of its bounding box, in blocks of rows, so memory stays bounded
by the float32 grid plus one block of float64 temporaries.
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.errors import MapError
from stairkit.maps.elevation import ElevationMap
from stairkit.world import BOUNDARY_TOLERANCE, MapSpec, Patch, World, max_cells_limit

__all__ = ["BLOCK_CELLS", "rasterize", "rasterize_patches", "patch_cell_window"]

#: Cells evaluated at once per patch (bounds the float64 temporaries to a few tens of MB).
BLOCK_CELLS = 1 << 20


def patch_cell_window(spec: MapSpec, patch: Patch) -> tuple[slice, slice] | None:
    """Rows and columns of the cells whose centres may lie in ``patch`` (None if none).

    One extra cell on every side absorbs rounding; the exact test is the shape's own.
    """
    xmin, ymin, xmax, ymax = patch.shape.bounds()
    x0, y0 = spec.origin
    r, tol = spec.resolution, BOUNDARY_TOLERANCE
    ix0 = max(math.ceil((xmin - tol - x0) / r - 0.5) - 1, 0)
    ix1 = min(math.floor((xmax + tol - x0) / r - 0.5) + 1, spec.nx - 1)
    iy0 = max(math.ceil((ymin - tol - y0) / r - 0.5) - 1, 0)
    iy1 = min(math.floor((ymax + tol - y0) / r - 0.5) + 1, spec.ny - 1)
    if ix1 < ix0 or iy1 < iy0:
        return None
    return slice(iy0, iy1 + 1), slice(ix0, ix1 + 1)


def rasterize_patches(spec: MapSpec, patches: tuple[Patch, ...],
                      max_cells: int | None = None) -> ElevationMap:
    """Paint ``patches`` in order onto a grid filled with ``spec.base``.

    Args:
        spec: Grid (resolution, extent, base).
        patches: Patches in painting order.
        max_cells: Memory guard (default ``$STAIRKIT_MAX_CELLS`` or 100 M cells); worlds
            from :func:`stairkit.world.load_world` already passed it.

    Returns:
        The elevation map (float32 heights, holes ``-inf``).

    Raises:
        MapError: If the grid has more cells than the memory guard allows.
    """
    limit = max_cells_limit(max_cells)
    if spec.n_cells > limit:
        raise MapError(f"map of {spec.nx} x {spec.ny} = {spec.n_cells} cells exceeds the limit "
                       f"of {limit} cells (raise it with STAIRKIT_MAX_CELLS)")
    heights = np.full((spec.ny, spec.nx), spec.base, dtype=np.float32)
    r = spec.resolution
    xs = spec.origin[0] + (np.arange(spec.nx) + 0.5) * r
    ys = spec.origin[1] + (np.arange(spec.ny) + 0.5) * r
    for patch in patches:
        window = patch_cell_window(spec, patch)
        if window is None:
            continue
        rows, cols = window
        width = cols.stop - cols.start
        step = max(1, BLOCK_CELLS // width)
        x_block = xs[cols][None, :]
        for start in range(rows.start, rows.stop, step):
            stop = min(start + step, rows.stop)
            patch.paint(x_block, ys[start:stop][:, None], heights[start:stop, cols])
    return ElevationMap(heights=heights, origin=np.asarray(spec.origin), resolution=r)


def rasterize(world: World, at: float | None = None) -> ElevationMap:
    """Elevation map of a world, optionally after its events up to time ``at`` [s].

    Args:
        world: A validated world.
        at: If given, apply every event with ``event.at <= at`` first.

    Returns:
        The elevation map.
    """
    patches = world.patches if at is None else world.patches_at(at)
    return rasterize_patches(world.map, patches)
