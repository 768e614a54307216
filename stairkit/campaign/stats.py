"""Per-row statistics of a campaign: success rates and mean costs with 95% intervals.

A *row* (as in the paper's tables) is one world, criterion, planner, preset and budget,
over all its seeds. Success rates get Wilson score intervals; mean costs a Student-t
interval over the successful runs. As in the paper (§4.1), costs, iterations and tree
sizes are averaged over the successful runs; iterations and time are also given over all.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import stats

from stairkit.campaign.spec import Budget

__all__ = ["Row", "RowKey", "current_rows", "mean_interval", "summarize", "wilson_interval"]

#: (world, criterion, planner, preset, budget kind, budget value).
RowKey = tuple[str, str, str, str, str, float]


def wilson_interval(successes: int, runs: int, z: float = 1.959964) -> tuple[float, float]:
    """95% Wilson score interval of a success rate (0..1)."""
    if runs == 0:
        return (0.0, 1.0)
    p = successes / runs
    denom = 1 + z * z / runs
    centre = (p + z * z / (2 * runs)) / denom
    half = z * math.sqrt(p * (1 - p) / runs + z * z / (4 * runs * runs)) / denom
    # rounding must not leave the observed rate outside (10/10: 1 - 1.1e-16)
    return (max(0.0, min(p, centre - half)), min(1.0, max(p, centre + half)))


def mean_interval(values: np.ndarray) -> tuple[float, float]:
    """95% Student-t interval of the mean (the point itself for fewer than two values)."""
    if values.size == 0:
        return (math.nan, math.nan)
    mean = float(values.mean())
    if values.size < 2:
        return (mean, mean)
    half = float(stats.t.ppf(0.975, values.size - 1) * values.std(ddof=1)
                 / math.sqrt(values.size))
    return (mean - half, mean + half)


@dataclass(frozen=True)
class Row:
    """Statistics of one row.

    Attributes:
        key: The row's identity.
        runs: Runs recorded.
        successes: Runs that reached the goal.
        success_ci: 95% interval of the success rate.
        cost_avg, cost_min, cost_max: Cost over the successful runs (None without one).
        cost_ci: 95% interval of the mean cost.
        iterations: Mean iterations over the successful runs (all runs if none).
        tree_size: Mean tree size over the successful runs (all runs if none).
        iterations_all: Mean iterations over all runs.
        time_s: Mean planning time per run [s].
        budget_s_equiv: The budget's seconds: the budget itself or the paper row it
            matches (None for plain iteration budgets).
        max_iterations: Iterations asked (None for wall-time budgets; the mean if it
            differs between seeds, which it does not).
    """

    key: RowKey
    runs: int
    successes: int
    success_ci: tuple[float, float]
    cost_avg: float | None
    cost_min: float | None
    cost_max: float | None
    cost_ci: tuple[float, float] | None
    iterations: float
    tree_size: float
    iterations_all: float
    time_s: float
    budget_s_equiv: float | None
    max_iterations: int | None

    @property
    def budget(self) -> Budget:
        """The row's budget."""
        return Budget(self.key[4], self.key[5])


def _key(row: dict[str, Any]) -> RowKey:
    return (str(row["world"]), str(row["criterion"]), str(row["planner"]),
            str(row["preset"]), str(row["budget_kind"]), float(row["budget_value"]))


def current_rows(rows: Iterable[dict[str, Any]]) -> tuple[list[dict[str, Any]], int]:
    """The rows of each world's latest version, and how many older rows were left out.

    A world changed during a campaign has rows under two ``world_key`` values (the world as
    the planner sees it; rows written before the key existed count by ``world_sha256``):
    only those of the version that finished a run last describe the world as it is. A
    change of the world's ``expect`` block or comments changes no key and drops nothing.
    """
    rows = list(rows)
    latest: dict[str, tuple[float, str]] = {}
    for row in rows:
        stamp = (float(row.get("finished", 0.0)), _world_version(row))
        if row["world"] not in latest or stamp > latest[row["world"]]:
            latest[row["world"]] = stamp
    kept = [r for r in rows if _world_version(r) == latest[r["world"]][1]]
    return kept, len(rows) - len(kept)


def _world_version(row: dict[str, Any]) -> str:
    return str(row.get("world_key") or row.get("world_sha256"))


def summarize(rows: Iterable[dict[str, Any]]) -> list[Row]:
    """Group result rows (duplicates of a config hash counted once) into table rows."""
    groups: dict[RowKey, list[dict[str, Any]]] = {}
    seen: set[str] = set()
    for row in rows:
        if row.get("config_hash") in seen:
            continue
        seen.add(str(row.get("config_hash")))
        groups.setdefault(_key(row), []).append(row)
    out = []
    for key in sorted(groups, key=lambda k: (k[1], k[0], k[2], k[3], k[4], k[5])):
        group = groups[key]
        good = [r for r in group if r["success"] and r["cost"] is not None]
        costs = np.array([float(r["cost"]) for r in good])
        basis = good or group
        kind, value = key[4], key[5]
        asked = {r.get("max_iterations") for r in group}
        single = next(iter(asked)) if len(asked) == 1 else None
        out.append(Row(
            key=key, runs=len(group), successes=len(good),
            success_ci=wilson_interval(len(good), len(group)),
            cost_avg=float(costs.mean()) if good else None,
            cost_min=float(costs.min()) if good else None,
            cost_max=float(costs.max()) if good else None,
            cost_ci=mean_interval(costs) if good else None,
            iterations=float(np.mean([r["iterations"] for r in basis])),
            tree_size=float(np.mean([r["tree_size"] for r in basis])),
            iterations_all=float(np.mean([r["iterations"] for r in group])),
            time_s=float(np.mean([r["time_s"] for r in group])),
            budget_s_equiv=value if kind in ("seconds", "paper_iterations") else None,
            max_iterations=int(single) if single is not None else None,
        ))
    return out
