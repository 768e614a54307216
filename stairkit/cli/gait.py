"""``stairkit gait WORLD.yaml [--footsteps FILE] [-o DIR]``: 3D IS-MPC gait of a plan."""

from __future__ import annotations

import argparse
import time

from stairkit.cli.common import (
    RawFormatter,
    add_output_option,
    add_plan_options,
    existing_file,
    output_dir,
)

__all__ = ["add_parser", "run"]

DESCRIPTION = """\
Generate the CoM/ZMP trajectories of the paper's 3D IS-MPC (§3.3) for a footstep plan
(IS-MPC only, no robot model): one QP per tick of delta over the whole walk, from rest
over the initial stance to rest over the last one.

  gait.npz   time, com, com_vel, zmp, box_center, box_yaw, box_size, eta, qp_solve_s
             (contract §3) and more: com_acc, zmp_vel, v_max, footsteps, contact, step
  gait.png   x, y, z of CoM and ZMP against time inside the moving box, and a top view
             of the soles and paths over the terrain

Without --footsteps the world is planned first (the planning options below apply).
Exit 3 if the MPC cannot realize the plan (an infeasible QP, a step too long for v_max);
the message names the step and the time. Equations and timing: docs/gait.md.

example:
  stairkit gait worlds/rod.yaml --iterations 20000
  stairkit plan worlds/rod.yaml -o /tmp/rod && \\
    stairkit gait worlds/rod.yaml --footsteps /tmp/rod/footsteps.json -o /tmp/rod
"""


def add_parser(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Register ``gait`` on the command's subparsers."""
    parser = sub.add_parser(
        "gait", help="3D IS-MPC: CoM and ZMP trajectories of a footstep plan",
        description=DESCRIPTION, formatter_class=RawFormatter,
    )
    parser.add_argument("world", metavar="WORLD.yaml", help="world file (see docs/worlds.md)")
    parser.add_argument("--footsteps", metavar="FILE", default=None,
                        help="footsteps.json to use instead of planning")
    parser.add_argument("--method", choices=("fast", "cvxpy"), default="fast",
                        help="QP solve path: fast (dual active set) or cvxpy (Clarabel)")
    add_plan_options(parser)
    add_output_option(parser)
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Plan (unless ``--footsteps``), run IS-MPC and write the files; return the exit code."""
    from stairkit.cli import prewarm
    from stairkit.cli.pipeline import kernel_groups, plan_prepared, prepare_world
    from stairkit.errors import PlanNotFoundError
    from stairkit.progress import compiling, current

    reporter = current()
    kernels = kernel_groups(None if args.footsteps else args.planner, args.method == "fast")
    prepared = prepare_world(args.world, kernels)  # the first stage line before heavy imports
    import numpy as np

    from stairkit.planner.footsteps import load_plan

    world, robot = prepared.world, prepared.robot
    if args.footsteps is not None:
        plan = load_plan(existing_file(args.footsteps, "footsteps file"))
    else:
        outcome = plan_prepared(prepared, criterion=args.criterion, budget=args.budget,
                                iterations=args.iterations, seed=args.seed,
                                planner=args.planner, preset=args.preset)
        if not outcome.success or outcome.plan is None:
            raise PlanNotFoundError(f"{world.name}: {outcome.summary()}")
        plan = outcome.plan
    from stairkit.gait import check_balance, generate_gait
    from stairkit.gait.mpc_fast import KERNELS, warm_up

    if args.method == "fast":
        with compiling("gait", KERNELS):
            prewarm.wait(["gait"])
            warm_up()
    reporter.begin("gait", what=f"({args.method}, {plan.n_steps} steps)")
    start = time.perf_counter()
    gait = generate_gait(plan, robot, method=args.method)
    elapsed = time.perf_counter() - start
    report = check_balance(gait, robot.foot_size)
    folder = output_dir(args, world.name)
    reporter.begin("writing", what=f"{folder}/")
    from stairkit.export.atomic import AtomicOutput
    from stairkit.export.gait_files import write_gait_npz
    from stairkit.export.plot_gait import draw_gait

    with AtomicOutput(folder) as out:
        write_gait_npz(out.path("gait.npz"), gait)
        draw_gait(out.path("gait.png"), gait, robot.foot_size, title=world.name,
                  emap=prepared.emap)
    reporter.end()
    duration = float(gait.time[-1])
    median_ms = 1e3 * float(np.median(gait.qp_solve_s))
    reporter.record(world=world.name, output=str(folder), method=args.method,
                    steps=int(plan.n_steps), walk_s=duration, ticks=len(gait.time),
                    median_tick_ms=median_ms, gait_s=elapsed,
                    box_excess_m=float(report.box_excess),
                    pyramid_margin=float(report.pyramid_margin),
                    friction_ratio=float(report.friction_ratio))
    print(
        f"{world.name}: {plan.n_steps} steps, {duration:.2f} s walk, {len(gait.time)} ticks "
        f"({args.method}: median {median_ms:.3f}"
        f" ms per tick, {elapsed:.2f} s in all); ZMP box excess {report.box_excess:+.4f} m, "
        f"pyramid margin {report.pyramid_margin:.3f}, friction ratio "
        f"{report.friction_ratio:.3f} -> {folder}/"
    )
    return 0
