"""The height error under a landed footprint, cell by cell (sim.online.checks)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from stairkit.cli.online import sole_histogram
from stairkit.cli.pipeline import prepare_world
from stairkit.maps import ElevationMap
from stairkit.planner.online.planner import OnlinePlanner
from stairkit.sim.online.checks import check_landing, footprint_errors

DATA = Path(__file__).resolve().parents[1] / "data"
RES = 0.02


def step_map() -> ElevationMap:
    """A 0.16 m tread for x < 1.0 m, 0.08 m beyond."""
    heights = np.full((60, 100), 0.08, dtype=np.float32)
    heights[:, :50] = 0.16
    return ElevationMap(heights, np.zeros(2), RES)


def test_footprint_errors_count_the_cells_off_the_planned_z_and_the_robot_maps_wrong_ones(
) -> None:
    truth = step_map()
    # A footstep on the upper tread whose toe reaches 1 cm over its edge.
    pose = np.array([0.90, 0.60, 0.16, 0.0])
    robot = truth.heights.copy()
    robot[:, 50] = 0.158  # the nosing smear: the upper height one cell onto the lower tread
    robot[:, 51] = np.nan
    errors, wrong, unknown = footprint_errors(truth, pose, (0.22, 0.12), 0.01, robot)
    errors_arr = np.array(errors)
    assert len(errors) > 50
    off = np.abs(errors_arr) > 0.02
    assert off.any() and np.allclose(errors_arr[off], -0.08)
    assert wrong == off.sum() and unknown == 0
    # Back on the tread: no cell off.
    errors, wrong, unknown = footprint_errors(truth, np.array([0.7, 0.6, 0.16, 0.0]),
                                              (0.22, 0.12), 0.01, robot)
    assert max(abs(e) for e in errors) < 1e-6 and wrong == 0 and unknown == 0


def test_landing_check_carries_the_footprint_errors() -> None:
    prepared = prepare_world(DATA / "flat_small.yaml")
    robot = prepared.robot
    truth = step_map()
    planner = OnlinePlanner(robot.planner, robot.online.planner, robot.foot_size,
                            tuple(truth.origin), truth.heights.shape, RES, (1.5, 0.6), 0.3)
    poses = np.array([[0.55, 0.725, 0.16, 0.0], [0.70, 0.475, 0.16, 0.0],
                      [0.90, 0.725, 0.16, 0.0]])
    check = check_landing(planner.problem, truth, poses, 0, 0.05, 3, 2.0,
                          truth.heights.copy())
    assert not check.ok and check.requirement == "R1"
    assert check.sole_cells_wrong > 0 and abs(check.sole_error - 0.08) < 1e-6
    assert check.map_wrong == 0 and check.map_unknown == 0  # the map was right: the plan not
    histogram = sole_histogram([check])
    assert histogram["8-"] == 1 and sum(histogram.values()) == 1
