"""Incremental elevation mapping from world-frame point clouds (paper §4.2).

:class:`ElevationMapper` keeps a global :class:`ElevationMap` on the world's grid. It
starts unknown (``NaN``) except for the "limited exogenous knowledge" the caller seeds
with :meth:`ElevationMapper.seed` (the ground around the start feet). Each
:meth:`ElevationMapper.integrate` call is one depth image:

1. points are binned into cells and sorted by (cell, z) in one ``np.lexsort``;
2. a cell's estimate is the median of its points (``np.bincount`` gives the counts): a
   cell holding the edge of a tread gets the height of the surface covering most of it,
   which is the rasterization rule's "surface at the cell centre" up to half a cell,
   and a few points spilled across the edge by depth noise do not move it (the camera
   already drops the points of vertical risers and walls by their normals);
3. points below ``hole_z`` (the scene's deep floor, seen through a hole or past the
   extent) mark their cell as a hole (``-inf``);
4. fusion with the stored height: an estimate within ``fuse_tolerance`` of it is averaged
   in (running mean over at most ``fuse_count`` observations, which filters sensor
   noise); any other estimate *replaces* it. A moved, added or removed obstacle is thus
   mapped as soon as one image sees the cell again, higher or lower. Cells not seen by
   the image (occluded) keep their last value.

Before the points, :meth:`ElevationMapper.integrate_scan` carves the free space of the
image's rays (:mod:`~stairkit.maps.free_space`): cells under a ray get a *ceiling* (an
upper bound of their height, which lets the planner use unseen cells in the occlusion
shadow behind a step down), and a stored height a ray passed below is forgotten (the
surface is gone: a moved or removed obstacle, even where it is no longer seen).

:meth:`ElevationMapper.snapshot` returns the immutable copy M_z^j given to the planner.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from stairkit.errors import MapError
from stairkit.maps.elevation import ElevationMap
from stairkit.maps.free_space import carve_rays
from stairkit.robot.online_params import MappingParams

__all__ = ["MappingParams", "ElevationMapper", "MapSnapshot"]


@dataclass(frozen=True, eq=False)
class MapSnapshot(ElevationMap):
    """An immutable map M_z^j with the free-space ceilings of its cells.

    Attributes:
        ceiling: (ny, nx) float32 upper bound of each cell's height from the free space
            along camera rays [m] (``inf``: no ray passed over the cell).
    """

    ceiling: np.ndarray | None = None


class ElevationMapper:
    """Global elevation map built from point clouds.

    Args:
        origin: Grid corner (xmin, ymin) [m].
        shape: Grid shape (ny, nx).
        resolution: Cell side [m].
        params: Mapper parameters.
    """

    def __init__(self, origin: tuple[float, float], shape: tuple[int, int], resolution: float,
                 params: MappingParams | None = None) -> None:
        self.origin = np.asarray(origin, dtype=np.float64).reshape(2)
        self.resolution = float(resolution)
        self.params = params or MappingParams()
        self.heights = np.full(shape, np.nan, dtype=np.float32)
        self.counts = np.zeros(shape, dtype=np.int32)
        self.ceiling = np.full(shape, np.inf, dtype=np.float32)
        self.updates = 0
        self.forgotten = 0

    @property
    def known_fraction(self) -> float:
        """Fraction of cells whose height is known (finite or hole)."""
        return float(np.mean(~np.isnan(self.heights)))

    def seed(self, truth: ElevationMap, centres: np.ndarray, radius: float) -> None:
        """Copy ``truth`` into the cells within ``radius`` of any of ``centres`` (x, y).

        Raises:
            MapError: If ``truth`` is on another grid.
        """
        if truth.heights.shape != self.heights.shape:
            raise MapError(f"seed map shape {truth.heights.shape} differs from the mapper's "
                           f"{self.heights.shape}")
        xs, ys = truth.cell_centers()
        near = np.zeros(self.heights.shape, dtype=bool)
        for cx, cy in np.asarray(centres, dtype=np.float64).reshape(-1, 2):
            near |= (xs[None, :] - cx) ** 2 + (ys[:, None] - cy) ** 2 <= radius**2
        self.heights[near] = truth.heights[near]
        self.counts[near] = self.params.fuse_count

    def carve(self, origin: np.ndarray, ray_ends: np.ndarray, ray_lengths: np.ndarray) -> int:
        """Free space along rays (:func:`~stairkit.maps.free_space.carve_rays`).

        Returns:
            The number of stored heights forgotten (a ray passed below them).
        """
        forgotten = int(carve_rays(
            self.ceiling, self.heights, float(self.origin[0]), float(self.origin[1]),
            self.resolution, np.asarray(origin, dtype=np.float64),
            np.ascontiguousarray(ray_ends, dtype=np.float64),
            np.ascontiguousarray(ray_lengths, dtype=np.float64), self.params.fuse_tolerance))
        self.forgotten += forgotten
        return forgotten

    def integrate_scan(self, scan: Any) -> int:
        """Carve a camera scan's free space, then fuse its points; return cells updated."""
        self.carve(scan.origin, scan.ray_ends, scan.ray_lengths)
        return self.integrate(scan.points)

    def integrate(self, points_world: np.ndarray) -> int:
        """Fuse one cloud of world-frame points (N, 3) [m]; return the cells updated."""
        pts = np.asarray(points_world, dtype=np.float64).reshape(-1, 3)
        pts = pts[np.isfinite(pts).all(axis=1)]
        ny, nx = self.heights.shape
        ix = np.floor((pts[:, 0] - self.origin[0]) / self.resolution).astype(np.int64)
        iy = np.floor((pts[:, 1] - self.origin[1]) / self.resolution).astype(np.int64)
        inside = (ix >= 0) & (iy >= 0) & (ix < nx) & (iy < ny)
        flat, z = iy[inside] * nx + ix[inside], pts[inside, 2]
        hole = z < self.params.hole_z
        size = ny * nx
        hole_cells = np.unique(flat[hole])
        flat, z = flat[~hole], z[~hole]
        order = np.lexsort((z, flat))
        flat, z = flat[order], z[order]
        number = np.bincount(flat, minlength=size)
        present = np.flatnonzero(number)
        first = np.concatenate(([0], np.cumsum(number[present])[:-1])).astype(np.int64)
        low = first + (number[present] - 1) // 2
        high = first + number[present] // 2
        enough = number[present] >= self.params.min_points
        seen = present[enough]
        estimate = 0.5 * (z[low] + z[high])[enough]
        # Holes seen through: only where no surface was seen in this image.
        hole_cells = hole_cells[number[hole_cells] == 0]
        heights = self.heights.reshape(-1)
        counts = self.counts.reshape(-1)
        stored = heights[seen].astype(np.float64)
        same = np.isfinite(stored) & (np.abs(estimate - stored) <= self.params.fuse_tolerance)
        n_old = np.minimum(counts[seen], self.params.fuse_count - 1)
        fused = np.where(same, (stored * n_old + estimate) / (n_old + 1), estimate)
        heights[seen] = fused.astype(np.float32)
        counts[seen] = np.where(same, n_old + 1, 1)
        heights[hole_cells] = -np.inf
        counts[hole_cells] = 1
        self.updates += 1
        return int(seen.size + hole_cells.size)

    def snapshot(self) -> MapSnapshot:
        """Immutable copy M_z^j of the current map (its arrays are read-only)."""
        heights = self.heights.copy()
        heights.setflags(write=False)
        ceiling = self.ceiling.copy()
        ceiling.setflags(write=False)
        return MapSnapshot(heights=heights, origin=self.origin.copy(),
                           resolution=self.resolution, ceiling=ceiling)
