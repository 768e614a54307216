"""``plan.png``: top view of a footstep plan over the elevation map.

The terrain is drawn with the map's height colours (:class:`~stairkit.scene.HeightColors`:
one colour per distinct height, so 8 cm treads and 1.2 m walls differ), thin outlines where
the height changes, and holes white with a hatch. Footsteps are drawn as oriented sole
rectangles (left and right in two colours), swing apexes as dots coloured by apex height,
the search tree as faint support-to-parent segments, the start stance and the goal disc on
top. The legend strings are :data:`LEGEND` (docs/planner.md quotes them).

A tree of more than :data:`MAX_TREE_EDGES` edges (the optimal planner's searches store
millions of stances) is drawn as the map cells holding any of its supports, shaded, plus
an evenly spaced subset of :data:`MAX_TREE_EDGES` of its edges in creation order: Agg
spends about 8 us per segment, so 2.3 million segments took 19 s of the ``plan`` command's
writing stage; the shading keeps every explored cell visible. The title then says how many
edges are drawn.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.collections import LineCollection, PatchCollection
from matplotlib.colors import ListedColormap
from matplotlib.patches import Circle, Polygon
from matplotlib.patches import Patch as LegendPatch
from matplotlib.ticker import MaxNLocator

from stairkit.export.figure import new_figure, save_figure
from stairkit.export.plot_map import downsample_for_plot
from stairkit.scene.colors import HeightColors

__all__ = ["LEGEND", "MAX_TREE_EDGES", "draw_plan", "draw_terrain", "draw_tree",
           "draw_world_plan", "height_colorbar", "sole_corners"]

_LEFT_COLOUR, _RIGHT_COLOUR = "#1f5fd6", "#d62728"
#: Every legend and colour-bar label of ``plan.png``.
LEGEND = {
    "height": "height [m] (white, hatched: hole)",
    "apex": "swing apex h [m]",
    "left": "left sole",
    "right": "right sole",
    "start": "start stance (black outline)",
    "goal": "goal disc (gold)",
    "hole": "hole",
}
#: The most tree edges drawn as segments; a larger tree is shaded by cell (module docs).
MAX_TREE_EDGES = 100_000
_TREE_COLOUR = "#2ca02c"


def sole_corners(x: float, y: float, yaw: float, length: float, width: float) -> np.ndarray:
    """Corners (4, 2) of a sole rectangle centred at (x, y) with the given yaw [m]."""
    local = 0.5 * np.array([[length, width], [-length, width], [-length, -width],
                            [length, -width]])
    rot = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
    return local @ rot.T + np.array([x, y])


def draw_terrain(ax: Any, heights: np.ndarray, extent: tuple[float, float, float, float],
                 levels: HeightColors | None = None, alpha: float = 0.85) -> Any:
    """Draw an elevation map on ``ax``: height colours, outlines, hatched white holes.

    Args:
        ax: Matplotlib axes.
        heights: Elevation map (ny, nx) [m]; holes ``-inf``, unknown ``NaN``.
        extent: (xmin, xmax, ymin, ymax) [m] of the grid.
        levels: Colour scale (default: from ``heights``).
        alpha: Opacity of the colours.

    Returns:
        The image (for a colour bar).
    """
    shown, _ = downsample_for_plot(np.asarray(heights))
    colours = levels if levels is not None else HeightColors.from_heights(shown)
    cmap, norm, _ = colours.matplotlib_scale()
    finite = np.isfinite(shown)
    image = ax.imshow(np.ma.masked_invalid(np.where(finite, shown, np.nan)), origin="lower",
                      extent=extent, cmap=cmap, norm=norm, interpolation="nearest", alpha=alpha,
                      zorder=0)
    ny, nx = shown.shape
    xs = np.linspace(extent[0], extent[1], nx + 1)
    ys = np.linspace(extent[2], extent[3], ny + 1)
    centres_x, centres_y = 0.5 * (xs[1:] + xs[:-1]), 0.5 * (ys[1:] + ys[:-1])
    if finite.any() and colours.levels.size > 1:
        rank = np.where(finite, np.searchsorted(colours.levels, np.where(finite, shown, 0.0)),
                        -1).astype(float)
        ax.contour(centres_x, centres_y, rank, levels=np.arange(-0.5, colours.levels.size),
                   colors="black", linewidths=0.35, alpha=0.55, zorder=1)
    if not finite.all():
        ax.contourf(centres_x, centres_y, (~finite).astype(float), levels=[0.5, 1.5],
                    colors="none", hatches=["////"], zorder=1)
    return image


def height_colorbar(ax: Any, image: Any, levels: HeightColors, label: str, **kwargs: Any) -> Any:
    """Colour bar of a :func:`draw_terrain` image: one tick per level when discrete.

    Tick labels of close levels never overlap: the discrete bar gives each level the same
    length whatever the height gaps and labels it at the middle of its colour box (not at
    its height, which may lie next to the box's edge), and a linear bar picks at most 6
    ticks.
    """
    bar = ax.figure.colorbar(image, ax=ax, label=label, **kwargs)
    if levels.discrete:
        bounds = np.asarray(getattr(image.norm, "boundaries", ()), dtype=np.float64)
        at = (0.5 * (bounds[1:] + bounds[:-1]) if bounds.size == levels.levels.size + 1
              else levels.levels)
        bar.set_ticks([float(t) for t in at])
        bar.set_ticklabels([f"{t:g}" for t in levels.levels])
    else:
        bar.locator = MaxNLocator(nbins=6)
        bar.update_ticks()
    return bar


def draw_tree(ax: Any, tree: Any, extent: tuple[float, float, float, float],
              resolution: float) -> str:
    """Draw a search tree's support-to-parent edges; a large one shaded by cell.

    Args:
        ax: Matplotlib axes.
        tree: A :class:`~stairkit.planner.TreeDrawing` with at least one vertex.
        extent: Map extent (xmin, xmax, ymin, ymax) [m].
        resolution: Cell side of the shading [m].

    Returns:
        A note for the title ("" when every edge is drawn).
    """
    n = len(tree.support)
    pick = np.arange(n) if n <= MAX_TREE_EDGES else np.unique(
        np.linspace(0, n - 1, MAX_TREE_EDGES).astype(np.int64))
    segments = np.stack([tree.parent_support[pick, :2], tree.support[pick, :2]], axis=1)
    ax.add_collection(LineCollection(list(segments), colors=_TREE_COLOUR, linewidths=0.3,
                                     alpha=0.25, zorder=2))
    if n <= MAX_TREE_EDGES:
        return ""
    nx = max(1, round((extent[1] - extent[0]) / resolution))
    ny = max(1, round((extent[3] - extent[2]) / resolution))
    counts, _, _ = np.histogram2d(tree.support[:, 1], tree.support[:, 0], bins=(ny, nx),
                                  range=((extent[2], extent[3]), (extent[0], extent[1])))
    shade = np.ma.masked_equal(np.minimum(counts, 1.0), 0.0)
    ax.imshow(shade, extent=extent, origin="lower", cmap=ListedColormap([_TREE_COLOUR]),
              alpha=0.3, interpolation="nearest", zorder=2)
    return f"tree: {len(pick):,} of {n:,} edges drawn, every cell it reached shaded"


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
    # Constrained: the colour bars never cover the axis labels (the apex bar hid "x [m]").
    fig = new_figure(figsize=(9.0, max(3.0, min(12.0, 9.0 * aspect)) + 0.6),
                     layout="constrained")
    ax = fig.subplots()
    levels = HeightColors.from_heights(heights)
    shown = draw_terrain(ax, heights, extent, levels)
    height_colorbar(ax, shown, levels, LEGEND["height"], fraction=0.035, pad=0.02)
    tree_note = ""
    if tree is not None and len(tree.support):
        tree_note = draw_tree(ax, tree, extent, resolution)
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
            apex_bar = fig.colorbar(dots, ax=ax, location="bottom", fraction=0.04, pad=0.02,
                                    label=LEGEND["apex"])
            apex_bar.locator = MaxNLocator(nbins=5)
            apex_bar.update_ticks()
    handles = [LegendPatch(facecolor=_LEFT_COLOUR, edgecolor="black", label=LEGEND["left"]),
               LegendPatch(facecolor=_RIGHT_COLOUR, edgecolor="black", label=LEGEND["right"]),
               LegendPatch(fill=False, edgecolor="black", label=LEGEND["start"]),
               LegendPatch(facecolor="#ffd700", edgecolor="#8a7400", label=LEGEND["goal"]),
               LegendPatch(facecolor="white", edgecolor="black", hatch="////",
                           label=LEGEND["hole"])]
    ax.legend(handles=handles, loc="upper right", fontsize=7, framealpha=0.85)
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("\n".join(t for t in (title, tree_note) if t), fontsize=9)
    save_figure(fig, path, "plan image", dpi=110, bbox_inches="tight")


def draw_world_plan(path: Path | str, plan: Any, emap: Any, world: Any,
                    foot_size: tuple[float, float], tree: Any | None = None,
                    title: str = "") -> None:
    """``plan.png`` of a plan in its world (start stance and goal from the world).

    Args:
        path: PNG path.
        plan: The :class:`~stairkit.planner.FootstepPlan` (walked or planned).
        emap: Elevation map (``heights``, ``origin``, ``resolution``).
        world: The :class:`~stairkit.world.World` (``start``, ``goal``, ``name``).
        foot_size: Sole (length, width) [m].
        tree: Search tree drawing, or None.
        title: Figure title (default: the world's name and the step count).
    """
    start = world.start.soles()
    draw_plan(path, np.asarray(emap.heights), (float(emap.origin[0]), float(emap.origin[1])),
              float(emap.resolution), foot_size, plan, tree, tuple(world.goal.center),
              float(world.goal.radius), start,
              title or f"{world.name}: {plan.n_steps} steps")
