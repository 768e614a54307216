"""The five files of ``stairkit build`` (contract §3).

``elevation.npz``, ``clearance.npz``, ``scene.xml``, ``elevation.png`` and ``terrain.ply``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from stairkit.export.atomic import AtomicOutput
from stairkit.export.plot_map import plot_elevation_png
from stairkit.export.ply import write_point_cloud_ply
from stairkit.scene import HeightColors, Scene

__all__ = ["BUILD_FILES", "BuildSummary", "terrain_points", "write_build_files"]

#: Files written by ``stairkit build``, in writing order.
BUILD_FILES = ("elevation.npz", "clearance.npz", "scene.xml", "elevation.png", "terrain.ply")


@dataclass(frozen=True)
class BuildSummary:
    """What a build produced.

    Attributes:
        nx: Cells along x.
        ny: Cells along y.
        n_finite: Finite cells (PLY points).
        n_heights: Distinct finite heights.
        n_boxes: Terrain boxes of the scene.
    """

    nx: int
    ny: int
    n_finite: int
    n_heights: int
    n_boxes: int


def terrain_points(
    heights: np.ndarray, origin: tuple[float, float], resolution: float,
    levels: HeightColors | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """One point per finite cell at (centre x, centre y, height), with its height colour.

    Args:
        heights: Elevation grid (ny, nx), row iy is y [m].
        origin: ``(xmin, ymin)`` [m].
        resolution: Cell size [m].
        levels: The map's colour scale (from the distinct finite heights if ``None``).

    Returns:
        ``(points float32 (n, 3) [m], colours uint8 (n, 3))`` in row-major cell order.
    """
    iy, ix = np.nonzero(np.isfinite(heights))
    z = heights[iy, ix]
    points = np.empty((iy.size, 3), dtype=np.float32)
    points[:, 0] = origin[0] + (ix + 0.5) * resolution
    points[:, 1] = origin[1] + (iy + 0.5) * resolution
    points[:, 2] = z
    del iy, ix
    # Colour the few distinct heights, then gather: no colormap call per point.
    colours = HeightColors(np.unique(z).astype(np.float64)) if levels is None else levels
    palette = colours.rgb_uint8(colours.levels)
    index = np.clip(np.searchsorted(colours.levels.astype(z.dtype), z), 0,
                    max(colours.levels.size - 1, 0))
    return points, palette[index]


def write_build_files(
    out: AtomicOutput, world: Any, robot: Any, emap: Any, clearance: Any, scene: Scene
) -> BuildSummary:
    """Write the five build files into an atomic output.

    Args:
        out: The open :class:`AtomicOutput`.
        world: The :class:`~stairkit.world.World` (name, start, goal).
        robot: The :class:`~stairkit.robot.Robot` (foot size), or ``None``.
        emap: Its :class:`~stairkit.maps.ElevationMap` (``save_npz``).
        clearance: Its :class:`~stairkit.maps.ClearanceMap` (``save_npz``, ``clearance``).
        scene: The built :class:`~stairkit.scene.Scene`.

    Returns:
        A :class:`BuildSummary`.
    """
    heights = np.asarray(emap.heights)
    origin = (float(emap.origin[0]), float(emap.origin[1]))
    resolution = float(emap.resolution)
    emap.save_npz(out.path("elevation.npz"))
    clearance.save_npz(out.path("clearance.npz"))
    out.path("scene.xml").write_text(scene.xml, encoding="utf-8")
    levels = HeightColors(np.asarray(scene.levels, dtype=np.float64))
    feet = None
    support = None
    if scene.feet is not None:
        feet = {"left": scene.feet.left, "right": scene.feet.right}
        support = scene.feet.support
    else:
        feet = {"left": tuple(world.start.left), "right": tuple(world.start.right)}
        support = world.start.support
    plot_elevation_png(
        out.path("elevation.png"), heights, origin, resolution,
        clearance=np.asarray(clearance.clearance), feet=feet, support=support,
        foot_size=tuple(robot.foot_size) if robot is not None else (0.25, 0.13),
        goal=(tuple(world.goal.center), float(world.goal.radius)), title=str(world.name),
        levels=levels,
    )
    points, colours = terrain_points(heights, origin, resolution, levels)
    write_point_cloud_ply(out.path("terrain.ply"), points, colours)
    return BuildSummary(
        nx=heights.shape[1], ny=heights.shape[0], n_finite=int(points.shape[0]),
        n_heights=int(levels.levels.size), n_boxes=scene.n_boxes,
    )
