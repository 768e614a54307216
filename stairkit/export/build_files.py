"""The five files of ``stairkit build`` (contract §3).

``elevation.npz``, ``clearance.npz``, ``scene.xml``, ``elevation.png`` and ``terrain.ply``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from stairkit.export.atomic import AtomicOutput
from stairkit.export.plot_map import plot_elevation_png
from stairkit.export.ply import PlyStream
from stairkit.scene import HeightColors, Scene

__all__ = [
    "BUILD_FILES", "BuildSummary", "terrain_points", "write_terrain_ply", "write_build_files",
]

#: Files written by ``stairkit build``, in writing order (the data files first, the picture
#: last).
BUILD_FILES = ("elevation.npz", "clearance.npz", "scene.xml", "terrain.ply", "elevation.png")


@dataclass(frozen=True)
class BuildSummary:
    """What a build produced.

    Attributes:
        nx: Cells along x.
        ny: Cells along y.
        n_finite: Finite cells (PLY points).
        n_heights: Distinct finite heights.
        n_boxes: Terrain boxes of the scene.
        seconds: Wall time spent writing each file [s], by file name.
    """

    nx: int
    ny: int
    n_finite: int
    n_heights: int
    n_boxes: int
    seconds: dict[str, float] = field(default_factory=dict)


def _cell_palette(levels: HeightColors) -> tuple[np.ndarray, np.ndarray]:
    return levels.levels, levels.rgb_uint8(levels.levels)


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
    colours = HeightColors(np.unique(z).astype(np.float64)) if levels is None else levels
    values, palette = _cell_palette(colours)
    # Colour the few distinct heights, then gather: no colormap call per point.
    index = np.clip(np.searchsorted(values.astype(z.dtype), z), 0, max(values.size - 1, 0))
    return points, palette[index]


def write_terrain_ply(
    path: Path | str, heights: np.ndarray, origin: tuple[float, float], resolution: float,
    levels: HeightColors, rows_per_chunk: int = 256,
) -> int:
    """Stream ``terrain.ply``: the points of :func:`terrain_points`, a block of rows at a time.

    Memory stays at one block of rows whatever the map size.

    Returns:
        The number of points written (finite cells).
    """
    heights = np.asarray(heights)
    n_points = int(np.count_nonzero(np.isfinite(heights)))
    values, palette = _cell_palette(levels)
    with PlyStream(path, n_points, np.float32, True) as ply:
        for start in range(0, heights.shape[0], rows_per_chunk):
            block = heights[start:start + rows_per_chunk]
            iy, ix = np.nonzero(np.isfinite(block))
            z = block[iy, ix]
            points = np.empty((iy.size, 3), dtype=np.float32)
            points[:, 0] = origin[0] + (ix + 0.5) * resolution
            points[:, 1] = origin[1] + (iy + start + 0.5) * resolution
            points[:, 2] = z
            index = np.clip(np.searchsorted(values.astype(z.dtype), z), 0,
                            max(values.size - 1, 0))
            ply.write(points, palette[index])
    return n_points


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
    seconds: dict[str, float] = {}
    clock = time.perf_counter()

    def lap(name: str) -> None:
        nonlocal clock
        now = time.perf_counter()
        seconds[name] = now - clock
        clock = now

    emap.save_npz(out.path("elevation.npz"))
    lap("elevation.npz")
    clearance.save_npz(out.path("clearance.npz"))
    lap("clearance.npz")
    out.path("scene.xml").write_text(scene.xml, encoding="utf-8")
    lap("scene.xml")
    levels = HeightColors(np.asarray(scene.levels, dtype=np.float64))
    n_points = write_terrain_ply(out.path("terrain.ply"), heights, origin, resolution, levels)
    lap("terrain.ply")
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
        levels=levels, patches=world.patches,
    )
    lap("elevation.png")
    return BuildSummary(
        nx=heights.shape[1], ny=heights.shape[0], n_finite=n_points,
        n_heights=int(levels.levels.size), n_boxes=scene.n_boxes, seconds=seconds,
    )
