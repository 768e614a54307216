"""Real-time factor of whole simulated walks, and the wall time of each stage.

Usage:
    python benchmarks/bench_simulate.py [WORLD.yaml ...] [--iterations N] [--mode M]

Default walks: the staircase test world ``tests/sim/data/stairs_walk.yaml`` with its
hand-written plan (3 steps of 8 cm up, a platform, 3 down; 18 steps), then every bundled
world under ``worlds/`` planned with ``--iterations`` RRT* iterations (seed 0; a world
without a plan is reported and skipped). Stages: build (world load, rasterization,
clearance), plan, gait (IS-MPC fast path), scene (MJCF, compile, reference), simulate
(the control loop: controller at 100 Hz, MuJoCo at 500 Hz; split into control, physics
and the rest: state read-out, contact forces, fall checks). Goal (issue 5): at least 5x
real time for the whole walk. Prints a table and writes
``benchmarks/results/bench_simulate.json``. The machine is shared: numbers vary.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numpy as np

from stairkit.cli.pipeline import plan_prepared, prepare_world
from stairkit.errors import StairkitError
from stairkit.sim import run_walk
from tests.fixtures.walks import stairs_plan

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"
STAIRS_WORLD = ROOT / "tests" / "sim" / "data" / "stairs_walk.yaml"


def timed_walk(world_path: Path, iterations: int, mode: str) -> dict:
    """One walk, timed per stage."""
    row: dict = {"world": world_path.stem, "mode": mode}
    t0 = time.perf_counter()
    prepared = prepare_world(world_path)
    row["build_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    if world_path == STAIRS_WORLD:
        plan = stairs_plan()[0]
    else:
        for attempt in range(3):  # double the iterations when no plan was found
            row["plan_iterations"] = iterations * 2**attempt
            outcome = plan_prepared(prepared, iterations=row["plan_iterations"], seed=0)
            if outcome.success and outcome.plan is not None:
                break
        else:
            row["error"] = f"no plan in {row['plan_iterations']} iterations"
            return row
        plan = outcome.plan
    row["plan_s"] = time.perf_counter() - t0
    outcome = run_walk(prepared, plan, mode=mode)
    result = outcome.result
    row["fall"] = outcome.fall
    row["reached_goal"] = outcome.reached_goal
    row["gait_s"] = outcome.stage_time["gait"]
    row["scene_s"] = outcome.stage_time["scene"]
    row.update({
        "steps": plan.n_steps, "steps_done": result.steps_done,
        "sim_time_s": result.sim_time, "simulate_s": result.wall_time,
        "control_s": result.control_time, "physics_s": result.physics_time,
        "force_ratio_peak": result.force_ratio_peak, "force_ratio_p99": result.force_ratio_p99,
        "force_ratio_ref_peak": result.force_ratio_ref_peak,
        "zmp_error_max_m": result.zmp_error_max,
        "zmp_error_rms_m": result.zmp_error_rms,
        "landing_error_max_m": float(np.nanmax(result.landing_errors))
        if np.isfinite(result.landing_errors).any() else None,
    })
    stages = ("build_s", "plan_s", "gait_s", "scene_s", "simulate_s")
    row["total_s"] = sum(row[k] for k in stages)
    row["rtf_simulate"] = result.sim_time / result.wall_time
    row["rtf_total"] = result.sim_time / row["total_s"]
    return row


def main() -> None:
    """Run the walks, print the table, write the JSON."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("worlds", nargs="*", type=Path)
    parser.add_argument("--iterations", type=int, default=40000)
    parser.add_argument("--mode", choices=("physics", "kinematic"), default="physics")
    args = parser.parse_args()
    worlds = args.worlds or [STAIRS_WORLD, *sorted((ROOT / "worlds").glob("*.yaml"))]
    rows = []
    header = (f"{'world':<12} {'steps':>7} {'sim s':>6} {'build':>6} {'plan':>6} {'gait':>6} "
              f"{'scene':>6} {'sim':>6} {'ctrl':>6} {'phys':>6} {'RTF sim':>8} {'RTF all':>8} "
              f"{'ratio':>6} {'land':>6}  result")
    print(header)
    for world in worlds:
        try:
            row = timed_walk(world.resolve(), args.iterations, args.mode)
        except StairkitError as exc:
            row = {"world": world.stem, "error": str(exc)}
        rows.append(row)
        if "error" in row:
            print(f"{row['world']:<12} {row['error']}")
            continue
        status = "fell: " + row["fall"] if row["fall"] else (
            "ok" if row["reached_goal"] else "goal missed")
        land = row["landing_error_max_m"]
        print(f"{row['world']:<12} {row['steps_done']:>3}/{row['steps']:<3} "
              f"{row['sim_time_s']:>6.1f} {row['build_s']:>6.2f} {row['plan_s']:>6.2f} "
              f"{row['gait_s']:>6.2f} {row['scene_s']:>6.2f} {row['simulate_s']:>6.2f} "
              f"{row['control_s']:>6.2f} {row['physics_s']:>6.2f} {row['rtf_simulate']:>8.1f} "
              f"{row['rtf_total']:>8.1f} {row['force_ratio_peak']:>6.3f} "
              f"{(land if land is not None else float('nan')):>6.3f}  {status}")
    RESULTS.mkdir(parents=True, exist_ok=True)
    out = {"machine": {"platform": platform.platform(), "cpus": os.cpu_count(),
                       "note": "shared 2-core machine"},
           "iterations": args.iterations, "rows": rows}
    (RESULTS / "bench_simulate.json").write_text(json.dumps(out, indent=1))
    print(f"-> {RESULTS / 'bench_simulate.json'}")


if __name__ == "__main__":
    main()
