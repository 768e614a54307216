"""Vertical ray casts onto a compiled scene's terrain (checks that a scene equals its map)."""

from __future__ import annotations

import mujoco
import numpy as np

from stairkit.scene.mjcf import TERRAIN_GROUP

__all__ = ["cast_terrain_heights"]


def cast_terrain_heights(
    model: mujoco.MjModel,
    origin: tuple[float, float],
    resolution: float,
    shape: tuple[int, int],
    z_from: float,
) -> np.ndarray:
    """Cast a vertical ray down at every cell centre and return the heights hit.

    Only geoms of group :data:`~stairkit.scene.mjcf.TERRAIN_GROUP` are hit, so the robot
    does not shadow the terrain.

    Args:
        model: A compiled scene.
        origin: ``(xmin, ymin)`` of the map [m].
        resolution: Cell size [m].
        shape: Map shape ``(ny, nx)``.
        z_from: Height the rays start from; above every terrain geom [m].

    Returns:
        float64 (ny, nx): the height of the first terrain surface below ``z_from`` at each
        cell centre [m], ``-inf`` where the ray hits nothing.
    """
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    groups = np.zeros(6, dtype=np.uint8)
    groups[TERRAIN_GROUP] = 1
    geom = np.zeros(1, dtype=np.int32)
    point = np.zeros(3)
    down = np.array([0.0, 0.0, -1.0])
    ny, nx = shape
    hits = np.empty(shape, dtype=np.float64)
    for iy in range(ny):
        point[1] = origin[1] + (iy + 0.5) * resolution
        for ix in range(nx):
            point[0] = origin[0] + (ix + 0.5) * resolution
            point[2] = z_from
            distance = mujoco.mj_ray(model, data, point, down, groups, 1, -1, geom)
            hits[iy, ix] = z_from - distance if distance >= 0.0 else -np.inf
    return hits
