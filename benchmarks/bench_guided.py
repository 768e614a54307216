"""Field guidance and footstep adjustment on the bundled worlds, side by side (issue 8, item 3).

For each bundled world and seed, runs the default RRT* (the robot file: field-guided
sampling and footstep adjustment) and the same planner with ``field_bias=0`` and
``adjust_shift=0`` (the robot file's refinements before them), alternately, so both see the
same machine load. Every plan goes through ``check_plan``. Prints a table and writes
``benchmarks/results/bench_guided.json``.

    python benchmarks/bench_guided.py --budget 1 --runs 10
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)

ROOT = Path(__file__).resolve().parents[1]
UNGUIDED = {"field_bias": 0.0, "adjust_shift": 0.0}


def _run(prepared: Any, params: dict[str, Any], budget: float, seed: int) -> dict[str, Any]:
    from stairkit.planner import PlanOptions, check_plan, plan_world
    from stairkit.planner.api import world_params

    world = prepared.world
    robot = prepared.robot
    if params:
        robot = replace(robot, planner=world_params(robot.planner, params))
    out = plan_world(world, robot, prepared.emap, prepared.clearance,
                     PlanOptions(criterion="steps", budget=budget, seed=seed))
    ok = out.plan is not None and check_plan(out.plan, prepared.emap, robot.planner,
                                             tuple(world.goal.center),
                                             float(world.goal.radius), robot.foot_size).ok
    return {"seed": seed, "success": bool(out.success and ok),
            "steps": out.n_steps if out.success else None, "iterations": out.iterations,
            "time_s": out.time_s}


def _cells(rows: list[dict[str, Any]]) -> tuple[str, str, str]:
    steps = [r["steps"] for r in rows if r["success"]]
    rate = sum(r["iterations"] for r in rows) / max(sum(r["time_s"] for r in rows), 1e-9)
    return (f"{len(steps)}/{len(rows)}", "-" if not steps else str(min(steps)), f"{rate:.0f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--budget", type=float, default=1.0)
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--output", type=Path,
                        default=ROOT / "benchmarks" / "results" / "bench_guided.json")
    args = parser.parse_args()
    from stairkit.cli.pipeline import prepare_world

    print("world | guided | best | it/s | unguided | best | it/s", flush=True)
    results = {}
    for path in sorted((ROOT / "worlds").glob("*.yaml")):
        prepared = prepare_world(path)
        rows: dict[str, list[dict[str, Any]]] = {"guided": [], "unguided": []}
        for seed in range(args.runs):
            rows["guided"].append(_run(prepared, {}, args.budget, seed))
            rows["unguided"].append(_run(prepared, UNGUIDED, args.budget, seed))
        results[path.stem] = rows
        print(" | ".join([path.stem, *_cells(rows["guided"]), *_cells(rows["unguided"])]),
              flush=True)
    doc = {"machine": {"platform": platform.platform(),
                       "note": "shared machine: other processes ran at the same time"},
           "date": time.strftime("%Y-%m-%d %H:%M:%S"), "budget_s": args.budget,
           "runs": args.runs, "unguided_params": UNGUIDED, "results": results}
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text(json.dumps(doc, indent=1))
    print(f"-> {args.output}")


if __name__ == "__main__":
    main()
