"""Join the JSON files of ``bench_planner.py --suite hard`` chunks into one Markdown table.

    python benchmarks/hard_table.py benchmarks/results/bench_planner_hard_planner14_c*.json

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

from bench_hard import _optimum_text  # noqa: E402

__all__ = ["table"]


def _fmt(v: Any) -> str:
    return "-" if v is None else f"{v:g}"


def _ratio(main: dict[str, Any], name: str) -> str:
    value, upper = main.get(f"{name}_over_optimal"), main.get(f"{name}_over_lower_bound")
    return (f"{value:.2f}" if value is not None else
            f"<= {upper:.2f}" if upper is not None else "-")


def table(paths: list[Path]) -> str:
    """The Markdown table and its provenance lines."""
    docs = [json.loads(p.read_text()) for p in paths]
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
    print(table([Path(p) for p in sys.argv[1:]]), end="")
