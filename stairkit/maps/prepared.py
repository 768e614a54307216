"""A world ready for planning and simulation: the world, its robot and its two maps.

:func:`prepare_world` is the one place that loads a world file (or a bundled world by
name), its robot, and rasterizes the elevation and clearance maps, so that every command,
the planner's tests and the simulator build them the same way. The clearance map is
computed when first asked for: ``stairkit plan`` on a world the R2 reachability field
proves unreachable never needs it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

from stairkit.errors import InputError
from stairkit.maps.clearance import ClearanceMap, compute_clearance
from stairkit.maps.elevation import ElevationMap
from stairkit.maps.rasterize import rasterize
from stairkit.resources import bundled_dir, bundled_world
from stairkit.robot import Robot, load_robot
from stairkit.world import World, load_world

__all__ = ["Prepared", "prepare_world", "resolve_world_path"]


@dataclass(frozen=True)
class Prepared:
    """A loaded world with its robot, elevation map and clearance map.

    Attributes:
        world: The validated world.
        robot: Its robot.
        emap: The elevation map rasterized from its patches.
    """

    world: World
    robot: Robot
    emap: ElevationMap

    @cached_property
    def clearance(self) -> ClearanceMap:
        """The clearance map of ``emap`` at the robot's threshold (computed on first use)."""
        return compute_clearance(self.emap, self.robot.planner.clearance_threshold)


def resolve_world_path(path: str | Path) -> Path:
    """The world file named by ``path``: an existing file, else a bundled world's name.

    Raises:
        InputError: If it is neither (the message lists the bundled worlds).
    """
    path = Path(path)
    if path.is_file():
        return path
    bundled = bundled_world(str(path))
    if bundled is not None:
        return bundled
    names = sorted(p.stem for p in bundled_dir("worlds").glob("*.yaml"))
    raise InputError(f"{path}: world file not found (bundled worlds: "
                     f"{', '.join(names) or 'none'})")


def prepare_world(path: str | Path,
                  on_loaded: Callable[[World, Robot], None] | None = None) -> Prepared:
    """Load and validate a world file (or bundled world), its robot, and rasterize its maps.

    Args:
        path: World file, or a bundled world's name.
        on_loaded: Called with the world and its robot once both are loaded, before the
            maps are built (a command starts work that needs only them).

    Raises:
        InputError: If the file does not exist and no bundled world has that name.
        WorldError: If the world is invalid.
        RobotError: If its robot cannot be loaded.
    """
    path = resolve_world_path(path)
    world = load_world(path)
    robot = load_robot(world.robot, relative_to=path.resolve().parent)
    if on_loaded is not None:
        on_loaded(world, robot)
    return Prepared(world=world, robot=robot, emap=rasterize(world))
