"""The hard-world suite (issue 8, item 6): ``python benchmarks/bench_planner.py --suite hard``.

Per world of ``worlds/hard/``, in one run (same machine load): the optimal planner (its
steps, time and status, bounded by ``--optimal-budget``), RRT* with the robot file's
refinements at each budget over ``--runs`` seeds (successes, iterations/s, best and median
steps, and the best of the first three seeds at the largest budget against the optimum),
the paper preset at the largest budget (``--paper-runs`` seeds), and the weighted A* at the
largest budget. ``--optimal-file`` takes the optimal planner's rows (steps, time, success
per world name) from the JSON of an earlier, longer run instead of running it here.
Every plan found goes through ``check_plan``. The best plan of each world is drawn
into ``docs/img/hard_<world>.png`` with ``--pictures``. Prints a table and writes
``benchmarks/results/bench_planner_hard.json``.
"""

from __future__ import annotations

import json
import os
import platform
import statistics
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]


def _run(prepared: Any, planner: str, preset: str | None, budget: float | None,
         seed: int) -> dict[str, Any]:
    from stairkit.planner import PlanOptions, check_plan, plan_world

    world, robot = prepared.world, prepared.robot
    out = plan_world(world, robot, prepared.emap, prepared.clearance,
                     PlanOptions(criterion="steps", budget=budget, seed=seed, planner=planner,
                                 preset=preset))
    checked = None
    if out.plan is not None:
        checked = check_plan(out.plan, prepared.emap, robot.planner, tuple(world.goal.center),
                             float(world.goal.radius), robot.foot_size).ok
    return {"planner": planner, "preset": preset, "budget_s": budget, "seed": seed,
            "success": out.success, "steps": out.n_steps if out.success else None,
            "iterations": out.iterations, "time_s": out.time_s, "checked": checked,
            "reason": out.reason, "outcome": out}


def _summary(rows: list[dict[str, Any]]) -> dict[str, Any]:
    steps = [r["steps"] for r in rows if r["success"]]
    first3 = [r["steps"] for r in rows[:3] if r["success"]]
    rates = [r["iterations"] / r["time_s"] for r in rows if r["time_s"] > 0]
    return {"successes": len(steps), "runs": len(rows),
            "best": min(steps) if steps else None,
            "best_of_3": min(first3) if first3 else None,
            "median": statistics.median(steps) if steps else None,
            "iterations_per_s": statistics.mean(rates) if rates else None,
            "all_checked": all(r["checked"] for r in rows if r["success"])}


def _optimal(prepared: Any, budget: float, known: dict[str, Any]) -> dict[str, Any]:
    """The optimal planner's row: run here, or taken from ``known`` (a file of an earlier run)."""
    name = prepared.world.name
    if name in known:
        row = dict(known[name])
        row.setdefault("planner", "optimal")
        row["source"] = "file"
        return row
    row = _run(prepared, "optimal", None, budget, 0)
    row["source"] = "this run"
    return row


def run_suite(budgets: list[float], runs: int, optimal_budget: float, worlds: list[str] | None,
              pictures: bool, output: Path, paper_runs: int | None = None,
              optimal_file: Path | None = None, markdown: Path | None = None) -> None:
    """Run the suite and write the JSON (see the module docstring)."""
    from stairkit.cli.pipeline import prepare_world
    from stairkit.export.plan_files import write_plan_png

    known = json.loads(optimal_file.read_text()) if optimal_file else {}
    paper_runs = runs if paper_runs is None else paper_runs
    paths = sorted((ROOT / "worlds" / "hard").glob("*.yaml"))
    if worlds:
        paths = [p for p in paths if p.stem in worlds]
    big = max(budgets)
    cols = (["world", "optimal", "opt t [s]"] + [f"RRT* {b:g} s" for b in budgets]
            + ["best", "best of 3", "median", "best of 3 / optimal", "it/s",
               f"paper {big:g} s", "paper best", f"A* {big:g} s"])
    print(" | ".join(cols), flush=True)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    results = []
    for path in paths:
        prepared = prepare_world(path)
        opt = _optimal(prepared, optimal_budget, known)
        entry: dict[str, Any] = {"world": prepared.world.name,
                                 "optimal": {k: v for k, v in opt.items() if k != "outcome"}}
        best_out = None
        for b in budgets:
            rows = [_run(prepared, "rrtstar", None, b, s) for s in range(runs)]
            for r in rows:
                if r["success"] and (best_out is None or r["steps"] < best_out.n_steps):
                    best_out = r["outcome"]
            entry[f"rrtstar_{b:g}s"] = _summary(rows) | {
                "rows": [{k: v for k, v in r.items() if k != "outcome"} for r in rows]}
        paper = [_run(prepared, "rrtstar", "paper", big, s) for s in range(paper_runs)]
        entry["paper"] = _summary(paper)
        astar = _run(prepared, "astar", None, big, 0)
        entry["astar"] = {k: v for k, v in astar.items() if k != "outcome"}
        main = entry[f"rrtstar_{big:g}s"]
        ratio = (main["best_of_3"] / opt["steps"]) if (main["best_of_3"] and opt["success"]
                                                         and opt["steps"]) else None
        entry["best_of_3_over_optimal"] = ratio
        results.append(entry)
        fmt = (lambda v: "-" if v is None else f"{v:g}")  # noqa: E731
        opt_text = str(opt["steps"]) if opt["success"] else "no plan"
        cells = ([entry["world"], opt_text, f"{opt['time_s']:.1f}"]
                 + [f"{entry[f'rrtstar_{b:g}s']['successes']}/{runs}" for b in budgets]
                 + [fmt(main["best"]), fmt(main["best_of_3"]), fmt(main["median"]),
                    "-" if ratio is None else f"{ratio:.2f}",
                    f"{(main['iterations_per_s'] or 0):.0f}",
                    f"{entry['paper']['successes']}/{paper_runs}", fmt(entry["paper"]["best"]),
                    fmt(astar["steps"])])
        print(" | ".join(cells), flush=True)
        lines.append("| " + " | ".join(cells) + " |")
        if pictures and best_out is not None:
            world = prepared.world
            start = [(f, *getattr(world.start, f)) for f in ("left", "right")]
            write_plan_png(ROOT / "docs" / "img" / f"hard_{world.name}.png", best_out,
                           prepared.emap, prepared.robot.foot_size, tuple(world.goal.center),
                           float(world.goal.radius), start,
                           title=f"{world.name}: {best_out.planner}, {best_out.n_steps} steps")
    doc = {"machine": {"platform": platform.platform(), "cpus": os.cpu_count(),
                       "note": "shared machine: other processes ran at the same time"},
           "date": time.strftime("%Y-%m-%d %H:%M:%S"), "budgets": budgets, "runs": runs,
           "paper_runs": paper_runs, "optimal_budget_s": optimal_budget,
           "optimal_file": str(optimal_file) if optimal_file else None, "results": results}
    output.parent.mkdir(parents=True, exist_ok=True)
    output.write_text(json.dumps(doc, indent=1, default=str))
    if markdown is not None:
        markdown.write_text("\n".join(lines) + "\n")
    print(f"-> {output}")
