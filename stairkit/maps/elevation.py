"""Elevation map: a grid of cell heights with point, rectangle and disc queries.

Cell (iy, ix) covers x in [xmin + ix*r, xmin + (ix+1)*r) and y in
[ymin + iy*r, ymin + (iy+1)*r) (contract §1). Heights are float32 [m]; ``-inf`` is a hole,
``NaN`` an unknown cell. Everything outside the extent counts as a hole.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from stairkit.maps.npzfile import npz_error, read_grid_frame, read_npz, write_npz
from stairkit.world.schema import CELL_INDEX_TOLERANCE

__all__ = ["ElevationMap", "OVERLAP_TOLERANCE"]

#: A cell counts as overlapping a rectangle or disc only if it reaches more than this far
#: into it [m]: cells that merely touch the shape along an edge or a corner are left out.
OVERLAP_TOLERANCE = 1e-9


@dataclass(frozen=True, eq=False)
class ElevationMap:
    """Heights on a regular grid.

    Attributes:
        heights: float32 array (ny, nx) [m]; row iy is y, column ix is x.
        origin: float64 (xmin, ymin) of the grid corner [m].
        resolution: Cell side [m].
    """

    heights: np.ndarray
    origin: np.ndarray
    resolution: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "heights", np.asarray(self.heights, dtype=np.float32))
        object.__setattr__(self, "origin", np.asarray(self.origin, dtype=np.float64).reshape(2))
        object.__setattr__(self, "resolution", float(self.resolution))
        if self.heights.ndim != 2 or min(self.heights.shape) < 1:
            raise ValueError(f"heights must be a non-empty 2D array, got {self.heights.shape}")
        if not (math.isfinite(self.resolution) and self.resolution > 0):
            raise ValueError(f"resolution must be positive, got {self.resolution}")

    # -- grid ---------------------------------------------------------------------------
    @property
    def ny(self) -> int:
        """Number of rows (cells along y)."""
        return int(self.heights.shape[0])

    @property
    def nx(self) -> int:
        """Number of columns (cells along x)."""
        return int(self.heights.shape[1])

    @property
    def shape(self) -> tuple[int, int]:
        """(ny, nx)."""
        return (self.ny, self.nx)

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) [m]."""
        x0, y0 = float(self.origin[0]), float(self.origin[1])
        return (x0, y0, x0 + self.nx * self.resolution, y0 + self.ny * self.resolution)

    def cell_index(self, x: np.ndarray | float,
                   y: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
        """Indices (iy, ix) of the cells holding the points (may lie outside the grid).

        Args:
            x: World x [m] (any shape, broadcast against y).
            y: World y [m].

        Returns:
            int64 arrays (iy, ix) of the broadcast shape.
        """
        fx = (np.asarray(x, dtype=np.float64) - self.origin[0]) / self.resolution
        fy = (np.asarray(y, dtype=np.float64) - self.origin[1]) / self.resolution
        ix = np.floor(fx + CELL_INDEX_TOLERANCE)
        iy = np.floor(fy + CELL_INDEX_TOLERANCE)
        ix, iy = np.broadcast_arrays(ix, iy)
        big = float(np.iinfo(np.int64).max // 2)
        # NaN or huge coordinates map to an index far outside the grid.
        ix = np.where(np.isfinite(ix), np.clip(ix, -big, big), big).astype(np.int64)
        iy = np.where(np.isfinite(iy), np.clip(iy, -big, big), big).astype(np.int64)
        return iy, ix

    def in_grid(self, iy: np.ndarray, ix: np.ndarray) -> np.ndarray:
        """Whether each index pair (iy, ix) is a cell of the grid."""
        inside: np.ndarray = (iy >= 0) & (iy < self.ny) & (ix >= 0) & (ix < self.nx)
        return inside

    def cell_centers(self) -> tuple[np.ndarray, np.ndarray]:
        """Centres of the columns and rows: xs (nx,), ys (ny,) float64 [m]."""
        r = self.resolution
        xs = self.origin[0] + (np.arange(self.nx) + 0.5) * r
        ys = self.origin[1] + (np.arange(self.ny) + 0.5) * r
        return xs, ys

    def height_at(self, x: np.ndarray | float, y: np.ndarray | float) -> np.ndarray:
        """Height [m] of the cell under each point; ``-inf`` outside the extent.

        Returns:
            float32 array of the broadcast shape of x and y.
        """
        if isinstance(x, (int, float)) and isinstance(y, (int, float)):
            return np.asarray(self._height_at_point(float(x), float(y)))
        iy, ix = self.cell_index(x, y)
        inside = self.in_grid(iy, ix)
        out = np.full(iy.shape, -np.inf, dtype=np.float32)
        out[inside] = self.heights[iy[inside], ix[inside]]
        return out

    def _height_at_point(self, x: float, y: float) -> np.float32:
        """Scalar fast path of :meth:`height_at` (same rule)."""
        fx = (x - float(self.origin[0])) / self.resolution + CELL_INDEX_TOLERANCE
        fy = (y - float(self.origin[1])) / self.resolution + CELL_INDEX_TOLERANCE
        if not (0.0 <= fx < self.nx and 0.0 <= fy < self.ny):
            return np.float32(-np.inf)
        return self.heights[int(fy), int(fx)]

    # -- footprint queries --------------------------------------------------------------
    def _window(self, xmin: float, ymin: float, xmax: float,
                ymax: float) -> tuple[slice, slice, bool]:
        """Cells whose squares may meet the box, clipped; and whether the box leaves the grid."""
        r, (x0, y0) = self.resolution, self.origin
        ix0, ix1 = math.floor((xmin - x0) / r), math.floor((xmax - x0) / r)
        iy0, iy1 = math.floor((ymin - y0) / r), math.floor((ymax - y0) / r)
        tol = OVERLAP_TOLERANCE
        leaves = (xmin < x0 - tol or ymin < y0 - tol or xmax > x0 + self.nx * r + tol
                  or ymax > y0 + self.ny * r + tol)
        cols = slice(max(ix0, 0), min(ix1 + 1, self.nx))
        rows = slice(max(iy0, 0), min(iy1 + 1, self.ny))
        return rows, cols, leaves

    def _centre_offsets(self, rows: slice, cols: slice, cx: float,
                        cy: float) -> tuple[np.ndarray, np.ndarray]:
        """Cell centres of a window minus (cx, cy): dx (1, w) and dy (h, 1) [m]."""
        r = self.resolution
        dx = self.origin[0] + (np.arange(cols.start, cols.stop) + 0.5) * r - cx
        dy = self.origin[1] + (np.arange(rows.start, rows.stop) + 0.5) * r - cy
        return dx[None, :], dy[:, None]

    def rect_mask(self, center_xy: tuple[float, float] | np.ndarray, yaw: float,
                  size: tuple[float, float] | np.ndarray) -> tuple[np.ndarray, np.ndarray, bool]:
        """Cells whose squares overlap a yawed rectangle (separating axis test).

        Args:
            center_xy: Rectangle centre (x, y) [m].
            yaw: Rotation of the rectangle's x axis from world +x [rad].
            size: Side lengths (sx, sy) along the rectangle's axes [m].

        Returns:
            (iy, ix) index arrays of the overlapping grid cells, and whether part of the
            rectangle lies outside the extent (where every point is a hole).
        """
        cx, cy = float(center_xy[0]), float(center_xy[1])
        c, s = abs(math.cos(yaw)), abs(math.sin(yaw))
        hx, hy, half = 0.5 * float(size[0]), 0.5 * float(size[1]), 0.5 * self.resolution
        reach_x, reach_y = hx * c + hy * s, hx * s + hy * c
        rows, cols, leaves = self._window(cx - reach_x, cy - reach_y, cx + reach_x, cy + reach_y)
        dx, dy = self._centre_offsets(rows, cols, cx, cy)
        tol = OVERLAP_TOLERANCE
        cos_yaw, sin_yaw = math.cos(yaw), math.sin(yaw)
        # Separating axes: world x, world y, then the rectangle's own two axes.
        overlap = (np.abs(dx) < half + reach_x - tol) & (np.abs(dy) < half + reach_y - tol)
        overlap &= np.abs(dx * cos_yaw + dy * sin_yaw) < hx + half * (c + s) - tol
        overlap &= np.abs(dy * cos_yaw - dx * sin_yaw) < hy + half * (c + s) - tol
        iy, ix = np.nonzero(overlap)
        return iy + rows.start, ix + cols.start, leaves

    def cells_in_rect(self, center_xy: tuple[float, float] | np.ndarray, yaw: float,
                      size: tuple[float, float] | np.ndarray) -> np.ndarray:
        """Heights [m] of every cell overlapping a yawed rectangle.

        One ``-inf`` is appended when part of the rectangle lies outside the extent, so a
        footprint leaving the map sees a hole.

        Returns:
            float32 array (n,).
        """
        iy, ix, leaves = self.rect_mask(center_xy, yaw, size)
        values = self.heights[iy, ix]
        return np.append(values, np.float32(-np.inf)) if leaves else values

    def disc_mask(self, center_xy: tuple[float, float] | np.ndarray,
                  radius: float) -> tuple[np.ndarray, np.ndarray, bool]:
        """Cells whose squares overlap a disc, and whether the disc leaves the extent."""
        cx, cy, radius = float(center_xy[0]), float(center_xy[1]), float(radius)
        rows, cols, leaves = self._window(cx - radius, cy - radius, cx + radius, cy + radius)
        dx, dy = self._centre_offsets(rows, cols, cx, cy)
        half = 0.5 * self.resolution
        # Distance from the disc centre to the nearest point of each cell square.
        gap_x = np.maximum(np.abs(dx) - half, 0.0)
        gap_y = np.maximum(np.abs(dy) - half, 0.0)
        reach = max(radius - OVERLAP_TOLERANCE, 0.0)
        overlap = gap_x**2 + gap_y**2 < reach**2
        iy, ix = np.nonzero(overlap)
        return iy + rows.start, ix + cols.start, leaves

    def cells_in_disc(self, center_xy: tuple[float, float] | np.ndarray,
                      radius: float) -> np.ndarray:
        """Heights [m] of every cell overlapping a disc (``-inf`` appended if it leaves the map)."""
        iy, ix, leaves = self.disc_mask(center_xy, radius)
        values = self.heights[iy, ix]
        return np.append(values, np.float32(-np.inf)) if leaves else values

    # -- files --------------------------------------------------------------------------
    def save_npz(self, path: str | Path) -> None:
        """Write ``elevation.npz`` (contract §3): heights, origin, resolution."""
        write_npz(path, heights=self.heights, origin=self.origin,
                  resolution=np.asarray(self.resolution, dtype=np.float64))

    @classmethod
    def load_npz(cls, path: str | Path) -> ElevationMap:
        """Read and validate an ``elevation.npz``.

        Raises:
            ExportError: If the file is missing, unreadable, or its arrays are malformed.
        """
        arrays = read_npz(path, {"heights": 2, "origin": 1, "resolution": 0})
        heights = arrays["heights"]
        if heights.dtype != np.float32 or min(heights.shape) < 1:
            raise npz_error(path, "heights", f"expected a non-empty float32 (ny, nx) array, "
                            f"got {heights.dtype} {heights.shape}")
        origin, resolution = read_grid_frame(path, arrays)
        return cls(heights, origin, resolution)
