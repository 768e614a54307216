"""The balance theory of §3.3 on the planner's plans of every bundled world."""

from pathlib import Path

import numpy as np
import pytest

from stairkit.cli.pipeline import plan_prepared, prepare_world
from stairkit.gait import check_balance, generate_gait, pyramid_margins

WORLDS = sorted((Path(__file__).resolve().parents[2] / "worlds").glob("*.yaml"))
ITERATIONS = 40000  # deterministic planner run: every bundled world gets a plan (seed 0)


@pytest.mark.parametrize("world", WORLDS, ids=[w.stem for w in WORLDS])
def test_balance_theory_on_planned_world(world):
    prepared = prepare_world(world)
    outcome = plan_prepared(prepared, iterations=ITERATIONS, seed=0)
    assert outcome.success, f"{world.stem}: no plan in {ITERATIONS} iterations"
    robot = prepared.robot
    gait = generate_gait(outcome.plan, robot)  # GaitError on any infeasible QP
    report = check_balance(gait, robot.foot_size)
    assert report.box_excess <= 1e-9
    assert report.bound_excess <= 0.0
    assert report.pyramid_margin > 0.0
    assert report.final_com_error < 1e-3 and report.final_com_speed < 1e-3
    assert report.friction_ratio < 0.2
    single = np.array([gait.timeline.phase(t).kind == "single" for t in gait.time])
    assert pyramid_margins(gait, robot.foot_size, with_box=True)[single].min() > 0.0
