"""``simulate_checks``: one check per ``expect.simulate`` key, its message naming why."""

from __future__ import annotations

import dataclasses

from stairkit.testing.expectations import simulate_checks
from stairkit.testing.metrics import WalkMetrics
from stairkit.testing.records import FAILED, PASSED
from stairkit.world.expectations import SimulateExpect

#: An on-line physics walk's numbers (the fields a run fills).
WALK = WalkMetrics(
    mode="physics", online=True, reaches_goal=True, falls=False, fall=None, steps=12,
    steps_planned=12, duration_s=9.5, landing_errors=(0.004, 0.006),
    landing_error_max=0.006, com_error_max=0.01, zmp_error_max=0.02, zmp_error_rms=0.01)


def _checks(walk: WalkMetrics, **expect: object) -> dict:
    return {c.name: c for c in simulate_checks(SimulateExpect(online=True, **expect), walk, 1.0)}


def test_landings_valid_names_the_first_failure_and_counts_the_rest() -> None:
    expect = {"landings_valid": True}
    assert _checks(WALK, **expect)["simulate.landings_valid"].status == PASSED
    bad = dataclasses.replace(WALK, landing_failures=(
        "footstep 7: R1: 3 cells of the enlarged sole 0.031 m below it", "footstep 9: R3"))
    check = _checks(bad, **expect)["simulate.landings_valid"]
    assert check.status == FAILED and check.measured is False
    assert "(first: footstep 7: R1: 3 cells" in check.message and "; 1 more)" in check.message
    assert check.message.endswith("(expected == true)")


def test_a_fall_fails_falls_and_reaches_goal_with_its_message() -> None:
    fell = dataclasses.replace(WALK, reaches_goal=False, falls=True,
                               fall="the base dropped below 0.45 m at t = 6.2 s")
    checks = _checks(fell, falls=False, reaches_goal=True)
    for name in ("simulate.falls", "simulate.reaches_goal"):
        assert checks[name].status == FAILED
        assert "(the base dropped below 0.45 m at t = 6.2 s)" in checks[name].message
