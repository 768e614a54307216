"""The exit-3 reason names the ground across a hole nearest the support's ground.

A stepping stone 6 cm from a landing, off the straight line to a goal on a far island: the
straight line crosses 2 m of hole, but the way starts with a gap one step crosses by width.
"""

from __future__ import annotations

import re

import numpy as np

from stairkit.planner.offline.explain import ground_across, stance_reason
from stairkit.planner.problem import build_problem
from tests.planner.maps import FOOT, PARAMS, RES

SIZE = (150, 150)  # 3 m x 3 m of 2 cm cells, a hole but for what is painted


def _world(stone_gap: float, goal_on_landing: bool = False) -> np.ndarray:
    heights = np.full(SIZE, -np.inf)
    heights[:25, :] = 0.0  # the landing: y < 0.50 m
    row0 = 25 + round(stone_gap / RES)
    heights[row0:row0 + 24, 45:69] = 0.05  # a 0.48 m stone at x 0.90-1.38 m
    heights[120:, :30] = 0.0  # the far island with the goal
    if goal_on_landing:
        heights[25:120, :10] = 0.0  # a causeway joins the island to the landing
    return heights


def _problem(heights: np.ndarray):
    return build_problem(heights, (0.0, 0.0), RES, None, (0.5, 0.35, 0.0, 1.5708),
                         (0.7, 0.35, 0.0, 1.5708), "right", (0.3, 2.7), 0.2, PARAMS, FOOT)


def test_the_stone_across_the_gap_is_named_with_its_gap() -> None:
    problem = _problem(_world(0.06))
    text = ground_across(problem, problem.start_support)
    found = re.search(r"at \(([\d.]+), ([\d.]+)\), height 0\.05 m, about ([\d.]+) m", text)
    assert found, text
    x, y, gap = (float(v) for v in found.groups())
    assert 0.9 < x < 1.38 and 0.56 <= y <= 0.58
    assert 0.04 <= gap <= 0.06  # the 6 cm gap, to a cell
    reason = stance_reason(problem, problem.start_swing, problem.start_support, 1)
    assert "across the hole, the nearest other ground" in reason


def test_nothing_is_added_when_the_goal_is_on_the_support_ground() -> None:
    problem = _problem(_world(0.06, goal_on_landing=True))
    assert ground_across(problem, problem.start_support) == ""


def test_ground_beyond_the_radius_or_the_rise_is_not_named() -> None:
    problem = _problem(_world(0.06))
    assert ground_across(problem, problem.start_support, radius=0.15) == ""  # 0.2 m off
    high = _world(0.06)
    high[high == 0.05] = 0.5  # a rise no step climbs
    problem = _problem(high)
    assert ground_across(problem, problem.start_support) == ""
