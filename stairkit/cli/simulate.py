"""``stairkit simulate WORLD.yaml``: plan, gait, whole-body control and MuJoCo physics."""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from stairkit.cli.common import (
    RawFormatter,
    add_output_option,
    add_plan_options,
    bounded_float,
    existing_file,
    output_dir,
)

if TYPE_CHECKING:
    from stairkit.export.pictures import BackgroundPictures

__all__ = ["add_parser", "run"]

DESCRIPTION = """\
Walk a world end to end: build its scene, plan footsteps (or read --footsteps), generate
the 3D IS-MPC gait, and track it with the kinematic controller (Pinocchio, 100 Hz) on the
robot simulated by MuJoCo (500 Hz, position servos); or, with --mode kinematic, record
the controller's motion without physics.

  replay.npz       format, mjcf, mode, time, qpos (T, nq), com, zmp, com_ref, zmp_ref
                   (contract §3), and the rest of the walk's recording (com_vel, soles,
                   sole_ref, footstep, force, foot_force, other_force), landing_errors,
                   landing_yaw_errors, landing_footsteps, metrics
  trajectory.ply   CoM (red), ZMP (green), left sole (blue), right sole (yellow) paths
  footsteps.json   the footstep plan walked (planned, or the --footsteps file)
  plan.png         that plan over the elevation map (as `stairkit plan` draws it)
  gait.png         the IS-MPC CoM/ZMP plot, its top view over the terrain
                   (both pictures drawn by a second process during the walk)

World events (a crate appearing, a patch moving) are applied to the physics scene at
their times, as on-line: a plan made before the event meets the new world; the summary
says when they were applied. --mpc-loop closed re-solves IS-MPC every control tick from
the measured CoM (paper Fig. 2; default: open, the gait computed before the walk).

Exit 3 if no plan is found, the robot falls (time, cause, last footstep and its landing
error named; the files of the walk up to the fall are written) or it ends without a
support foot in the goal. A poor landing is not a fall: its error is in the metrics.
Details: docs/simulation.md. Watch the result with `stairkit replay DIR/replay.npz`.

With --online (paper §4; physics by default, --mode kinematic records the controller;
docs/online.md) the robot knows only the ground around its feet: its head depth camera
builds the map, the sensor-based planner replans during every step, world events move
obstacles; it also writes footsteps.json (executed), map.npz,
map.ply, map_sequence.npz (the map at each replan) and online.png.
Details: docs/online.md.

example:
  stairkit simulate worlds/rod.yaml --iterations 3000
  stairkit simulate worlds/rod.yaml --footsteps build/rod/footsteps.json --mode kinematic
  stairkit simulate tests/data/online_block.yaml --online
"""


def add_parser(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Register ``simulate`` on the command's subparsers."""
    parser = sub.add_parser(
        "simulate", help="plan, gait, control and MuJoCo physics of a whole walk",
        description=DESCRIPTION, formatter_class=RawFormatter,
    )
    parser.add_argument("world", metavar="WORLD.yaml", help="world file (see docs/worlds.md)")
    parser.add_argument("--footsteps", metavar="FILE", default=None,
                        help="footsteps.json to walk instead of planning")
    parser.add_argument("--mode", choices=("physics", "kinematic"), default=None,
                        help="physics: MuJoCo simulation; kinematic: controller only "
                        "(default: physics)")
    parser.add_argument("--online", action="store_true",
                        help="the on-line case of §4: map with the head depth camera and "
                        "replan during every step (docs/online.md)")
    parser.add_argument("--base-noise", type=bounded_float(0.0, 1.0), default=0.0,
                        metavar="STD",
                        help="noise on the measured base pose (localization error) [m, rad]")
    parser.add_argument("--mpc-loop", choices=("open", "closed"), default="open",
                        help="closed: IS-MPC re-solved every control tick from the measured "
                        "CoM (paper Fig. 2); open: the gait computed before the walk")
    parser.add_argument("--pictures", choices=("background", "inline"), default="background",
                        help="background: plan.png and gait.png drawn by a second process "
                        "during the walk; inline: drawn by this process at the end")
    add_plan_options(parser)
    add_output_option(parser)
    parser.set_defaults(run=run)


def _load_plan(args: argparse.Namespace, prepared: Any) -> Any:
    from stairkit.errors import PlanNotFoundError
    from stairkit.planner.footsteps import load_plan

    if args.footsteps is not None:
        return load_plan(existing_file(args.footsteps, "footsteps file"))
    from stairkit.cli.pipeline import plan_prepared

    outcome = plan_prepared(prepared, criterion=args.criterion, budget=args.budget,
                            iterations=args.iterations, seed=args.seed,
                            planner=args.planner, preset=args.preset)
    if not outcome.success or outcome.plan is None:
        raise PlanNotFoundError(f"{prepared.world.name}: {outcome.summary()}")
    return outcome.plan


def run(args: argparse.Namespace) -> int:
    """Run the walk and write its files; return the exit code."""
    from stairkit.cli.pipeline import kernel_groups, prepare_world
    from stairkit.errors import InputError

    if args.base_noise < 0:
        raise InputError(f"--base-noise: expected a non-negative number, got {args.base_noise}")
    timings: dict[str, float] = {}
    clock = time.perf_counter()
    kernels = () if args.online else kernel_groups(
        None if args.footsteps else args.planner, gait=True, physics=args.mode != "kinematic")
    prepared = prepare_world(args.world, kernels)  # the first stage line before heavy imports
    if args.online:
        from stairkit.cli.online import run_online

        return run_online(args, prepared)
    args.mode = args.mode or "physics"
    world, robot = prepared.world, prepared.robot
    timings["build"] = time.perf_counter() - clock
    clock = time.perf_counter()
    plan = _load_plan(args, prepared)
    timings["plan"] = time.perf_counter() - clock
    from stairkit.export.pictures import BackgroundPictures
    from stairkit.export.plot_gait import draw_gait
    from stairkit.export.plot_plan import draw_world_plan

    with BackgroundPictures(background=args.pictures == "background") as pictures:
        # plan.png and gait.png are drawn by a second process during the gait and physics
        pictures.draw("plan.png", draw_world_plan, plan, prepared.emap, world, robot.foot_size)

        def draw_gait_picture(gait: Any) -> None:
            pictures.draw("gait.png", draw_gait, gait, robot.foot_size, title=world.name,
                          emap=prepared.emap)

        return _walk_and_write(args, prepared, plan, timings, pictures, draw_gait_picture)


def _walk_and_write(args: argparse.Namespace, prepared: Any, plan: Any,
                    timings: dict[str, float], pictures: BackgroundPictures,
                    on_gait: Callable[[Any], None]) -> int:
    """Walk the plan (pictures drawn meanwhile), write the files; return the exit code."""
    import numpy as np

    from stairkit.cli.pipeline import walk_stages
    from stairkit.errors import SimulationError
    from stairkit.progress import current
    from stairkit.sim import SimOptions, run_walk

    world = prepared.world
    progress = walk_stages(args.mode)
    try:
        options = SimOptions(mode=args.mode, base_noise=args.base_noise,
                             mpc_loop=args.mpc_loop)
        outcome = run_walk(prepared, plan, progress=progress, options=options,
                           on_gait=on_gait)
    finally:
        progress.close()
    timings.update(outcome.stage_time)
    result = outcome.result
    goal = np.asarray(world.goal.center, dtype=np.float64)
    metrics = _metrics(result, plan, timings, outcome.reached_goal, len(world.events))
    folder = output_dir(args, world.name)
    current().begin("writing", what=f"{folder}/")
    from stairkit.export.atomic import AtomicOutput
    from stairkit.export.plan_files import write_footsteps_json
    from stairkit.export.replay_files import write_replay_npz, write_trajectory_ply

    with AtomicOutput(folder) as out:
        write_replay_npz(out.path("replay.npz"), outcome.walk.mjcf, result, metrics)
        write_trajectory_ply(out.path("trajectory.ply"), result)
        write_footsteps_json(out.path("footsteps.json"), plan)
        pictures.collect(out)  # plan.png, gait.png: drawn during the walk
    current().record(world=world.name, output=str(folder), **metrics)
    print(_summary(world.name, metrics, folder))
    if outcome.error is not None:
        raise outcome.error
    if not outcome.reached_goal:
        raise SimulationError(f"{world.name}: the walk ended without a support foot in the "
                              f"goal (centre {tuple(goal.round(3))}, radius {world.goal.radius})")
    return 0


def _metrics(result: Any, plan: Any, timings: dict[str, float], reached: bool,
             events: int) -> dict[str, Any]:
    """The walk's summary (computed once by the simulator) with the plan and stage times."""
    return result.summary() | {
        "steps": int(plan.n_steps), "reached_goal": reached, "stage_time_s": timings,
        "world_events": events,
    }


def _summary(name: str, m: dict[str, Any], folder: Any) -> str:
    ratio = f"{m['force_ratio_ref_peak']:.3f} in the gait" if m["mode"] == "kinematic" else (
        f"{m['force_ratio_peak']:.3f} (p99 {m['force_ratio_p99']:.3f}, gait "
        f"{m['force_ratio_ref_peak']:.3f})")
    landing = "n/a" if m["landing_error_max_m"] is None else (
        f"{m['landing_error_max_m']:.3f} m, {m['landing_yaw_error_max_rad']:.3f} rad")
    status = "fell" if m["fall"] else ("goal reached" if m["reached_goal"] else "goal missed")
    events = ""
    if m["world_events"]:
        applied = ", ".join(f"{t:.1f}" for t in m["events_applied_s"]) or "none reached"
        events = f"; world events applied to the scene at t = {applied} s"
        for held in m.get("events_held", []):
            until = ("to the end of the walk" if held["applied_s"] is None else
                     f"until t = {held['applied_s']:.1f} s")
            events += (f" (the event of t = {held['scheduled_s']:.1f} s held back {until}: "
                       f"its terrain would have appeared inside {held['robot_geom']})")
    return (f"{name}: {m['steps_done']}/{m['steps']} steps, {m['distance_m']:.2f} m, "
            f"{m['sim_time_s']:.1f} s simulated in {m['wall_time_s']:.2f} s "
            f"({m['real_time_factor']:.1f}x real time, {m['mode']}, IS-MPC {m['mpc_loop']} "
            f"loop); max ZMP error {m['zmp_error_max_m']:.3f} m (rms "
            f"{m['zmp_error_rms_m']:.3f}), peak force ratio {ratio}, max landing error "
            f"{landing}{events}; {status} -> {folder}/")
