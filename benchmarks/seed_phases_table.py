"""Join ``seed_phases.py`` JSON files into one Markdown table of success and steps per world.

    python benchmarks/seed_phases_table.py \\
        --optimal benchmarks/results/optimal_known_planner21.json \\
        --baseline 'benchmarks/results/seed_phases_g*_main_rrt23.json' \\
        benchmarks/results/seed_phases_g*_rrt23.json

One row per world (in file order): the runs that planned out of all, the best and median
steps, the best of 3 (seeds 0-2) and its ratio to the optimum (``<=`` over a lower bound
when the optimum is not settled), the same best of 3 of the ``--baseline`` files (a world's
rows from the first ``--baseline`` glob that has it), RRT*'s loop iterations (the mean over
the world's runs, and over the baseline's), and the load range of the rows. Rows of a world
found in several files are pooled.
"""

from __future__ import annotations

import argparse
import glob
import json
import statistics
from pathlib import Path
from typing import Any

__all__ = ["rows_by_world", "main"]


def rows_by_world(patterns: list[str], first: bool = False) -> dict[str, list[dict[str, Any]]]:
    """The rows of the files matching ``patterns``, by world, in file order.

    With ``first``, a world's rows are those of the first pattern that has it.
    """
    out: dict[str, list[dict[str, Any]]] = {}
    for pattern in patterns:
        found: dict[str, list[dict[str, Any]]] = {}
        for name in sorted(glob.glob(pattern)) or [pattern]:
            for row in json.loads(Path(name).read_text())["rows"]:
                found.setdefault(row["world"], []).append(row)
        for world, rows in found.items():
            if not (first and world in out):
                out.setdefault(world, []).extend(rows)
    return out


def _best3(rows: list[dict[str, Any]]) -> int | None:
    steps = [r["steps"] for r in rows if r["seed"] in (0, 1, 2) and r["steps"] is not None]
    return min(steps) if steps else None


def _iterations(rows: list[dict[str, Any]]) -> str:
    return f"{statistics.mean(r['iterations'] for r in rows):.0f}" if rows else "-"


def _ratio(best: int | None, optimum: dict[str, Any] | None) -> str:
    if best is None or optimum is None:
        return "-"
    if optimum.get("status") == "found" and optimum.get("steps"):
        return f"{best / optimum['steps']:.2f}"
    low = optimum.get("lower_bound")
    return f"<= {best / low:.2f}" if low else "-"


def main() -> None:
    """Print the table (module docstring)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("files", nargs="+")
    ap.add_argument("--baseline", action="append", default=[], help="a glob; repeatable")
    ap.add_argument("--optimal", type=Path, default=None)
    args = ap.parse_args()
    optimal = json.loads(args.optimal.read_text()) if args.optimal else {}
    runs, base = rows_by_world(args.files), rows_by_world(args.baseline, first=True)
    print("| world | success | best | median | best of 3 | / optimum | baseline best of 3 "
          "| optimum | loop iterations | baseline's | load |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for world, rows in runs.items():
        steps = [r["steps"] for r in rows if r["steps"] is not None]
        opt = optimal.get(world)
        opt_text = ("-" if opt is None else str(opt["steps"]) if opt.get("status") == "found"
                    else f">= {opt.get('lower_bound')}")
        b3 = _best3(rows)
        loads = [r["load"] for r in rows]
        print(f"| {world} | {len(steps)}/{len(rows)} | {min(steps) if steps else '-'} | "
              f"{statistics.median(steps) if steps else '-'} | {b3 if b3 is not None else '-'}"
              f" | {_ratio(b3, opt)} | {_best3(base[world]) if world in base else '-'} | "
              f"{opt_text} | {_iterations(rows)} | {_iterations(base.get(world, []))} | "
              f"{min(loads):.1f}-{max(loads):.1f} |")


if __name__ == "__main__":
    main()
