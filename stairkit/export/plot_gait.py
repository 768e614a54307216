"""``gait.png``: CoM and ZMP against time with the moving-box bounds, and a top view.

Left: x, y and z of the CoM and the ZMP against time, with the world-axis extent of the
moving box (its rotated footprint projected on the axis) shaded. Right: top view of the
soles, the ZMP and the CoM paths over the terrain (when the map is given, drawn as in
``plan.png``). Measured signals (a simulation) may be overlaid.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.patches import Polygon

from stairkit.export.figure import new_figure, save_figure
from stairkit.gait.balance import sole_corners
from stairkit.gait.gait import Gait

__all__ = ["LEGEND", "box_axis_extent", "draw_gait"]

#: Legend and colour-bar labels of ``gait.png``.
LEGEND = {
    "box": "moving box", "zmp": "ZMP", "com": "CoM", "box_centre": "box centre",
    "terrain": "terrain height [m] (white, hatched: hole)",
    "top": "top view (soles: left blue, right red)",
}

_COM, _ZMP, _BOX = "#1f5fd6", "#d62728", "#f2c14e"
_FEET = {"left": "#1f5fd6", "right": "#d62728"}


def box_axis_extent(box_yaw: np.ndarray, box_size: np.ndarray) -> np.ndarray:
    """(T, 3) half extent of the rotated moving box along the world x, y, z axes [m]."""
    hx, hy, hz = np.asarray(box_size, dtype=np.float64) / 2.0
    cos, sin = np.abs(np.cos(box_yaw)), np.abs(np.sin(box_yaw))
    return np.column_stack([cos * hx + sin * hy, sin * hx + cos * hy,
                            np.full(len(box_yaw), hz)])


def draw_gait(path: Path | str, gait: Gait, foot_size: tuple[float, float], title: str = "",
              measured: dict[str, np.ndarray] | None = None, emap: Any | None = None) -> None:
    """Write ``gait.png``.

    Args:
        path: PNG path.
        gait: The generated gait.
        foot_size: Sole (length, width) [m].
        title: Figure title.
        measured: Optional ``time`` (T',), ``com`` and ``zmp`` (T', 3) of a simulation,
            drawn dashed over the references.
        emap: Elevation map (``heights``, ``origin``, ``resolution``) drawn under the top
            view, or None.

    Raises:
        ExportError: If the file cannot be written.
    """
    fig = new_figure(figsize=(13, 7.5), layout="constrained")
    grid = fig.add_gridspec(3, 2, width_ratios=[1.5, 1.0])
    extent = box_axis_extent(gait.box_yaw, gait.box_size)
    t = gait.time
    for axis in range(3):
        ax = fig.add_subplot(grid[axis, 0])
        lo = gait.box_center[:, axis] - extent[:, axis]
        hi = gait.box_center[:, axis] + extent[:, axis]
        ax.fill_between(t, lo, hi, color=_BOX, alpha=0.6, lw=0, label=LEGEND["box"])
        ax.plot(t, gait.zmp[:, axis], color=_ZMP, lw=1.2, label=LEGEND["zmp"])
        ax.plot(t, gait.com[:, axis], color=_COM, lw=1.2, label=LEGEND["com"])
        if measured is not None:
            ax.plot(measured["time"], measured["zmp"][:, axis], color=_ZMP, lw=0.8, ls="--",
                    label="ZMP (measured)")
            ax.plot(measured["time"], measured["com"][:, axis], color=_COM, lw=0.8, ls="--",
                    label="CoM (measured)")
        ax.set_ylabel(f"{'xyz'[axis]} [m]")
        ax.grid(alpha=0.3)
        if axis == 0:
            ax.legend(loc="upper left", fontsize=8, ncol=3)
        if axis == 2:
            ax.set_xlabel("time [s]")
    top = fig.add_subplot(grid[:, 1])
    if emap is not None:
        _terrain_under(top, emap, gait)
    timeline = gait.timeline
    for pose, foot in zip(timeline.poses, timeline.plan.feet()):
        corners = sole_corners(pose[:3], float(pose[3]), foot_size)[:, :2]
        top.add_patch(Polygon(corners, closed=True, fill=False, ec=_FEET[foot], lw=1.0))
    top.plot(gait.com[:, 0], gait.com[:, 1], color=_COM, lw=1.0, label=LEGEND["com"])
    top.plot(gait.zmp[:, 0], gait.zmp[:, 1], color=_ZMP, lw=1.0, label=LEGEND["zmp"])
    top.plot(gait.box_center[:, 0], gait.box_center[:, 1], color=_BOX, lw=2.5, alpha=0.7,
             label=LEGEND["box_centre"], zorder=0)
    if measured is not None:
        top.plot(measured["zmp"][:, 0], measured["zmp"][:, 1], color=_ZMP, lw=0.8, ls="--")
    top.set_aspect("equal", adjustable="datalim")
    top.set_xlabel("x [m]")
    top.set_ylabel("y [m]")
    top.grid(alpha=0.3)
    top.legend(loc="best", fontsize=8)
    top.set_title(LEGEND["top"], fontsize=9)
    solve_ms = 1e3 * np.median(gait.qp_solve_s)
    fig.suptitle(f"{title}  IS-MPC ({gait.method}): {t[-1]:.1f} s, median tick {solve_ms:.3f} ms,"
                 f" v_max {gait.v_max:.2f} m/s".strip())
    # "tight": the constrained layout can leave a y label of the left column outside the
    # figure when that axis's tick labels widen at the final draw (a label was cut off).
    save_figure(fig, path, "gait picture", dpi=110, format="png", bbox_inches="tight",
                pad_inches=0.08)


def _terrain_under(ax: Any, emap: Any, gait: Gait) -> None:
    """Draw the part of the elevation map around the walk under the top view."""
    from stairkit.export.plot_plan import draw_terrain, height_colorbar
    from stairkit.scene.colors import HeightColors

    heights = np.asarray(emap.heights)
    res = float(emap.resolution)
    ox, oy = float(emap.origin[0]), float(emap.origin[1])
    xy = np.concatenate([gait.com[:, :2], gait.zmp[:, :2]])
    lo, hi = xy.min(axis=0) - 0.6, xy.max(axis=0) + 0.6
    ix0 = int(np.clip(np.floor((lo[0] - ox) / res), 0, heights.shape[1] - 1))
    ix1 = int(np.clip(np.ceil((hi[0] - ox) / res), ix0 + 1, heights.shape[1]))
    iy0 = int(np.clip(np.floor((lo[1] - oy) / res), 0, heights.shape[0] - 1))
    iy1 = int(np.clip(np.ceil((hi[1] - oy) / res), iy0 + 1, heights.shape[0]))
    extent = (ox + ix0 * res, ox + ix1 * res, oy + iy0 * res, oy + iy1 * res)
    window = heights[iy0:iy1, ix0:ix1]
    levels = HeightColors.from_heights(window)
    image = draw_terrain(ax, window, extent, levels, alpha=0.45)
    height_colorbar(ax, image, levels, LEGEND["terrain"], location="bottom", fraction=0.04,
                    pad=0.06)
