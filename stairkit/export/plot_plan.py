"""``plan.png``: top view of a footstep plan over the elevation map.

Footsteps are drawn as oriented sole rectangles (left and right in two colours), swing
apexes as dots coloured by apex height, the search tree as faint support-to-parent
segments, the start stance and the goal disc on top.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection, PatchCollection  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

from stairkit.errors import ExportError  # noqa: E402

__all__ = ["draw_plan", "sole_corners"]

_LEFT_COLOUR, _RIGHT_COLOUR = "#1f5fd6", "#d62728"


def sole_corners(x: float, y: float, yaw: float, length: float, width: float) -> np.ndarray:
    """Corners (4, 2) of a sole rectangle centred at (x, y) with the given yaw [m]."""
    local = 0.5 * np.array([[length, width], [-length, width], [-length, -width],
                            [length, -width]])
    rot = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
    return local @ rot.T + np.array([x, y])


def _terrain_image(heights: np.ndarray) -> np.ndarray:
    """Heights with holes masked, for imshow."""
    image = np.array(heights, dtype=np.float64)
    image[~np.isfinite(image)] = np.nan
    return np.ma.masked_invalid(image)


def draw_plan(path: Path | str, heights: np.ndarray, origin: tuple[float, float],
              resolution: float, foot_size: tuple[float, float], plan: Any | None,
              tree: Any | None, goal_center: tuple[float, float], goal_radius: float,
              start: list[tuple[str, float, float, float]], title: str = "") -> None:
    """Write the top view.

    Args:
        path: PNG path.
        heights: Elevation map (ny, nx) [m].
        origin: Grid corner (xmin, ymin) [m].
        resolution: Cell side [m].
        foot_size: Sole (length, width) [m].
        plan: A :class:`~stairkit.planner.FootstepPlan` or None.
        tree: A :class:`~stairkit.planner.TreeDrawing` or None.
        goal_center: Goal disc centre [m].
        goal_radius: Goal disc radius [m].
        start: Initial stance as (foot, x, y, yaw) entries.
        title: Figure title.

    Raises:
        ExportError: If the image cannot be written.
    """
    ny, nx = heights.shape
    extent = (origin[0], origin[0] + nx * resolution, origin[1], origin[1] + ny * resolution)
    aspect = (extent[3] - extent[2]) / max(extent[1] - extent[0], 1e-9)
    fig, ax = plt.subplots(figsize=(9.0, max(3.0, min(12.0, 9.0 * aspect)) + 0.6))
    cmap = matplotlib.colormaps["Greys"].with_extremes(bad="#202020")
    shown = ax.imshow(_terrain_image(heights), origin="lower", extent=extent, cmap=cmap,
                      interpolation="nearest", alpha=0.8)
    fig.colorbar(shown, ax=ax, fraction=0.035, pad=0.02, label="height [m] (black: hole)")
    if tree is not None and len(tree.support):
        segments = np.stack([tree.parent_support[:, :2], tree.support[:, :2]], axis=1)
        ax.add_collection(LineCollection(list(segments), colors="#2ca02c", linewidths=0.3,
                                         alpha=0.25, zorder=2))
    ax.add_patch(Circle(goal_center, goal_radius, facecolor="#ffd700", edgecolor="#8a7400",
                        alpha=0.55, zorder=3))
    for foot, x, y, yaw in start:
        ax.add_patch(Polygon(sole_corners(x, y, yaw, *foot_size), closed=True, fill=False,
                             edgecolor="black", linewidth=1.5, zorder=5))
    if plan is not None:
        soles = [Polygon(sole_corners(f.x, f.y, f.yaw, *foot_size), closed=True)
                 for f in plan.footsteps]
        colours = [_LEFT_COLOUR if f.foot == "left" else _RIGHT_COLOUR for f in plan.footsteps]
        ax.add_collection(PatchCollection(soles, facecolors=colours, edgecolors="black",
                                          linewidths=0.4, alpha=0.65, zorder=4))
        if plan.swings:
            tops = np.array([s.points[np.argmax(s.points[:, 2])] for s in plan.swings])
            apex = np.array([s.apex for s in plan.swings])
            dots = ax.scatter(tops[:, 0], tops[:, 1], c=apex, s=10, cmap="viridis", zorder=6,
                              vmin=0.0, vmax=max(float(apex.max()), 1e-3))
            fig.colorbar(dots, ax=ax, location="bottom", fraction=0.04, pad=0.08,
                         label="swing apex h [m]")
    ax.plot([], [], "s", color=_LEFT_COLOUR, label="left")
    ax.plot([], [], "s", color=_RIGHT_COLOUR, label="right")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title, fontsize=9)
    try:
        fig.savefig(path, dpi=110, bbox_inches="tight")
    except OSError as exc:
        raise ExportError(f"{path}: cannot write plan image: {exc.strerror}") from exc
    finally:
        plt.close(fig)
