"""The optimal planner on the hard-world suite, this tree against a baseline tree, side by side.

``python benchmarks/bench_optimal.py [--baseline /work/main] [--budget 20] [--weights 1.5 2]
[--lattice catalogue|dense] [--continuous E[,E]] [worlds...]``

Per world of ``worlds/hard/`` (``--suite bundled``: ``worlds/*.yaml``; or those named), in one
run and alternating so that both see the same machine load: the optimal planner of this
tree and, with ``--baseline``, that of another checkout (its ``PYTHONPATH``), each in a
fresh interpreter whose numba kernels are compiled before the clock starts (a
one-expansion run). Reported: status, steps,
planning time (wall, and the process's CPU time, which a shared machine inflates less),
expansions and stored stances, the heuristic's bound at the start (h0) and the bound on the
fewest steps proven when the search stopped (``lb``). ``--weights``: also this tree's search
with ``optimal_weight`` w (weighted A*: a plan of at most w times the fewest steps), kept
apart from the optimal columns. ``--continuous 0.05,0.005``: also this tree's lower bound
of every checker-valid plan (the snapped-plan field of ``offline/optimal_snap.py``, for
footstep yaws within each error of the 0.1 rad grid; 0.05: every plan), computed after the
timed plan. Prints a table and writes ``benchmarks/results/optimal.json``.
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

#: Run inside the child interpreter: argv = world path, budget, optimal_weight, world to
#: compile the kernels on (the kernels are compiled before the clock); prints one JSON line.
_CHILD = r"""
import json, sys, time
from dataclasses import replace
import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)
from stairkit.cli.pipeline import prepare_world
from stairkit.planner import PlanOptions, check_plan, plan_world
def keyed(p):
    extra = {}
    if len(sys.argv) > 3 and float(sys.argv[3]) != 1.0:
        extra["optimal_weight"] = float(sys.argv[3])
    if len(sys.argv) > 5 and sys.argv[5] != "-":
        extra["optimal_lattice"] = sys.argv[5]
    if not extra:
        return p
    from stairkit.planner.api import world_params
    world = p.world
    if world.planner is not None:  # the world's block would override the robot's
        world = replace(world, planner=replace(world.planner, extra={**world.planner.extra,
                                                                     **extra}))
    return replace(p, world=world, robot=replace(p.robot, planner=world_params(
        p.robot.planner, extra)))
p = keyed(prepare_world(sys.argv[1]))
warm = PlanOptions(criterion="steps", iterations=1, planner="optimal")
w = keyed(prepare_world(sys.argv[4])) if len(sys.argv) > 4 else p  # small: compiles the same
import stairkit.planner.api as api
import stairkit.planner.offline.optimal as optimal
solve = api.solve_problem
if "coarse" in optimal.run_optimal.__code__.co_varnames:  # coarse first: the fine field's
    extra = {"double": 1} if "double" in optimal.run_optimal.__code__.co_varnames else {}
    def solve_warm(problem, **kw):  # kernels are compiled only past the coarse expansions
        optimal.run_optimal(problem, expansions=2, coarse=1, **extra)  # requeue compiled too
        return solve(problem, **kw)
    api.solve_problem = solve_warm
plan_world(w.world, w.robot, w.emap, w.clearance, warm)
api.solve_problem = solve
if sys.argv[2].startswith("e"):  # a fixed expansion count: independent of the load
    opts = PlanOptions(criterion="steps", iterations=int(sys.argv[2][1:]), planner="optimal")
else:
    opts = PlanOptions(criterion="steps", budget=float(sys.argv[2]), planner="optimal")
wall, cpu = time.perf_counter(), time.process_time()
out = plan_world(p.world, p.robot, p.emap, p.clearance, opts)
wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
checked = None
if out.plan is not None:
    checked = check_plan(out.plan, p.emap, p.robot.planner, tuple(p.world.goal.center),
                         float(p.world.goal.radius), p.robot.foot_size).ok
reason = out.reason or ""
status = ("found" if out.success else "proof" if "proof" in reason else
          "memory" if "memory bound" in reason else "stopped")
bounds = {}
if len(sys.argv) > 6 and sys.argv[6] != "-":  # after the clock: the snapped-plan field
    from stairkit.planner.api import world_problem
    from stairkit.planner.offline.optimal_snap import continuous_bound
    problem, _ = world_problem(p.world, p.robot, p.emap, p.clearance)
    for err in sys.argv[6].split(","):
        bounds[err] = continuous_bound(problem, float(err))
print(json.dumps({"continuous_lb": bounds, "status": status,
                  "steps": out.n_steps if out.success else None,
                  "plan_s": wall, "cpu_s": cpu, "expansions": out.iterations,
                  "states": out.tree_size, "checked": checked, "reason": reason[:300],
                  "h0": out.search.stats.get("h0"),
                  "lower_bound": out.search.stats.get("lower_bound")}))
"""


def run_one(tree: Path, world: Path, budget: float | str, weight: float = 1.0,
            lattice: str | None = None, continuous: str | None = None) -> dict[str, Any]:
    """Plan ``world`` with the optimal planner of checkout ``tree`` in a fresh interpreter.

    ``budget``: seconds, or ``"eN"`` for exactly N expansions; ``lattice``: the
    ``optimal_lattice`` key (None: the world's or the robot's); ``continuous``: yaw
    errors [rad] (comma-separated) of the snapped-plan bounds to compute after the plan
    (``offline/optimal_snap.continuous_bound``, planner19; None: none).
    """
    # the tree first (what _checkout measures), then benchmarks/ for the child's import
    env = {**os.environ, "PYTHONPATH": os.pathsep.join((str(tree), str(ROOT / "benchmarks")))}
    warm = ROOT / "worlds" / "hard" / "beam.yaml"  # the kernels compiled on it, any suite
    extra = [str(weight), str(warm), lattice or "-", continuous or "-"]
    done = subprocess.run([sys.executable, "-c", _CHILD, str(world), str(budget), *extra],
                          env=env,
                          cwd=tree, capture_output=True, text=True, check=False)
    lines = [ln for ln in done.stdout.splitlines() if ln.startswith("{")]
    if done.returncode != 0 or not lines:
        return {"status": "error", "error": done.stderr.strip().splitlines()[-1:]}
    return json.loads(lines[-1])


def _cell(r: dict[str, Any] | None) -> str:
    if r is None:
        return "-"
    what = str(r["steps"]) if r["status"] == "found" else r["status"]
    if r["status"] == "error":
        return "error"
    return f"{what:>7} {r['plan_s']:6.2f} {r['cpu_s']:6.2f} {r['expansions']:>8}"


def main() -> None:
    """Parse the arguments, run the suite, print the table and write the JSON."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("worlds", nargs="*", help="world names of the suite (default: all)")
    parser.add_argument("--suite", choices=("hard", "bundled"), default="hard",
                        help="worlds/hard (default) or the bundled worlds/*.yaml")
    parser.add_argument("--budget", type=float, default=20.0, help="planning budget [s]")
    parser.add_argument("--baseline", type=Path, default=None,
                        help="another checkout to run side by side (e.g. /work/main)")
    parser.add_argument("--output", type=Path, default=ROOT / "benchmarks" / "results" /
                        "optimal.json")
    parser.add_argument("--expansions", type=int, default=None,
                        help="exactly this many expansions instead of --budget")
    parser.add_argument("--lattice", choices=("catalogue", "dense"), default=None,
                        help="the optimal_lattice key of every run (default: the worlds')")
    parser.add_argument("--continuous", default=None, metavar="ERR[,ERR]",
                        help="also this tree's lower bound of every checker-valid plan "
                             "(snapped-plan field) for these yaw errors [rad], e.g. 0.05,0.005")
    parser.add_argument("--weights", type=float, nargs="*", default=[],
                        help="optimal_weight values > 1 of extra bounded-suboptimal runs")
    args = parser.parse_args()
    bound: float | str = f"e{args.expansions}" if args.expansions else args.budget
    paths = sorted((ROOT / "worlds" / ("hard" if args.suite == "hard" else "")).glob("*.yaml"))
    if args.worlds:
        paths = [p for p in paths if p.stem in args.worlds]
    head = f"{'world':<18} {'after: steps/status  plan s  cpu s  expansions':>40}"
    if args.baseline:
        head += f"   {'before: steps/status  plan s  cpu s  expansions':>40}"
    print(head, flush=True)
    load_before = os.getloadavg()
    rows = []
    for path in paths:
        before = (run_one(args.baseline, path, bound, lattice=args.lattice) if args.baseline
                  else None)
        after = run_one(ROOT, path, bound, lattice=args.lattice, continuous=args.continuous)
        weighted = {str(w): run_one(ROOT, path, bound, w, args.lattice) for w in args.weights}
        rows.append({"world": path.stem, "after": after, "before": before,
                     "weighted": weighted})
        line = f"{path.stem:<18} {_cell(after):>40} h0 {after.get('h0')} lb " \
               f"{after.get('lower_bound')}"
        if args.continuous:
            line += f" continuous lb {after.get('continuous_lb')}"
        if args.baseline:
            line += f"   {_cell(before):>40} h0 {before.get('h0')} lb " \
                    f"{before.get('lower_bound')}"
        for w, r in weighted.items():
            line += f"   w={w}: {_cell(r)}"
        print(line, flush=True)
    doc = {"machine": {"platform": platform.platform(), "cpus": os.cpu_count(),
                       "load_average": os.getloadavg(), "load_average_start": load_before,
                       "note": "shared machine: other processes ran at the same time"},
           "date": time.strftime("%Y-%m-%d %H:%M:%S"), "budget_s": args.budget,
           "expansions": args.expansions, "lattice": args.lattice,
           "command": "python benchmarks/bench_optimal.py " + " ".join(sys.argv[1:]),
           "baseline": str(args.baseline) if args.baseline else None, "results": rows}
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text(json.dumps(doc, indent=1))
    print(f"-> {args.output}")


if __name__ == "__main__":
    main()
