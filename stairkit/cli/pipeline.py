"""Stages shared by several commands: a prepared world, planned with the command's options.

Commands call these so that every command resolves defaults (command line, then the world's
``planner`` block, then the robot file) and builds maps the same way. Loading lives in
:mod:`stairkit.maps.prepared` (the planner, the simulator and the tests use it too); this
module hands it to the commands and imports it only when used, so that ``stairkit --help``
stays fast.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from stairkit.maps.prepared import Prepared
    from stairkit.planner import PlanOutcome

__all__ = ["Prepared", "prepare_world", "plan_prepared"]


def __getattr__(name: str) -> Any:
    """``Prepared``, imported on first use."""
    if name == "Prepared":
        from stairkit.maps.prepared import Prepared

        return Prepared
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def prepare_world(path: str | Path) -> Prepared:
    """:func:`stairkit.maps.prepared.prepare_world` (a file or a bundled world's name)."""
    from stairkit.maps.prepared import prepare_world as prepare

    return prepare(path)


def plan_prepared(
    prepared: Prepared,
    criterion: str | None = None,
    budget: float | None = None,
    iterations: int | None = None,
    seed: int | None = None,
    planner: str = "rrtstar",
) -> PlanOutcome:
    """Plan footsteps on a prepared world (defaults: world ``planner`` block, then robot)."""
    from stairkit.planner import PlanOptions, plan_world

    options = PlanOptions(criterion=criterion, budget=budget, iterations=iterations, seed=seed,
                          planner=planner)
    return plan_world(prepared.world, prepared.robot, prepared.emap, prepared.clearance,
                      options)
