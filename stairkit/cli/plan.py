"""``stairkit plan WORLD.yaml``: plan footsteps with RRT* (paper §3.2) or weighted A* (§5)."""

from __future__ import annotations

import argparse

from stairkit.cli.common import RawFormatter, add_output_option, add_plan_options, output_dir

__all__ = ["add_parser", "run"]

DESCRIPTION = """\
Plan a footstep sequence from the world's start stance to its goal disc and write:

  footsteps.json  the plan (contract §3; JSON Schema: docs/footsteps.schema.json)
  plan.png        top view: soles (left blue, right red), swing apexes, tree, goal
  tree.ply        with --tree-ply: the search tree (support footsteps and edges)

Criterion, budget and seed default to the world's planner block, then the robot file.
--iterations N runs exactly N iterations: the same world, seed and N give the same
footsteps, swings and cost, bit for bit. Exit 3 when no plan reaches the goal: the
message names why (a proof by the distance field, given at once without spending the
budget; or the closest stance reached, the obstacle in front of it and the requirement
that rejects most candidates there), and plan.png (plus tree.ply with --tree-ply) of the
search so far is written, atomically, but no footsteps.json. --planner optimal returns
the fewest steps of the catalogue lattice or proves there is no plan; it runs to the end
(or its memory bound, planner.max_states) unless --budget or --iterations is given.
Algorithm and choices: docs/planner.md.

example:
  stairkit plan worlds/maze.yaml --budget 5
  stairkit plan worlds/spacious.yaml --criterion height --iterations 20000 --seed 3
  stairkit plan worlds/rod.yaml --planner astar -o /tmp/rod
  stairkit plan worlds/hard/beam.yaml --planner optimal
  stairkit plan worlds/maze.yaml --preset paper --iterations 25000
"""


def add_parser(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Register ``plan`` on the command's subparsers."""
    parser = sub.add_parser("plan", help="plan footsteps (RRT*, weighted A*, optimal)",
                            description=DESCRIPTION, formatter_class=RawFormatter)
    parser.add_argument("world", metavar="WORLD.yaml", help="world file")
    add_plan_options(parser)
    add_output_option(parser)
    parser.add_argument("--tree-ply", action="store_true",
                        help="also write tree.ply with the search tree")
    parser.set_defaults(run=run)


def check_plan_arguments(args: argparse.Namespace) -> None:
    """Reject a non-positive budget or a negative iteration count (exit 2).

    Raises:
        InputError: With the option and the value.
    """
    from stairkit.errors import InputError

    if args.budget is not None and not args.budget > 0:
        raise InputError(f"--budget: expected a positive number of seconds, got {args.budget}")
    if args.iterations is not None and args.iterations < 0:
        raise InputError(f"--iterations: expected a non-negative integer, got {args.iterations}")
    if args.seed is not None and args.seed < 0:
        raise InputError(f"--seed: expected a non-negative integer, got {args.seed}")


def run(args: argparse.Namespace) -> int:
    """Plan the world named by ``args.world``; return the exit code."""
    from stairkit.cli.pipeline import kernel_groups, plan_prepared, prepare_world, prove_prepared
    from stairkit.errors import PlanNotFoundError
    from stairkit.progress import current

    check_plan_arguments(args)
    prepared = prepare_world(args.world, kernel_groups(args.planner, gait=False))
    world = prepared.world
    # A goal the R2 field proves unreachable is answered here: no clearance map, no planner
    # module or kernel, a raster picture of the reachable region (docs/planner.md).
    proof = prove_prepared(prepared, criterion=args.criterion, seed=args.seed,
                           planner=args.planner, preset=args.preset)
    if proof is not None:
        outcome = proof.outcome
    else:
        outcome = plan_prepared(prepared, criterion=args.criterion, budget=args.budget,
                                iterations=args.iterations, seed=args.seed,
                                planner=args.planner, preset=args.preset)
    summary = f"{world.name}: {args.planner}: {outcome.summary()}"
    folder = output_dir(args, world.name)
    start = world.start.soles()
    current().begin("writing", what=f"{folder}/")
    from stairkit.export.atomic import AtomicOutput
    from stairkit.export.plan_files import (
        write_footsteps_json,
        write_plan_png,
        write_proof_png,
        write_tree_ply,
    )

    with AtomicOutput(folder) as out:
        if outcome.plan is not None:
            write_footsteps_json(out.path("footsteps.json"), outcome.plan)
        else:  # no plan: an earlier run's plan must not stay beside this picture
            out.discard("footsteps.json")
        title = summary if outcome.plan is not None else summary.split("; ")[0]
        goal = (world.goal.center, float(world.goal.radius))
        if proof is not None:
            write_proof_png(out.path("plan.png"), proof.reach.reached, prepared.emap,
                            prepared.robot.foot_size, *goal, start, title=title)
        else:
            write_plan_png(out.path("plan.png"), outcome, prepared.emap,
                           prepared.robot.foot_size, *goal, start, title=title)
        if args.tree_ply:
            write_tree_ply(out.path("tree.ply"), outcome.tree)
        else:
            out.discard("tree.ply")
    if outcome.plan is None:
        raise PlanNotFoundError(f"{summary} (search drawn in {folder}/plan.png)")
    current().record(world=world.name, output=str(folder), planner=args.planner,
                     success=bool(outcome.success), steps=int(outcome.plan.n_steps),
                     cost=float(outcome.cost), iterations=int(outcome.iterations))
    print(f"{summary} -> {folder}/")
    return 0
