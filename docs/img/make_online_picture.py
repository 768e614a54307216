"""Draw docs/img/online_maps.png: true and reconstructed maps of two on-line walks.

Usage: python docs/img/make_online_picture.py  (about a minute; kinematic walks, 1 s budget)
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Polygon

from stairkit.cli.pipeline import prepare_world
from stairkit.maps import rasterize
from stairkit.sim.online import run_online_walk

ROOT = Path(__file__).resolve().parents[2]
WORLDS = ("online_block.yaml", "stairs_small.yaml")


def _sole(ax: object, pose: np.ndarray, size: tuple[float, float], colour: str) -> None:
    c, s = np.cos(pose[3]), np.sin(pose[3])
    half = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]]) * np.array(size) / 2
    corners = pose[:2] + half @ np.array([[c, s], [-s, c]])
    ax.add_patch(Polygon(corners, closed=True, fill=False, edgecolor=colour,  # type: ignore[attr-defined]
                         linewidth=0.8))


def main() -> None:
    """Walk both worlds on-line and draw their true and reconstructed maps."""
    fig = Figure(figsize=(11, 4.2 * len(WORLDS)), dpi=110, layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(len(WORLDS), 2, squeeze=False)
    for row, name in enumerate(WORLDS):
        prepared = prepare_world(ROOT / "tests" / "data" / name)
        world, robot = prepared.world, prepared.robot
        walk = run_online_walk(prepared, robot, mode="kinematic")
        truth = rasterize(world, at=float("inf"))
        x0, y0, x1, y1 = truth.extent
        top = float(np.nanmax(np.where(np.isfinite(truth.heights), truth.heights, np.nan)))
        for col, (grid, label) in enumerate(((truth.heights, "true map at the end"),
                                             (walk.final_map.heights, "reconstructed map"))):
            ax = axes[row, col]
            ax.set_facecolor("#bbbbbb")
            image = ax.imshow(np.ma.masked_invalid(grid), origin="lower",
                              extent=(x0, x1, y0, y1), cmap="viridis", vmin=0.0,
                              vmax=max(top, 0.05), interpolation="nearest")
            ax.add_patch(Circle(tuple(world.goal.center), world.goal.radius, fill=False,
                                edgecolor="gold", linewidth=2.0))
            for step in walk.executed.footsteps[2:] if col == 1 else ():
                _sole(ax, step.pose, robot.foot_size, "tab:blue" if step.foot == "left"
                      else "tab:red")
            steps = walk.executed.n_steps
            known = np.mean(~np.isnan(walk.final_map.heights))
            ax.set_title(f"{world.name}: {label}" + (f" ({steps} steps walked, "
                                                    f"{known:.0%} known; grey unknown)"
                                                    if col == 1 else ""), fontsize=9)
            ax.set_xlabel("x [m]")
            ax.set_ylabel("y [m]")
            ax.set_aspect("equal")
        fig.colorbar(image, ax=axes[row, 1], label="height [m]", shrink=0.8)
    out = ROOT / "docs" / "img" / "online_maps.png"
    fig.savefig(out)
    print(f"wrote {out.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
