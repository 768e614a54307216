"""Distinct heights of a grid and the connected regions they form.

The clearance map runs one distance transform per group of cells of equal height, over a
window around the group; these functions find the groups cheaply for maps made of
patches (few distinct heights, compact regions) without sorting every cell.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

__all__ = ["height_levels", "height_groups"]

#: A height covering more than this fraction of the map is one group (splitting it into
#: regions would not shrink the windows much).
DOMINANT_FRACTION = 0.25
#: Beyond this many connected regions, fall back to one group per height.
MAX_REGIONS = 4096

Box = tuple[slice, slice]


def height_levels(heights: np.ndarray) -> list[tuple[float, tuple[slice, slice], int]]:
    """Distinct non-NaN heights of a grid, each with the bounding box and count of its cells.

    Uses the runs of equal values along rows, so the cost is one pass over the grid plus
    a sort of the run values (few for maps made of patches).

    Returns:
        ``[(height, (rows, cols), n_cells), ...]`` sorted by height (``-inf`` first).
    """
    ny, nx = heights.shape
    starts_here = np.ones((ny, nx), dtype=bool)
    left, right = heights[:, :-1], heights[:, 1:]
    starts_here[:, 1:] = (left != right) & ~(np.isnan(left) & np.isnan(right))
    flat_starts = np.flatnonzero(starts_here)
    del starts_here
    values = heights.reshape(-1)[flat_starts]
    keep = ~np.isnan(values)
    ends = np.append(flat_starts[1:], ny * nx) - 1  # a row's last run ends at its last cell
    flat_starts, ends, values = flat_starts[keep], ends[keep], values[keep]
    if values.size == 0:
        return []
    rows, first_col, last_col = flat_starts // nx, flat_starts % nx, ends % nx
    levels, which = np.unique(values, return_inverse=True)
    count = levels.size
    row_lo = np.full(count, ny, dtype=np.int64)
    row_hi = np.full(count, -1, dtype=np.int64)
    col_lo = np.full(count, nx, dtype=np.int64)
    col_hi = np.full(count, -1, dtype=np.int64)
    np.minimum.at(row_lo, which, rows)
    np.maximum.at(row_hi, which, rows)
    np.minimum.at(col_lo, which, first_col)
    np.maximum.at(col_hi, which, last_col)
    n_cells = np.bincount(which, weights=last_col - first_col + 1, minlength=count)
    return [(float(levels[k]), (slice(int(row_lo[k]), int(row_hi[k]) + 1),
                                slice(int(col_lo[k]), int(col_hi[k]) + 1)), int(n_cells[k]))
            for k in range(count)]


def height_groups(heights: np.ndarray) -> Iterator[tuple[float, Box, np.ndarray]]:
    """Groups of cells of one height: ``(height, region, mask)``, mask over the region.

    A height covering more than :data:`DOMINANT_FRACTION` of the map is one group over
    its bounding box. The other cells are split into 4-connected regions (one labelling of
    the whole grid) and each region by height. Every non-NaN cell is in exactly one group.
    """
    from scipy import ndimage  # on first use: ``stairkit plan``'s early exit needs none

    levels = height_levels(heights)
    rest = ~np.isnan(heights)
    for level, box, n_cells in levels:
        if n_cells > DOMINANT_FRACTION * heights.size:
            mine = heights[box] == np.float32(level)
            rest[box] &= ~mine
            yield level, box, mine
    labels, count = ndimage.label(rest)
    if count > MAX_REGIONS:
        for level, box, n_cells in levels:
            if n_cells <= DOMINANT_FRACTION * heights.size:
                yield level, box, (heights[box] == np.float32(level)) & rest[box]
        return
    del rest
    for k, region in enumerate(ndimage.find_objects(labels), start=1):
        if region is None:
            continue
        member = labels[region] == k
        values = heights[region]
        for level in np.unique(values[member]):
            yield float(level), region, member & (values == level)
