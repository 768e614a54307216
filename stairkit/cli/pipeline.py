"""Stages shared by several commands: load a world with its robot and maps, plan it.

Commands call these so that every command resolves defaults (command line, then the world's
``planner`` block, then the robot file) and builds maps the same way.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from stairkit.errors import InputError

__all__ = ["Prepared", "prepare_world", "plan_prepared"]


@dataclass(frozen=True)
class Prepared:
    """A loaded world with its robot, elevation map and clearance map."""

    world: Any
    robot: Any
    emap: Any
    clearance: Any


def prepare_world(path: str | Path) -> Prepared:
    """Load and validate a world file, its robot, and rasterize its maps.

    Raises:
        InputError: If the file does not exist.
        WorldError: If the world is invalid.
        RobotError: If its robot cannot be loaded.
    """
    from stairkit.maps import compute_clearance, rasterize
    from stairkit.robot import load_robot
    from stairkit.world import load_world

    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: world file not found")
    world = load_world(path)
    robot = load_robot(world.robot, relative_to=path.resolve().parent)
    emap = rasterize(world)
    clearance = compute_clearance(emap, robot.planner.clearance_threshold)
    return Prepared(world=world, robot=robot, emap=emap, clearance=clearance)


def plan_prepared(
    prepared: Prepared,
    criterion: str | None = None,
    budget: float | None = None,
    iterations: int | None = None,
    seed: int | None = None,
    planner: str = "rrtstar",
    preset: str | None = None,
) -> Any:
    """Plan footsteps on a prepared world (defaults: world ``planner`` block, then robot)."""
    from stairkit.planner import plan_world

    return plan_world(
        prepared.world,
        prepared.robot,
        prepared.emap,
        prepared.clearance,
        criterion=criterion,
        budget=budget,
        iterations=iterations,
        seed=seed,
        planner=planner,
        preset=preset,
    )
