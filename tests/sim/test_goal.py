"""The walk's goal test (the goal disc itself) and the planner's goal margin that feeds it."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from stairkit.cli.pipeline import prepare_world
from stairkit.planner.footsteps import load_plan
from stairkit.sim import SimOptions, landings, reached_goal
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


@pytest.mark.parametrize("distance, reached", [
    (0.29, True), (0.30, True), (0.3001, False), (0.33, False)])
def test_a_sole_inside_the_disc_reaches_the_goal(distance, reached):
    rec = _ending_at(distance)
    assert reached_goal(rec, np.zeros(2), 0.3) is reached
    assert reached_goal(rec, np.zeros(2), 0.3, tolerance=0.02) is (distance <= 0.32)


@pytest.mark.slow
def test_the_doorway_plan_ends_inside_by_the_margin_and_the_walk_reaches_the_goal():
    """``stairkit plan worlds/hard/doorway.yaml --iterations 20000 --seed 0`` (9 steps with
    R3's body volume on; the cylinder's 11-step plan fails ``stairkit check`` at stance (8, 9)).

    Without the planner's goal margin its last footstep was 0.2994 m from the centre of the
    0.3 m goal disc; the walk landed it 5 mm off, outside the disc: "goal missed" (walk5).
    With the robot file's ``goal_margin`` (1.5 cm) it ends inside the shrunk disc.
    """
    prepared = prepare_world(ROOT / "worlds" / "hard" / "doorway.yaml")
    plan = load_plan(DATA / "doorway_rrtstar.json")
    goal, radius = np.asarray(prepared.world.goal.center), prepared.world.goal.radius
    margin = prepared.robot.planner.extra["goal_margin"]
    assert margin == 0.015
    last = np.asarray(plan.poses())[-1]
    assert np.hypot(*(last[:2] - goal)) <= radius - margin
    written = json.loads((DATA / "doorway_rrtstar.json").read_text())["goal"]
    assert written["radius"] == pytest.approx(radius)  # footsteps.json keeps the world's
    out = run_walk(prepared, plan, options=SimOptions(mode="physics"))
    assert out.fall is None and out.result.metrics.steps_done == plan.n_steps == 9
    land = landings(out.result.recording)
    assert np.all(land.error <= 0.015)
    assert out.reached_goal
