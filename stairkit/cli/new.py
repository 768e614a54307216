"""``stairkit new WORLD.yaml --template stairs|stones|maze``: write a commented starter world."""

from __future__ import annotations

import argparse
import re
from pathlib import Path

from stairkit.cli.common import RawFormatter

__all__ = ["TEMPLATES", "add_parser", "render_template", "run"]

DESCRIPTION = """\
Write a starter world file, commented key by key, that builds and plans as it is:

  stairs   two flights of stairs joined by a landing (a `generate: stairs` item; its
           layout key makes it an L or a U)
  stones   a field of low stepping stones with height jitter (`generate: stones`)
  maze     walls with a doorway and a grid of low tiles (`generate: grid`)

The world's name is the file name (lower case, [a-z0-9_-]). The file is refused if it
exists, unless --force. Edit it, then `stairkit build` / `stairkit plan` it.
Every key: docs/worlds.md.

example:
  stairkit new my_stairs.yaml --template stairs
  stairkit build my_stairs.yaml && stairkit plan my_stairs.yaml --iterations 3000
"""

_HEADER = """\
# A stairkit world (format: docs/worlds.md). Units: metres and radians; z is up.
stairkit: 1                       # format version
name: {name}                      # also the default output folder build/{name}/
description: {description}
robot: hrp4                       # a bundled robot, or a folder with robot.yaml
map:
  resolution: 0.02                # cell side [m]
  extent: {extent}   # [xmin, ymin, xmax, ymax]: whole cells
  base: hole                      # height where no patch lies: a number or hole
"""

_STAIRS = """\
patches:                          # painted in order: the last patch containing a cell wins
  - name: floor
    height: 0.0
    rect: {min: [0.0, 0.0], max: [6.0, 3.0]}
  - name: top                     # the platform the last flight arrives on
    height: 0.32
    rect: {min: [4.4, 0.0], max: [6.0, 3.0]}
generate:                         # parametric layouts, expanded into patches at load time
  - stairs:
      name: flight                # patches flight-flight1, flight-landing1, flight-flight2
      start: [1.4, 1.5]           # middle of the first tread's leading edge [m]
      yaw: 0.0                    # direction of travel of the first flight [rad]
      width: 3.0
      tread: 0.5                  # depth of a tread [m]
      rise: 0.08                  # height change per tread [m] (negative: down)
      from: 0.0                   # height before the first tread [m]
      flights: [2, 2]             # treads per flight
      landing: 1.0                # landing depth [m]
      layout: straight            # straight, L or U (a U also takes gap); or turn: <radians>
                                  # (|turn| <= pi/2); L and U need a landing >= width
start:                            # sole poses [x, y, yaw]; support: the foot that stays
  left: [0.6, 1.625, 0.0]
  right: [0.6, 1.375, 0.0]
  support: right
goal: {center: [5.2, 1.5], radius: 0.5}
planner: {criterion: steps, budget: 5.0, seed: 0}
"""

_STONES = """\
patches:
  - name: floor
    height: 0.0
    rect: {min: [0.0, 0.0], max: [4.4, 2.4]}
generate:
  - stones:
      name: stone                 # patches stone-<ix>-<iy>
      min: [1.4, 0.8]             # the field's rectangle [m]
      max: [3.0, 1.8]
      size: 0.4                   # a stone [m]: one number (square) or [sx, sy]
      gap: 0.1                    # between stones [m]: one number or [gx, gy]
      stagger: false              # true: every other row shifted by half a pitch
      height: 0.06                # mean height [m]
      jitter: 0.03                # uniform height noise +- [m], rounded to the mm
      seed: 0                     # same seed, same field
      ground: none                # under the stones: none (keep the floor), a height, or
                                  # hole (a true stepping-stone field: the robot must step
                                  # from stone to stone; plan it with a larger budget)
start:
  left: [0.6, 0.525, 0.0]
  right: [0.6, 0.275, 0.0]
  support: right
goal: {center: [3.8, 1.3], radius: 0.4}
planner: {criterion: steps, budget: 5.0, seed: 0}
"""

_MAZE = """\
patches:
  - name: floor
    height: 0.0
    rect: {min: [0.0, 0.0], max: [5.0, 4.0]}
  - name: wall-1                  # 1.2 m walls: never stepped on nor over
    height: 1.2
    rect: {min: [2.4, 0.0], max: [2.6, 1.4]}
  - name: wall-2                  # the doorway between the walls is 1.2 m wide
    height: 1.2
    rect: {min: [2.4, 2.6], max: [2.6, 4.0]}
generate:
  - grid:                         # copies of one patch: tile-<i>-<j>
      name: tile
      patch: {height: 0.05, rect: {center: [3.4, 1.4], size: [0.6, 0.6]}}
      count: [2, 2]               # [nx, ny] copies
      spacing: [0.7, 1.0]         # [dx, dy] between copies [m]
start:
  left: [0.6, 2.125, 0.0]
  right: [0.6, 1.875, 0.0]
  support: right
goal: {center: [4.4, 2.0], radius: 0.4}
planner: {criterion: steps, budget: 5.0, seed: 0}
"""

#: Template name -> (description, extent, body).
TEMPLATES = {
    "stairs": ("two flights of stairs joined by a landing", "[0.0, 0.0, 6.0, 3.0]", _STAIRS),
    "stones": ("a field of low stepping stones", "[0.0, 0.0, 4.4, 2.4]", _STONES),
    "maze": ("two walls with a doorway, low tiles beyond", "[0.0, 0.0, 5.0, 4.0]", _MAZE),
}


def add_parser(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Register ``new`` on the command's subparsers."""
    parser = sub.add_parser("new", help="write a commented starter world (stairs, stones, maze)",
                            description=DESCRIPTION, formatter_class=RawFormatter)
    parser.add_argument("world", metavar="WORLD.yaml", help="world file to write")
    parser.add_argument("--template", choices=tuple(TEMPLATES), default="stairs",
                        help="starter layout")
    parser.add_argument("--force", action="store_true", help="overwrite an existing file")
    parser.set_defaults(run=run)


def render_template(template: str, name: str) -> str:
    """The text of a starter world.

    Args:
        template: One of :data:`TEMPLATES`.
        name: The world's name (``[a-z0-9_-]+``).
    """
    description, extent, body = TEMPLATES[template]
    return _HEADER.format(name=name, description=description, extent=extent) + body


def run(args: argparse.Namespace) -> int:
    """Write the starter world; return the exit code."""
    from stairkit.errors import InputError
    from stairkit.export.atomic import atomic_write_text
    from stairkit.progress import current
    from stairkit.world import parse_world

    path = Path(args.world)
    if path.suffix.lower() not in (".yaml", ".yml"):
        raise InputError(f"{path}: expected a file name ending in .yaml")
    if path.exists() and not args.force:
        raise InputError(f"{path}: already exists (use --force to overwrite)")
    name = re.sub(r"[^a-z0-9_-]+", "-", path.stem.lower()).strip("-") or "world"
    text = render_template(args.template, name)
    world = parse_world(text, source=str(path), base_dir=path.resolve().parent)
    atomic_write_text(path, text)
    current().record(world=world.name, template=args.template, path=str(path),
                     patches=len(world.patches))
    print(f"{path}: {args.template} world {world.name!r}, {len(world.patches)} patches; "
          f"next: stairkit build {path}")
    return 0
