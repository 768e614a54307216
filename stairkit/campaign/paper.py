"""The paper's Tables 1-4, transcribed into ``data/paper_tables.csv``.

Tables 1-3 (RRT*, 100 runs per row) give, per criterion, world and time budget, the
average, minimum and maximum cost, the mean iteration count and tree size (averaged over
the successful runs, paper §4.1) and the successes; Table 4 (weighted A*, w = 5, steps,
100 s) one run per world. :func:`paper_iterations` turns a row into the iteration count
of an iteration-matched budget.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from stairkit.campaign.spec import CampaignError

__all__ = ["PAPER_TABLES", "PaperRow", "paper_iterations", "paper_row", "paper_rows"]

#: The data file, beside this module.
PAPER_TABLES = Path(__file__).resolve().parent / "data" / "paper_tables.csv"


@dataclass(frozen=True)
class PaperRow:
    """One row of the paper's tables (costs None where the paper reports Fail)."""

    table: int
    planner: str
    criterion: str
    world: str
    budget_s: float
    avg_cost: float | None
    min_cost: float | None
    max_cost: float | None
    iterations: float
    tree_size: float
    successes: int
    runs: int


def _number(text: str) -> float | None:
    return float(text) if text.strip() else None


@lru_cache(maxsize=1)
def paper_rows() -> tuple[PaperRow, ...]:
    """Every row of Tables 1-4, in the paper's order."""
    with PAPER_TABLES.open(encoding="utf-8") as handle:
        lines = [line for line in handle if not line.startswith("#")]
    return tuple(
        PaperRow(table=int(r["table"]), planner=r["planner"], criterion=r["criterion"],
                 world=r["world"], budget_s=float(r["budget_s"]),
                 avg_cost=_number(r["avg_cost"]), min_cost=_number(r["min_cost"]),
                 max_cost=_number(r["max_cost"]), iterations=float(r["iterations"]),
                 tree_size=float(r["tree_size"]), successes=int(r["successes"]),
                 runs=int(r["runs"]))
        for r in csv.DictReader(lines))


def paper_row(planner: str, criterion: str, world: str, budget_s: float) -> PaperRow | None:
    """The paper's row for this planner, criterion, world name and budget [s], if any.

    The optimal reference planner has no row of its own; it is compared with RRT*'s.
    """
    wanted = "astar" if planner == "astar" else "rrtstar"
    for row in paper_rows():
        if (row.planner, row.criterion, row.world, row.budget_s) == (
                wanted, criterion, world, float(budget_s)):
            return row
    return None


def paper_iterations(planner: str, criterion: str, world: str, budget_s: float) -> int:
    """Iteration count of an iteration-matched budget: the paper row's mean, rounded.

    Raises:
        CampaignError: If the paper has no such row.
    """
    row = paper_row(planner, criterion, world, budget_s)
    if row is None:
        raise CampaignError(f"paper_iterations: {budget_s:g} s: the paper has no row for "
                            f"{planner} / {criterion} / {world} at that budget (rows: 1, 5, "
                            "10, 25 s for RRT*, 100 s for A*)")
    return int(round(row.iterations))
