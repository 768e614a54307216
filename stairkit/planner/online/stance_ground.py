"""The ground under the soles the robot stands on, for the on-line planner and checks.

The camera never sees the ground within about 0.45 m of the feet (the neck pitches down
0.8 rad at most: docs/online.md, "blind zone"), so cells under the soles of the stance
the robot stands in may be unknown, their height bounded only by a free-space ceiling a
few centimetres up (rays stop 3 sigma + 4 cm short of their hit). Their ground is where
the soles are. Counted at their ceiling, the first swing samples of the foot lifted from
them collided with the map for every candidate: on ``corridor_online`` (physics, 1500
iterations, footstep adjustment 0.06) three such cells at the rear edge of the right sole
(ceiling 0.049 m over floor 0) kept every step of that foot out of the tree, the tree never
grew beyond the root's children and the walk ended in the §4.5 search with no subgoal.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

import numpy as np

__all__ = ["pressed", "sole_cells", "stance_ground", "stood_on"]


def sole_cells(shape: tuple[int, ...], origin: np.ndarray, resolution: float,
               pose: np.ndarray, foot_size: tuple[float, float], margin: float) -> np.ndarray:
    """(ny, nx) mask of the cells overlapping R1's footprint at ``pose``.

    The footprint is the sole enlarged by ``margin`` [m] on every side; a cell is taken by
    the overlap rule of R1 (:func:`~stairkit.planner.kernels.known_cells.footstep_height`:
    its centre within half a cell, measured along the footprint's axes, of the footprint).
    The half cell diagonal used before took cells a few millimetres beyond that: on
    ``stairs_small`` (physics, 1500 iterations, adjustment 0.06) the unseen cells past a
    tread's edge in front of the support sole's toe were set to the tread's height, and
    the next footstep, turned on the same spot, covered them and broke R1 at its landing.

    Args:
        shape: Map shape (ny, nx).
        origin: Grid corner (x, y) [m].
        resolution: Cell side [m].
        pose: Sole (x, y, z, yaw) [m, rad].
        foot_size: Sole (length, width) [m].
        margin: Footprint margin [m].
    """
    ny, nx = shape
    xs = origin[0] + (np.arange(nx) + 0.5) * resolution
    ys = origin[1] + (np.arange(ny) + 0.5) * resolution
    dx, dy = xs[None, :] - pose[0], ys[:, None] - pose[1]
    c, s = np.cos(pose[3]), np.sin(pose[3])
    half_length, half_width = 0.5 * foot_size[0] + margin, 0.5 * foot_size[1] + margin
    half = 0.5 * resolution
    ext_x = half_length * abs(c) + half_width * abs(s) + half
    ext_y = half_length * abs(s) + half_width * abs(c) + half
    slack = half * (abs(c) + abs(s))
    along, across = c * dx + s * dy, -s * dx + c * dy
    return ((np.abs(dx) < ext_x) & (np.abs(dy) < ext_y)
            & (np.abs(along) < half_length + slack) & (np.abs(across) < half_width + slack))


def stood_on(heights: np.ndarray, origin: np.ndarray, resolution: float,
             soles: Iterable[np.ndarray], foot_size: tuple[float, float],
             margin: float) -> np.ndarray:
    """``heights`` with the unknown cells under the ``soles`` stood on at their sole's z.

    Args:
        heights: (ny, nx) map [m] (NaN: unknown).
        origin: Grid corner (x, y) [m].
        resolution: Cell side [m].
        soles: Poses (x, y, z, yaw) of the soles the robot stands on [m, rad].
        foot_size: Sole (length, width) [m].
        margin: Footprint margin [m].

    Returns:
        A float32 copy; known cells unchanged.
    """
    return _set_under_soles(heights, origin, resolution, soles, foot_size, margin,
                            lambda cells, z: np.isnan(cells))


def pressed(heights: np.ndarray, origin: np.ndarray, resolution: float,
            soles: Iterable[np.ndarray], foot_size: tuple[float, float],
            margin: float) -> np.ndarray:
    """``heights`` with R1's cells under ``soles`` at most at their sole's z.

    Nothing stands above a sole the robot stands on.

    For the swing test: R1 held for those cells at the sole's landing (within z-bar),
    and the swing test keeps the top edges of risers at their mapped height
    (:func:`~stairkit.planner.online.edges.edge_mask`), so a sole standing on one, mapped
    a millimetre above the sole's z (noise), would otherwise fail every first swing
    sample of its foot.

    Args:
        heights: (ny, nx) map [m] (NaN: unknown).
        origin: Grid corner (x, y) [m].
        resolution: Cell side [m].
        soles: Poses (x, y, z, yaw) of the soles the robot stands on [m, rad].
        foot_size: Sole (length, width) [m].
        margin: Footprint margin [m].

    Returns:
        A float32 copy; unknown cells unchanged.
    """
    return _set_under_soles(heights, origin, resolution, soles, foot_size, margin,
                            lambda cells, z: cells > z)


def _set_under_soles(heights: np.ndarray, origin: np.ndarray, resolution: float,
                     soles: Iterable[np.ndarray], foot_size: tuple[float, float],
                     margin: float, pick: Callable[[np.ndarray, np.float32], np.ndarray]
                     ) -> np.ndarray:
    """A float32 copy of ``heights``, its cells under each sole that ``pick`` selects at z.

    Soles are applied one after the other; ``pick(heights, z)`` gives the cells of the map
    so far to set to the sole's z [m] (NaN comparisons are quiet).
    """
    out = np.array(heights, dtype=np.float32)
    origin = np.asarray(origin, dtype=np.float64)
    for pose in soles:
        pose = np.asarray(pose, dtype=np.float64)
        z = np.float32(pose[2])
        under = sole_cells(out.shape, origin, resolution, pose, foot_size, margin)
        with np.errstate(invalid="ignore"):
            under &= pick(out, z)
        out[under] = z
    return out


def stance_ground(heights: np.ndarray, origin: np.ndarray, resolution: float,
                  soles: Iterable[np.ndarray], foot_size: tuple[float, float],
                  margin: float) -> tuple[np.ndarray, np.ndarray]:
    """The map under the stance's soles, for the swing test and for R1.

    Args:
        heights: (ny, nx) map [m] (NaN: unknown).
        origin: Grid corner (x, y) [m].
        resolution: Cell side [m].
        soles: Poses (x, y, z, yaw) of the soles the robot stands on [m, rad].
        foot_size: Sole (length, width) [m].
        margin: Footprint margin [m] (R1's cells).

    Returns:
        (swing, footing): for the swing test, the unknown cells within half a cell more than
        R1's cells stood on (:func:`stood_on`) and R1's cells pressed to at most their
        sole's z (:func:`pressed`); for R1, the unknown cells of R1's footprint stood on.
    """
    soles = [np.asarray(pose, dtype=np.float64) for pose in soles]
    swing = pressed(stood_on(heights, origin, resolution, soles, foot_size,
                             margin + 0.5 * resolution),
                    origin, resolution, soles, foot_size, margin)
    return swing, stood_on(heights, origin, resolution, soles, foot_size, margin)
