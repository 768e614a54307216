"""The walk's goal test: the goal radius plus the landing tolerance (1.5 cm)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from stairkit.cli.pipeline import prepare_world
from stairkit.planner.footsteps import load_plan
from stairkit.sim import SimOptions, landings, reached_goal
from stairkit.sim.metrics import GOAL_TOLERANCE
from stairkit.sim.recording import Recorder
from stairkit.sim.run import run_walk

ROOT = Path(__file__).parents[2]
DATA = Path(__file__).parent / "data"


def _ending_at(distance: float):
    """A two-tick recording whose left sole ends ``distance`` from the origin (right far)."""
    rec = Recorder("kinematic", nq=1)
    for _ in range(2):
        soles = np.array([[distance, 0.0, 0.0, 0.0], [5.0, 5.0, 0.0, 0.0]])
        rec.append(time=0.0, qpos=np.zeros(1), com=np.zeros(3), com_vel=np.zeros(3),
                   zmp=np.zeros(3), com_ref=np.zeros(3), zmp_ref=np.zeros(3), soles=soles,
                   sole_ref=soles, footstep=np.array([2, 3]), force=np.zeros(3),
                   foot_force=np.zeros((2, 3)), other_force=0.0)
    return rec.recording()


def test_goal_tolerance_is_the_landing_tolerance():
    assert GOAL_TOLERANCE == 0.015


@pytest.mark.parametrize("distance, reached", [
    (0.29, True), (0.30, True), (0.3149, True),   # inside the disc, and within 1.5 cm of it
    (0.3151, False), (0.33, False)])                # farther out: missed
def test_a_sole_within_radius_plus_tolerance_reaches_the_goal(distance, reached):
    rec = _ending_at(distance)
    assert reached_goal(rec, np.zeros(2), 0.3) is reached
    assert reached_goal(rec, np.zeros(2), 0.3, tolerance=0.0) is (distance <= 0.3)


@pytest.mark.slow
def test_the_doorway_plan_ending_on_the_goal_circle_reaches_it():
    """``stairkit plan worlds/hard/doorway.yaml --iterations 20000 --seed 0`` (11 steps).

    Its last footstep is 0.2994 m from the centre of the 0.3 m goal disc (the planner's goal
    test has no margin); the walk landed it 5 mm off, outside the disc, and reported the
    goal missed (walk5, the hard suite).
    """
    prepared = prepare_world(ROOT / "worlds" / "hard" / "doorway.yaml")
    plan = load_plan(DATA / "doorway_rrtstar.json")
    goal = np.asarray(prepared.world.goal.center)
    last = np.asarray(plan.poses())[-1]
    assert 0.29 < np.hypot(*(last[:2] - goal)) <= prepared.world.goal.radius
    out = run_walk(prepared, plan, options=SimOptions(mode="physics"))
    assert out.fall is None and out.result.metrics.steps_done == plan.n_steps == 11
    land = landings(out.result.recording)
    assert np.all(land.error <= 0.015)
    assert out.reached_goal
    end = out.result.recording.soles[-1]
    closest = float(np.min(np.hypot(end[:, 0] - goal[0], end[:, 1] - goal[1])))
    assert closest <= prepared.world.goal.radius + GOAL_TOLERANCE
