"""Checking one world's ``expect`` block: plan per seed, walk, golden comparison.

Stages, each run only when a selected expectation needs it:

1. **plan**: one planner run per seed of ``expect.plan`` (``iterations``: deterministic;
   ``budget``: wall time, a performance check); a failing seed's ``plan.png`` is saved in
   the report folder.
2. **golden plan**: the first seed's plan against ``<stem>.golden.json``, bit for bit; on
   a difference the first differing footstep is named and ``golden-diff.png`` (golden
   plan beside this run's) is saved.
3. **simulate**: off-line, the plan of the first successful seed is walked (physics by
   default); on-line (``online: true``) the on-line walk of §4 runs. Skipped when a plan
   check failed: a world whose plan regressed is not re-planned for its walk.
4. **golden walk**: the walk summary against the golden one, within ``expect.golden``.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from stairkit.errors import StairkitError
from stairkit.testing.expectations import (
    expectation_names,
    plan_checks,
    simulate_checks,
    skipped_checks,
)
from stairkit.testing.golden import (
    compare_plans,
    compare_walks,
    golden_path,
    load_golden,
    plan_record,
    walk_record,
    write_golden,
)
from stairkit.testing.metrics import WalkMetrics, walk_metrics
from stairkit.testing.records import FAILED, PASSED, CheckResult, RunOptions, SeedRun, WorldReport
from stairkit.testing.scenario import Scenario, load_scenario

__all__ = ["check_world"]


def _pictures() -> Any:
    """The picture writers (matplotlib is imported only when a picture is drawn)."""
    from stairkit.testing import pictures

    return pictures


class _Run:
    """State of one world's check: scenario, options, report, golden document."""

    def __init__(self, path: Path, options: RunOptions) -> None:
        self.scenario: Scenario = load_scenario(path)
        self.world = self.scenario.world
        self.expect = self.world.expect
        self.options = options
        self.report = WorldReport(world=self.world.name, path=str(path))
        self.golden_file = golden_path(path)
        self.golden = load_golden(self.golden_file)
        self.names = expectation_names(self.expect, self.golden, options.update_golden)
        self.folder: Path | None = None
        if options.artifacts is not None:
            self.folder = Path(options.artifacts) / self.world.name
        self.first_plan: Any = None
        self.first_outcome: Any = None
        self.walk_summary: dict[str, Any] | None = None
        self.seed0: tuple[int, Any] = (0, None)

    def picture_path(self, name: str) -> Path | None:
        if self.folder is None:
            return None
        self.folder.mkdir(parents=True, exist_ok=True)
        return self.folder / name

    def add(self, checks: list[CheckResult]) -> None:
        self.report.checks += [c for c in checks if self.options.wants(c.name)]

    # -- plan -----------------------------------------------------------------------------
    def plan_stage(self) -> bool:
        """Run the plan expectations; return False when a plan check failed."""
        exp = self.expect.plan
        sim_needs_plan = self._simulating() and not self.expect.simulate.online
        wanted = self.options.wants_any("plan.") or self.options.wants("golden.plan")
        if exp is None:
            if sim_needs_plan:
                outcome = self._plan(None, None, None, None)
                self.first_outcome = outcome
                self.first_plan = outcome.plan
            return True
        if not (wanted or sim_needs_plan or self.options.update_golden):
            return True
        seeds = list(exp.seeds or (0,))
        if not wanted:
            seeds = seeds[:1]
        clock = time.perf_counter()
        runs, failed_pictures = [], {}
        for seed in seeds:
            outcome = self._plan(exp.criterion, exp.budget, exp.iterations, seed)
            runs.append(SeedRun(seed=seed, success=bool(outcome.success),
                                cost=float(outcome.cost) if outcome.success else None,
                                steps=int(outcome.n_steps), iterations=int(outcome.iterations),
                                tree_size=int(outcome.tree_size),
                                closest_goal_distance=float(outcome.closest_goal_distance),
                                time_s=float(outcome.time_s)))
            if outcome.success and self.first_plan is None:
                self.first_plan, self.first_outcome = outcome.plan, outcome
            if seed == seeds[0]:
                self.seed0 = (seed, outcome)
            over = exp.max_cost is not None and outcome.success and outcome.cost > exp.max_cost
            bad = not outcome.success or over
            path = self.picture_path(f"plan-seed{seed}.png") if bad else None
            if path is not None:
                _pictures().draw_outcome(path, self.scenario, outcome,
                                      f"{self.world.name} seed {seed}: {outcome.summary()}")
                failed_pictures[seed] = str(path)
        seconds = time.perf_counter() - clock
        checks = plan_checks(exp, runs, seconds, failed_pictures)
        self.add(checks)
        self.golden_plan_stage()
        return all(c.passed for c in checks)

    def _plan(self, criterion: str | None, budget: float | None, iterations: int | None,
              seed: int | None) -> Any:
        from stairkit.planner.api import PlanOptions, plan_world

        s = self.scenario
        options = PlanOptions(criterion=criterion, budget=budget, iterations=iterations,
                              seed=seed)
        return plan_world(s.world, s.robot, s.emap, s.clearance, options)

    def golden_plan_stage(self) -> None:
        exp = self.expect.plan
        if self.golden is None or not self.options.wants("golden.plan") or \
                self.options.update_golden:
            return
        seed, outcome = self.seed0
        old = self.golden.get("plan")
        now = plan_record(outcome.plan, seed, exp.iterations) if outcome.success else None
        if exp.iterations is None:
            self.add([CheckResult("golden.plan", FAILED, bound="== golden", message=(
                "golden plans are compared bit for bit: expect.plan needs iterations, "
                "not budget"))])
            return
        if old is None:
            return
        if (old.get("seed"), old.get("iterations")) != (seed, exp.iterations):
            self.add([CheckResult("golden.plan", FAILED, bound="== golden", message=(
                f"the golden plan is of seed {old.get('seed')}, {old.get('iterations')} "
                f"iterations; expect.plan asks seed {seed}, {exp.iterations} iterations "
                "(regenerate with --update-golden)"))])
            return
        if now is None:
            diff_at, text = 0, f"seed {seed} found no plan ({outcome.summary()})"
        else:
            diff = compare_plans(old, now)
            if diff is None:
                self.add([CheckResult("golden.plan", PASSED, len(now["footsteps"]), "== golden",
                                      f"{len(now['footsteps'])} footsteps, cost {now['cost']} "
                                      "identical to the golden plan")])
                return
            diff_at, text = diff.footstep, diff.message
        path = self.picture_path("golden-diff.png")
        arts: tuple[str, ...] = ()
        if path is not None:
            _pictures().draw_golden_difference(path, self.scenario, old, now, diff_at, text)
            self.report.pictures["golden"] = str(path)
            arts = (str(path),)
        self.add([CheckResult("golden.plan", FAILED, diff_at, "== golden",
                              f"plan differs from {self.golden_file.name}: {text}",
                              details={"first_differing_footstep": diff_at}, artifacts=arts)])

    # -- simulate -------------------------------------------------------------------------
    def _simulating(self) -> bool:
        return (self.options.simulate and self.expect.simulate is not None
                and (self.options.wants_any("simulate.") or self.options.wants("golden.walk")))

    def _sim_names(self) -> list[str]:
        return [n for n in self.names if n.startswith("simulate.") or n == "golden.walk"]

    def simulate_stage(self, plan_ok: bool) -> None:
        sim = self.expect.simulate
        if not self._simulating():
            return
        if not plan_ok:
            failed = ", ".join(c.name for c in self.report.checks if not c.passed)
            self.add(skipped_checks(self._sim_names(), f"the plan check failed ({failed})"))
            return
        clock = time.perf_counter()
        try:
            metrics, walk = self._walk(sim)
        except StairkitError as exc:
            if exc.exit_code == 2:
                raise
            line = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            self.add([CheckResult(n, FAILED, message=f"the walk failed: {line}",
                                  seconds=time.perf_counter() - clock)
                      for n in self._sim_names()])
            return
        seconds = time.perf_counter() - clock
        self.add(simulate_checks(sim, metrics, seconds))
        self.walk_summary = walk_record(metrics)
        self._golden_walk(metrics, seconds)
        path = self.picture_path("gait.png") if self.options.pictures else None
        if path is not None and not sim.online:
            drawn = _pictures().draw_walk_gait(path, self.scenario, walk)
            self.report.pictures["gait"] = str(drawn)

    def _walk(self, sim: Any) -> tuple[WalkMetrics, Any]:
        s = self.scenario
        clock = time.perf_counter()
        if sim.online:
            from stairkit.sim.online import run_online_walk

            seeds = self.expect.plan.seeds if self.expect.plan and self.expect.plan.seeds else (0,)
            walk: Any = run_online_walk(s, s.robot, mode=sim.mode or "kinematic",
                                        iterations=sim.iterations, seed=seeds[0])
        else:
            from stairkit.sim import run_walk

            if self.first_plan is None:
                raise _NoPlan(f"no plan to walk ({self.first_outcome.summary()})"
                              if self.first_outcome is not None else "no plan to walk")
            walk = run_walk(s, self.first_plan, mode=sim.mode or "physics")
        wall = time.perf_counter() - clock
        return walk_metrics(walk, s.world, s.robot, wall), walk

    def _golden_walk(self, metrics: WalkMetrics, seconds: float) -> None:
        old = self.golden.get("walk") if self.golden else None
        if old is None or not self.options.wants("golden.walk") or self.options.update_golden:
            return
        found = compare_walks(old, walk_record(metrics), self.expect.golden)
        self.add([CheckResult(
            "golden.walk", FAILED if found else PASSED, len(found), "== golden within tolerance",
            ("walk differs from the golden summary: " + "; ".join(found)) if found else
            "walk summary within the golden tolerances", seconds,
            details={"differences": found})])

    # -- golden update and pictures -------------------------------------------------------
    def update_golden(self) -> None:
        plan_doc = None
        exp = self.expect.plan
        if exp is not None:
            seed, outcome = self.seed0
            if not outcome.success:
                self.add([CheckResult("golden.plan", FAILED, message=(
                    f"golden file not written: seed {seed} found no plan "
                    f"({outcome.summary()})"))])
                return
            plan_doc = plan_record(outcome.plan, seed, int(exp.iterations))
        write_golden(self.golden_file, self.world, plan_doc, self.walk_summary)
        self.report.golden_written = str(self.golden_file)
        written = f"written to {self.golden_file.name}"
        if plan_doc is not None:
            self.add([CheckResult("golden.plan", PASSED, len(plan_doc["footsteps"]), "written",
                                  f"{len(plan_doc['footsteps'])} footsteps, cost "
                                  f"{plan_doc['cost']} {written}")])
        if self.walk_summary is not None:
            self.add([CheckResult("golden.walk", PASSED, self.walk_summary["steps"], "written",
                                  f"walk summary of {self.walk_summary['steps']} steps "
                                  f"{written}")])

    def draw_pictures(self) -> None:
        path = self.picture_path("world.png")
        if path is not None:
            self.report.pictures["world"] = str(_pictures().draw_world(path, self.scenario))
        path = self.picture_path("plan.png")
        if path is not None and self.first_outcome is not None:
            self.report.pictures["plan"] = str(_pictures().draw_outcome(
                path, self.scenario, self.first_outcome,
                f"{self.world.name}: {self.first_outcome.summary()}"))


class _NoPlan(StairkitError):
    """No plan to walk (the checks of the walk fail)."""

    exit_code = 3


def check_world(path: Path | str, options: RunOptions | None = None) -> WorldReport:
    """Check one world's ``expect`` block.

    Args:
        path: The world file.
        options: What to run and where pictures go (default: every expectation, no
            pictures).

    Returns:
        The report: one check per expectation with its measured value and bound.

    Raises:
        WorldError: If the world is invalid (exit 2).
        InputError: If its golden file is unreadable (exit 2).
    """
    clock = time.perf_counter()
    run = _Run(Path(path), options or RunOptions())
    if run.expect is not None:
        plan_ok = run.plan_stage()
        run.simulate_stage(plan_ok)
        if run.options.update_golden:
            run.update_golden()
    if run.options.pictures:
        run.draw_pictures()
    run.report.seconds = time.perf_counter() - clock
    return run.report
