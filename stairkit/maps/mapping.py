"""Incremental elevation mapping with uncertainty from depth images (paper §4.2).

:class:`ElevationMapper` keeps a global map on the world's grid: per cell a height
estimate and its variance (elevation mapping for legged robots, Fankhauser et al. 2014).
It starts unknown except for the "limited exogenous knowledge" the caller seeds with
:meth:`ElevationMapper.seed` (the ground around the start feet). Each
:meth:`ElevationMapper.integrate` call is one depth image:

1. points are binned into cells and sorted by (cell, z) in one ``np.lexsort``;
2. a cell's measurement is the median of its points (a tread cell holding an edge gets
   the surface covering most of it; points spilled across the edge by noise do not move
   it), and only with at least ``min_points`` points; its variance is the median's,
   ``pi/2 * mean(sigma_z^2) / n``, from each point's vertical variance (the camera's
   range-dependent noise model projected on the vertical,
   :meth:`~stairkit.sim.rgbd.DepthCamera.scan`), plus ``measurement_sigma^2`` (what the
   median of one image cannot resolve: sub-cell structure, edges);
3. points below ``hole_z`` (the scene's deep floor) mark their cell a hole (``-inf``);
4. fusion (:func:`~stairkit.maps.fusion.fuse_cells`): a measurement within ``gate``
   standard deviations is fused by the scalar Kalman update, a higher one replaces the
   estimate (an obstacle appeared), a lower one is an outlier until ``outlier_count`` of
   them in a row replace it (the surface went away).

Before the points, :meth:`ElevationMapper.integrate_scan` carves the free space of the
image's rays (:mod:`~stairkit.maps.free_space`): cells under a ray get a *ceiling* (an
upper bound of their height, which lets the planner use unseen cells in the occlusion
shadow behind a step down), and a stored height a ray passed below by more than
``forget_tolerance`` is forgotten: moving obstacles are forgotten by evidence, even where
their old place is not seen directly.
Points on steep faces bound their cells' heights from below (:meth:`integrate_faces`).

:meth:`ElevationMapper.snapshot` returns the immutable copy M_z^j given to the planner: a
cell is *known* there only when its standard deviation is at most ``known_sigma``.
:func:`map_quality` counts the known cells that are wrong against the true map.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from stairkit.errors import MapError
from stairkit.maps.elevation import ElevationMap
from stairkit.maps.free_space import carve_rays
from stairkit.maps.fusion import fuse_cells
from stairkit.maps.spill import SPILL_REACH, agrees_along_ray, own_points
from stairkit.robot.online_params import MappingParams

__all__ = ["MappingParams", "ElevationMapper", "MapSnapshot", "MapQuality", "map_quality"]

#: Efficiency of the median against the mean for Gaussian samples (variance ratio).
MEDIAN_VARIANCE = math.pi / 2.0


@dataclass(frozen=True, eq=False)
class MapSnapshot(ElevationMap):
    """An immutable map M_z^j with the free-space ceilings and variances of its cells.

    Attributes:
        ceiling: (ny, nx) float32 upper bound of each cell's height from the free space
            along camera rays [m] (``inf``: no ray passed over the cell).
        variance: (ny, nx) float32 variance of each cell's height [m^2] (``inf``:
            unknown; heights of cells not confident enough are NaN).
        faces: (ny, nx) float32 lower bound of each cell's height from the points seen
            on steep faces in it (walls, crates' sides, risers) [m] (NaN: none).
    """

    ceiling: np.ndarray | None = None
    variance: np.ndarray | None = None
    faces: np.ndarray | None = None


@dataclass(frozen=True)
class MapQuality:
    """A reconstructed map against the true one.

    Attributes:
        cells: Cells of the grid.
        known: Known cells (finite height or hole).
        wrong: Known cells farther than the tolerance from the truth (or hole vs surface).
        max_error: Largest error of a known finite cell [m] (0 when none).
        wrong_at_edges: Wrong cells next to an edge of the true map (one of their eight
            neighbours differs from them by more than the tolerance): the cell straddles
            a wall's, a crate's or a tread's edge, whose points of both sides fall in it.
    """

    cells: int
    known: int
    wrong: int
    max_error: float
    wrong_at_edges: int = 0

    @property
    def known_fraction(self) -> float:
        """Fraction of the cells that are known."""
        return self.known / self.cells if self.cells else 0.0


def map_quality(heights: np.ndarray, truth: np.ndarray, tolerance: float = 0.02) -> MapQuality:
    """Count the known cells of ``heights`` wrong by more than ``tolerance`` [m] vs ``truth``."""
    heights = np.asarray(heights, dtype=np.float64)
    truth = np.asarray(truth, dtype=np.float64)
    known = ~np.isnan(heights)
    both = known & np.isfinite(heights) & np.isfinite(truth)
    with np.errstate(invalid="ignore"):
        error = np.where(both, np.abs(heights - truth), 0.0)
    wrong = (error > tolerance) | (known & (np.isinf(heights) != np.isinf(truth)))
    return MapQuality(cells=int(heights.size), known=int(known.sum()), wrong=int(wrong.sum()),
                      max_error=float(error.max()) if both.any() else 0.0,
                      wrong_at_edges=int((wrong & _at_edges(truth, tolerance)).sum()))


def _at_edges(truth: np.ndarray, tolerance: float) -> np.ndarray:
    """(ny, nx) mask of the cells one of whose eight neighbours differs by > ``tolerance``."""
    filled = np.where(np.isfinite(truth), truth, -1e3)
    padded = np.pad(filled, 1, mode="edge")
    ny, nx = truth.shape
    edge = np.zeros(truth.shape, dtype=bool)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            if dy or dx:
                edge |= np.abs(padded[1 + dy:1 + dy + ny, 1 + dx:1 + dx + nx] - filled) > tolerance
    return edge


class ElevationMapper:
    """Global elevation map with per-cell variance, built from point clouds.

    Args:
        origin: Grid corner (xmin, ymin) [m].
        shape: Grid shape (ny, nx).
        resolution: Cell side [m].
        params: Mapper parameters.

    Attributes:
        heights: (ny, nx) float32 estimates [m] (NaN unknown, -inf hole).
        variance: (ny, nx) float32 variances [m^2] (``inf`` unknown).
        misses: (ny, nx) int32 lower outliers in a row.
        ceiling: (ny, nx) float32 free-space upper bounds [m].
        faces: (ny, nx) float32 lower bounds from points on steep faces [m] (NaN: none).
    """

    def __init__(self, origin: tuple[float, float], shape: tuple[int, int], resolution: float,
                 params: MappingParams | None = None) -> None:
        self.origin = np.asarray(origin, dtype=np.float64).reshape(2)
        self.resolution = float(resolution)
        self.params = params or MappingParams()
        self.heights = np.full(shape, np.nan, dtype=np.float32)
        self.variance = np.full(shape, np.inf, dtype=np.float32)
        self.misses = np.zeros(shape, dtype=np.int32)
        self.ceiling = np.full(shape, np.inf, dtype=np.float32)
        self.faces = np.full(shape, np.nan, dtype=np.float32)
        self._scratch = np.full(shape, np.inf, dtype=np.float32)
        self.updates = 0
        self.forgotten = 0
        self.rejected = 0
        self.spilled = 0

    @property
    def known(self) -> np.ndarray:
        """(ny, nx) mask of the cells confident enough to be known."""
        return ~np.isnan(self.heights) & (self.variance <= np.float32(
            self.params.known_sigma**2))

    @property
    def known_fraction(self) -> float:
        """Fraction of cells whose height is known (finite or hole)."""
        return float(np.mean(self.known))

    def seed(self, truth: ElevationMap, centres: np.ndarray, radius: float) -> None:
        """Copy ``truth`` into the cells within ``radius`` of any of ``centres`` (x, y).

        The seeded cells get the variance of one cell measurement (``measurement_sigma``).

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
        self.variance[near] = np.float32(self.params.measurement_sigma**2)
        self.misses[near] = 0

    def carve(self, origin: np.ndarray, ray_ends: np.ndarray, ray_lengths: np.ndarray) -> int:
        """Free space along rays (:func:`~stairkit.maps.free_space.carve_rays`).

        Returns:
            The number of stored heights forgotten (a ray passed below them).
        """
        before = np.isnan(self.heights)
        forgotten = int(carve_rays(
            self.ceiling, self.heights, float(self.origin[0]), float(self.origin[1]),
            self.resolution, np.asarray(origin, dtype=np.float64),
            np.ascontiguousarray(ray_ends, dtype=np.float64),
            np.ascontiguousarray(ray_lengths, dtype=np.float64), self.params.forget_tolerance))
        if forgotten:
            gone = np.isnan(self.heights) & ~before
            self.variance[gone] = np.inf
            self.misses[gone] = 0
        self.forgotten += forgotten
        # Face bounds a ray passed below are gone too (a crate or a door moved away).
        carve_rays(self._scratch, self.faces, float(self.origin[0]), float(self.origin[1]),
                   self.resolution, np.asarray(origin, dtype=np.float64),
                   np.ascontiguousarray(ray_ends, dtype=np.float64),
                   np.ascontiguousarray(ray_lengths, dtype=np.float64),
                   self.params.forget_tolerance)
        return forgotten

    def integrate_scan(self, scan: Any) -> int:
        """Carve a camera scan's free space, then fuse its points; return cells measured.

        The scan's points on steep faces (``scan.faces``) raise the cells' face bounds
        (:meth:`integrate_faces`).
        """
        self.carve(scan.origin, scan.ray_ends, scan.ray_lengths)
        faces = getattr(scan, "faces", None)
        if faces is not None:
            self.integrate_faces(faces)
        return self.integrate(scan.points, getattr(scan, "variances", None),
                              getattr(scan, "horizontal", None), getattr(scan, "origin", None))

    def integrate_faces(self, points_world: np.ndarray) -> int:
        """Raise the face bounds with points seen on steep faces (N, 3) [m].

        A wall seen from the side, not from above, is still an obstacle: each of its
        points lies at or below the top of its cell, so the second highest of a cell's
        points in one image (one stray point does not count; at least ``min_points``)
        is a lower bound of the cell's height. The bound only grows, until a free-space
        ray passes below it (:meth:`carve`). Points below ``hole_z`` count nothing.

        Returns:
            The number of cells whose bound was raised.
        """
        pts = np.asarray(points_world, dtype=np.float64).reshape(-1, 3)
        pts = pts[np.isfinite(pts).all(axis=1) & (pts[:, 2] >= self.params.hole_z)]
        ny, nx = self.faces.shape
        ix = np.floor((pts[:, 0] - self.origin[0]) / self.resolution).astype(np.int64)
        iy = np.floor((pts[:, 1] - self.origin[1]) / self.resolution).astype(np.int64)
        inside = (ix >= 0) & (iy >= 0) & (ix < nx) & (iy < ny)
        flat, z = iy[inside] * nx + ix[inside], pts[inside, 2]
        if flat.size == 0:
            return 0
        order = np.lexsort((z, flat))
        flat, z = flat[order], z[order]
        number = np.bincount(flat, minlength=ny * nx)
        present = np.flatnonzero(number >= max(self.params.min_points, 2))
        last = np.cumsum(number)[present] - 1
        bound = z[last - 1].astype(np.float32)
        faces = self.faces.reshape(-1)
        raised = ~(faces[present] >= bound)
        faces[present[raised]] = bound[raised]
        return int(raised.sum())

    def measure(self, points_world: np.ndarray, variances: np.ndarray | None = None,
                horizontal: np.ndarray | None = None, camera: np.ndarray | None = None
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Cell measurements of one cloud: (cells, z, variance, hole cells), flat indices.

        With ``horizontal`` and ``camera`` a cell is measured from its *own* points only
        (:func:`~stairkit.maps.spill.own_points`: the noise along a point's ray cannot
        have brought it from a neighbouring cell), and a cell with fewer than
        ``min_points`` own points only when its two neighbours along the ray from the
        camera are measured within ``spill_tolerance`` of it
        (:func:`~stairkit.maps.spill.agrees_along_ray`): points spilled over a step
        down into its occlusion shadow, or onto the cell in front of a riser, then make no
        measurement (the cell stays as it was, unknown if never seen closer).

        Args:
            points_world: (N, 3) world-frame points [m].
            variances: (N,) vertical variance of each point [m^2]; None: ``default_sigma``.
            horizontal: (N,) horizontal variance of each point along its ray [m^2]; None:
                every point is its cell's own.
            camera: (3,) camera position of the image [m] (with ``horizontal``).
        """
        pts = np.asarray(points_world, dtype=np.float64).reshape(-1, 3)
        var = (np.full(len(pts), self.params.default_sigma**2) if variances is None
               else np.asarray(variances, dtype=np.float64).reshape(-1))
        spill = (horizontal is not None and camera is not None
                 and self.params.spill_sigmas > 0)
        hvar = (np.asarray(horizontal, dtype=np.float64).reshape(-1) if spill
                else np.zeros(len(pts)))
        ok = np.isfinite(pts).all(axis=1) & np.isfinite(var) & np.isfinite(hvar)
        pts, var, hvar = pts[ok], var[ok], hvar[ok]
        ny, nx = self.heights.shape
        ix = np.floor((pts[:, 0] - self.origin[0]) / self.resolution).astype(np.int64)
        iy = np.floor((pts[:, 1] - self.origin[1]) / self.resolution).astype(np.int64)
        inside = (ix >= 0) & (iy >= 0) & (ix < nx) & (iy < ny)
        flat, z, var = iy[inside] * nx + ix[inside], pts[inside, 2], var[inside]
        hole = z < self.params.hole_z
        hole_cells = np.unique(flat[hole])
        flat, z, var = flat[~hole], z[~hole], var[~hole]
        size = ny * nx
        present, n, median, r = self._medians(flat, z, var, size)
        enough = n >= self.params.min_points
        # Holes seen through: only where no surface was seen in this image.
        number = np.zeros(size, dtype=np.int64)
        number[present] = n
        hole_cells = hole_cells[number[hole_cells] == 0]
        if not spill:
            return present[enough], median[enough], r[enough], hole_cells
        xy = pts[inside][~hole, :2]
        own = own_points(xy, np.sqrt(hvar[inside][~hole]), np.asarray(camera)[:2],
                         self.origin, self.resolution, self.params.spill_sigmas)
        o_present, o_n, o_median, o_r = self._medians(flat[own], z[own], var[own], size)
        o_enough = o_n >= self.params.min_points
        # The image's measurement of each cell: from its own points where it has enough,
        # else from all its points (still to be checked against its neighbours).
        image = np.full(size, np.nan)
        image[present[enough]] = median[enough]
        rimage = np.full(size, np.nan)
        rimage[present[enough]] = r[enough]
        image[o_present[o_enough]] = o_median[o_enough]
        rimage[o_present[o_enough]] = o_r[o_enough]
        owned = np.zeros(size, dtype=bool)
        owned[o_present[o_enough]] = True
        candidates = present[enough]
        agree = agrees_along_ray(image.reshape(ny, nx), candidates, np.asarray(camera)[:2],
                                 self.origin, self.resolution, self.params.spill_tolerance,
                                 SPILL_REACH)
        cells = candidates[owned[candidates] | agree]
        self.spilled += int((~(owned[candidates] | agree)).sum())
        return cells, image[cells], rimage[cells], hole_cells

    def _medians(self, flat: np.ndarray, z: np.ndarray, var: np.ndarray, size: int
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(cells, points, median, median's variance) of the points binned in ``flat``."""
        order = np.lexsort((z, flat))
        flat, z, var = flat[order], z[order], var[order]
        number = np.bincount(flat, minlength=size)
        present = np.flatnonzero(number)
        n = number[present]
        first = np.concatenate(([0], np.cumsum(n)[:-1])).astype(np.int64)
        median = 0.5 * (z[first + (n - 1) // 2] + z[first + n // 2])
        mean_var = np.bincount(flat, weights=var, minlength=size)[present] / np.maximum(n, 1)
        r = MEDIAN_VARIANCE * mean_var / np.maximum(n, 1) + self.params.measurement_sigma**2
        return present, n, median, r

    def integrate(self, points_world: np.ndarray, variances: np.ndarray | None = None,
                  horizontal: np.ndarray | None = None,
                  camera: np.ndarray | None = None) -> int:
        """Fuse one cloud of world-frame points (N, 3) [m]; return the cells measured.

        Args:
            points_world: (N, 3) points [m].
            variances: (N,) vertical variance of each point [m^2] (None: ``default_sigma``).
            horizontal: (N,) horizontal variance of each point along its ray [m^2] (None:
                no spill test, :meth:`measure`).
            camera: (3,) camera position [m] (with ``horizontal``).
        """
        cells, z, r, hole_cells = self.measure(points_world, variances, horizontal, camera)
        p = self.params
        heights, variance = self.heights.reshape(-1), self.variance.reshape(-1)
        misses = self.misses.reshape(-1)
        self.rejected += int(fuse_cells(heights, variance, misses, cells, z, r, p.gate,
                                        p.process_sigma**2, p.outlier_count))
        heights[hole_cells] = -np.inf
        variance[hole_cells] = np.float32(p.measurement_sigma**2)
        misses[hole_cells] = 0
        self.updates += 1
        return int(cells.size + hole_cells.size)

    def snapshot(self) -> MapSnapshot:
        """Immutable copy M_z^j: heights of the known cells, NaN elsewhere (read-only)."""
        heights = np.where(self.known, self.heights, np.float32(np.nan)).astype(np.float32)
        ceiling = self.ceiling.copy()
        variance = self.variance.copy()
        faces = self.faces.copy()
        for array in (heights, ceiling, variance, faces):
            array.setflags(write=False)
        return MapSnapshot(heights=heights, origin=self.origin.copy(),
                           resolution=self.resolution, ceiling=ceiling, variance=variance,
                           faces=faces)
