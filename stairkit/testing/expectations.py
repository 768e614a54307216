"""The expectations of a world's ``expect`` block: their names and their evaluation.

:func:`expectation_names` lists, from the block alone, the checks a run makes (the pytest
plugin collects one item per name); :func:`plan_checks` and :func:`simulate_checks` turn
measured numbers (:class:`~stairkit.testing.records.SeedRun`,
:class:`~stairkit.testing.metrics.WalkMetrics`) into :class:`CheckResult` records that
state the measured value against the bound.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass
from typing import Any

from stairkit.testing.metrics import WalkMetrics
from stairkit.testing.records import FAILED, PASSED, SKIPPED, CheckResult, SeedRun

__all__ = ["SIMULATE_CHECKS", "SimulateCheck", "expectation_names", "plan_checks",
           "simulate_checks", "skipped_checks"]


@dataclass(frozen=True)
class SimulateCheck:
    """How one ``expect.simulate`` key is checked.

    Attributes:
        key: The key of ``expect.simulate``.
        metric: The :class:`WalkMetrics` field measured.
        test: ``(measured, expected) -> bool``.
        bound: ``expected -> text`` of the bound.
        what: What the metric is, for the message.
        unit: Unit printed after numbers.
        performance: Whether it depends on wall time.
    """

    key: str
    metric: str
    test: Callable[[Any, Any], bool]
    bound: Callable[[Any], str]
    what: str
    unit: str = ""
    performance: bool = False


def _le(measured: Any, bound: Any) -> bool:
    return bool(measured is not None and not math.isnan(measured) and measured <= bound)


def _ge(measured: Any, bound: Any) -> bool:
    return bool(measured is not None and not math.isnan(measured) and measured >= bound)


def _within(measured: Any, bound: Any) -> bool:
    return bool(bound[0] <= measured <= bound[1])


def _same(measured: Any, bound: Any) -> bool:
    return bool(measured == bound)


def _text(value: Any) -> str:
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)


def _range_text(bound: Any) -> str:
    return f"== {_text(bound[0])}" if bound[0] == bound[1] else \
        f"in [{_text(bound[0])}, {_text(bound[1])}]"


#: Every simulate expectation, in report order.
SIMULATE_CHECKS = (
    SimulateCheck("reaches_goal", "reaches_goal", _same, lambda b: f"== {_text(b)}",
                  "reached the goal"),
    SimulateCheck("falls", "falls", _same, lambda b: f"== {_text(b)}", "fell"),
    SimulateCheck("max_landing_error", "landing_error_max", _le, lambda b: f"<= {b:g}",
                  "largest landing error", " m"),
    SimulateCheck("min_zmp_margin", "zmp_margin_min", _ge, lambda b: f">= {b:g}",
                  "smallest ZMP margin in the balance pyramid", " m/m"),
    SimulateCheck("max_force_ratio", "force_ratio", _le, lambda b: f"<= {b:g}",
                  "force ratio |F_xy|/F_z"),
    SimulateCheck("steps", "steps", _within, _range_text, "steps walked"),
    SimulateCheck("duration", "duration_s", _within, _range_text, "walk duration", " s"),
    SimulateCheck("max_replan_s", "replan_max_s", _le, lambda b: f"<= {b:g}",
                  "largest replanning time", " s", performance=True),
    SimulateCheck("map_known", "map_known", _ge, lambda b: f">= {b:g}",
                  "known fraction of the map"),
    SimulateCheck("map_wrong_cells", "map_wrong_cells", _le, lambda b: f"<= {b}",
                  "wrong map cells"),
    SimulateCheck("landings_valid", "landings_valid", _same, lambda b: f"== {_text(b)}",
                  "every footstep satisfied R1-R3 on the true map at its landing"),
)


def expectation_names(expect: Any, golden: dict[str, Any] | None,
                      updating: bool = False) -> list[str]:
    """Names of the checks a run of this ``expect`` block makes, in report order.

    Args:
        expect: The world's :class:`~stairkit.world.Expect` (None: no checks).
        golden: The world's golden document (None: no golden file): ``golden.plan`` and
            ``golden.walk`` are checked for the parts it holds.
        updating: The run writes the golden file: ``golden.plan`` and ``golden.walk``
            report what is written.
    """
    if expect is None:
        return []
    names = []
    plan, sim = expect.plan, expect.simulate
    if plan is not None:
        names += [f"plan.{key}" for key in ("success_rate", "max_cost")
                  if getattr(plan, key) is not None]
        if updating or (golden is not None and golden.get("plan") is not None):
            names.append("golden.plan")
    if sim is not None:
        names += [f"simulate.{c.key}" for c in SIMULATE_CHECKS if getattr(sim, c.key) is not None]
        if updating or (golden is not None and golden.get("walk") is not None):
            names.append("golden.walk")
    return names


def plan_checks(expect: Any, runs: list[SeedRun], seconds: float,
                artifacts: dict[int, str]) -> list[CheckResult]:
    """The ``plan.success_rate`` and ``plan.max_cost`` checks of per-seed runs.

    Args:
        expect: The :class:`~stairkit.world.PlanExpect`.
        runs: One run per seed.
        seconds: Wall time of the runs [s].
        artifacts: ``plan.png`` saved per failing seed (no plan, or over ``max_cost``).
    """
    per_seed = {"runs": [asdict(r) for r in runs],
                "budget_s": expect.budget, "iterations": expect.iterations}
    reached = [r for r in runs if r.success]
    failing = [r.seed for r in runs if not r.success]
    pictures = tuple(artifacts[s] for s in failing if s in artifacts)
    over_pictures = tuple(artifacts[r.seed] for r in runs if r.success and r.seed in artifacts)
    checks = []
    if expect.success_rate is not None:
        rate = len(reached) / len(runs)
        ok = rate >= expect.success_rate - 1e-12
        seeds = "" if not failing else "; no plan for seed " + ", ".join(
            f"{r.seed} (closest {r.closest_goal_distance:.3f} m to the goal centre after "
            f"{r.iterations} iterations)" for r in runs if not r.success)
        checks.append(CheckResult(
            "plan.success_rate", PASSED if ok else FAILED, rate, f">= {expect.success_rate:g}",
            f"success rate {rate:g} ({len(reached)}/{len(runs)} runs reached the goal; "
            f"expected >= {expect.success_rate:g}){seeds}", seconds, expect.timed, per_seed,
            pictures))
    if expect.max_cost is not None:
        worst = max((r for r in reached), key=lambda r: r.cost or 0.0, default=None)
        cost = float(worst.cost) if worst is not None and worst.cost is not None else math.inf
        ok = worst is not None and cost <= expect.max_cost
        over = [r for r in reached if r.cost is not None and r.cost > expect.max_cost]
        if worst is None:
            why = "no run reached the goal"
        else:
            why = f"worst cost {cost:g} (seed {worst.seed}, {worst.iterations} iterations)"
        if over:
            why += "; over the bound: " + ", ".join(f"seed {r.seed} cost {r.cost:g}"
                                                     for r in over)
        checks.append(CheckResult(
            "plan.max_cost", PASSED if ok else FAILED, cost if math.isfinite(cost) else None,
            f"<= {expect.max_cost:g}", f"{why} (expected <= {expect.max_cost:g})", seconds,
            expect.timed, per_seed, (pictures + over_pictures) if not ok else ()))
    return checks


def simulate_checks(expect: Any, metrics: WalkMetrics, seconds: float) -> list[CheckResult]:
    """One check per ``expect.simulate`` key that is set."""
    checks = []
    details = metrics.to_dict()
    for spec in SIMULATE_CHECKS:
        bound = getattr(expect, spec.key)
        if bound is None:
            continue
        measured = getattr(metrics, spec.metric)
        ok = spec.test(measured, bound)
        unit = "" if isinstance(measured, bool) else spec.unit
        text = f"{spec.what}: {_text(measured)}{unit}"
        if spec.key in ("falls", "reaches_goal") and metrics.fall:
            text += f" ({metrics.fall})"
        if spec.key == "landings_valid" and metrics.landing_failures:
            more = len(metrics.landing_failures) - 1
            text += f" (first: {metrics.landing_failures[0]}" + (
                f"; {more} more)" if more else ")")
        checks.append(CheckResult(
            f"simulate.{spec.key}", PASSED if ok else FAILED, _plain(measured),
            spec.bound(bound), f"{text} (expected {spec.bound(bound)})", seconds,
            spec.performance, details))
    return checks


def skipped_checks(names: list[str], reason: str) -> list[CheckResult]:
    """Checks not run, each with ``reason``."""
    return [CheckResult(name, SKIPPED, message=f"not run: {reason}") for name in names]


def _plain(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value
