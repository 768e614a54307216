"""RRT* step counts at a fixed iteration count, this tree against a baseline tree, side by side.

``python benchmarks/bench_iterations.py --baseline /tmp/base --worlds maze --iterations 35000
--seeds 0 1 2 --variant default --variant field_bias=0 --variant adjust_shift=0``

Per world, variant (``default``: the robot file; ``KEY=VALUE[,KEY=VALUE]``: keys of the
robot's ``planner`` block overridden) and seed, the default RRT* minimizing steps runs a
fixed ``--iterations`` (deterministic: the numbers do not depend on the machine's load) in
a fresh interpreter per checkout (its ``PYTHONPATH``), this tree and, with ``--baseline``,
another one, world by world. Every plan goes through ``check_plan``. Reported: steps per
seed (``-``: no plan) and the process's CPU seconds. Prints a table and writes
``benchmarks/results/bench_iterations.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]

#: Run inside the child interpreter: argv = world path, iterations, JSON [[variant, seed]...].
_CHILD = r"""
import json, sys, time
from dataclasses import replace
import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)
from stairkit.cli.pipeline import prepare_world
from stairkit.planner import PlanOptions, check_plan, plan_world
from stairkit.planner.api import world_params
p = prepare_world(sys.argv[1])
iterations = int(sys.argv[2])
plan_world(p.world, p.robot, p.emap, p.clearance, PlanOptions(criterion="steps", iterations=1))
for variant, seed in json.loads(sys.argv[3]):
    robot = p.robot
    keys = {} if variant == "default" else {
        k: float(v) for k, v in (item.split("=") for item in variant.split(","))}
    if keys:
        robot = replace(robot, planner=world_params(robot.planner, keys))
    cpu = time.process_time()
    out = plan_world(p.world, robot, p.emap, p.clearance,
                     PlanOptions(criterion="steps", iterations=iterations, seed=seed))
    cpu = time.process_time() - cpu
    ok = out.plan is not None and check_plan(out.plan, p.emap, robot.planner,
                                             tuple(p.world.goal.center),
                                             float(p.world.goal.radius), robot.foot_size).ok
    print(json.dumps({"variant": variant, "seed": seed, "steps": out.n_steps if ok else None,
                      "success": bool(out.success), "checked": ok, "cpu_s": cpu}), flush=True)
"""


def run_tree(tree: Path, world: Path, iterations: int,
             jobs: list[tuple[str, int]]) -> list[dict[str, Any]]:
    """Run ``jobs`` (variant, seed) on ``world`` with checkout ``tree`` in a fresh interpreter."""
    env = {**os.environ, "PYTHONPATH": str(tree)}
    done = subprocess.run([sys.executable, "-c", _CHILD, str(world), str(iterations),
                           json.dumps(jobs)], env=env, cwd=tree, capture_output=True,
                          text=True, check=False)
    rows = [json.loads(ln) for ln in done.stdout.splitlines() if ln.startswith("{")]
    if done.returncode != 0:
        raise RuntimeError(f"{tree}: {done.stderr.strip().splitlines()[-1:]}")
    return rows


def _steps(rows: list[dict[str, Any]], variant: str) -> str:
    return "/".join("-" if r["steps"] is None else str(r["steps"])
                    for r in rows if r["variant"] == variant)


def main() -> None:
    """Parse the arguments, run, print the table and write the JSON."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--worlds", nargs="+", default=["maze"],
                        help="world paths or names under worlds/ (worlds/hard/ with hard/)")
    parser.add_argument("--iterations", type=int, default=35000)
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--variant", action="append", default=None,
                        help="default, or KEY=VALUE[,KEY=VALUE] of the planner block")
    parser.add_argument("--baseline", type=Path, default=None, help="baseline checkout")
    parser.add_argument("--output", type=Path, default=ROOT / "benchmarks" / "results" /
                        "bench_iterations.json")
    args = parser.parse_args()
    variants = args.variant or ["default"]
    jobs = [(v, s) for v in variants for s in args.seeds]
    trees = {"this": ROOT} | ({"baseline": args.baseline} if args.baseline else {})
    print(f"{args.iterations} iterations, seeds {args.seeds}; steps per seed")
    print("| world | variant | " + " | ".join(trees) + " |")
    print("|---|---|" + "---|" * len(trees))
    results: dict[str, Any] = {}
    for name in args.worlds:
        world = Path(name) if name.endswith(".yaml") else ROOT / "worlds" / f"{name}.yaml"
        results[world.stem] = {label: run_tree(tree, world, args.iterations, jobs)
                               for label, tree in trees.items()}
        for v in variants:
            cells = [_steps(results[world.stem][label], v) for label in trees]
            print(f"| {world.stem} | {v} | " + " | ".join(cells) + " |", flush=True)
    doc = {"machine": {"platform": platform.platform(), "load": os.getloadavg(),
                       "note": "shared machine; the step counts do not depend on the load"},
           "date": time.strftime("%Y-%m-%d %H:%M:%S"), "iterations": args.iterations,
           "seeds": args.seeds, "variants": variants,
           "trees": {k: str(v) for k, v in trees.items()}, "results": results}
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text(json.dumps(doc, indent=1))
    print(f"-> {args.output}")


if __name__ == "__main__":
    main()
