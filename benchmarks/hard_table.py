"""Join the JSON files of ``bench_planner.py --suite hard`` chunks into one Markdown table.

    python benchmarks/hard_table.py benchmarks/results/bench_planner_hard_planner14_c*.json
    python benchmarks/hard_table.py --optimal-file OPT.json CHUNK.json ...

``--optimal-file`` takes the optimal columns from a file of ``{world: {steps, status,
lower_bound, time_s, catalogue_steps, catalogue_status, catalogue_lower_bound}}`` (a longer
or later run of the optimal planner, e.g. from ``bench_optimal.py``) instead of the chunks'
own rows, and recomputes the ratios against it.

One row per world (file order, then world order): the optimal planner's dense and catalogue
optimum (or lower bound, or proof) and its time, then per budget RRT*'s successes, best,
median and their ratio to the optimum (``<=`` over its lower bound when it is not
settled), iterations/s, the paper preset's successes and best, weighted A*'s steps; the
best of 3 at the largest budget; and under the table each file's commit, time and load.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_hard import _optimum_text, set_ratios  # noqa: E402

__all__ = ["table"]


def _fmt(v: Any) -> str:
    return "-" if v is None else f"{v:g}"


def _ratio(main: dict[str, Any], name: str) -> str:
    value, upper = main.get(f"{name}_over_optimal"), main.get(f"{name}_over_lower_bound")
    return (f"{value:.2f}" if value is not None else
            f"<= {upper:.2f}" if upper is not None else "-")


def _rejoin(entry: dict[str, Any], opt: dict[str, Any], budgets: list[float]) -> None:
    """Put ``opt`` in ``entry`` as its optimal row; recompute RRT*'s ratios against it."""
    entry["optimal"] = opt
    for b in budgets:
        set_ratios(entry[f"{b:g}s"]["rrtstar"], opt)


def table(paths: list[Path], optimal: dict[str, Any] | None = None) -> str:
    """The Markdown table and its provenance lines (``optimal``: rows replacing the chunks')."""
    docs = [json.loads(p.read_text()) for p in paths]
    for doc in docs:
        for entry in doc["results"]:
            if optimal and entry["world"] in optimal:
                _rejoin(entry, optimal[entry["world"]], doc["budgets"])
    budgets = docs[0]["budgets"]
    cols = ["world", "optimal", "catalogue", "opt t [s]"]
    for b in budgets:
        cols += [f"RRT* {b:g} s", "best", "median", "best / opt", "median / opt", "it/s",
                 f"paper {b:g} s", f"A* {b:g} s"]
    cols.append(f"best of 3 ({max(budgets):g} s)")
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for doc in docs:
        for entry in doc["results"]:
            opt = entry["optimal"]
            cells = [entry["world"], _optimum_text(opt)[0],
                     _optimum_text(opt, "catalogue_")[0] if "catalogue_steps" in opt else "-",
                     f"{opt.get('time_s') or 0:.1f}"]
            for b in budgets:
                part = entry[f"{b:g}s"]
                main, paper, astar = part["rrtstar"], part["paper"], part["astar"]
                cells += [f"{main['successes']}/{main['runs']}", _fmt(main["best"]),
                          _fmt(main["median"]), _ratio(main, "best"), _ratio(main, "median"),
                          f"{(main['iterations_per_s'] or 0):.0f}",
                          f"{paper['successes']}/{paper['runs']}"
                          + (f" ({_fmt(paper['best'])})" if paper["best"] else ""),
                          _fmt(astar["best"])]
            cells.append(_fmt(entry[f"{max(budgets):g}s"]["rrtstar"]["best_of_3"]))
            lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    for path, doc in zip(paths, docs):
        lines.append(f"- `{path.name}`: commit {doc.get('commit')}, {doc['date']}, load "
                     f"{doc.get('load_start')} -> {doc.get('load_end')}, "
                     f"{doc.get('wall_s', 0):.0f} s wall, {doc.get('cpu_s', 0):.0f} CPU s, "
                     f"{doc['runs']} seeds, paper preset {doc['paper_runs']} seeds")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    args = sys.argv[1:]
    known = None
    if args[:1] == ["--optimal-file"]:
        known, args = json.loads(Path(args[1]).read_text()), args[2:]
    print(table([Path(p) for p in args], known), end="")
