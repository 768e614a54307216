"""Reproduce the layout of the paper's Tables 1-3 (and Table 4 for weighted A*).

For each criterion (steps, height, clearance), bundled world and budget, runs the planner
``--runs`` times (seeds 0..runs-1) and reports average, minimum and maximum cost over the
successful runs, mean iterations and tree size, and successes, next to the paper's row.

    python benchmarks/planner_tables.py --runs 5 --budgets 1 5

Writes ``benchmarks/results/planner_tables.json`` and the markdown tables into
``docs/results.md``. The machine is shared: timings vary with its load.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

__all__ = ["PAPER_RRTSTAR", "PAPER_ASTAR", "PAPER_MIN_STEPS"]

#: The paper's Tables 1-3: (avg cost, min cost, max cost, iterations, tree size,
#: successes of 100) by criterion, world and budget [s].
PAPER_RRTSTAR: dict[str, dict[str, dict[float, tuple[float, ...]]]] = {
    "steps": {
        "rod": {
            1: (22.938, 15, 35, 6393.8, 2948.7, 96),
            5: (19.81, 15, 28, 21537.8, 9863.0, 100),
            10: (18.05, 15, 25, 34758.2, 15705.5, 100),
            25: (16.6, 15, 24, 62862.0, 27944.5, 100),
        },
        "ditch": {
            1: (40.364, 30, 51, 5966.7, 2119.5, 33),
            5: (36.45, 27, 47, 18632.4, 7100.4, 100),
            10: (33.42, 25, 42, 29195.2, 11503.3, 100),
            25: (30.94, 25, 38, 52090.5, 20755.6, 100),
        },
        "corridor": {
            1: (57.823, 51, 68, 6131.4, 1880.7, 17),
            5: (60.213, 46, 86, 21589.9, 5068.1, 89),
            10: (55.687, 42, 81, 36426.8, 8068.1, 99),
            25: (49.7, 42, 60, 70242.7, 14415.3, 100),
        },
        "maze": {
            1: (74.773, 62, 89, 5813.2, 2264.9, 22),
            5: (70.949, 54, 94, 21482.0, 8695.5, 99),
            10: (65.52, 53, 80, 35986.2, 15327.2, 100),
            25: (58.24, 50, 76, 67507.5, 28891.7, 100),
        },
        "spacious": {
            1: (47.156, 37, 68, 5749.5, 2971.2, 96),
            5: (41.7, 35, 55, 20899.7, 10630.8, 100),
            10: (39.29, 33, 55, 34665.6, 17412.8, 100),
            25: (36.57, 31, 46, 65308.0, 31889.3, 100),
        },
    },
    "height": {
        "rod": {
            1: (0.45, 0.42, 0.48, 6634.0, 3186.5, 96),
            5: (0.431, 0.42, 0.48, 20559.8, 9883.2, 100),
            10: (0.425, 0.42, 0.48, 31652.4, 15140.0, 100),
            25: (0.423, 0.42, 0.48, 53598.0, 25297.7, 100),
        },
        "ditch": {
            1: (0.64, 0.64, 0.64, 6218.1, 2294.4, 34),
            5: (0.64, 0.64, 0.64, 17250.0, 6750.3, 100),
            10: (0.64, 0.64, 0.64, 25333.2, 10171.4, 100),
            25: (0.64, 0.64, 0.64, 42419.5, 17402.7, 100),
        },
        "corridor": {
            1: (0.4, 0.4, 0.4, 6437.1, 2035.2, 26),
            5: (0.4, 0.4, 0.4, 20834.9, 5288.8, 92),
            10: (0.4, 0.4, 0.4, 33405.4, 8035.9, 99),
            25: (0.4, 0.4, 0.4, 61279.5, 13747.2, 100),
        },
        "maze": {
            1: (0.48, 0.48, 0.48, 6170.1, 2455.4, 24),
            5: (0.48, 0.48, 0.48, 20751.2, 8991.1, 99),
            10: (0.48, 0.48, 0.48, 33049.3, 14808.7, 100),
            25: (0.48, 0.48, 0.48, 57441.5, 26592.6, 100),
        },
        "spacious": {
            1: (0.346, 0.0, 0.4, 5961.4, 3254.5, 97),
            5: (0.248, 0.0, 0.4, 20470.8, 11047.0, 100),
            10: (0.212, 0.0, 0.4, 32485.0, 17641.2, 100),
            25: (0.168, 0.0, 0.4, 57866.5, 30630.2, 100),
        },
    },
    "clearance": {
        "rod": {
            1: (30.06, 20.556, 58.287, 4925.5, 2143.6, 92),
            5: (25.48, 18.266, 42.102, 16219.7, 6785.2, 100),
            10: (23.142, 17.586, 36.173, 26342.3, 10602.8, 100),
            25: (20.331, 17.627, 27.902, 48444.6, 18275.1, 100),
        },
        "ditch": {
            1: (78.095, 58.308, 98.54, 4200.6, 1446.2, 10),
            5: (72.377, 54.725, 99.004, 13681.3, 4456.7, 96),
            10: (64.84, 49.282, 83.708, 21817.8, 7302.6, 100),
            25: (55.466, 44.438, 71.903, 39632.2, 13139.3, 100),
        },
        "corridor": {
            1: (94.234, 72.764, 112.454, 4538.3, 1376.9, 12),
            5: (97.323, 73.304, 139.995, 15477.9, 3418.1, 82),
            10: (88.866, 66.266, 139.7, 26354.5, 5314.1, 98),
            25: (78.178, 64.615, 102.587, 52076.3, 9236.0, 100),
        },
        "maze": {
            1: (107.971, 95.34, 127.139, 4374.8, 1744.1, 8),
            5: (106.62, 81.63, 149.408, 16037.0, 5919.7, 88),
            10: (99.264, 73.844, 133.529, 27154.9, 10394.0, 100),
            25: (84.433, 65.234, 119.569, 52035.2, 19752.6, 100),
        },
        "spacious": {
            1: (52.476, 32.652, 85.874, 4467.9, 2286.9, 97),
            5: (47.138, 30.16, 70.1, 15879.2, 7689.2, 100),
            10: (43.535, 28.001, 66.777, 26325.6, 12425.1, 100),
            25: (38.048, 27.357, 57.544, 49981.9, 22038.9, 100),
        },
    },
}

#: Table 4, weighted A* (w = 5), minimizing steps: cost (None: fail), iterations, tree size.
PAPER_ASTAR: dict[str, tuple[float | None, int, int]] = {
    "rod": (22.0, 650, 4049), "ditch": (None, 11687, 21911), "corridor": (None, 12343, 22483),
    "spacious": (31.0, 34, 546), "maze": (None, 9546, 22333),
}

#: Minimal step counts the paper reports (Table 1, 25 s, min cost).
PAPER_MIN_STEPS = {"rod": 15, "ditch": 25, "corridor": 42, "maze": 50, "spacious": 31}


TITLES = {"steps": "Table 1: minimizing the number of steps",
          "height": "Table 2: minimizing the height variation",
          "clearance": "Table 3: maximizing the clearance (sum of 1/sigma)"}


def run_cell(prepared, criterion: str, budget: float, runs: int, planner: str) -> dict:
    from stairkit.planner import PlanOptions, plan_world

    world, robot = prepared.world, prepared.robot
    costs, iters, sizes = [], [], []
    for seed in range(runs):
        outcome = plan_world(world, robot, prepared.emap, prepared.clearance,
                             PlanOptions(criterion=criterion, budget=budget, seed=seed,
                                         planner=planner))
        iters.append(outcome.iterations)
        sizes.append(outcome.tree_size)
        if outcome.success:
            costs.append(outcome.cost)
    return {"world": world.name, "criterion": criterion, "budget_s": budget,
            "planner": planner, "runs": runs, "successes": len(costs),
            "cost_avg": float(np.mean(costs)) if costs else None,
            "cost_min": float(min(costs)) if costs else None,
            "cost_max": float(max(costs)) if costs else None,
            "iterations": float(np.mean(iters)), "tree_size": float(np.mean(sizes))}


def _num(value: float | None, digits: int = 3) -> str:
    return "fail" if value is None else f"{value:.{digits}f}"


def bench_section(path: Path) -> list[str]:
    """Markdown of ``bench_planner.json`` (speed, success, compile time), if it exists."""
    if not path.is_file():
        return []
    doc = json.loads(path.read_text())
    lines = ["## Speed and success (`python benchmarks/bench_planner.py`)", "",
             f"{doc['date']}, {doc['machine']['cpus']} CPUs shared with other jobs, criterion "
             f"{doc['criterion']}. Kernel compilation from an empty numba cache: "
             f"{doc['compile_s_empty_cache']:.1f} s; loading the cache: "
             f"{doc['compile_s_cached']:.1f} s (imports included; outside every budget).", "",
             "| world | budget [s] | successes | iterations/s | iterations | tree size | "
             "best steps | paper best (25 s) | paper successes | longest run [s] |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in doc["results"]:
        paper = PAPER_RRTSTAR.get(doc["criterion"], {}).get(r["world"], {}).get(r["budget_s"])
        best = "-" if r["cost_min"] is None else f"{r['cost_min']:.0f}"
        lines.append(f"| {r['world']} | {r['budget_s']:g} | {r['successes']}/{r['runs']} | "
                     f"{r['iterations_per_s']:.0f} | {r['iterations']:.0f} | "
                     f"{r['tree_size']:.0f} | {best} | {PAPER_MIN_STEPS.get(r['world'], '-')} | "
                     f"{str(paper[5]) + '/100' if paper else '-'} | {r['time_s_max']:.3f} |")
    return lines + [""]


def markdown(cells: list[dict], runs: int, astar: list[dict]) -> str:
    lines = ["# Planner results", ""]
    lines += bench_section(ROOT / "benchmarks" / "results" / "bench_planner.json")
    lines += ["## Tables 1-4 (`python benchmarks/planner_tables.py`)", "",
              "Generated by `python benchmarks/planner_tables.py` "
             f"({time.strftime('%Y-%m-%d %H:%M')}, {runs} runs per row, seeds 0..{runs - 1}, "
             f"{os.cpu_count()} CPUs shared with other jobs). Each row: ours, then the paper's "
             "(100 runs, C++, i7-8700K). Costs over successful runs; iterations and tree size "
             "averaged over all runs.", ""]
    for criterion in ("steps", "height", "clearance"):
        rows = [c for c in cells if c["criterion"] == criterion]
        if not rows:
            continue
        lines += [f"### {TITLES[criterion]}", "",
                  "| world | budget [s] | | avg cost | min cost | max cost | iters | tree size "
                  "| successes |", "|---|---|---|---|---|---|---|---|---|"]
        for c in rows:
            lines.append(f"| {c['world']} | {c['budget_s']:g} | ours | {_num(c['cost_avg'])} | "
                         f"{_num(c['cost_min'])} | {_num(c['cost_max'])} | "
                         f"{c['iterations']:.0f} | {c['tree_size']:.0f} | "
                         f"{c['successes']}/{c['runs']} |")
            paper = PAPER_RRTSTAR[criterion].get(c["world"], {}).get(c["budget_s"])
            if paper:
                lines.append(f"| | | paper | {paper[0]:.3f} | {paper[1]:.3f} | {paper[2]:.3f} | "
                             f"{paper[3]:.0f} | {paper[4]:.0f} | {paper[5]}/100 |")
        lines.append("")
    if astar:
        lines += ["### Table 4: weighted A* (w = 5), minimizing steps", "",
                  "| world | budget [s] | cost (ours) | expansions | states | cost (paper) | "
                  "iters (paper) | tree (paper) |", "|---|---|---|---|---|---|---|---|"]
        for c in astar:
            ref_astar = PAPER_ASTAR.get(c["world"])
            ref = (f"{_num(ref_astar[0], 1)} | {ref_astar[1]} | {ref_astar[2]}" if ref_astar
                   else "- | - | -")
            lines.append(f"| {c['world']} | {c['budget_s']:g} | {_num(c['cost_min'], 1)} | "
                         f"{c['iterations']:.0f} | {c['tree_size']:.0f} | {ref} |")
        lines.append("")
    return "\n".join(lines)


def main() -> None:
    sys.path.insert(0, str(ROOT))
    from stairkit.cli.pipeline import prepare_world

    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--budgets", type=float, nargs="+", default=[1.0, 5.0])
    parser.add_argument("--criteria", nargs="+", default=["steps", "height", "clearance"])
    parser.add_argument("--worlds", nargs="*", default=None)
    parser.add_argument("--astar-budget", type=float, default=100.0,
                        help="budget of the weighted A* rows (0: skip them)")
    parser.add_argument("--json", type=Path,
                        default=ROOT / "benchmarks" / "results" / "planner_tables.json")
    parser.add_argument("--markdown", type=Path, default=ROOT / "docs" / "results.md")
    args = parser.parse_args()
    paths = sorted((ROOT / "worlds").glob("*.yaml"))
    if args.worlds:
        paths = [p for p in paths if p.stem in args.worlds]
    worlds = [prepare_world(p) for p in paths]
    cells = []
    for criterion in args.criteria:
        for prepared in worlds:
            for budget in args.budgets:
                cell = run_cell(prepared, criterion, budget, args.runs, "rrtstar")
                cells.append(cell)
                print(json.dumps({k: cell[k] for k in ("world", "criterion", "budget_s",
                                                       "successes", "cost_avg", "iterations")}),
                      flush=True)
    astar = [run_cell(p, "steps", args.astar_budget, 1, "astar") for p in worlds] \
        if args.astar_budget > 0 else []
    doc = {"machine": {"platform": platform.platform(), "cpus": os.cpu_count(),
                       "note": "shared machine"}, "runs": args.runs, "rrtstar": cells,
           "astar": astar}
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(doc, indent=1))
    args.markdown.write_text(markdown(cells, args.runs, astar) + "\n")
    print(f"-> {args.json}, {args.markdown}")


if __name__ == "__main__":
    main()
