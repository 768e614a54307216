"""``plan.png`` of a goal proved unreachable: where footsteps can get, drawn in milliseconds.

When the R2 reachability field (:mod:`stairkit.planner.kernels.r2_field`) proves that no
plan exists, ``stairkit plan`` exits at once and draws the proof instead of a search: a top
view of the elevation map in the height colours of every map picture, with

* the cells a footstep can be centred in after some steps (the reachable region) in full
  colour, the rest of the terrain faded, and the region's edge in orange;
* the reachable cell nearest the goal (where the region ends) as a red cross;
* holes white, hatched grey;
* the start stance's soles (left blue, right red, black outline) and the goal disc (gold).

The picture is raster (:mod:`stairkit.export.raster`, no matplotlib): about 3 pixels per
0.02 m cell, north up; its title (the command's summary) is a PNG text chunk.
:data:`LEGEND` names the colours (docs/planner.md quotes them).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from stairkit.errors import ExportError
from stairkit.export.raster import fill_convex, height_rgb, png_bytes, ring

__all__ = ["LEGEND", "MAX_PIXELS", "draw_reach"]

#: The colours of the picture.
LEGEND = {
    "reachable": "reachable region (full colour; orange edge)",
    "faded": "terrain no footstep reaches (faded)",
    "end": "reachable cell nearest the goal (red cross)",
    "hole": "hole (white, grey hatch)",
    "left": "left sole (blue)",
    "right": "right sole (red)",
    "goal": "goal disc (gold)",
}
#: Longest side of the picture [px] (larger maps get fewer pixels per cell).
MAX_PIXELS = 1200
_TARGET_PIXELS = 900
_EDGE, _END, _GOAL = (245, 130, 0), (220, 0, 0), (212, 160, 0)
_FOOT_RGB = {"left": (31, 95, 214), "right": (214, 39, 40)}


def _scale(ny: int, nx: int) -> tuple[int, int]:
    """(pixels per cell, cells per pixel) so that the longest side is near the target."""
    side = max(ny, nx)
    if side <= MAX_PIXELS:
        return max(1, min(8, _TARGET_PIXELS // side)), 1
    return 1, -(-side // MAX_PIXELS)


def draw_reach(path: Path | str, heights: np.ndarray, origin: tuple[float, float],
               resolution: float, reached: np.ndarray, foot_size: tuple[float, float],
               start: list[tuple[str, float, float, float]], goal_center: tuple[float, float],
               goal_radius: float, title: str = "") -> None:
    """Write the picture of a proof (module docstring).

    Args:
        path: PNG path.
        heights: Elevation map (ny, nx) [m]; holes ``-inf``, unknown ``NaN``.
        origin: Grid corner (xmin, ymin) [m].
        resolution: Cell side [m].
        reached: (ny, nx) bool reachable cells.
        foot_size: Sole (length, width) [m].
        start: Start stance as (foot, x, y, yaw) entries [m, rad].
        goal_center: Goal disc centre [m].
        goal_radius: Goal disc radius [m].
        title: Stored as the PNG's ``Title`` text.

    Raises:
        ExportError: If the file cannot be written.
    """
    heights = np.asarray(heights, dtype=np.float64)
    reached = np.asarray(reached, dtype=bool)
    k, stride = _scale(*heights.shape)
    z, seen = heights[::stride, ::stride], reached[::stride, ::stride]
    cells = height_rgb(z)
    faded = ~seen & np.isfinite(z)
    cells[faded] = (0.4 * cells[faded] + 0.6 * 255.0).astype(np.uint8)
    inner = seen.copy()
    inner[1:, :] &= seen[:-1, :]
    inner[:-1, :] &= seen[1:, :]
    inner[:, 1:] &= seen[:, :-1]
    inner[:, :-1] &= seen[:, 1:]
    cells[seen & ~inner] = _EDGE
    image = np.repeat(np.repeat(cells[::-1], k, axis=0), k, axis=1)  # north up
    h, w = image.shape[:2]
    rows, cols = np.indices((h, w))
    hatch = ~np.isfinite(z[::-1]).repeat(k, axis=0).repeat(k, axis=1) & ((rows + cols) % 6 == 0)
    image[hatch] = (170, 170, 170)
    px = k / (stride * resolution)  # pixels per metre

    def pixel(x: float, y: float) -> tuple[float, float]:
        return (x - origin[0]) * px, h - (y - origin[1]) * px

    ring(image, pixel(*goal_center), goal_radius * px, max(2.0, 0.3 * k), _GOAL)
    length, width = foot_size
    for foot, x, y, yaw in start:
        local = 0.5 * np.array([[length, width], [-length, width], [-length, -width],
                                [length, -width]])
        rot = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
        corners = np.array([pixel(*p) for p in local @ rot.T + np.array([x, y])])
        centre = corners.mean(axis=0)
        fill_convex(image, centre + (corners - centre) * (1.0 + 2.0 / max(
            np.linalg.norm(corners - centre, axis=1).min(), 1.0)), (0, 0, 0))
        fill_convex(image, corners, _FOOT_RGB.get(foot, (0, 0, 0)))
    if reached.any():
        iy, ix = np.nonzero(reached)
        cx = origin[0] + (ix + 0.5) * resolution
        cy = origin[1] + (iy + 0.5) * resolution
        j = int(np.argmin(np.hypot(cx - goal_center[0], cy - goal_center[1])))
        c, r = pixel(float(cx[j]), float(cy[j]))
        arm = max(4, 3 * k)
        for t in range(-arm, arm + 1):
            for dr, dc in ((t, t), (t, -t)):
                for wdt in (0, 1):
                    rr, cc = int(r + dr), int(c + dc + wdt)
                    if 0 <= rr < h and 0 <= cc < w:
                        image[rr, cc] = _END
    try:
        Path(path).write_bytes(png_bytes(image, {"Title": title} if title else None))
    except OSError as exc:
        raise ExportError(f"{path}: cannot write the picture: {exc.strerror}") from exc
