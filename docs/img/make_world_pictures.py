"""Draw the pictures of docs/worlds.md: the example world's elevation and clearance maps.

Run from the repository root::

    python docs/img/make_world_pictures.py

It reads ``tests/world/data/small.yaml`` (the example of docs/worlds.md) and writes
``docs/img/worlds_example.png``.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

from stairkit.maps import compute_clearance, rasterize  # noqa: E402
from stairkit.world import load_world  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
WORLD = ROOT / "tests" / "world" / "data" / "small.yaml"
OUTPUT = ROOT / "docs" / "img" / "worlds_example.png"
FOOT = (0.25, 0.13)  # sole length and width of hrp4 [m], for the drawing only
THRESHOLD = 0.16  # max(dz-, dz+) of hrp4 [m]


def _foot(ax: plt.Axes, pose: tuple[float, float, float], colour: str) -> None:
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    local = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * np.array(FOOT) / 2
    corners = local @ np.array([[c, -s], [s, c]]).T + (x, y)
    ax.add_patch(Polygon(corners, closed=True, fill=False, edgecolor=colour, linewidth=1.5))


def main() -> None:
    """Render the example world and save the picture."""
    world = load_world(WORLD)
    emap = rasterize(world)
    cmap = compute_clearance(emap, THRESHOLD)
    extent = emap.extent
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    heights = np.ma.masked_invalid(np.where(np.isneginf(emap.heights), np.nan, emap.heights))
    colours = plt.get_cmap("viridis").copy()
    colours.set_bad("black")
    image = axes[0].imshow(heights, origin="lower", cmap=colours, interpolation="nearest",
                           extent=(extent[0], extent[2], extent[1], extent[3]))
    fig.colorbar(image, ax=axes[0], label="height [m] (black: hole)")
    for patch in world.patches[1:]:  # every patch but the floor
        x0, y0, x1, y1 = patch.shape.bounds()
        axes[0].text(0.5 * (x0 + x1), 0.5 * (y0 + y1), patch.name or "", ha="center",
                     va="center", fontsize=7, color="white")
    _foot(axes[0], world.start.left, "tab:red")
    _foot(axes[0], world.start.right, "tab:orange")
    axes[0].add_patch(Circle(world.goal.center, world.goal.radius, fill=False,
                             edgecolor="white", linestyle="--"))
    gx, gy = world.goal.center
    axes[0].text(gx, gy - world.goal.radius, "goal", ha="center", va="top", color="white",
                 fontsize=8)
    axes[0].set_title(f"elevation map of '{world.name}' ({emap.nx} x {emap.ny} cells)")
    clear = np.ma.masked_invalid(np.where(np.isfinite(emap.heights), cmap.clearance, np.nan))
    image = axes[1].imshow(clear, origin="lower", cmap=colours, interpolation="nearest",
                           extent=(extent[0], extent[2], extent[1], extent[3]))
    fig.colorbar(image, ax=axes[1], label="clearance [m]")
    axes[1].set_title(f"clearance map, threshold {THRESHOLD} m (holes in black)")
    for ax in axes:
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_aspect("equal")
    fig.savefig(OUTPUT, dpi=110)
    print(f"wrote {OUTPUT.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
