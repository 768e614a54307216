"""Walk robustness: random catalogue walks land within 1.5 cm and 0.03 rad, without falls.

Short walks here (the 30-step suite with pushes and noise is
``benchmarks/bench_simulate.py --suite robust``).
"""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.control.reference import reference_from_gait
from stairkit.gait import generate_gait
from stairkit.robot import load_robot
from stairkit.robot.model import load_robot_model
from stairkit.sim import PhysicsScene, simulate_walk
from tests.fixtures.walks import grid_plan, random_walk


@pytest.fixture(scope="module")
def rmodel():
    return load_robot_model(load_robot("hrp4"))


@pytest.mark.parametrize("kind,seed", [("rises", 3), ("stone_rises", 4)])
def test_random_catalogue_walk_lands_on_its_footsteps(rmodel, kind, seed):
    robot = rmodel.robot
    poses, grid = random_walk(robot, np.random.default_rng(seed), 6, kind)
    assert np.ptp(poses[:, 2]) >= 0.16  # it does climb or descend a 0.16 m rise
    plan = grid_plan(poses, grid)
    ref = reference_from_gait(generate_gait(plan, robot), rmodel.control.control_period)
    start = type("Start", (), {"left": tuple(poses[1, [0, 1, 3]]),
                               "right": tuple(poses[0, [0, 1, 3]]), "support": "left"})()
    scene = PhysicsScene.from_grid(grid, robot, start, rmodel.control)
    result = simulate_walk(scene, rmodel, ref)
    m = result.metrics
    assert result.fall is None and m.steps_done == plan.n_steps
    assert m.landing_error_max_m <= 0.015
    assert m.landing_yaw_error_max_rad <= 0.03
    assert m.zmp_margin_min_m is not None
