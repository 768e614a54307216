"""``stairkit campaign report DIR``: the paper's tables (ours beside theirs) and plots.

Writes ``tables.md`` and ``tables.csv`` (one line per row: our statistics, then the
paper's row it corresponds to: the same budget in seconds, or the row whose mean iteration
count an iteration-matched budget copies) and, per criterion, ``success_<criterion>.png``
and ``cost_<criterion>.png``: success rate and mean cost against the budget, one panel per
world, with 95% intervals, and the paper's values. Every file is written atomically.
"""

from __future__ import annotations

import csv
import io
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from stairkit.campaign.paper import PaperRow, paper_row
from stairkit.campaign.spec import CampaignError
from stairkit.campaign.stats import Row, current_rows, summarize
from stairkit.campaign.store import RUNS_FILE, read_rows
from stairkit.export.atomic import AtomicOutput

__all__ = ["TITLES", "markdown_tables", "write_report"]

TITLES = {"steps": "Table 1: minimizing the number of steps",
          "height": "Table 2: minimizing the height variation",
          "clearance": "Table 3: maximizing the clearance (sum of 1/sigma)"}
_ASTAR_TITLE = "Table 4: weighted A* (w = 5), minimizing the number of steps"
_WORLD_ORDER = ("rod", "ditch", "corridor", "maze", "spacious")


def _num(value: float | None, digits: int = 3) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def _paper(row: Row) -> PaperRow | None:
    world, criterion, planner = row.key[0], row.key[1], row.key[2]
    if row.budget_s_equiv is None:
        return None
    return paper_row(planner, criterion, world, row.budget_s_equiv)


def _budget_text(row: Row) -> str:
    kind, value = row.key[4], row.key[5]
    if kind == "seconds":
        return f"{value:g} s"
    if kind == "iterations":
        return f"{int(value)} it"
    return f"{row.max_iterations} it (= {value:g} s row)"


def _world_rank(world: str) -> tuple[int, str]:
    return (_WORLD_ORDER.index(world) if world in _WORLD_ORDER else len(_WORLD_ORDER), world)


def _sort_key(row: Row) -> tuple[object, ...]:
    seconds = row.budget_s_equiv if row.budget_s_equiv is not None else float("inf")
    return (_world_rank(row.key[0]), seconds, row.key[4] != "seconds", row.key[2], row.key[3],
            row.key[5])


def _table(rows: list[Row], title: str) -> list[str]:
    lines = [f"### {title}", "",
             "| world | budget | planner / preset | runs | avg cost (95% CI) | min | max | "
             "iters | tree size | successes (95% CI) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    shown: set[tuple[str, float]] = set()
    for row in sorted(rows, key=_sort_key):
        paper = _paper(row)
        if paper is not None and (paper.world, paper.budget_s) not in shown:
            shown.add((paper.world, paper.budget_s))
            lines.append(f"| {paper.world} | {paper.budget_s:g} s | **paper** | {paper.runs} "
                         f"| {_num(paper.avg_cost)} | {_num(paper.min_cost)} | "
                         f"{_num(paper.max_cost)} | {paper.iterations:.0f} | "
                         f"{paper.tree_size:.0f} | {paper.successes}/{paper.runs} |")
        ci = ("" if row.cost_ci is None or row.cost_avg is None or row.successes < 2
              else f" ({row.cost_ci[0]:.3f}-{row.cost_ci[1]:.3f})")
        low, high = row.success_ci
        lines.append(f"| {row.key[0]} | {_budget_text(row)} | {row.key[2]} / {row.key[3]} | "
                     f"{row.runs} | {_num(row.cost_avg)}{ci} | {_num(row.cost_min)} | "
                     f"{_num(row.cost_max)} | {row.iterations:.0f} | {row.tree_size:.0f} | "
                     f"{row.successes}/{row.runs} ({100 * low:.0f}-{100 * high:.0f}%) |")
    return lines + [""]


def markdown_tables(rows: Sequence[Row], heading: str = "###") -> str:
    """The markdown of Tables 1-4 for these rows (sections without rows are left out)."""
    lines: list[str] = []
    rrt = [r for r in rows if r.key[2] != "astar"]
    for criterion, title in TITLES.items():
        chosen = [r for r in rrt if r.key[1] == criterion]
        if chosen:
            lines += _table(chosen, title)
    astar = [r for r in rows if r.key[2] == "astar"]
    if astar:
        lines += _table(astar, _ASTAR_TITLE)
    text = "\n".join(lines)
    return text.replace("### ", heading + " ") if heading != "###" else text


_CSV_FIELDS = ("world", "criterion", "planner", "preset", "budget_kind", "budget_value",
               "budget_s_equiv", "max_iterations", "runs", "successes", "success_rate",
               "success_ci_low", "success_ci_high", "cost_avg", "cost_ci_low", "cost_ci_high",
               "cost_min", "cost_max", "iterations", "tree_size", "iterations_all", "time_s",
               "paper_avg_cost", "paper_min_cost", "paper_max_cost", "paper_iterations",
               "paper_tree_size", "paper_successes", "paper_runs")


def _csv(rows: Sequence[Row]) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(_CSV_FIELDS)
    for row in rows:
        paper = _paper(row)
        ci = row.cost_ci or (None, None)
        writer.writerow([
            *row.key, row.budget_s_equiv, row.max_iterations, row.runs, row.successes,
            row.successes / row.runs, row.success_ci[0], row.success_ci[1], row.cost_avg,
            ci[0], ci[1], row.cost_min, row.cost_max, row.iterations, row.tree_size,
            row.iterations_all, row.time_s,
            *((paper.avg_cost, paper.min_cost, paper.max_cost, paper.iterations,
               paper.tree_size, paper.successes, paper.runs) if paper else ("",) * 7)])
    return buffer.getvalue().replace(",None", ",")


def _code_note(rows: Sequence[dict[str, Any]]) -> str:
    """A sentence when the runs were made by more than one code version (or by unknown ones).

    A run's identity leaves the code out (changing the planner does not re-run a campaign),
    so a folder may mix the rows of two planners in one line; the report says so.
    """
    commits = sorted({str((r.get("code") or {}).get("commit") or "unknown") for r in rows})
    unrecorded = sum(1 for r in rows if "code" not in r)
    if len(commits) < 2 and not unrecorded:
        return ""
    if commits == ["unknown"]:
        return (f" The code version of {unrecorded or len(rows)} runs is not known (written "
                "before it was recorded, or by an installed package without a git commit).")
    shown = ", ".join(c[:8] if c != "unknown" else c for c in commits)
    return (f" The runs were made by {len(commits)} code versions ({shown}); a line may mix "
            "runs of different planner code.")


def write_report(folder: Path) -> list[Path]:
    """Write the tables and plots of the campaign in ``folder``; returns the files.

    Raises:
        CampaignError: If the folder holds no results.
    """
    from stairkit.campaign.plots import write_plots

    folder = Path(folder)
    rows = read_rows(folder / RUNS_FILE)
    if not rows:
        raise CampaignError(f"{folder}: no {RUNS_FILE} with finished runs")
    rows, superseded = current_rows(rows)
    table_rows = summarize(rows)
    counts = sorted({r.runs for r in table_rows})
    stale = (f" {superseded} runs of earlier versions of changed world files are left out."
             if superseded else "")
    stale += _code_note(rows)
    header = [f"# Campaign results ({folder.name})", "",
              f"Generated by `stairkit campaign report` on {time.strftime('%Y-%m-%d %H:%M')} "
              f"from {len(rows)} runs in {len(table_rows)} rows (runs per row: "
              f"{', '.join(map(str, counts))}). Each **paper** line is the paper's row (100 "
              "runs, C++, i7-8700K) that the lines below it match: the same budget in "
              "seconds, or its mean iteration count (`it (= S s row)`). Costs, iterations and "
              "tree sizes are averaged over the successful runs, as in the paper; intervals "
              "are 95% (Student-t for the mean cost, Wilson for the success rate)." + stale, ""]
    written = []
    with AtomicOutput(folder) as out:
        out.path("tables.md").write_text("\n".join(header) + "\n" + markdown_tables(
            table_rows) + "\n", encoding="utf-8")
        out.path("tables.csv").write_text(_csv(table_rows), encoding="utf-8")
        for name in write_plots(table_rows, out.path):
            written.append(out.final_path(name))
        written[:0] = [out.final_path("tables.md"), out.final_path("tables.csv")]
    return written
