"""Weighted A* baseline (paper §5): feasible plans, determinism, budget exhaustion."""

from __future__ import annotations

import numpy as np

from stairkit.planner import solve_problem
from tests.planner.maps import FOOT, PARAMS, RES, flat, problem, with_band
from tests.planner.validate import assert_valid_plan

HEIGHTS = with_band(with_band(flat(3.0, 2.0), 1.2, 3.0, 0.08), 1.8, 3.0, 0.16)


def test_astar_climbs_two_steps_and_is_deterministic() -> None:
    pb = problem(HEIGHTS, goal=(2.4, 1.0), radius=0.3)
    first = solve_problem(pb, iterations=3000, planner="astar")
    second = solve_problem(pb, iterations=3000, planner="astar")
    assert first.success and first.planner == "astar"
    assert first.plan.to_dict()["footsteps"] == second.plan.to_dict()["footsteps"]
    assert first.plan.planner["name"] == "astar"
    assert first.cost == first.plan.n_steps
    assert first.plan.poses()[-1, 2] == np.float32(0.16)
    assert_valid_plan(first.plan, (HEIGHTS, (0.0, 0.0), RES), PARAMS, pb.goal_center,
                      pb.goal_radius, FOOT)


def test_astar_gives_up_when_the_expansions_run_out() -> None:
    walled = with_band(flat(), 1.5, 1.6, 1.2)
    outcome = solve_problem(problem(walled, goal=(2.5, 1.0)), iterations=50, planner="astar")
    assert not outcome.success
    assert outcome.iterations == 50
    assert outcome.tree_size > 50
