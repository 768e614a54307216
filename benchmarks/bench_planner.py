"""Planner speed and success benchmark on the bundled worlds (issue 3, goal 3).

For each world and budget, runs the RRT* planner ``--runs`` times (seeds 0..runs-1)
minimizing steps and reports successes, iterations per second, tree size and costs; the
best plan length is compared with the paper's minimal step counts. Compilation is timed
apart: once from an empty numba cache (a fresh process with ``NUMBA_CACHE_DIR`` set to an
empty folder; skipped with ``--no-cold-compile``, recorded as null) and once loading the
cache, both outside any budget.

    python benchmarks/bench_planner.py --budgets 1 5 --runs 20
    python benchmarks/bench_planner.py --suite hard --runs 20 [--optimal-budget 60]

``--suite hard`` runs the hard-world suite of ``worlds/hard/`` instead (benchmarks/bench_hard.py:
the optimal planner, RRT*, the paper preset and weighted A* side by side).

``--iterations N`` runs a fixed iteration count instead of the budgets (success counts
that do not depend on the machine's load; with ``--suite hard``, RRT* alone on the hard
worlds), and ``--param KEY=VALUE`` overrides a key of
the robot's ``planner`` block (e.g. ``--param goal_bias=0 --param retire_after=0`` for
the paper's sampling and selection). Prints a table and writes
``benchmarks/results/bench_planner.json`` (``--output`` elsewhere). The numbers depend on
the machine and on what else runs on it: say so when you quote them.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)
import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

from planner_tables import PAPER_MIN_STEPS, PAPER_RRTSTAR  # noqa: E402

_COMPILE_SNIPPET = (
    "import time; t = time.perf_counter();"
    "from stairkit.planner.offline.rrtstar import warm_up; from stairkit.robot import load_robot;"
    "r = load_robot('hrp4'); warm_up(r.planner, r.foot_size);"
    "print(time.perf_counter() - t)"
)


def compile_seconds(empty_cache: bool) -> float:
    """Import plus first warm-up of the kernels in a fresh process [s]."""
    env = dict(os.environ)
    with tempfile.TemporaryDirectory() as cache:
        if empty_cache:
            env["NUMBA_CACHE_DIR"] = cache
        done = subprocess.run([sys.executable, "-c", _COMPILE_SNIPPET], env=env, cwd=ROOT,
                              capture_output=True, text=True, check=True)
    return float(done.stdout.strip().splitlines()[-1])


def bench_world(path: Path, budget: float | None, runs: int, criterion: str,
                iterations: int | None = None,
                params: dict[str, Any] | None = None) -> dict[str, Any]:
    from dataclasses import replace

    from stairkit.cli.pipeline import prepare_world
    from stairkit.planner import PlanOptions, check_plan, plan_world
    from stairkit.planner.api import world_params

    prepared = prepare_world(path)
    world, robot = prepared.world, prepared.robot
    if params:
        robot = replace(robot, planner=world_params(robot.planner, params))
    rows: list[dict[str, Any]] = []
    for seed in range(runs):
        outcome = plan_world(world, robot, prepared.emap, prepared.clearance,
                             PlanOptions(criterion=criterion, budget=budget,
                                         iterations=iterations, seed=seed))
        feasible = None
        if outcome.plan is not None:
            feasible = check_plan(outcome.plan, prepared.emap, robot.planner,
                                  tuple(world.goal.center), float(world.goal.radius),
                                  robot.foot_size).ok
        rows.append({"seed": seed, "success": outcome.success, "cost": outcome.cost
                     if outcome.success else None, "steps": outcome.n_steps,
                     "iterations": outcome.iterations, "tree_size": outcome.tree_size,
                     "time_s": outcome.time_s, "checked": feasible,
                     "closest_goal_distance": outcome.closest_goal_distance})
    costs = [r["cost"] for r in rows if r["success"]]
    rates = [r["iterations"] / r["time_s"] for r in rows]
    return {
        "world": world.name, "budget_s": budget, "iterations_fixed": iterations,
        "params": params or {}, "criterion": criterion, "runs": runs,
        "successes": len(costs), "all_checked": all(r["checked"] for r in rows if r["success"]),
        "iterations_per_s": float(np.mean(rates)), "iterations": float(np.mean(
            [r["iterations"] for r in rows])), "tree_size": float(np.mean(
                [r["tree_size"] for r in rows])),
        "time_s_max": float(max(r["time_s"] for r in rows)),
        "cost_avg": float(np.mean(costs)) if costs else None,
        "cost_min": float(min(costs)) if costs else None,
        "cost_max": float(max(costs)) if costs else None, "rows": rows,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--budgets", type=float, nargs="+", default=[1.0, 5.0])
    parser.add_argument("--runs", type=int, default=20, help="runs (seeds) per world and budget")
    parser.add_argument("--criterion", default="steps")
    parser.add_argument("--iterations", type=int, default=None,
                        help="fixed iteration count per run instead of the budgets")
    parser.add_argument("--param", action="append", default=[], metavar="KEY=VALUE",
                        help="override a key of the robot's planner block (repeatable)")
    parser.add_argument("--worlds", nargs="*", default=None, help="world names (default: all)")
    parser.add_argument("--output", type=Path, default=ROOT / "benchmarks" / "results" /
                        "bench_planner.json")
    parser.add_argument("--suite", choices=("bundled", "hard"), default="bundled",
                        help="bundled worlds (worlds/*.yaml) or the hard suite (worlds/hard/)")
    parser.add_argument("--optimal-budget", type=float, default=60.0,
                        help="--suite hard: time bound of the optimal planner per world [s]")
    parser.add_argument("--paper-runs", type=int, default=None,
                        help="--suite hard: seeds of the paper preset (default: --runs)")
    parser.add_argument("--optimal-file", type=Path, default=None,
                        help="--suite hard: JSON {world: {steps, time_s, success}} of an "
                             "earlier optimal run, used instead of running it")
    parser.add_argument("--markdown", type=Path, default=None,
                        help="--suite hard: also write the table as Markdown to this file")
    parser.add_argument("--no-cold-compile", action="store_true",
                        help="skip the empty-cache compile measurement (minutes under load); "
                             "only the cached load is timed")
    parser.add_argument("--pictures", action="store_true",
                        help="--suite hard: draw each world's best plan into docs/img/")
    args = parser.parse_args()
    if args.suite == "hard" and args.iterations is None:
        from bench_hard import run_suite

        output = args.output if args.output.name != "bench_planner.json" else \
            args.output.with_name("bench_planner_hard.json")
        run_suite(list(args.budgets), args.runs, args.optimal_budget, args.worlds,
                  args.pictures, output, args.paper_runs, args.optimal_file, args.markdown)
        return
    params = {}
    for item in args.param:
        key, sep, value = item.partition("=")
        if not sep:
            parser.error(f"--param {item!r}: expected KEY=VALUE")
        params[key] = yaml.safe_load(value)
    budgets: list[float | None] = [None] if args.iterations else list(args.budgets)
    # --suite hard --iterations N: the fixed-iteration success of RRT* on the hard worlds
    paths = sorted((ROOT / "worlds" / ("hard" if args.suite == "hard" else "")).glob("*.yaml"))
    if args.worlds:
        paths = [p for p in paths if p.stem in args.worlds]
    cold = None if args.no_cold_compile else compile_seconds(empty_cache=True)
    warm = compile_seconds(empty_cache=False)
    cold_text = "not measured (--no-cold-compile)" if cold is None else f"{cold:.2f} s"
    print(f"kernel compile, empty numba cache: {cold_text}; loading the cache: {warm:.2f} s "
          "(import included, outside every budget)")
    results = []
    header = (f"{'world':<18} {'budget':>6} {'succ':>7} {'it/s':>8} {'iters':>8} {'tree':>7} "
              f"{'avg':>7} {'min':>5} {'max':>5} {'paper min':>9} {'paper succ':>10} {'max t':>6}")
    print(header)
    for path in paths:
        for budget in budgets:
            res = bench_world(path, budget, args.runs, args.criterion, args.iterations, params)
            results.append(res)
            paper = PAPER_RRTSTAR.get(args.criterion, {}).get(res["world"], {}).get(budget) \
                if budget is not None else None
            label = f"{budget:g}" if budget is not None else f"{args.iterations}it"
            fmt = (lambda v: "-" if v is None else f"{v:.1f}")  # noqa: E731
            paper_min = PAPER_MIN_STEPS.get(res["world"], "-") if args.criterion == "steps" else "-"
            print(f"{res['world']:<18} {label:>6} {res['successes']:>3}/{args.runs:<3} "
                  f"{res['iterations_per_s']:>8.0f} {res['iterations']:>8.0f} "
                  f"{res['tree_size']:>7.0f} {fmt(res['cost_avg']):>7} {fmt(res['cost_min']):>5} "
                  f"{fmt(res['cost_max']):>5} "
                  f"{paper_min:>9} "
                  f"{(str(paper[5]) + '/100') if paper else '-':>10} {res['time_s_max']:>6.3f}",
                  flush=True)
    doc = {"machine": {"platform": platform.platform(), "cpus": os.cpu_count(),
                       "python": platform.python_version(),
                       "note": "shared machine: other processes ran at the same time"},
           "date": time.strftime("%Y-%m-%d %H:%M:%S"), "compile_s_empty_cache": cold,
           "compile_s_cached": warm, "criterion": args.criterion, "params": params,
           "iterations": args.iterations, "results": results}
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text(json.dumps(doc, indent=1))
    print(f"-> {args.output}")


if __name__ == "__main__":
    main()
