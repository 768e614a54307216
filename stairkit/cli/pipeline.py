"""Stages shared by several commands: load a world with its robot and maps, plan it.

Commands call these so that every command resolves defaults (command line, then the world's
``planner`` block, then the robot file) and builds maps the same way. Each reports its stage
(``build``, ``compile`` on a cold kernel cache, ``plan``) to :func:`stairkit.progress.current`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from stairkit.errors import InputError

__all__ = ["Prepared", "WalkProgress", "prepare_world", "plan_prepared", "walk_stages"]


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
    from stairkit.progress import current

    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: world file not found")
    reporter = current()
    with reporter.stage("build", what=str(path)):
        from stairkit.maps import compute_clearance, rasterize
        from stairkit.robot import load_robot
        from stairkit.world import load_world

        world = load_world(path)
        robot = load_robot(world.robot, relative_to=path.resolve().parent)
        emap = rasterize(world)
        reporter.detail(f"{world.name}: {emap.heights.shape[1]} x {emap.heights.shape[0]} "
                        f"cells of {float(emap.resolution):g} m, {len(world.patches)} patches")
        clearance = compute_clearance(emap, robot.planner.clearance_threshold)
    return Prepared(world=world, robot=robot, emap=emap, clearance=clearance)


def plan_prepared(
    prepared: Prepared,
    criterion: str | None = None,
    budget: float | None = None,
    iterations: int | None = None,
    seed: int | None = None,
    planner: str = "rrtstar",
) -> Any:
    """Plan footsteps on a prepared world (defaults: world ``planner`` block, then robot)."""
    from stairkit.planner import plan_world
    from stairkit.planner.rrtstar import warm_up
    from stairkit.planner.rrtstar_kernel import expand_tree
    from stairkit.progress import compiling, current

    robot = prepared.robot
    with compiling("planner", [expand_tree]):
        warm_up(robot.planner, robot.foot_size)
    expected = None
    if iterations is None:
        expected = budget or prepared.world.planner.budget or robot.planner.budget
    with current().stage("plan", expected_s=expected, what=f"({planner})"):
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
        )


class WalkProgress:
    """``progress(t, duration)`` of a walk: the first call starts the walk's stage.

    Args:
        stage: Name of the stage the walk itself runs in (``physics`` or ``kinematic``).
    """

    def __init__(self, stage: str) -> None:
        self.stage = stage
        self.started = False

    def __call__(self, t: float, duration: float) -> None:
        """Report ``t`` of ``duration`` seconds walked."""
        from stairkit.progress import current

        reporter = current()
        if not self.started:
            reporter.begin(self.stage)
            self.started = True
        reporter.advance(t, duration, f"{t:.1f}/{duration:.1f} s walked")

    def close(self) -> None:
        """Nothing to release (the reporter ends the stage)."""


def walk_stages(mode: str) -> WalkProgress:
    """Compile the gait kernels (said once, on a cold cache), start the ``gait`` stage.

    Returns:
        The progress callback of the walk, which starts the ``mode`` stage (physics or
        kinematic) when the walk reports first.
    """
    from stairkit.gait.mpc_fast import KERNELS, warm_up
    from stairkit.progress import compiling, current

    with compiling("gait", KERNELS):
        warm_up()
    current().begin("gait")
    return WalkProgress("physics" if mode == "physics" else "kinematic")
