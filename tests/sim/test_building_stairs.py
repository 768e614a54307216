"""hrp4-long walks building_stairs' plans: feet within 1.5 cm and 0.03 rad, descent too.

The catalogue lattice's optimal plan (``data/building_stairs_catalogue.json``: ``stairkit
plan worlds/hard/building_stairs.yaml --planner optimal`` with ``planner:
{optimal_lattice: catalogue}``, the default lattice until planner23; 20 steps, one 0.30 m
x 0.16 m tread per step, 0.6 m and 0.32 m between a foot's footsteps, the feet 0.30 m
apart) is walked in physics, open loop, at toe-off pitches of 0.3 rad and 0.4 rad (the
robot file's, since the RRT* plan of 24 steps needed it: ``robots/hrp4-long/robot.yaml``).

The dense lattice's (the default's) plan of 20 steps (``data/building_stairs_optimal.json``)
also climbs one tread per step, with the feet 0.18-0.32 m apart and a 0.3 rad turn on the
landing: it walks in closed loop (below), not open loop (planner23, measured: at a pitch of
0.3 rad it tips at 19.95 s, in the last swing, after footstep 20; at 0.4 rad it lands every
footstep within 1.32 cm but footstep 18, the last tread down, 0.088 rad off; docs/planner.md,
"Default lattice: dense")."""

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
PLAN = Path(__file__).parent / "data" / "building_stairs_catalogue.json"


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
    ("platform_far_side", "platform_far_side_rrtstar.json", 33)])
def test_hard_rrtstar_plans_walk_with_terrain_shaped_swings(world, plan_file, steps):
    """``stairkit plan worlds/hard/W.yaml --iterations 20000 --seed 0``, walked end to end.

    platform_far_side's plan was regenerated with R3's body volume on (robots/hrp4: 33
    steps; the cylinder's plan of 46 steps fails ``stairkit check`` at stance (27, 28)).
    With the planner's fixed-apex swings both fell (building_stairs at footstep 7, a swing
    0.2 m over a two-tread climb; the 46-step platform_far_side plan at footstep 30): the
    swing legs hit their knee and hip limits and the commanded sole landed 13-14 cm behind.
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
@pytest.mark.parametrize("plan_file, steps", [
    ("building_stairs_rrtstar_24.json", 24), ("building_stairs_rrtstar_22.json", 22)])
def test_building_stairs_rrtstar_plans_walk_down_two_treads_per_swing(plan_file, steps):
    """RRT* plans of ``worlds/hard/building_stairs.yaml`` (``--iterations 20000 --seed 0``).

    ``_24``: the planner of the morning of 2026-12-24; ``_22``: after planner9's rewire
    (the hard suite's plan). Both go down the flight two treads per swing (0.60-0.65 m
    forward, 0.32 m down), the 24-step one with a 0.4 rad turn before it. They fell
    (18.56 s, 16.00 s) with the plan's descent swings (the swing knee on its limit, the
    sole 17-21 cm and up to 1.17 rad off in kinematic mode), before the descents were
    shaped forward-then-down and the trailing heel lifted 0.4 rad from 0.20 m behind
    (``robots/hrp4-long/robot.yaml``, ``docs/simulation.md``).
    """
    prepared = prepare_world(WORLD)
    plan = load_plan(DATA / plan_file)
    out = run_walk(prepared, plan, options=SimOptions(mode="physics"))
    assert out.fall is None and out.reached_goal
    assert out.result.metrics.steps_done == plan.n_steps == steps
    land = landings(out.result.recording)
    assert len(land) == steps
    heights = np.asarray(plan.poses())[land.footstep, 2]
    assert heights.max() > 0.9 and heights[-1] == 0.0  # up to the landing and down again
    assert np.all(land.error <= 0.015) and np.all(land.yaw_error <= 0.03)


@pytest.mark.slow
def test_building_stairs_plans_of_both_planners_are_the_walked_ones():
    """The stored plans are today's: ``stairkit plan`` (RRT*, 20 000 iterations, seed 0;
    ``--planner optimal`` on either lattice) gives the same footsteps."""
    from stairkit.planner import PlanOptions, plan_world
    from stairkit.planner.api import world_params

    prepared = prepare_world(WORLD)
    catalogue = replace(prepared.robot, planner=world_params(
        prepared.robot.planner, {"optimal_lattice": "catalogue"}))
    optimal = PlanOptions(planner="optimal", iterations=200_000)
    # RRT* at 20 000 iterations gave 22 steps (building_stairs_rrtstar_22.json) until the
    # plan refinement of 4721087; it gives 20 since (building_stairs_rrtstar_20.json).
    for options, robot, name in (
            (PlanOptions(iterations=20_000, seed=0), prepared.robot,
             "building_stairs_rrtstar_20"),
            (optimal, prepared.robot, "building_stairs_optimal"),  # the dense lattice
            (optimal, catalogue, "building_stairs_catalogue")):
        out = plan_world(prepared.world, robot, prepared.emap, prepared.clearance, options)
        assert out.success, out.reason
        stored = np.asarray(load_plan(DATA / f"{name}.json").poses())
        assert np.allclose(np.asarray(out.plan.poses()), stored, atol=1e-6), name


def _closed_loop_walk(plan_file: str, steps: int) -> None:
    prepared = prepare_world(WORLD)
    plan = load_plan(DATA / plan_file)
    out = run_walk(prepared, plan, options=SimOptions(mode="physics", mpc_loop="closed"))
    assert out.fall is None and out.reached_goal, out.fall
    assert out.result.metrics.steps_done == plan.n_steps == steps
    land = landings(out.result.recording)
    assert len(land) == steps
    assert np.all(land.error <= 0.015) and np.all(land.yaw_error <= 0.03)


@pytest.mark.slow
@pytest.mark.parametrize("plan_file", ["building_stairs_catalogue.json",
                                       "building_stairs_optimal.json"])
def test_building_stairs_optimal_plan_walks_in_closed_loop(plan_file):
    """IS-MPC re-solved every tick from the measured CoM, with the robot's weight of the
    measurement (``sim.mpc_loop.estimate_gain``: 0.17 per tick for the 50 ms lag of the
    measured CoM). With the measurement taken as is (weight 1) the re-solved reference ran
    1.5-4 cm behind the open-loop one and the robot 6-8 cm behind it on the descent; it
    tipped at 16.16 s, after footstep 16 (``docs/simulation.md``; the catalogue lattice's
    plan). The dense lattice's plan (the default's since planner23) walks too."""
    _closed_loop_walk(plan_file, 20)


@pytest.mark.slow
@pytest.mark.parametrize("plan_file, steps", [
    ("building_stairs_rrtstar_20.json", 20), ("building_stairs_rrtstar_22.json", 22),
    ("building_stairs_rrtstar_24.json", 24)])
def test_building_stairs_rrtstar_plans_walk_in_closed_loop(plan_file, steps):
    """With the soles' force difference control (``control.compliance.dfz_admittance``,
    2e-4 m/(s N) for hrp4-long). Without it both tipped (22 at 17.32 s after footstep 17,
    24 at 20.33 s): in the double support before the two-tread descent the heel-lifted
    trailing sole kept 40 % of the weight the reference had moved to the leading one, the
    ground squeezed the soles (44 N mean, 89 N peak), the CoM left at 0.22 m/s outward
    against the reference's 0.07 (docs/simulation.md, "Sole force control")."""
    _closed_loop_walk(plan_file, steps)


@pytest.mark.slow
@pytest.mark.parametrize("dfz", [1e-4, 2e-4, 4e-4])
@pytest.mark.parametrize("plan_file, steps", [
    ("building_stairs_rrtstar_s2.json", 23), ("building_stairs_rrtstar_s1.json", 25)])
def test_building_stairs_closed_loop_walks_over_a_factor_4_of_force_gain(plan_file, steps,
                                                                          dfz):
    """RRT* plans of seeds 2 and 1 (``--iterations 20000``), closed loop, the force
    difference gain from half to twice hrp4-long's 2e-4 m/(s N).

    With the stabilizer at its full gain in closed loop (``control.feedback.
    closed_zmp_scale`` 1) the seed-2 plan tipped at every gain from 1e-4 to 4e-4 (19.26 s
    at 2e-4, after footstep 19: the CoM drifted 4.7 cm rms sideways in the two-tread swing)
    and the seed-1 plan at 1e-4; with 0.4 both walk (docs/simulation.md, "Gain margin").
    """
    prepared = prepare_world(WORLD)
    plan = load_plan(DATA / plan_file)
    gains = prepared.robot.control.compliance
    robot = replace(prepared.robot, control=replace(
        prepared.robot.control, compliance=replace(gains, dfz_admittance=dfz)))
    prepared = replace(prepared, robot=robot)
    out = run_walk(prepared, plan, options=SimOptions(mode="physics", mpc_loop="closed"))
    assert out.fall is None and out.reached_goal, out.fall
    assert out.result.metrics.steps_done == plan.n_steps == steps
    land = landings(out.result.recording)
    assert np.all(land.error <= 0.015) and np.all(land.yaw_error <= 0.03)
