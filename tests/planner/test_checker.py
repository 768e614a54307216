"""The reference checker: accepts planner output, names the first failing footstep."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from stairkit.planner import Footstep, FootstepPlan, Swing, check_plan, solve_problem
from stairkit.planner.kernels.swing import swing_points
from tests.planner.maps import FOOT, PARAMS, RES, flat, problem, with_band

HEIGHTS = with_band(flat(3.0, 2.0), 1.6, 3.0, 0.08)  # an 8 cm step up at x = 1.6
PB = problem(HEIGHTS, goal=(2.3, 1.0), radius=0.4)
EMAP = (HEIGHTS, (0.0, 0.0), RES)


@pytest.fixture(scope="module")
def plan() -> FootstepPlan:
    outcome = solve_problem(PB, iterations=3000, seed=2)
    assert outcome.success
    return outcome.plan


def check(plan: FootstepPlan, heights: np.ndarray = HEIGHTS):
    return check_plan(plan, (heights, (0.0, 0.0), RES), PARAMS, PB.goal_center,
                      PB.goal_radius, FOOT)


def replace_footstep(plan: FootstepPlan, j: int, **changes: float) -> FootstepPlan:
    steps = list(plan.footsteps)
    steps[j] = dataclasses.replace(steps[j], **changes)
    return dataclasses.replace(plan, footsteps=tuple(steps))


def test_planner_output_passes(plan) -> None:
    report = check(plan)
    assert report.ok and report.index is None, report.message


def test_r1_wrong_height_and_foot_over_the_edge(plan) -> None:
    report = check(replace_footstep(plan, 3, z=plan.footsteps[3].z + 0.05))
    assert (report.ok, report.index, report.requirement) == (False, 3, "R1")
    # A height off by less than a millimetre is named with the digits that show it.
    report = check(replace_footstep(plan, 3, z=plan.footsteps[3].z + 4e-5))
    assert (report.index, report.requirement) == (3, "R1")
    assert "by 4e-05 m (tolerance 1e-06 m)" in report.message, report.message
    on_edge = replace_footstep(plan, 1, x=1.6, z=0.08)
    report = check(on_edge)
    assert (report.index, report.requirement) == (1, "R1")
    assert "footprint" in report.message


def test_r2_same_foot_and_step_too_long(plan) -> None:
    report = check(replace_footstep(plan, 2, foot=plan.footsteps[1].foot))
    assert (report.index, report.requirement) == (2, "R2")
    assert "alternate" in report.message
    # Lift the whole map under a relocated footstep 3 far ahead of footstep 2.
    far = replace_footstep(plan, 3, x=plan.footsteps[2].x + 0.5)
    report = check(far, np.zeros_like(HEIGHTS))
    assert (report.index, report.requirement) == (3, "R2")
    assert "eq. (1)" in report.message


def test_r3_swing_through_terrain_and_body_cylinder(plan) -> None:
    swings = list(plan.swings)
    points = swings[0].points.copy()
    points[1:-1, 2] = -0.01  # below the ground
    swings[0] = dataclasses.replace(swings[0], points=points)
    report = check(dataclasses.replace(plan, swings=tuple(swings)))
    assert (report.index, report.requirement) == (2, "R3")
    assert "swing sample" in report.message
    # A 1.2 m pillar 0.2 m in front of the stance midpoint: clear of both soles and of the
    # swing, inside the body cylinder (r_b = 0.25 m) and so inside the robot file's body
    # volume (0.15 m ahead, 0.09 m behind: the message names the volume).
    steps = (Footstep("left", 0.4, 1.125, 0.0, 0.0), Footstep("right", 0.4, 0.875, 0.0, 0.0),
             Footstep("left", 0.5, 1.125, 0.0, 0.0))
    points, _ = swing_points(steps[0].pose, steps[2].pose, PARAMS.h_min)
    short = FootstepPlan("w", "", "hrp4", {}, {}, {}, steps, (Swing(0, 2, PARAMS.h_min, points),))
    pillar = with_band(HEIGHTS, 0.66, 0.70, 1.2, 0.98, 1.02)
    report = check(short, pillar)
    assert (report.index, report.requirement) == (2, "R3")
    assert "body volume" in report.message and "0.150 m ahead" in report.message
    assert check(short).requirement == "goal"  # without the pillar only the goal is missed


def test_goal_not_reached(plan) -> None:
    short = dataclasses.replace(plan, footsteps=plan.footsteps[:4], swings=plan.swings[:2])
    report = check(short)
    assert (report.ok, report.requirement, report.index) == (False, "goal", 3)


def test_swing_must_join_its_footsteps(plan) -> None:
    swings = list(plan.swings)
    points = swings[1].points.copy()
    points[-1, 0] += 0.05
    swings[1] = dataclasses.replace(swings[1], points=points)
    report = check(dataclasses.replace(plan, swings=tuple(swings)))
    assert (report.index, report.requirement) == (3, "R3")


def test_initial_stance_alone_is_checked() -> None:
    steps = (Footstep("left", 0.4, 1.125, 0.0, 0.0), Footstep("right", 0.4, 0.875, 0.0, 0.0))
    plan = FootstepPlan("w", "", "hrp4", {}, {}, {}, steps, ())
    assert check(plan).requirement == "goal"
