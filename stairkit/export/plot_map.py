"""Top-view pictures of maps (``elevation.png``): heights, clearance, start feet, goal.

The left panel names each named patch at the middle of its bounds (as the picture of
docs/worlds.md); the legend strings are :data:`LEGEND` (docs/worlds.md quotes them).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from stairkit.export.figure import new_figure, save_figure
from stairkit.scene.colors import HeightColors

__all__ = ["LEGEND", "MAX_NAMED_PATCHES", "MAX_PLOT_CELLS", "downsample_for_plot",
           "plot_elevation_png"]

#: Longest side of a plotted grid [cells]; larger maps are strided down to it.
MAX_PLOT_CELLS = 1200
#: At most this many patch names are written (the largest patches first).
MAX_NAMED_PATCHES = 40
#: Every legend and colour-bar label of ``elevation.png``.
LEGEND = {
    "height": "height [m] (white: hole)",
    "clearance": "clearance [m]",
    "left": "left sole (blue)",
    "right": "right sole (red)",
    "support": "filled: initial support foot",
    "goal": "goal disc (gold)",
}
_FOOT_COLOURS = {"left": "tab:blue", "right": "tab:red"}


def downsample_for_plot(grid: np.ndarray) -> tuple[np.ndarray, int]:
    """Stride a grid down to at most :data:`MAX_PLOT_CELLS` per side.

    Args:
        grid: 2-D array (ny, nx).

    Returns:
        ``(strided view, stride)``.
    """
    stride = max(1, math.ceil(max(grid.shape) / MAX_PLOT_CELLS))
    return grid[::stride, ::stride], stride


def _draw_foot(ax: object, pose: Sequence[float], size: tuple[float, float], filled: bool,
               colour: str) -> None:
    from matplotlib.patches import Polygon

    x, y, yaw = float(pose[0]), float(pose[1]), float(pose[-1])
    hx, hy = 0.5 * size[0], 0.5 * size[1]
    c, s = math.cos(yaw), math.sin(yaw)
    corners = [(x + c * px - s * py, y + s * px + c * py)
               for px, py in ((hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy))]
    ax.add_patch(Polygon(corners, closed=True, fill=filled, facecolor=colour,  # type: ignore[attr-defined]
                         edgecolor=colour, linewidth=1.2, alpha=0.9))
    ax.plot([x, x + c * hx], [y, y + s * hx], color="black", linewidth=0.8)  # type: ignore[attr-defined]


def plot_elevation_png(
    path: Path | str,
    heights: np.ndarray,
    origin: Sequence[float],
    resolution: float,
    clearance: np.ndarray | None = None,
    feet: Mapping[str, Sequence[float]] | None = None,
    support: str | None = None,
    foot_size: tuple[float, float] = (0.25, 0.13),
    goal: tuple[Sequence[float], float] | None = None,
    title: str = "",
    levels: HeightColors | None = None,
    patches: Sequence[object] = (),
) -> list[str]:
    """Write the top view of an elevation map, with clearance in a second panel.

    Args:
        path: Output PNG file.
        heights: Elevation grid (ny, nx), row iy is y [m]; holes ``-inf``, unknown ``NaN``.
        origin: ``(xmin, ymin)`` [m].
        resolution: Cell size [m].
        clearance: Clearance grid (ny, nx) [m], or ``None`` for one panel.
        feet: ``{"left": (x, y, ..., yaw), "right": ...}`` start soles, or ``None``.
        support: Initial support foot (drawn filled).
        foot_size: Sole length and width [m].
        goal: ``((x, y), radius)`` of the goal region, or ``None``.
        title: Figure title (the world's name).
        levels: The map's colour scale (computed from ``heights`` if ``None``).
        patches: The world's patches (``name`` and ``shape.bounds()``); named ones are
            labelled on the elevation panel.

    Returns:
        The legend and colour-bar labels drawn (values of :data:`LEGEND`).
    """
    from matplotlib.patches import Circle

    ny, nx = heights.shape
    extent = (origin[0], origin[0] + nx * resolution, origin[1], origin[1] + ny * resolution)
    panels = 2 if clearance is not None else 1
    aspect = min(max(ny / max(nx, 1), 0.4), 2.5)
    panel_w = 4.6 / max(aspect, 1.0) ** 0.5 + 1.3
    fig = new_figure(figsize=(panel_w * panels, 4.6 * min(aspect, 1.0) ** 0.3 + 0.6), dpi=130,
                     layout="constrained")
    axes = fig.subplots(1, panels, squeeze=False)[0]
    colours = levels if levels is not None else HeightColors.from_heights(heights)
    cmap, norm, _ = colours.matplotlib_scale()
    shown, _ = downsample_for_plot(heights)
    image = axes[0].imshow(np.ma.masked_invalid(shown), origin="lower", extent=extent,
                           cmap=cmap, norm=norm, interpolation="nearest")
    from stairkit.export.plot_plan import height_colorbar  # (plot_plan imports this module)

    height_colorbar(axes[0], image, colours, LEGEND["height"], shrink=0.9)
    drawn = [LEGEND["height"]]
    axes[0].set_title(f"{title} elevation" if title else "elevation")
    if clearance is not None:
        shown_c, _ = downsample_for_plot(clearance)
        image_c = axes[1].imshow(shown_c, origin="lower", extent=extent, cmap="magma",
                                 interpolation="nearest")
        fig.colorbar(image_c, ax=axes[1], label=LEGEND["clearance"], shrink=0.9)
        drawn.append(LEGEND["clearance"])
        axes[1].set_title("clearance")
    for ax in axes:
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_aspect("equal")
        if goal is not None:
            (gx, gy), radius = goal
            ax.add_patch(Circle((gx, gy), radius, fill=False, edgecolor="gold", linewidth=2.0))
            ax.plot([gx], [gy], marker="+", color="gold")
        for side, colour in _FOOT_COLOURS.items():
            if feet is not None and side in feet:
                _draw_foot(ax, feet[side], foot_size, side == support, colour)
    _name_patches(axes[0], patches, extent)
    from matplotlib.patches import Patch as LegendPatch

    handles = [LegendPatch(facecolor="none", edgecolor=_FOOT_COLOURS["left"],
                           label=LEGEND["left"]),
               LegendPatch(facecolor="none", edgecolor=_FOOT_COLOURS["right"],
                           label=LEGEND["right"]),
               LegendPatch(facecolor="grey", edgecolor="grey", label=LEGEND["support"])]
    if goal is not None:
        handles.append(LegendPatch(facecolor="none", edgecolor="gold", label=LEGEND["goal"]))
    fig.legend(handles=handles, loc="outside lower center", ncol=len(handles), fontsize=7,
               frameon=False)
    drawn += [str(h.get_label()) for h in handles]
    save_figure(fig, path, "elevation picture", format="png")
    return drawn


def _name_patches(ax: object, patches: Sequence[object],
                  extent: tuple[float, float, float, float]) -> None:
    """Write each named patch's name at the middle of its bounds, largest patches first.

    Floors (a patch covering half the map or more) are not named: their middle would sit
    on the patches painted over them.
    """
    import matplotlib.patheffects as effects

    named = []
    for patch in patches:
        name = getattr(patch, "name", None)
        shape = getattr(patch, "shape", None)
        if not name or shape is None:
            continue
        x0, y0, x1, y1 = shape.bounds()
        if (x1 - x0) * (y1 - y0) >= 0.5 * (extent[1] - extent[0]) * (extent[3] - extent[2]):
            continue
        named.append(((x1 - x0) * (y1 - y0), name, 0.5 * (x0 + x1), 0.5 * (y0 + y1)))
    named.sort(key=lambda item: -item[0])
    outline = [effects.withStroke(linewidth=1.8, foreground="black")]
    for _, name, x, y in named[:MAX_NAMED_PATCHES]:
        ax.text(x, y, name, ha="center", va="center", fontsize=6, color="white",  # type: ignore[attr-defined]
                path_effects=outline, clip_on=True)
