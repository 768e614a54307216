"""Pictures of a regression run.

A failing seed's plan, the golden difference side by side, and the world, plan and gait
pictures of the HTML page.

Each writer draws through :mod:`stairkit.export` and returns the path it wrote.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
from matplotlib.collections import PatchCollection
from matplotlib.patches import Circle, Polygon

from stairkit.export.figure import new_figure, save_figure
from stairkit.export.plot_plan import sole_corners

__all__ = ["draw_world", "draw_outcome", "draw_walk_gait", "draw_golden_difference"]

_LEFT, _RIGHT, _FIRST = "#1f5fd6", "#d62728", "#ff7f0e"


def _start(world: Any) -> list[tuple[str, float, float, float]]:
    return world.start.soles()


def draw_world(path: Path, scenario: Any) -> Path:
    """The elevation and clearance maps with the start stance and goal (``world.png``)."""
    from stairkit.export.plot_map import plot_elevation_png

    world, emap = scenario.world, scenario.emap
    plot_elevation_png(path, np.asarray(emap.heights), tuple(emap.origin), float(emap.resolution),
                       clearance=np.asarray(scenario.clearance.clearance),
                       feet={"left": world.start.left, "right": world.start.right},
                       support=world.start.support, foot_size=scenario.robot.foot_size,
                       goal=(world.goal.center, world.goal.radius), title=world.name)
    return path


def draw_outcome(path: Path, scenario: Any, outcome: Any, title: str) -> Path:
    """``plan.png`` of a planner outcome (the tree alone when it found no plan)."""
    from stairkit.export.plan_files import write_plan_png

    world = scenario.world
    write_plan_png(path, outcome, scenario.emap, scenario.robot.foot_size, world.goal.center,
                   world.goal.radius, _start(world), title=title)
    return path


def draw_walk_gait(path: Path, scenario: Any, walk: Any) -> Path:
    """``gait.png`` of an off-line walk: the IS-MPC references with the measured CoM/ZMP."""
    from stairkit.export.plot_gait import draw_gait

    result = walk.result
    draw_gait(path, walk.gait, scenario.robot.foot_size, title=scenario.world.name,
              measured={"time": result.time, "com": result.com, "zmp": result.zmp})
    return path


def _draw_steps(ax: Any, steps: list[dict[str, Any]], foot_size: tuple[float, float],
                first: int) -> None:
    soles = [Polygon(sole_corners(s["x"], s["y"], s["yaw"], *foot_size), closed=True)
             for s in steps]
    colours = [_LEFT if s["foot"] == "left" else _RIGHT for s in steps]
    ax.add_collection(PatchCollection(soles, facecolors=colours, edgecolors="black",
                                      linewidths=0.4, alpha=0.6, zorder=4))
    if 0 <= first < len(steps):
        s = steps[first]
        ax.add_patch(Polygon(sole_corners(s["x"], s["y"], s["yaw"], *foot_size), closed=True,
                             fill=False, edgecolor=_FIRST, linewidth=2.5, zorder=6))
        ax.annotate(f"footstep {first}", (s["x"], s["y"]), xytext=(8, 8),
                    textcoords="offset points", color=_FIRST, fontsize=8, zorder=7)
    ax.plot([s["x"] for s in steps], [s["y"] for s in steps], "-", color="#444444",
            linewidth=0.6, zorder=5)


def draw_golden_difference(path: Path, scenario: Any, golden: dict[str, Any],
                           now: dict[str, Any] | None, first: int, message: str) -> Path:
    """Golden plan (left) against the plan of this run (right) over the map.

    Args:
        path: PNG path.
        scenario: The world's scenario (map, robot, goal).
        golden: The golden plan record (``footsteps``).
        now: This run's plan record (None: no plan).
        first: First differing footstep (outlined in orange on both sides).
        message: The difference, as the figure title.

    Raises:
        ExportError: If the image cannot be written.
    """
    emap, world, foot = scenario.emap, scenario.world, scenario.robot.foot_size
    heights = np.array(emap.heights, dtype=np.float64)
    heights[~np.isfinite(heights)] = np.nan
    ny, nx = heights.shape
    x0, y0, r = float(emap.origin[0]), float(emap.origin[1]), float(emap.resolution)
    extent = (x0, x0 + nx * r, y0, y0 + ny * r)
    aspect = (extent[3] - extent[2]) / max(extent[1] - extent[0], 1e-9)
    fig = new_figure(figsize=(13.0, max(3.0, min(9.0, 6.0 * aspect)) + 0.8))
    axes = fig.subplots(1, 2)
    cmap = matplotlib.colormaps["Greys"].with_extremes(bad="#202020")
    for ax, doc, label in ((axes[0], golden, "golden"), (axes[1], now, "now")):
        ax.imshow(np.ma.masked_invalid(heights), origin="lower", extent=extent, cmap=cmap,
                  interpolation="nearest", alpha=0.8)
        ax.add_patch(Circle(world.goal.center, world.goal.radius, facecolor="#ffd700",
                            edgecolor="#8a7400", alpha=0.5, zorder=3))
        steps = doc["footsteps"] if doc else []
        _draw_steps(ax, steps, foot, first)
        ax.set_title(f"{label} plan over this run's map: {max(len(steps) - 2, 0)} steps, cost "
                     f"{doc.get('cost') if doc else 'no plan'}", fontsize=9)
        ax.set_xlim(extent[0], extent[1])
        ax.set_ylim(extent[2], extent[3])
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
    axes[0].set_ylabel("y [m]")
    fig.suptitle(f"{world.name}: {message}", fontsize=9)
    save_figure(fig, path, "the golden difference", dpi=100, bbox_inches="tight")
    return path
