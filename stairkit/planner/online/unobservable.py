"""Frontier ground the camera does not map from where the robot stands (V_fron, §4.3).

V_fron of eq. (24) holds the vertices with a child whose support z is unspecified: the
robot walks there and looks at the subgoal (§4.4) so that the unknown ground beside it
gets mapped. Ground within about 0.45 m of the feet is never in the image (the neck
pitches down 0.8 rad at most: docs/online.md, "blind zone"), so unknown cells close to a
stance that the camera did not see on the way there stay unknown while the robot stands
beside them, and a frontier vertex next to them stays the best by eq. (24) for ever:
measured on ``corridor_online`` (physics, 1500 iterations, adjustment 0.06, main 003fd59),
149 of 200 steps paced with 1-3-step frontier plans beside a strip of unknown floor at
the end of the dead-end room's west wall, 0.3 m from the feet.

:class:`FrontierViews` counts, per cell, the *views* of unknown frontier ground from close
by: every invocation whose plan ends at a frontier vertex adds one to the unknown cells
under the footprints of the tree's unknown children (the frontier ground of V_fron) that
lie within ``radius`` of the root stance's midpoint and in front of it (the half plane the
gaze reaches; the robot turns for what lies behind). Counting only the cells of v*'s own
children was measured too slow: a 0.3 x 0.12 m patch beside the stance stayed a frontier
after 5 invocations from that stance (each v* covered another part of it).

A cell counted ``views`` times and still unknown is *unobservable from there*: a child
whose unknown cells are all unobservable no longer puts its parent in V_fron. A cell whose
known state changes (seen, or forgotten by free space: an obstacle moved) starts counting
again.

Such cells are *hidden*: the robot must step back to see them
(:mod:`~stairkit.planner.online.viewing`). :meth:`FrontierViews.hidden` gives them, less
those already looked at ``views`` times from a viewing stance
(:meth:`FrontierViews.record_afar`) without being mapped: those are given up until their
state changes.
"""

from __future__ import annotations

import numpy as np

__all__ = ["FrontierViews"]


class FrontierViews:
    """Per-cell views of unknown frontier ground from close by.

    Args:
        shape: Map shape (ny, nx).
        origin: Grid corner (x, y) [m].
        resolution: Cell side [m].
        half_size: Half (length, width) of the footprint whose cells are counted [m].
        views: Views after which an unknown cell is unobservable (0: never).
        radius: Largest distance from the root stance's midpoint of a counted cell [m].
    """

    def __init__(self, shape: tuple[int, int], origin: tuple[float, float], resolution: float,
                 half_size: tuple[float, float], views: int, radius: float) -> None:
        self.shape = (int(shape[0]), int(shape[1]))
        self.origin = np.asarray(origin, dtype=np.float64).reshape(2)
        self.resolution = float(resolution)
        self.views = int(views)
        self.radius = float(radius)
        self.counts = np.zeros(self.shape, dtype=np.int32)
        #: Invocations rooted at a viewing stance of the cell while it stayed unknown.
        self.afar = np.zeros(self.shape, dtype=np.int32)
        self._unknown: np.ndarray | None = None
        # Footprint sample offsets (along, across) at cell spacing, edges included [m].
        along = np.linspace(-half_size[0], half_size[0],
                            max(2, int(np.ceil(2 * half_size[0] / resolution)) + 1))
        across = np.linspace(-half_size[1], half_size[1],
                             max(2, int(np.ceil(2 * half_size[1] / resolution)) + 1))
        a, c = np.meshgrid(along, across, indexing="ij")
        self._offsets = np.stack([a.ravel(), c.ravel()], axis=1)

    def refresh(self, unknown: np.ndarray) -> None:
        """Take the invocation's unknown mask; cells whose state changed count from 0.

        Args:
            unknown: (ny, nx) cells of unspecified height as the footstep rule reads them.
        """
        unknown = np.asarray(unknown, dtype=bool)
        if self._unknown is not None:
            changed = unknown != self._unknown
            self.counts[changed] = 0
            self.afar[changed] = 0
        self._unknown = unknown.copy()

    def cells(self, poses: np.ndarray) -> np.ndarray:
        """(k, P) flat cell indices of the footprint samples of ``poses`` (-1: off the map).

        Args:
            poses: (k, 4) support footsteps (x, y, z, yaw) [m, rad].
        """
        poses = np.asarray(poses, dtype=np.float64).reshape(-1, 4)
        cos, sin = np.cos(poses[:, 3])[:, None], np.sin(poses[:, 3])[:, None]
        u, v = self._offsets[None, :, 0], self._offsets[None, :, 1]
        x = poses[:, 0:1] + cos * u - sin * v
        y = poses[:, 1:2] + sin * u + cos * v
        ix = np.floor((x - self.origin[0]) / self.resolution).astype(np.int64)
        iy = np.floor((y - self.origin[1]) / self.resolution).astype(np.int64)
        ny, nx = self.shape
        inside = (ix >= 0) & (iy >= 0) & (ix < nx) & (iy < ny)
        return np.where(inside, iy * nx + ix, -1)

    def observable(self, poses: np.ndarray) -> np.ndarray:
        """(k,) whether each unknown child at ``poses`` has an unknown cell still observable.

        Children off the counted ground (no unknown sample: e.g. a drop cell read at its
        lower surface) stay observable.
        """
        poses = np.asarray(poses, dtype=np.float64).reshape(-1, 4)
        if self.views <= 0 or self._unknown is None or len(poses) == 0:
            return np.ones(len(poses), dtype=bool)
        cells = self.cells(poses)
        valid = cells >= 0
        flat = np.where(valid, cells, 0)
        unknown = self._unknown.reshape(-1)[flat] & valid
        fresh = unknown & (self.counts.reshape(-1)[flat] < self.views)
        return fresh.any(axis=1) | ~unknown.any(axis=1)

    def hidden(self, poses: np.ndarray) -> np.ndarray:
        """Flat indices of the hidden cells under ``poses``, each once.

        A hidden cell is unknown, was viewed ``views`` times from close by, and was not
        yet looked at ``views`` times from a viewing stance (:meth:`record_afar`).

        Args:
            poses: (k, 4) unknown children (supports) [m, rad].
        """
        poses = np.asarray(poses, dtype=np.float64).reshape(-1, 4)
        if self.views <= 0 or self._unknown is None or len(poses) == 0:
            return np.zeros(0, dtype=np.int64)
        cells = np.unique(self.cells(poses))
        cells = cells[cells >= 0]
        keep = (self._unknown.reshape(-1)[cells] & (self.counts.reshape(-1)[cells] >= self.views)
                & (self.afar.reshape(-1)[cells] < self.views))
        return cells[keep].astype(np.int64)

    def unobservable_mask(self) -> np.ndarray:
        """(ny, nx) unknown cells viewed ``views`` times from close by; none if ``views`` is 0.

        The cost-to-go field's obstacles (:mod:`~stairkit.planner.online.cost_to_go`).
        """
        if self.views <= 0 or self._unknown is None:
            return np.zeros(self.shape, dtype=bool)
        return self._unknown & (self.counts >= self.views)

    def record_afar(self, cells: np.ndarray) -> None:
        """One look at hidden ``cells`` (flat indices) from a viewing stance."""
        self.afar.reshape(-1)[np.asarray(cells, dtype=np.int64)] += 1

    def centres(self, cells: np.ndarray) -> np.ndarray:
        """(k, 2) centres (x, y) of flat cell indices [m]."""
        cells = np.asarray(cells, dtype=np.int64)
        nx = self.shape[1]
        return np.stack([self.origin[0] + (cells % nx + 0.5) * self.resolution,
                         self.origin[1] + (cells // nx + 0.5) * self.resolution], axis=1)

    def record(self, poses: np.ndarray, stance: tuple[np.ndarray, np.ndarray]) -> int:
        """One view of the unknown cells under ``poses`` near and in front of ``stance``.

        Args:
            poses: (k, 4) the tree's unknown children (supports).
            stance: The root stance (swing, support) footsteps [m, rad].

        Returns:
            The number of cells counted.
        """
        if self.views <= 0 or self._unknown is None or len(poses) == 0:
            return 0
        cells = np.unique(self.cells(poses))
        cells = cells[cells >= 0]
        cells = cells[self._unknown.reshape(-1)[cells]]
        ny, nx = self.shape
        x = self.origin[0] + (cells % nx + 0.5) * self.resolution
        y = self.origin[1] + (cells // nx + 0.5) * self.resolution
        swing, support = (np.asarray(f, dtype=np.float64) for f in stance)
        mid = 0.5 * (swing[:2] + support[:2])
        dx, dy = x - mid[0], y - mid[1]
        ahead = dx * np.cos(support[3]) + dy * np.sin(support[3]) >= 0.0
        near = dx * dx + dy * dy <= self.radius**2
        counted = cells[near & ahead]
        self.counts.reshape(-1)[counted] += 1
        return int(counted.size)
