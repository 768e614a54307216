"""``stairkit check WORLD.yaml FOOTSTEPS.json``: validate a plan against R1-R3 and the goal."""

from __future__ import annotations

import argparse
import sys

from stairkit.cli.common import RawFormatter

__all__ = ["add_parser", "run"]

DESCRIPTION = """\
Check any footstep plan file against the world it walks in, with the plain reference
implementation of the paper's requirements (docs/planner.md, "Checker"):

  R1  every footstep lies on one horizontal patch (enlarged footprint, map height)
  R2  feet alternate; each footstep is kinematically admissible after the previous one
  R3  each swing is collision-free with the foot's extent; the body cylinder is free
  goal  a support footstep lies in the goal disc

Writes nothing. Exit 0 when the plan is feasible, 3 naming the first failing footstep
and requirement otherwise, 2 on an unreadable world or plan file.

example:
  stairkit check worlds/maze.yaml build/maze/footsteps.json
"""


def add_parser(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Register ``check`` on the command's subparsers."""
    parser = sub.add_parser("check", help="validate a plan file against R1-R3 and the goal",
                            description=DESCRIPTION, formatter_class=RawFormatter)
    parser.add_argument("world", metavar="WORLD.yaml", help="world file")
    parser.add_argument("footsteps", metavar="FOOTSTEPS.json", help="plan file")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Check ``args.footsteps`` in ``args.world``; return the exit code."""
    from stairkit.cli.common import existing_file
    from stairkit.cli.pipeline import prepare_world
    from stairkit.errors import PlanInvalidError
    from stairkit.progress import current

    plan_path = existing_file(args.footsteps, "footstep plan")
    prepared = prepare_world(args.world)  # prints the first stage line before heavy imports
    from stairkit.planner import check_plan, load_plan
    from stairkit.planner.api import world_params

    plan = load_plan(plan_path)
    world, robot = prepared.world, prepared.robot
    if plan.world_sha256 and plan.world_sha256 != world.sha256:
        print(f"stairkit check: note: {plan_path} was planned for world {plan.world!r} with "
              "another file content (world_sha256 differs)", file=sys.stderr)
    current().begin("check", what=f"({plan.n_steps} steps)")
    # The same effective parameters as ``plan``: the robot's, with the world's overrides.
    params = world_params(robot.planner, world.planner.extra)
    report = check_plan(plan, prepared.emap, params, world.goal.center,
                        float(world.goal.radius), robot.foot_size)
    current().end()
    current().record(world=world.name, footsteps=str(plan_path), feasible=bool(report.ok),
                     message=report.message)
    if not report.ok:
        raise PlanInvalidError(f"{plan_path}: {report.message}")
    print(f"{plan_path}: {report.message}")
    return 0
