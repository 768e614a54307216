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
from stairkit.sim import SimOptions, WalkSimulator, landings, run_walk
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


HARD = ROOT / "worlds" / "hard"
DATA = Path(__file__).parent / "data"


@pytest.mark.slow
@pytest.mark.parametrize("world, plan_file, steps", [
    ("building_stairs", "building_stairs_rrtstar.json", 21),
    ("platform_far_side", "platform_far_side_rrtstar.json", 46)])
def test_hard_rrtstar_plans_walk_with_terrain_shaped_swings(world, plan_file, steps):
    """``stairkit plan worlds/hard/W.yaml --iterations 20000 --seed 0``, walked end to end.

    With the planner's fixed-apex swings both fell (building_stairs at footstep 7, a swing
    0.2 m over a two-tread climb; platform_far_side at footstep 30): the swing legs hit
    their knee and hip limits and the commanded sole landed 13-14 cm behind.
    """
    prepared = prepare_world(HARD / f"{world}.yaml")
    plan = load_plan(DATA / plan_file)
    out = run_walk(prepared, plan, options=SimOptions(mode="physics"))
    assert out.fall is None and out.reached_goal
    assert out.result.metrics.steps_done == plan.n_steps == steps
    land = landings(out.result.recording)
    assert np.all(land.error <= 0.015) and np.all(land.yaw_error <= 0.03)


@pytest.mark.slow
def test_building_stairs_rrtstar_falls_with_the_plans_own_swings():
    """The same plan with ``shape_swings`` off: the swing over two treads falls (footstep 7)."""
    prepared = prepare_world(WORLD)
    plan = load_plan(DATA / "building_stairs_rrtstar.json")
    out = run_walk(prepared, plan, options=SimOptions(mode="physics", shape_swings=False))
    assert out.fall is not None and "footstep 7" in out.fall


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason=(
    "issue 9 open: today's RRT* plan of building_stairs (24 steps, planner of 2026-12-24) "
    "falls after footstep 18 (open loop 18.56 s, closed 19.74 s): footstep 19 swings "
    "0.65 m forward, 0.32 m down over two treads and turns 0.4 rad; landings before it "
    "within 0.4 cm. Measured: in the double support before it the lower front sole bears "
    "no weight (0 N at 17.9-18.0 s, 0.9 cm over its tread) while the rear heel lifts, the "
    "CoM 4.4 cm behind its reference; in the swing the swing sole's yaw runs 0.5 rad off "
    "and the support sole spins (yaw 0.1 -> 1.5 rad); shaping the descents too falls "
    "earlier (18.09 s). walk5: the same with the rotated-box terrain (the world's treads "
    "were one box each already: 13 boxes before and after). In kinematic mode (no "
    "physics) every two-tread descent swing of this plan (footsteps 19-23) leaves the "
    "swing sole 17-21 cm and 0.93-1.17 rad off its reference, the swing knee on its limit "
    "(2.39 of 2.4 rad) and the ankle on its dorsiflexion limit (-1.19 of -1.2): the "
    "reference is out of the leg's reach; holding limit joints in the IK instead of "
    "clipping removed the yaw excursion but raised the CoM 14 cm and fell at footstep 6; "
    "shaping the two-tread descents only: 4.5-6.8 cm / 0.24 rad in kinematic mode, the "
    "physics walk still falls (18.66 s)"))
def test_building_stairs_rrtstar_24_steps_walks():
    """``stairkit plan worlds/hard/building_stairs.yaml --iterations 20000 --seed 0`` (today's)."""
    prepared = prepare_world(WORLD)
    plan = load_plan(DATA / "building_stairs_rrtstar_24.json")
    out = run_walk(prepared, plan, options=SimOptions(mode="physics"))
    assert out.fall is None and out.reached_goal
    land = landings(out.result.recording)
    assert np.all(land.error <= 0.015) and np.all(land.yaw_error <= 0.03)
