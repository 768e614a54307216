"""hrp4-long walks building_stairs' optimal plan: feet within 1.5 cm and 0.03 rad, descent too.

The plan (``data/building_stairs_optimal.json``: ``stairkit plan
worlds/hard/building_stairs.yaml --planner optimal``, 20 steps, one 0.30 m x 0.16 m tread
per step, 0.6 m and 0.32 m between a foot's footsteps) is walked in physics, open loop,
at toe-off pitches of 0.3 rad (the robot file's) and 0.4 rad (a setting next to it: before
the yaw hold of a loaded sole during the other foot's toe-off only 0.3 rad walked).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from stairkit.cli.pipeline import prepare_world
from stairkit.control.controller import KinematicController
from stairkit.gait import generate_gait
from stairkit.planner.footsteps import load_plan
from stairkit.sim import SimOptions, WalkSimulator, landings
from stairkit.sim.scene_walk import prepare_walk

ROOT = Path(__file__).parents[2]
WORLD = ROOT / "worlds" / "hard" / "building_stairs.yaml"
PLAN = Path(__file__).parent / "data" / "building_stairs_optimal.json"


@pytest.fixture(scope="module")
def walk():
    prepared = prepare_world(WORLD)
    plan = load_plan(PLAN)
    gait = generate_gait(plan, prepared.robot)
    return plan, prepare_walk(prepared.emap, prepared.robot, prepared.world, gait)


@pytest.mark.slow
@pytest.mark.parametrize("pitch", [0.3, 0.4])
def test_building_stairs_up_and_down_lands_on_every_footstep(walk, pitch):
    plan, w = walk

    def factory(rm, reference, q0, options):
        return KinematicController(rm, reference, q0, replace(options, toe_off_pitch=pitch))

    sim = WalkSimulator(w.scene, w.rmodel, SimOptions(mode="physics"), controller=factory)
    sim.feed(w.reference)
    result = sim.run()
    assert result.fall is None and result.metrics.steps_done == plan.n_steps == 20
    land = landings(result.recording)
    assert len(land) == 20
    heights = np.asarray(plan.poses())[land.footstep, 2]
    assert heights.max() > 0.9  # up the flight to the 0.96 m landing ...
    assert np.all(land.error <= 0.015)  # ... and down again, every footstep within bounds
    assert np.all(land.yaw_error <= 0.03)
