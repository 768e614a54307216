"""A world under test, and the validation of every world of a run.

Every world (and golden file) is validated before anything runs: a bad one is exit 2
before any output.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from stairkit.errors import InputError, StairkitError
from stairkit.testing.golden import golden_path, load_golden
from stairkit.world.checker import WorldValidationError

__all__ = ["Scenario", "load_scenario", "validate_worlds"]


@dataclass(frozen=True)
class Scenario:
    """A loaded world with its robot, elevation map and clearance map.

    It has the fields of :class:`stairkit.maps.prepared.Prepared` (which it is built
    from), so the simulator's ``run_walk`` and ``run_online_walk`` accept it.
    """

    path: Path
    world: Any
    robot: Any
    emap: Any
    clearance: Any


def load_scenario(path: Path | str) -> Scenario:
    """Load a world file, its robot and its maps.

    Raises:
        InputError: If the file does not exist.
        WorldError: If the world is invalid.
        RobotError: If its robot cannot be loaded.
    """
    from stairkit.maps.prepared import prepare_world

    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: world file not found")
    prepared = prepare_world(path)
    return Scenario(path=path, world=prepared.world, robot=prepared.robot,
                    emap=prepared.emap, clearance=prepared.clearance)


def validate_worlds(paths: list[Path], update_golden: bool = False) -> list[Any]:
    """Load and validate every world (and its golden file) before any runs.

    Args:
        paths: World files.
        update_golden: Golden files will be written: every plan expectation must then
            run under ``iterations`` (deterministic).

    Returns:
        The validated worlds, in order.

    Raises:
        WorldValidationError: Listing every error of every world (exit 2).
    """
    from stairkit.world import load_world

    worlds, errors = [], []
    for path in paths:
        try:
            if not path.is_file():
                raise InputError(f"{path}: world file not found")
            world = load_world(path)
            load_golden(golden_path(path))
        except WorldValidationError as exc:
            errors += exc.errors
            continue
        except StairkitError as exc:
            errors.append(str(exc))
            continue
        plan = world.expect.plan if world.expect else None
        if update_golden and plan is not None and plan.iterations is None:
            errors.append(f"{path}: expect.plan: --update-golden needs deterministic plans: "
                          "set expect.plan.iterations instead of budget")
        worlds.append(world)
    if errors:
        raise WorldValidationError(errors)
    return worlds
