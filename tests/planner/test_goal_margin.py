"""The planner's goal margin: plans end inside the goal disc by ``goal_margin``."""

from __future__ import annotations

import dataclasses
import math

import pytest

from stairkit.planner.offline.astar import run_astar
from stairkit.planner.offline.rrtstar import run_rrtstar
from stairkit.planner.problem import goal_margin
from tests.planner.maps import PARAMS, flat, problem

GOAL = (2.0, 1.0)


def _end_distance(result) -> float:
    """Planar distance [m] of the plan's last support footstep from the goal centre."""
    assert result.poses is not None, "no plan"
    last = result.poses[-1]
    return math.hypot(last[0] - GOAL[0], last[1] - GOAL[1])


def test_margin_shrinks_the_disc_the_planners_aim_at() -> None:
    pm = problem(flat(), GOAL, radius=0.3, extra={"goal_margin": 0.05})
    assert pm.goal_radius == pytest.approx(0.25) and pm.goal_margin == pytest.approx(0.05)
    assert pm.search.goal_r == pytest.approx(0.25)
    p0 = problem(flat(), GOAL, radius=0.3, extra={"goal_margin": 0.0})
    assert p0.goal_radius == pytest.approx(0.3) and p0.goal_margin == 0.0


def test_margin_is_at_most_half_the_radius() -> None:
    params = dataclasses.replace(PARAMS, extra={**PARAMS.extra, "goal_margin": 0.5})
    assert goal_margin(params, 0.3) == pytest.approx(0.15)


def _ends(margin: float) -> list[float]:
    pm = problem(flat(), GOAL, radius=0.3, extra={"goal_margin": margin})
    return [_end_distance(run_rrtstar(pm, iterations=1500, seed=0)),
            _end_distance(run_astar(pm, expansions=20000))]


def test_plans_end_inside_the_shrunk_disc() -> None:
    # without a margin these plans stop near the rim (0.25-0.29 m): the margin moves them in
    assert max(_ends(0.0)) > 0.18
    assert max(_ends(0.12)) <= 0.18 + 1e-9
