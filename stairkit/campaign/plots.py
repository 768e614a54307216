"""Plots of a campaign: success rate and mean cost against the budget, with 95% intervals.

One figure per criterion and quantity (``success_<criterion>.png``, ``cost_<criterion>.png``),
one panel per world; one line per planner, preset and budget kind, and the paper's values.
The x axis is the budget in seconds: an iteration-matched budget is drawn at the seconds of
the paper row it matches. Plain iteration budgets have no seconds and are left out.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

from stairkit.campaign.paper import paper_rows
from stairkit.campaign.stats import Row
from stairkit.export.figure import new_figure, save_figure

__all__ = ["write_plots"]

_WORLD_ORDER = ("rod", "ditch", "corridor", "maze", "spacious")
_KIND_TEXT = {"seconds": "wall time", "paper_iterations": "paper's iterations"}


def _series(rows: Sequence[Row]) -> dict[tuple[str, str, str], list[Row]]:
    out: dict[tuple[str, str, str], list[Row]] = {}
    for row in rows:
        if row.budget_s_equiv is not None:
            out.setdefault((row.key[2], row.key[3], row.key[4]), []).append(row)
    return {k: sorted(v, key=lambda r: r.budget_s_equiv or 0.0) for k, v in out.items()}


def _figure(rows: Sequence[Row], criterion: str, quantity: str, path: Path) -> None:
    worlds = sorted({r.key[0] for r in rows},
                    key=lambda w: (_WORLD_ORDER.index(w) if w in _WORLD_ORDER else 9, w))
    fig = new_figure(figsize=(3.6 * len(worlds), 3.4))
    axes = fig.subplots(1, len(worlds), squeeze=False)
    for ax, world in zip(axes[0], worlds, strict=True):
        mine = [r for r in rows if r.key[0] == world]
        for (planner, preset, kind), series in sorted(_series(mine).items()):
            x = [r.budget_s_equiv for r in series]
            if quantity == "success":
                y = [r.successes / r.runs for r in series]
                low = [y_ - r.success_ci[0] for y_, r in zip(y, series, strict=True)]
                high = [r.success_ci[1] - y_ for y_, r in zip(y, series, strict=True)]
            else:
                kept = [r for r in series if r.cost_avg is not None and r.cost_ci is not None]
                x = [r.budget_s_equiv for r in kept]
                y = [float(r.cost_avg) for r in kept]  # type: ignore[arg-type]
                low = [y_ - r.cost_ci[0] for y_, r in zip(y, kept, strict=True)]  # type: ignore[index]
                high = [r.cost_ci[1] - y_ for y_, r in zip(y, kept, strict=True)]  # type: ignore[index]
            ax.errorbar(x, y, yerr=[low, high], marker="o", ms=3, capsize=3,
                        linestyle="--" if kind == "paper_iterations" else "-",
                        label=f"{planner}/{preset} ({_KIND_TEXT.get(kind, kind)})")
        paper = sorted((p for p in paper_rows() if p.planner == "rrtstar"
                        and p.criterion == criterion and p.world == world),
                       key=lambda p: p.budget_s)
        if quantity == "success":
            px, py = [p.budget_s for p in paper], [p.successes / p.runs for p in paper]
        else:
            kept_paper = [p for p in paper if p.avg_cost is not None]
            px = [p.budget_s for p in kept_paper]
            py = [float(p.avg_cost or 0.0) for p in kept_paper]
        if px:
            ax.plot(px, py, "k^:", ms=5, label="paper (100 runs)")
        if not _series(mine):
            ax.text(0.5, 0.5, "no budget in seconds\n(plain iteration budgets)",
                    ha="center", va="center", transform=ax.transAxes, fontsize=8)
        ax.set_xscale("log")
        ax.set_title(world)
        ax.set_xlabel("budget [s]")
        ax.grid(True, alpha=0.3)
        if quantity == "success":
            ax.set_ylim(-0.05, 1.05)
    axes[0][0].set_ylabel("success rate" if quantity == "success" else f"mean {criterion} cost")
    handles, labels = axes[0][0].get_legend_handles_labels()
    for ax in axes[0][1:]:
        for h, label in zip(*ax.get_legend_handles_labels(), strict=True):
            if label not in labels:
                handles.append(h)
                labels.append(label)
    if labels:
        fig.legend(handles, labels, loc="lower center", ncol=min(4, len(labels)), fontsize=8,
                   bbox_to_anchor=(0.5, -0.02))
    fig.suptitle(f"{'Success rate' if quantity == 'success' else 'Mean cost'} against budget, "
                 f"criterion {criterion} (95% intervals)")
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    save_figure(fig, path, "campaign plot", dpi=110)


def write_plots(rows: Sequence[Row], path_of: Callable[[str], Path]) -> list[str]:
    """Write the PNG plots; ``path_of(name)`` gives where to write each file."""
    names = []
    for criterion in sorted({r.key[1] for r in rows if r.key[2] != "astar"}):
        chosen = [r for r in rows if r.key[1] == criterion and r.key[2] != "astar"]
        for quantity in ("success", "cost"):
            name = f"{quantity}_{criterion}.png"
            _figure(chosen, criterion, quantity, path_of(name))
            names.append(name)
    return names
