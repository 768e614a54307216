"""The expect block of a world: v1.1 keys, ranges, exclusions, did-you-mean."""

from __future__ import annotations

import pytest

from stairkit.testing.expectations import expectation_names
from stairkit.world import GoldenTolerance, WorldValidationError, parse_world
from tests.testing.worlds import WALL


def _parse(expect: str):
    head = WALL.read_text(encoding="utf-8").split("expect:")[0]
    return parse_world(head + expect, source="w.yaml")


def _errors(expect: str) -> list[str]:
    with pytest.raises(WorldValidationError) as info:
        _parse(expect)
    return info.value.errors


def test_plan_iterations_and_simulate_metrics_are_read() -> None:
    world = _parse("expect:\n  plan: {iterations: 300, seeds: [3, 1], max_cost: 9}\n"
                   "  simulate: {max_landing_error: 0.02, min_zmp_margin: -0.1, steps: [3, 9],"
                   " duration: 12, max_force_ratio: 0.3, falls: false}\n"
                   "  golden: {landing_error: 0.01, tracking: 0.02}\n")
    exp = world.expect
    assert exp.plan.iterations == 300 and exp.plan.budget is None and not exp.plan.timed
    assert exp.plan.seeds == (3, 1)
    sim = exp.simulate
    assert sim.steps == (3, 9) and sim.duration == (0.0, 12.0) and sim.min_zmp_margin == -0.1
    assert not sim.online and sim.mode is None
    assert exp.golden == GoldenTolerance(landing_error=0.01, tracking=0.02)
    assert expectation_names(exp, None) == [
        "plan.max_cost", "simulate.falls", "simulate.max_landing_error",
        "simulate.min_zmp_margin", "simulate.max_force_ratio", "simulate.steps",
        "simulate.duration"]
    both = {"plan": {}, "walk": {}}
    assert expectation_names(exp, both)[1] == "golden.plan"
    assert expectation_names(exp, both)[-1] == "golden.walk"
    assert "golden.walk" not in expectation_names(exp, {"plan": {}, "walk": None})
    assert expectation_names(exp, None, updating=True) == expectation_names(exp, both)


def test_exact_step_count_and_online_keys() -> None:
    sim = _parse("expect:\n  simulate: {online: true, iterations: 500, steps: 7, map_known: 0.5,"
                 " map_wrong_cells: 3, max_replan_s: 1.0}\n").expect.simulate
    assert sim.online and sim.steps == (7, 7) and sim.map_wrong_cells == 3
    assert sim.iterations == 500 and sim.max_replan_s == 1.0
    physics = _parse("expect:\n  simulate: {online: true, mode: physics, landings_valid: true}"
                     "\n").expect.simulate
    assert physics.online and physics.mode == "physics" and physics.landings_valid is True


def test_budgeted_plan_is_a_performance_check() -> None:
    assert _parse("expect:\n  plan: {budget: 0.5}\n").expect.plan.timed


@pytest.mark.parametrize("expect, fragment", [
    ("  plan: {budget: 1.0, iterations: 100}\n",
     "expect.plan.iterations: expected either budget (seconds) or iterations"),
    ("  plan: {iteratons: 100}\n", "expect.plan.iteratons: unknown key; did you mean "
                                   "'iterations'?"),
    ("  simulate: {max_landing_eror: 0.1}\n", "did you mean 'max_landing_error'?"),
    ("  simulate: {map_known: 0.5}\n",
     "expect.simulate.map_known: expected only with online: true"),
    ("  simulate: {online: true, max_force_ratio: 0.2}\n",
     "expect.simulate.max_force_ratio: expected only with an off-line walk"),
    ("  simulate: {landings_valid: true}\n",
     "expect.simulate.landings_valid: expected only with online: true"),
    ("  simulate: {online: true, mode: walk}\n",
     "expect.simulate.mode: expected one of physics, kinematic"),
    ("  simulate: {steps: [9, 3]}\n", "expect.simulate.steps: expected min <= max"),
    ("  simulate: {duration: [1, 2, 3]}\n", "expect.simulate.duration: expected [min, max]"),
    ("  golden: {tracking: -1}\n", "expect.golden.tracking: expected a non-negative number"),
    ("  plan: {iterations: 0}\n", "expect.plan.iterations: expected a positive integer"),
])
def test_bad_expectations_name_line_and_key(expect: str, fragment: str) -> None:
    errors = _errors("expect:\n" + expect)
    assert any(fragment in e for e in errors), errors
    assert all(e.startswith("w.yaml:") for e in errors)
