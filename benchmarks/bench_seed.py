"""RRT*'s stance search seed alone, this tree against a baseline tree, side by side.

``python benchmarks/bench_seed.py [--baseline /tmp/base] [--expansions 20000] [worlds...]``

Per world (the hard suite and the bundled worlds, or those named), in one run and
alternating so that both see the same machine load: the seed search of RRT*
(``stairkit.planner.offline.seeding.find_seed`` with the world's keys, at most
``--expansions`` expansions, no wall-time bound: deterministic) of this tree and, with
``--baseline``, that of another checkout (its ``PYTHONPATH``), each in a fresh interpreter
whose kernels are loaded and whose fields are built before the clock starts. Reported: the
search's CPU seconds (``time.process_time``, which a shared machine inflates less than wall
time), expansions, states stored and the plan's steps (the same search gives the same
numbers in both trees when only its speed changed). Prints a table and writes
``benchmarks/results/bench_seed.json``.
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

#: Run inside the child interpreter: argv = world path, expansions; prints one JSON line.
_CHILD = r"""
import json, sys, time
import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)
from stairkit.cli.pipeline import prepare_world
from stairkit.planner import PlanOptions, plan_world
import stairkit.planner.offline.rrtstar as rrtstar
import stairkit.planner.offline.seeding as seeding
held = {}
def capture(problem, budget, expansions, weight):
    held["problem"], held["weight"] = problem, weight
    return seeding.find_seed(problem, budget, expansions, weight)
rrtstar.find_seed = capture  # trees before planner11's anytime_seed
rrtstar.anytime_seed = lambda problem, budget, expansions, weight: (
    capture(problem, budget, expansions, weight), {})  # its first search only
p = prepare_world(sys.argv[1])
plan_world(p.world, p.robot, p.emap, p.clearance,
           PlanOptions(criterion="steps", iterations=2, planner="rrtstar"))
problem, weight = held["problem"], held["weight"]
seeding.find_seed(problem, None, 1, weight)  # kernels loaded, fields built
cpu = time.process_time()
seed = seeding.find_seed(problem, None, int(sys.argv[2]), weight)
cpu = time.process_time() - cpu
print(json.dumps({"cpu_s": cpu, "expansions": seed.expansions, "steps": seed.steps,
                  "search": seeding.seed_search(problem)}))
"""


def run_one(tree: Path, world: Path, expansions: int) -> dict[str, Any]:
    """The seed search of ``tree`` on ``world`` in a fresh interpreter."""
    env = {**os.environ, "PYTHONPATH": str(tree), "STAIRKIT_PREWARM": "0"}
    done = subprocess.run([sys.executable, "-c", _CHILD, str(world), str(expansions)],
                          cwd=tree, env=env, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        return {"error": done.stderr.strip().splitlines()[-1:]}
    return dict(json.loads(done.stdout.strip().splitlines()[-1]))


def main() -> None:
    """Run the comparison and write the JSON (see the module docstring)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("worlds", nargs="*", help="world names (default: hard and bundled)")
    parser.add_argument("--baseline", type=Path, default=None,
                        help="another checkout to compare with (its PYTHONPATH)")
    parser.add_argument("--expansions", type=int, default=20000)
    parser.add_argument("--output", type=Path,
                        default=ROOT / "benchmarks" / "results" / "bench_seed.json")
    args = parser.parse_args()
    paths = sorted((ROOT / "worlds" / "hard").glob("*.yaml")) + sorted(
        (ROOT / "worlds").glob("*.yaml"))
    if args.worlds:
        paths = [p for p in paths if p.stem in args.worlds]
    print(f"{'world':18s} {'cpu s':>7s} {'base s':>7s} {'ratio':>6s} {'exp':>6s} "
          f"{'base exp':>8s} {'steps':>5s} {'base':>5s}", flush=True)
    rows = []
    for path in paths:
        now = run_one(ROOT, path, args.expansions)
        before = run_one(args.baseline, path, args.expansions) if args.baseline else None
        row = {"world": path.stem, "this": now, "baseline": before}
        rows.append(row)
        b = before or {}
        ratio = (now.get("cpu_s", 0.0) / b["cpu_s"]) if b.get("cpu_s") else None
        print(f"{path.stem:18s} {now.get('cpu_s', float('nan')):7.3f} "
              f"{b.get('cpu_s', float('nan')):7.3f} "
              f"{'-' if ratio is None else f'{ratio:.2f}':>6s} {now.get('expansions', -1):6d} "
              f"{b.get('expansions', -1):8d} {now.get('steps', -1):5d} {b.get('steps', -1):5d}",
              flush=True)
    doc = {"machine": {"platform": platform.platform(), "cpus": os.cpu_count(),
                       "load": os.getloadavg(),
                       "note": "shared machine: other processes ran at the same time"},
           "date": time.strftime("%Y-%m-%d %H:%M:%S"), "expansions": args.expansions,
           "baseline": str(args.baseline) if args.baseline else None, "results": rows}
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text(json.dumps(doc, indent=1))
    print(f"-> {args.output}")


if __name__ == "__main__":
    main()
