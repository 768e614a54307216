"""Draw the pictures of docs/worlds.md with the code that draws ``elevation.png``.

Run from the repository root::

    python docs/img/make_world_pictures.py

It writes ``docs/img/worlds_example.png`` (the example world ``tests/world/data/small.yaml``)
and ``docs/img/worlds_generators.png`` (the ``generate:`` example of docs/worlds.md, kept in
``docs/img/generators.yaml``), both exactly as ``stairkit build`` draws ``elevation.png``
(same colours, legend and patch names).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from stairkit.export.plot_map import plot_elevation_png
from stairkit.maps import compute_clearance, rasterize
from stairkit.world import load_world

ROOT = Path(__file__).resolve().parents[2]
PICTURES = {
    ROOT / "tests" / "world" / "data" / "small.yaml": ROOT / "docs" / "img" / "worlds_example.png",
    ROOT / "docs" / "img" / "generators.yaml": ROOT / "docs" / "img" / "worlds_generators.png",
}
FOOT = (0.25, 0.13)  # sole length and width of hrp4 [m], for the drawing only
THRESHOLD = 0.16  # max(dz-, dz+) of hrp4 [m]


def main() -> None:
    """Render each world and save its picture."""
    for source, output in PICTURES.items():
        world = load_world(source)
        emap = rasterize(world)
        clearance = compute_clearance(emap, THRESHOLD)
        feet = {"left": world.start.left, "right": world.start.right}
        plot_elevation_png(output, np.asarray(emap.heights), emap.origin, emap.resolution,
                           clearance=np.asarray(clearance.clearance), feet=feet,
                           support=world.start.support, foot_size=FOOT,
                           goal=(world.goal.center, world.goal.radius), title=world.name,
                           patches=world.patches)
        print(f"wrote {output.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
