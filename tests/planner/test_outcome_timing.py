"""Footstep times written by the planner agree with the gait's timeline."""

from __future__ import annotations

import numpy as np

from stairkit.gait.timeline import Timeline
from stairkit.planner import plan_footsteps
from stairkit.robot import load_robot


def test_footstep_times_are_the_lift_times_of_the_gait() -> None:
    robot = load_robot("hrp4")
    heights = np.zeros((60, 120), dtype=np.float32)
    g = robot.gait
    outcome = plan_footsteps(
        (heights, (0.0, -0.6), 0.02), None, (0.3, 0.125, 0.0, 0.0), (0.3, -0.125, 0.0, 0.0),
        "right", (1.8, 0.0), 0.3, robot.planner, iterations=3000, seed=0,
        timing=(g.single_support, g.double_support, g.first_lift), foot_size=robot.foot_size,
    )
    assert outcome.success
    plan = outcome.plan
    timeline = Timeline.from_plan(plan, g)
    for j in range(plan.n_steps):
        lift = plan.footsteps[j].t
        assert lift == g.lift_time(j)
        before, after = timeline.phase(lift - 1e-6), timeline.phase(lift + 1e-6)
        assert before.kind == "double" and after.kind == "single"
        assert after.swing_from == j and after.swing_to == j + 2
