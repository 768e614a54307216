"""``stairkit simulate --online``: the on-line case of paper §4 (not a command of its own).

The robot starts knowing only the ground around its feet; its head depth camera maps the
world as it walks, the sensor-based planner (§4.3) replans once per step, and world
``events`` move, add or remove patches during the walk. Writes ``replay.npz``,
``trajectory.ply``, ``footsteps.json`` (the executed footsteps), ``map.npz`` and ``map.ply``
(the reconstructed elevation map), ``map_sequence.npz`` (the map given to every replan)
and ``online.png`` (true and reconstructed maps, replan times).
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from stairkit.cli.common import output_dir
from stairkit.errors import InputError, SimulationError

if TYPE_CHECKING:
    from stairkit.sim.online.checks import LandingCheck

__all__ = ["SOLE_BINS_CM", "landing_summary", "online_metrics", "run_online", "sole_histogram"]

#: Bin edges of the landings' height error under the footprint [cm] (last bin open).
SOLE_BINS_CM = (0.0, 0.5, 1.0, 2.0, 4.0, 8.0)


def sole_histogram(landings: Any) -> dict[str, int]:
    """Landings per bin of their largest height error under R1's footprint [cm].

    Bins :data:`SOLE_BINS_CM`.

    Keys ``"a-b"`` [cm] (``"8-"``: 8 cm and more, holes included).
    """
    edges = SOLE_BINS_CM
    names = [f"{a:g}-{b:g}" for a, b in zip(edges, edges[1:])] + [f"{edges[-1]:g}-"]
    counts = dict.fromkeys(names, 0)
    for c in landings:
        cm = 100.0 * c.sole_error
        k = sum(cm >= e for e in edges[1:])
        counts[names[k]] += 1
    return counts


def online_metrics(walk: Any) -> dict[str, Any]:
    """The numbers of an on-line walk (replay.npz ``metrics``, benchmarks)."""
    import numpy as np

    stepping = ~np.array(walk.standstill, dtype=bool)
    times = walk.replan_time_s
    moving = times[stepping] if stepping.any() else np.zeros(1)
    q = walk.map_quality
    failed = [c for c in walk.landings if not c.ok]
    return {
        "mode": walk.mode, "online": True, "steps": int(walk.executed.n_steps),
        "replans": int(walk.replans), "reached_goal": bool(walk.reached_goal),
        "reason": walk.reason,
        "replan_time_mean_s": float(moving.mean()), "replan_time_max_s": float(moving.max()),
        "overruns": int(walk.overruns), "standstill_replans": int((~stepping).sum()),
        "stalled": bool(walk.stalled), "gait_stops": int(walk.gait_stops),
        "plan_kinds": {k: walk.plan_kinds.count(k) for k in sorted(set(walk.plan_kinds))},
        "ticks_during_planning": int(sum(i.ticks_during for i in walk.invocations)),
        "map_known_fraction": q.known_fraction, "map_known_cells": q.known,
        "map_wrong_cells": q.wrong, "map_wrong_at_edges": q.wrong_at_edges,
        "map_max_error_m": q.max_error,
        "landings_checked": len(walk.landings), "landings_failed": len(failed),
        "landing_failures": [c.message for c in failed][:10],
        "landing_height_error_max_m": max((c.height_error for c in walk.landings),
                                          default=0.0),
        # The height error under the landed footprints, cell by cell (R1's enlarged
        # footprint; sim.online.checks.footprint_errors).
        "sole_error_max_m": max((c.sole_error for c in walk.landings), default=0.0),
        "sole_error_hist": sole_histogram(walk.landings),
        "landings_sole_wrong": sum(c.sole_cells_wrong > 0 for c in walk.landings),
        "sole_cells_wrong": sum(c.sole_cells_wrong for c in walk.landings),
        "map_wrong_under_soles": sum(max(c.map_wrong, 0) for c in walk.landings),
        "sim_time_s": walk.sim_time,
        "fall": walk.fall,
        "events_held": [{"scheduled_s": a, "applied_s": b, "robot_geom": g}
                        for a, b, g in getattr(walk, "events_held", ())],
    }


def run_online(args: argparse.Namespace, prepared: Any) -> int:
    """Walk ``prepared`` on-line and write its files; return the exit code.

    Raises:
        InputError: On options the on-line walk does not take (--footsteps).
        SimulationError: If the walk ends without a support foot in the goal (exit 3).
    """
    import numpy as np

    from stairkit.export.atomic import AtomicOutput
    from stairkit.export.build_files import write_terrain_ply
    from stairkit.export.online_files import draw_online_summary, write_map_sequence_npz
    from stairkit.export.plan_files import write_footsteps_json
    from stairkit.export.replay_files import write_replay_npz, write_trajectory_ply
    from stairkit.maps import rasterize
    from stairkit.progress import current
    from stairkit.scene import HeightColors
    from stairkit.sim.online import ONLINE_MODES, run_online_walk

    mode = args.mode or ONLINE_MODES[0]
    if mode not in ONLINE_MODES:
        raise InputError(f"--online --mode {mode}: on-line walks run in "
                         f"{', '.join(ONLINE_MODES)} mode only (docs/online.md)")
    if args.footsteps is not None:
        raise InputError("--online --footsteps: an on-line walk plans as it maps; "
                         "give either --online or --footsteps")
    world = prepared.world
    current().begin("walk", what=f"(on-line, {mode})")
    walk = run_online_walk(prepared, prepared.robot, mode=mode, budget=args.budget,
                           iterations=args.iterations, seed=args.seed or 0)
    metrics = online_metrics(walk)
    final = walk.final_map
    heights = final.heights
    finite = heights[np.isfinite(heights)]
    folder = output_dir(args, world.name)
    current().begin("writing", what=f"{folder}/")
    with AtomicOutput(folder) as out:
        write_replay_npz(out.path("replay.npz"), walk.mjcf, walk, metrics)
        write_trajectory_ply(out.path("trajectory.ply"), walk)
        write_footsteps_json(out.path("footsteps.json"), walk.executed)
        final.save_npz(out.path("map.npz"))
        write_terrain_ply(out.path("map.ply"), heights, tuple(final.origin), final.resolution,
                          HeightColors(np.unique(finite).astype(float)))
        write_map_sequence_npz(out.path("map_sequence.npz"), walk,
                               (tuple(world.goal.center), float(world.goal.radius)),
                               prepared.robot.foot_size)
        draw_online_summary(out.path("online.png"), walk,
                            rasterize(world, at=walk.sim_time).heights, world,
                            prepared.robot.foot_size)
    current().record(world=world.name, output=str(folder), **metrics)
    q = walk.map_quality
    status = "goal reached" if walk.reached_goal else f"goal missed ({walk.reason})"
    print(f"{world.name}: on-line ({mode}): {metrics['steps']} steps, {walk.replans} replans "
          f"(mean {metrics['replan_time_mean_s']:.3f} s, max {metrics['replan_time_max_s']:.3f}"
          f" s, {walk.overruns} overruns, {metrics['standstill_replans']} standing still), "
          f"map {100 * q.known_fraction:.0f}% known, {q.wrong} cells wrong ({q.wrong_at_edges} "
          f"at edges); R1-R3 at landing {landing_summary(walk.landings)}; {status} -> {folder}/")
    if not walk.reached_goal:
        raise SimulationError(f"{world.name}: the on-line walk ended without a support foot "
                              f"in the goal after {walk.replans} replans: {walk.reason}")
    return 0


def landing_summary(landings: Sequence[LandingCheck]) -> str:
    """``ok``, or how many landings broke R1-R3 on the true map and why the first did.

    Args:
        landings: R1-R3 of every executed step at its landing.
    """
    bad = [c for c in landings if not c.ok]
    if not bad:
        return "ok"
    first = bad[0]
    where = ""
    if first.map_unknown >= 0 and first.map_wrong >= 0:
        where = (f"; under it {first.map_unknown} cells unknown, {first.map_wrong} wrong on "
                 f"the robot's map")
    return (f"VIOLATED at {len(bad)} of {len(landings)} (first: step {first.index} at "
            f"t = {first.time:.1f} s: {first.message}{where})")
