"""``stairkit simulate --online``: the on-line case of paper §4 (not a command of its own).

The robot starts knowing only the ground around its feet; its head depth camera maps the
world as it walks, the sensor-based planner (§4.3) replans once per step, and world
``events`` move, add or remove patches during the walk. Writes ``replay.npz``,
``trajectory.ply``, ``footsteps.json`` (the executed footsteps), ``map.npz`` and ``map.ply``
(the reconstructed elevation map).
"""

from __future__ import annotations

import argparse
from typing import Any

from stairkit.cli.common import output_dir
from stairkit.errors import InputError, SimulationError

__all__ = ["run_online"]


def run_online(args: argparse.Namespace, prepared: Any) -> int:
    """Walk ``prepared`` on-line and write its files; return the exit code.

    Raises:
        InputError: On options the on-line walk does not take (physics mode, --footsteps).
        SimulationError: If the walk ends without a support foot in the goal (exit 3).
    """
    import numpy as np

    from stairkit.export.atomic import AtomicOutput
    from stairkit.export.build_files import write_terrain_ply
    from stairkit.export.plan_files import write_footsteps_json
    from stairkit.export.replay_files import write_replay_npz, write_trajectory_ply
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
    final = walk.final_map
    heights = final.heights
    finite = heights[np.isfinite(heights)]
    replan_max = float(np.max(walk.replan_time_s)) if walk.replans else 0.0
    metrics: dict[str, Any] = {
        "mode": mode, "online": True, "steps": int(walk.executed.n_steps),
        "replans": int(walk.replans), "reached_goal": bool(walk.reached_goal),
        "replan_time_mean_s": float(np.mean(walk.replan_time_s)) if walk.replans else None,
        "replan_time_max_s": replan_max,
        "plan_kinds": list(walk.plan_kinds),
        "map_known_fraction": float(np.mean(~np.isnan(heights))),
    }
    folder = output_dir(args, world.name)
    current().begin("writing", what=f"{folder}/")
    with AtomicOutput(folder) as out:
        write_replay_npz(out.path("replay.npz"), walk.mjcf, walk, metrics)
        write_trajectory_ply(out.path("trajectory.ply"), walk)
        write_footsteps_json(out.path("footsteps.json"), walk.executed)
        final.save_npz(out.path("map.npz"))
        write_terrain_ply(out.path("map.ply"), heights, tuple(final.origin), final.resolution,
                          HeightColors(np.unique(finite).astype(float)))
    current().record(world=world.name, output=str(folder), **metrics)
    status = "goal reached" if walk.reached_goal else "goal missed"
    print(f"{world.name}: on-line ({mode}): {metrics['steps']} steps, {walk.replans} replans "
          f"(max {replan_max:.3f} s), map "
          f"{100 * metrics['map_known_fraction']:.0f}% known; {status} -> {folder}/")
    if not walk.reached_goal:
        raise SimulationError(f"{world.name}: the on-line walk ended without a support foot "
                              f"in the goal after {walk.replans} replans")
    return 0
