"""Walk robustness: random catalogue walks land within 1.5 cm and 0.03 rad, without falls.

Short walks here (the suite with pushes and noise is ``benchmarks/bench_simulate.py
--suite robust``). Steps down 0.16 m are held to the same bound (the moving box stands at
the mean height of the two footsteps at their touchdown, docs/simulation.md).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from stairkit.control.reference import reference_from_gait
from stairkit.control.swing_shape import shape_plan_swings
from stairkit.gait import generate_gait
from stairkit.robot import load_robot
from stairkit.robot.model import load_robot_model
from stairkit.sim import PhysicsScene, landings, simulate_walk
from tests.fixtures.walks import grid_plan, random_walk


@pytest.fixture(scope="module")
def rmodel():
    return load_robot_model(load_robot("hrp4"))


@pytest.mark.parametrize("kind,seed", [("stones", 0), ("rises", 0), ("stone_rises", 1)])
def test_random_catalogue_walk_lands_on_its_footsteps(rmodel, kind, seed):
    robot = rmodel.robot
    poses, grid = random_walk(robot, np.random.default_rng(seed), 6, kind)
    shaped = shape_plan_swings(grid_plan(poses, grid), grid, robot)  # as run_walk does
    plan = shaped.plan
    ref = replace(reference_from_gait(generate_gait(plan, robot), rmodel.control.control_period),
                  floors=shaped.floors)
    start = type("Start", (), {"left": tuple(poses[1, [0, 1, 3]]),
                               "right": tuple(poses[0, [0, 1, 3]]), "support": "left"})()
    scene = PhysicsScene.from_grid(grid, robot, start, rmodel.control)
    result = simulate_walk(scene, rmodel, ref)
    assert result.fall is None and result.metrics.steps_done == plan.n_steps
    land = landings(result.recording)
    assert len(land.footstep) == plan.n_steps
    assert np.all(land.error <= 0.015)
    assert np.all(land.yaw_error <= 0.03)
    assert result.metrics.zmp_margin_min_m is not None
