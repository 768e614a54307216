"""``stairkit test``: check every world's ``expect`` block (regression tests of scenarios).

For each world, the ``plan`` expectations run the planner once per seed with the expected
criterion and budget and check the success rate and the worst cost; the ``simulate``
expectations plan (seed of the first successful run), generate the gait and walk it in
physics, then check goal reach and falls. Exit 0 when every expectation holds, 3 otherwise.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from stairkit.cli.common import RawFormatter
from stairkit.cli.pipeline import plan_prepared, prepare_world
from stairkit.errors import InputError, StairkitError
from stairkit.export import atomic_write_text
from stairkit.progress import current

if TYPE_CHECKING:  # imported lazily: numba and scipy load with it, --help need not
    from stairkit.maps.prepared import Prepared

__all__ = ["Check", "WorldReport", "add_parser", "run", "check_world"]


@dataclass
class Check:
    """One expectation and its outcome."""

    name: str
    passed: bool
    detail: str


@dataclass
class WorldReport:
    """Every check of one world."""

    world: str
    path: str
    checks: list[Check] = field(default_factory=list)
    seconds: float = 0.0

    @property
    def passed(self) -> bool:
        """True when every check passed (a world without expectations passes)."""
        return all(c.passed for c in self.checks)


def add_parser(sub: Any) -> None:
    """Register the ``test`` command."""
    parser = sub.add_parser(
        "test",
        help="check the worlds' expect blocks (regression tests)",
        description="Check each world's `expect` block: plan once per expected seed and check the "
        "success rate and maximum cost; simulate the walk and check goal reach and falls.\n"
        "Exit 0 when all hold, 3 when one fails, 2 on bad input.",
        formatter_class=RawFormatter,
    )
    parser.add_argument("worlds", nargs="*", type=Path, metavar="WORLD.yaml",
                        help="world files (default: every worlds/*.yaml)")
    parser.add_argument("--no-simulate", action="store_true",
                        help="check only the plan expectations")
    parser.add_argument("--report", type=Path, default=None, metavar="FILE",
                        help="also write the results as JSON to FILE")
    parser.set_defaults(run=run)


def _default_worlds() -> list[Path]:
    for folder in (Path("worlds"), Path(__file__).resolve().parents[2] / "worlds"):
        found = sorted(folder.glob("*.yaml"))
        if found:
            return found
    raise InputError("no world files given and no worlds/*.yaml found")


def _check_plan(prepared: Prepared, report: WorldReport) -> Any:
    """Run the plan expectations; return the plan of the first successful run (or None)."""
    world = prepared.world
    exp = world.expect.plan if world.expect else None
    if exp is None:
        return None
    seeds = list(exp.seeds) if exp.seeds else [0]
    costs: list[float] = []
    first_plan = None
    for seed in seeds:
        outcome = plan_prepared(prepared, criterion=exp.criterion, budget=exp.budget, seed=seed)
        if outcome.success:
            costs.append(float(outcome.cost))
            first_plan = first_plan or outcome.plan
    rate = len(costs) / len(seeds)
    if exp.success_rate is not None:
        report.checks.append(Check(
            "plan.success_rate", rate >= exp.success_rate - 1e-12,
            f"{len(costs)}/{len(seeds)} runs reached the goal (expected >= {exp.success_rate:g})"))
    if exp.max_cost is not None:
        worst = max(costs) if costs else math.inf
        report.checks.append(Check(
            "plan.max_cost", worst <= exp.max_cost,
            f"worst cost {worst:g} (expected <= {exp.max_cost:g})"))
    return first_plan


def _check_simulate(prepared: Prepared, plan: Any, report: WorldReport) -> None:
    world = prepared.world
    exp = world.expect.simulate if world.expect else None
    if exp is None or (exp.reaches_goal is None and exp.falls is None):
        return
    from stairkit.sim import run_walk

    if plan is None:
        outcome = plan_prepared(prepared)
        if not outcome.success:
            report.checks.append(Check("simulate", False, "no plan to simulate"))
            return
        plan = outcome.plan
    walk = run_walk(prepared, plan, mode="physics")
    if exp.falls is not None:
        fell = walk.fall is not None
        detail = f"fell: {walk.fall}" if fell else "did not fall"
        report.checks.append(Check("simulate.falls", fell == exp.falls,
                                   f"{detail} (expected falls: {str(exp.falls).lower()})"))
    if exp.reaches_goal is not None:
        report.checks.append(Check(
            "simulate.reaches_goal", walk.reached_goal == exp.reaches_goal,
            f"reached goal: {str(walk.reached_goal).lower()} "
            f"(expected {str(exp.reaches_goal).lower()})"))


def check_world(path: Path, simulate: bool = True) -> WorldReport:
    """Check one world's expectations.

    Raises:
        WorldError: If the world is invalid (exit 2).
    """
    t0 = time.perf_counter()
    prepared = prepare_world(path)
    report = WorldReport(world=prepared.world.name, path=str(path))
    plan = _check_plan(prepared, report)
    if simulate:
        try:
            _check_simulate(prepared, plan, report)
        except StairkitError as exc:
            if exc.exit_code == 2:
                raise
            report.checks.append(Check("simulate", False, str(exc).splitlines()[0]))
    report.seconds = time.perf_counter() - t0
    return report


def run(args: argparse.Namespace) -> int:
    """Run ``stairkit test``."""
    paths = list(args.worlds) or _default_worlds()
    for path in paths:
        if not path.is_file():
            raise InputError(f"{path}: world file not found")
    reports = []
    for path in paths:
        report = check_world(path, simulate=not args.no_simulate)
        reports.append(report)
        status = "PASS" if report.passed else "FAIL"
        if not report.checks:
            status = "----"
        print(f"{status} {report.world:<12} ({report.seconds:.1f} s)")
        for check in report.checks:
            print(f"  {'ok  ' if check.passed else 'FAIL'} {check.name}: {check.detail}")
        if not report.checks:
            print("  no expectations")
    failed = [r.world for r in reports if not r.passed]
    current().record(passed=len(reports) - len(failed), failed=len(failed),
                     worlds=[asdict(r) | {"passed": r.passed} for r in reports])
    print(f"{len(reports) - len(failed)} passed, {len(failed)} failed")
    if args.report is not None:
        doc = {"worlds": [asdict(r) | {"passed": r.passed} for r in reports]}
        atomic_write_text(args.report, json.dumps(doc, indent=1))
    return 3 if failed else 0
