"""Clearance map: distance from each cell to the nearest cell of a too different height.

Contract §3: for each cell, the distance [m] from its centre to the nearest cell centre
whose height differs from its own by more than ``threshold`` (max(dz-, dz+) of the robot);
cells outside the extent count as holes. Conventions for the special values:

* a hole (``-inf``) is "the same height" as another hole and differs from everything else,
  so a finite cell's clearance is at most its distance to the nearest hole or to the
  outside of the map, and a hole cell's clearance is its distance to the nearest non-hole;
* an unknown cell (``NaN``) differs from everything: it is an obstacle for every other
  cell and its own clearance is 0;
* two heights differ "by more than threshold" when ``|h1 - h2| > threshold + 1e-6`` (the
  1e-6 m absorbs the float32 rounding of the heights);
* a cell with no obstacle anywhere (only possible for a hole when the map has no finite
  or unknown cell) has clearance ``+inf``.

Algorithm: cells are grouped by distinct height (found from the row runs of the grid, not
by sorting every cell), then by connected region of that height. For each region, one
exact Euclidean distance transform (:mod:`stairkit.maps.edt`, a numba kernel whose twin is
:func:`scipy.ndimage.distance_transform_edt`) runs over a window around it, grown until
each of its cells is provably closer to an obstacle inside the window than to anything
outside it; the map-wide window is the fallback. A large floor costs one full-grid pass,
a block or a tread only its neighbourhood.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from stairkit.maps.edt import distance_to_obstacles
from stairkit.maps.elevation import ElevationMap
from stairkit.maps.npzfile import npz_error, read_grid_frame, read_npz, write_npz
from stairkit.maps.regions import height_groups

__all__ = ["HEIGHT_TOLERANCE", "ClearanceMap", "compute_clearance"]

#: Added to the threshold when comparing heights [m].
HEIGHT_TOLERANCE = 1e-6
_FIRST_MARGIN = 32  # cells added around a height's bounding box at first
_GROWTH = 4


@dataclass(frozen=True, eq=False)
class ClearanceMap:
    """Clearance of every cell.

    Attributes:
        clearance: float32 array (ny, nx) [m].
        threshold: Height difference that makes a cell an obstacle [m].
        origin: float64 (xmin, ymin) [m].
        resolution: Cell side [m].
    """

    clearance: np.ndarray
    threshold: float
    origin: np.ndarray
    resolution: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "clearance", np.asarray(self.clearance, dtype=np.float32))
        object.__setattr__(self, "origin", np.asarray(self.origin, dtype=np.float64).reshape(2))
        object.__setattr__(self, "threshold", float(self.threshold))
        object.__setattr__(self, "resolution", float(self.resolution))

    @property
    def shape(self) -> tuple[int, int]:
        """(ny, nx)."""
        return (int(self.clearance.shape[0]), int(self.clearance.shape[1]))

    def clearance_at(self, x: np.ndarray | float, y: np.ndarray | float) -> np.ndarray:
        """Clearance [m] of the cell under each point; 0 outside the extent (a hole)."""
        grid = ElevationMap(self.clearance, self.origin, self.resolution)
        iy, ix = grid.cell_index(x, y)
        inside = grid.in_grid(iy, ix)
        out = np.zeros(iy.shape, dtype=np.float32)
        out[inside] = self.clearance[iy[inside], ix[inside]]
        return out

    def save_npz(self, path: str | Path) -> None:
        """Write ``clearance.npz`` (contract §3): clearance, threshold, origin, resolution."""
        write_npz(path, clearance=self.clearance,
                  threshold=np.asarray(self.threshold, dtype=np.float64),
                  origin=self.origin, resolution=np.asarray(self.resolution, dtype=np.float64))

    @classmethod
    def load_npz(cls, path: str | Path) -> ClearanceMap:
        """Read and validate a ``clearance.npz``.

        Raises:
            ExportError: If the file is missing, unreadable, or its arrays are malformed.
        """
        arrays = read_npz(path, {"clearance": 2, "threshold": 0, "origin": 1, "resolution": 0})
        clearance = arrays["clearance"]
        if clearance.dtype != np.float32 or min(clearance.shape) < 1:
            raise npz_error(path, "clearance", f"expected a non-empty float32 (ny, nx) array, "
                            f"got {clearance.dtype} {clearance.shape}")
        threshold = float(arrays["threshold"])
        if not (math.isfinite(threshold) and threshold >= 0):
            raise npz_error(path, "threshold", f"expected a non-negative number, got {threshold}")
        origin, resolution = read_grid_frame(path, arrays)
        return cls(clearance, threshold, origin, resolution)


def _free_cells(window: np.ndarray, level: float, threshold: float) -> np.ndarray:
    """Cells of ``window`` that are not obstacles for cells of height ``level``."""
    if level == -math.inf:
        free: np.ndarray = window == -np.inf
        return free
    return np.abs(window - np.float32(level)) <= np.float32(threshold + HEIGHT_TOLERANCE)


def _group_clearance(heights: np.ndarray, level: float, region: tuple[slice, slice],
                     mine: np.ndarray, threshold: float, resolution: float, out: np.ndarray,
                     margin: int) -> int:
    """Exact clearance of the cells of ``region`` where ``mine`` (all of height ``level``).

    Args:
        heights: The elevation grid [m].
        level: The height of the group [m].
        region: Rows and columns of the group's bounding box.
        mine: Mask of the group's cells within ``region``.
        threshold: Obstacle height difference [m].
        resolution: Cell side [m].
        out: Clearance grid written in place [m].
        margin: First window margin tried around the region [cells].

    Returns:
        The margin that gave the exact result (a good first guess for similar regions).
    """
    ny, nx = heights.shape
    rows, cols = region
    hole_level = level == -math.inf
    while True:
        r0, r1 = max(rows.start - margin, 0), min(rows.stop + margin, ny)
        c0, c1 = max(cols.start - margin, 0), min(cols.stop + margin, nx)
        if (r1 - r0) * (c1 - c0) * 2 > ny * nx:
            r0, r1, c0, c1 = 0, ny, 0, nx
        free = _free_cells(heights[r0:r1, c0:c1], level, threshold)
        top, left = 0, 0
        if not hole_level:
            # Outside the grid is a hole: an obstacle ring for finite heights (for holes,
            # cells beyond the grid are never obstacles, so no ring is needed).
            pad = ((int(r0 == 0), int(r1 == ny)), (int(c0 == 0), int(c1 == nx)))
            free = np.pad(free, pad, constant_values=False)
            top, left = pad[0][0], pad[1][0]
        rs = slice(rows.start - r0 + top, rows.stop - r0 + top)
        cs = slice(cols.start - c0 + left, cols.stop - c0 + left)
        dist = distance_to_obstacles(free, resolution, rs, cs)
        del free
        if _exact(dist, mine, rows, cols, (r0, r1, c0, c1), heights.shape, resolution):
            np.copyto(out[region], dist, where=mine, casting="unsafe")
            return margin
        margin *= _GROWTH


def _exact(dist: np.ndarray, mine: np.ndarray, rows: slice, cols: slice,
           window: tuple[int, int, int, int], shape: tuple[int, ...], resolution: float) -> bool:
    """Whether every cell of ``mine`` is nearer an obstacle than any cell beyond the window."""
    r0, r1, c0, c1 = window
    ny, nx = shape
    if (r0, r1, c0, c1) == (0, ny, 0, nx):
        return True
    iy = np.arange(rows.start, rows.stop)[:, None]
    ix = np.arange(cols.start, cols.stop)[None, :]
    reach = np.full(mine.shape, np.inf)
    # Distance to the nearest cell centre beyond each side that is not the map edge.
    if r0 > 0:
        reach = np.minimum(reach, (iy - r0 + 1) * resolution)
    if r1 < ny:
        reach = np.minimum(reach, (r1 - iy) * resolution)
    if c0 > 0:
        reach = np.minimum(reach, (ix - c0 + 1) * resolution)
    if c1 < nx:
        reach = np.minimum(reach, (c1 - ix) * resolution)
    return bool(np.all((dist <= reach) | ~mine))


def compute_clearance(emap: ElevationMap, threshold: float) -> ClearanceMap:
    """Clearance of every cell of an elevation map (rules in the module docstring).

    Args:
        emap: The elevation map.
        threshold: Height difference that makes a cell an obstacle [m], max(dz-, dz+).

    Returns:
        The :class:`ClearanceMap` (float32).

    Raises:
        ValueError: If ``threshold`` is negative or not finite.
    """
    if not (math.isfinite(threshold) and threshold >= 0):
        raise ValueError(f"threshold must be a non-negative number, got {threshold}")
    heights = emap.heights
    out = np.zeros(heights.shape, dtype=np.float32)  # NaN cells keep 0
    margins: dict[float, int] = {}  # last margin that sufficed, per height
    for level, region, mine in height_groups(heights):
        margins[level] = _group_clearance(heights, level, region, mine, threshold,
                                          emap.resolution, out,
                                          margins.get(level, _FIRST_MARGIN))
    return ClearanceMap(clearance=out, threshold=threshold, origin=emap.origin,
                        resolution=emap.resolution)
