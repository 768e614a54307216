"""plan_world defaults: explicit argument, then the world's planner block, then the robot."""

from __future__ import annotations

from pathlib import Path

import yaml

from stairkit.maps.prepared import prepare_world
from stairkit.planner import PlanOptions, plan_world
from stairkit.planner.api import world_params
from tests.planner.maps import PARAMS

SPACIOUS = Path(__file__).resolve().parents[2] / "worlds" / "spacious.yaml"


def test_world_block_overrides_the_robot_and_arguments_override_both(tmp_path) -> None:
    doc = yaml.safe_load(SPACIOUS.read_text())
    doc["planner"] = {"criterion": "height", "iterations": 300, "seed": 4}
    path = tmp_path / "spacious.yaml"
    path.write_text(yaml.safe_dump(doc))
    world = prepare_world(path)
    outcome = plan_world(world.world, world.robot, world.emap, world.clearance)
    assert (outcome.iterations, outcome.criterion, outcome.seed) == (300, "height", 4)
    again = plan_world(world.world, world.robot, world.emap, world.clearance,
                       PlanOptions(iterations=200, criterion="steps", seed=1))
    assert (again.iterations, again.criterion, again.seed) == (200, "steps", 1)


def test_numeric_overrides_replace_robot_numbers() -> None:
    params = world_params(PARAMS, {"r_b": 0.3, "iterations": 10, "neighbourhood": "relocation"})
    assert params.r_b == 0.3 and params.k_mu == PARAMS.k_mu
    assert params.neighbourhood == "relocation" and "iterations" not in params.extra
    assert world_params(PARAMS, {}) is PARAMS


def test_world_block_sets_the_sampling_and_selection_keys(tmp_path) -> None:
    from stairkit.planner.api import _pose3
    from stairkit.planner.problem import build_problem

    doc = yaml.safe_load(SPACIOUS.read_text())
    doc["planner"] = {"goal_bias": 0.2, "retire_after": 7, "sampling": "walkable"}
    path = tmp_path / "spacious.yaml"
    path.write_text(yaml.safe_dump(doc))
    world = prepare_world(path)
    params = world_params(world.robot.planner, world.world.planner.extra)
    emap, start = world.emap, world.world.start
    swing, support = (start.right, start.left) if start.support == "left" else (start.left,
                                                                                 start.right)
    pb = build_problem(emap.heights, emap.origin, emap.resolution, world.clearance.clearance,
                       _pose3(emap, swing), _pose3(emap, support), start.support,
                       (3.0, 3.0), 0.5, params, world.robot.foot_size)
    assert (pb.search.goal_bias, pb.search.retire_after) == (0.2, 7.0)
    assert 0 < pb.sample_cells.size < emap.heights.size
