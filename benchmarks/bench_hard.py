"""The hard-world suite (issue 8, item 6): ``python benchmarks/bench_planner.py --suite hard``.

Per world of ``worlds/hard/``, in one run (same machine load), at every budget of
``--budgets`` (1 and 5 s by default): RRT* with the robot file's refinements over
``--runs`` seeds (successes, iterations/s, best and median steps, the best of the first
three seeds), the paper preset (``preset: paper``, ``--paper-runs`` seeds) and the weighted
A* (deterministic: one run), side by side; against the optimal planner (its steps or
lower bound, its time and status, bounded by ``--optimal-budget``). ``--optimal-file``
takes the optimal rows from the JSON of an earlier, longer run (``{world: {steps,
time_s, success, status, lower_bound, catalogue_steps, catalogue_status,
catalogue_lower_bound}}``: the dense lattice's optimum and the catalogue lattice's)
instead of running it here. Every plan found goes through ``check_plan``. With
``--pictures`` the best plan of each world (fewest steps over every planner and budget)
is drawn into ``docs/img/hard/<world>.png``; a world the R2 field proves unreachable gets
the picture of its proof. Prints a table (Markdown with ``--markdown``) and writes
``benchmarks/results/bench_planner_hard.json`` with the load before and after and the
git commit.
"""

from __future__ import annotations

import json
import os
import platform
import statistics
import time
from pathlib import Path
from typing import Any

import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)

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
    out = row["outcome"]
    stats = out.search.stats if out.search is not None else {}
    bound = stats.get("lower_bound")
    status = ("found" if row["success"] else
              "proof" if out.search is not None and out.search.infeasible else "stopped")
    fields = {"steps": row["steps"], "status": status,
              "lower_bound": row["steps"] if status == "found" else
              (-1 if status == "proof" else bound)}
    # the row's columns name the lattice it searched: the robot's (or world's) default
    from stairkit.planner.offline.optimal import LATTICES  # LATTICES[0]: the default

    lattice = prepared.robot.planner.extra.get("optimal_lattice", LATTICES[0])
    if lattice == "catalogue":
        row.update({f"catalogue_{k}": v for k, v in fields.items()}, steps=None,
                   status="", lower_bound=None)
    else:
        row.update(fields)
    row.update(lattice=lattice, source="this run")
    return row


def _load() -> list[float]:
    return [round(v, 2) for v in os.getloadavg()]


def _commit() -> str:
    import subprocess

    done = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                          capture_output=True, text=True, check=False)
    return done.stdout.strip() or "unknown"


def _optimum_text(opt: dict[str, Any], prefix: str = "") -> tuple[str, int | None]:
    """(``12``, ``lb 26`` or ``none``; the steps when found) of a known optimal row."""
    status = opt.get(f"{prefix}status", "found" if opt.get("success") else "")
    steps = opt.get(f"{prefix}steps")
    bound = opt.get(f"{prefix}lower_bound")
    if status == "found" and steps:
        return str(steps), int(steps)
    if status in ("infeasible", "proved", "proof") or steps == -1 or bound == -1:
        return "none (proof)", None
    return (f"lb {bound}" if bound else "-"), None


def _bound(opt: dict[str, Any]) -> int | None:
    """The dense optimum's lower bound when it was not found (None otherwise)."""
    bound = opt.get("lower_bound")
    return int(bound) if bound and bound > 0 and opt.get("status") != "found" else None


def set_ratios(main: dict[str, Any], opt: dict[str, Any]) -> None:
    """Set ``main``'s best and median over the dense optimum of ``opt`` (or its lower bound).

    Where the optimum is not settled, the ratio to its lower bound bounds it above.
    """
    _, dense = _optimum_text(opt)
    lb = _bound(opt)
    for name in ("best", "median"):
        main[f"{name}_over_optimal"] = main[name] / dense if dense and main[name] else None
        main[f"{name}_over_lower_bound"] = main[name] / lb if lb and main[name] else None


def run_suite(budgets: list[float], runs: int, optimal_budget: float, worlds: list[str] | None,
              pictures: bool, output: Path, paper_runs: int | None = None,
              optimal_file: Path | None = None, markdown: Path | None = None) -> None:
    """Run the suite and write the JSON (see the module docstring)."""
    from stairkit.cli.pipeline import prepare_world
    from stairkit.export.plan_files import write_plan_png, write_proof_png

    known = json.loads(optimal_file.read_text()) if optimal_file else {}
    paper_runs = runs if paper_runs is None else paper_runs
    paths = sorted((ROOT / "worlds" / "hard").glob("*.yaml"))
    if worlds:
        paths = [p for p in paths if p.stem in worlds]
    cols = (["world", "optimal (dense)", "catalogue", "opt t [s]"]
            + [c for b in budgets for c in (f"RRT* {b:g} s", "best", "median", "best/opt",
                                             "med/opt", "it/s", f"paper {b:g} s",
                                             "paper best", f"A* {b:g} s")]
            + ["best of 3"])
    print(" | ".join(cols), flush=True)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    results = []
    load_start, cpu_start, wall_start = _load(), time.process_time(), time.perf_counter()
    commit = _commit()  # the code that runs (HEAD may move while the suite runs)
    fmt = (lambda v: "-" if v is None else f"{v:g}")  # noqa: E731
    for path in paths:
        prepared = prepare_world(path)
        opt = _optimal(prepared, optimal_budget, known)
        dense_text, _ = _optimum_text(opt)
        cat_text, _ = _optimum_text(opt, "catalogue_") if "catalogue_steps" in opt else ("-", None)
        entry: dict[str, Any] = {"world": prepared.world.name,
                                 "optimal": {k: v for k, v in opt.items() if k != "outcome"}}
        best_out, proof_reason, best_label = None, None, ""
        cells = [entry["world"], dense_text, cat_text, f"{opt.get('time_s') or 0:.1f}"]
        for b in budgets:
            runs_of = {"rrtstar": [_run(prepared, "rrtstar", None, b, s) for s in range(runs)],
                       "paper": [_run(prepared, "rrtstar", "paper", b, s)
                                 for s in range(paper_runs)],
                       "astar": [_run(prepared, "astar", None, b, 0)]}
            for rows in runs_of.values():
                for r in rows:
                    if r["success"] and (best_out is None or r["steps"] < best_out.n_steps):
                        best_out = r["outcome"]
                        best_label = (f"{'paper preset' if r['preset'] else r['planner']} "
                                      f"{b:g} s, seed {r['seed']}")
                    if r["iterations"] == 0 and "proof by" in (r["reason"] or ""):
                        proof_reason = r["reason"]
            summary = {name: _summary(rows) | {
                "rows": [{k: v for k, v in r.items() if k not in ("outcome", "reason")}
                         for r in rows]} for name, rows in runs_of.items()}
            main = summary["rrtstar"]
            set_ratios(main, opt)
            entry[f"{b:g}s"] = summary

            def ratio(name: str) -> str:
                value, upper = main[f"{name}_over_optimal"], main[f"{name}_over_lower_bound"]
                return (f"{value:.2f}" if value is not None else
                        f"<= {upper:.2f}" if upper is not None else "-")

            cells += [f"{main['successes']}/{runs}", fmt(main["best"]), fmt(main["median"]),
                      ratio("best"), ratio("median"),
                      f"{(main['iterations_per_s'] or 0):.0f}",
                      f"{summary['paper']['successes']}/{paper_runs}",
                      fmt(summary["paper"]["best"]), fmt(summary["astar"]["best"])]
        big = entry[f"{max(budgets):g}s"]["rrtstar"]
        cells.append(fmt(big["best_of_3"]))
        entry["proved_unreachable"] = proof_reason is not None
        results.append(entry)
        print(" | ".join(cells), flush=True)
        lines.append("| " + " | ".join(cells) + " |")
        if pictures:
            world = prepared.world
            folder = ROOT / "docs" / "img" / "hard"
            folder.mkdir(parents=True, exist_ok=True)
            start = [(f, *getattr(world.start, f)) for f in ("left", "right")]
            goal = (tuple(world.goal.center), float(world.goal.radius))
            if best_out is not None:
                write_plan_png(folder / f"{world.name}.png", best_out, prepared.emap,
                               prepared.robot.foot_size, *goal, start,
                               title=f"{world.name}: best plan, {best_out.n_steps} steps "
                                     f"({best_label})")
                entry["best_plan"] = {"steps": best_out.n_steps, "by": best_label}
            elif proof_reason is not None:
                from stairkit.planner.api import PlanOptions, prove_problem, world_problem

                problem, _ = world_problem(world, prepared.robot, prepared.emap, None,
                                           PlanOptions())
                proof = prove_problem(problem)
                if proof is not None:
                    write_proof_png(folder / f"{world.name}.png", proof.reach.reached,
                                    prepared.emap, prepared.robot.foot_size, *goal, start,
                                    title=f"{world.name}: proved unreachable")
    doc = {"machine": {"platform": platform.platform(), "cpus": os.cpu_count(),
                       "note": "shared machine: other processes ran at the same time"},
           "date": time.strftime("%Y-%m-%d %H:%M:%S"), "commit": commit,
           "load_start": load_start, "load_end": _load(),
           "cpu_s": time.process_time() - cpu_start, "wall_s": time.perf_counter() - wall_start,
           "budgets": budgets, "runs": runs, "paper_runs": paper_runs,
           "optimal_budget_s": optimal_budget,
           "optimal_file": str(optimal_file) if optimal_file else None, "results": results}
    output.parent.mkdir(parents=True, exist_ok=True)
    output.write_text(json.dumps(doc, indent=1, default=str))
    if markdown is not None:
        markdown.write_text("\n".join(lines) + "\n")
    print(f"-> {output} (load {load_start} -> {doc['load_end']}, {doc['wall_s']:.0f} s wall, "
          f"{doc['cpu_s']:.0f} CPU s, commit {doc['commit']})")
