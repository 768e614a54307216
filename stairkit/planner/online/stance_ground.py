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

from collections.abc import Iterable

import numpy as np

__all__ = ["sole_cells", "stood_on"]


def sole_cells(shape: tuple[int, ...], origin: np.ndarray, resolution: float,
               pose: np.ndarray, foot_size: tuple[float, float], margin: float) -> np.ndarray:
    """(ny, nx) mask of the cells that may overlap R1's footprint at ``pose``.

    The footprint is the sole enlarged by ``margin`` [m] on every side; a cell is taken
    when its centre lies within half a cell diagonal of it.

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
    along, across = c * dx + s * dy, -s * dx + c * dy
    reach = margin + resolution * np.sqrt(0.5)
    return ((np.abs(along) <= 0.5 * foot_size[0] + reach)
            & (np.abs(across) <= 0.5 * foot_size[1] + reach))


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
    out = np.array(heights, dtype=np.float32)
    origin = np.asarray(origin, dtype=np.float64)
    for pose in soles:
        pose = np.asarray(pose, dtype=np.float64)
        under = sole_cells(out.shape, origin, resolution, pose, foot_size, margin) \
            & np.isnan(out)
        out[under] = np.float32(pose[2])
    return out
