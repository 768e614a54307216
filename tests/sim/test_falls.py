"""Falls are falls: a walk that truly falls (named cause, footstep, landing error), a walk
that lands off its footsteps but stands (a metric, not a stop), and a video of a fall."""

from __future__ import annotations

import re
import shutil

import numpy as np
import pytest

from stairkit.cli.main import main
from stairkit.control.reference import reference_from_gait
from stairkit.export.replay_files import read_replay_npz, write_replay_npz
from stairkit.gait import generate_gait
from stairkit.robot import load_robot
from stairkit.robot.model import load_robot_model
from stairkit.sim import PhysicsScene, Push, SimOptions, WalkFall, landings, simulate_walk
from tests.fixtures.walks import footstep_grid, grid_plan, primitive_poses


@pytest.fixture(scope="module")
def rmodel():
    return load_robot_model(load_robot("hrp4"))


def _walk(rmodel, poses, grid, options=None):
    robot = rmodel.robot
    plan = grid_plan(poses, grid)
    ref = reference_from_gait(generate_gait(plan, robot), rmodel.control.control_period)
    start = type("Start", (), {"left": tuple(poses[1, [0, 1, 3]]),
                               "right": tuple(poses[0, [0, 1, 3]]), "support": "left"})()
    scene = PhysicsScene.from_grid(grid, robot, start, rmodel.control)
    return scene, simulate_walk(scene, rmodel, ref, options)


@pytest.fixture(scope="module")
def stones(rmodel):
    # 0.20 m strides: the 0.31 m stones of one foot do not touch.
    poses = primitive_poses(rmodel.robot, [(0.20, 0.25, 0.0)] * 3 + [(0.0, 0.25, 0.0)])
    return poses


def test_missing_stone_is_a_fall_naming_footstep_and_cause(rmodel, stones, tmp_path):
    """Footstep 3's stone is missing: the foot steps into the hole and the robot falls."""
    grid = footstep_grid(np.delete(stones, 3, axis=0), rmodel.robot.foot_size, "stones")
    scene = None
    with pytest.raises(WalkFall) as info:
        scene, _ = _walk(rmodel, stones, grid)
    fall = info.value
    assert fall.result.fall_cause in ("drop", "contact", "tilt", "tipping")
    assert f"({fall.result.fall_cause})" in str(fall)
    assert re.search(r"after footstep [2-5] \((left|right) sole \d\.\d{3} m off, [+-]\d\.\d{3} m "
                     r"in height\)", str(fall))
    assert fall.result.recording.time[-1] < 6.0
    # The fall's replay renders (stairkit replay --video) up to the moment of the fall.
    if shutil.which("ffmpeg") is None:
        pytest.skip("needs the ffmpeg executable")
    start = type("Start", (), {"left": tuple(stones[1, [0, 1, 3]]),
                               "right": tuple(stones[0, [0, 1, 3]]), "support": "left"})()
    mjcf = PhysicsScene.from_grid(grid, rmodel.robot, start, rmodel.control).mjcf
    replay = tmp_path / "fall.npz"
    write_replay_npz(replay, mjcf, fall.result, fall.result.summary())
    assert len(read_replay_npz(replay).extra["landing_errors"]) == fall.result.metrics.steps_done
    video = tmp_path / "fall.mp4"
    assert main(["replay", str(replay), "--video", str(video), "--size", "160", "120",
                 "--fps", "5", "--fast"]) == 0
    data = video.read_bytes()
    assert len(data) > 1000 and data[4:8] == b"ftyp"


def test_push_during_a_swing_lands_badly_but_stands(rmodel):
    """A lateral push in a swing lands the foot badly: a metric, not a stop.

    140 N for 0.1 s at 1.9 s turns footstep 3's landing by about 0.05 rad (beyond the
    0.03 rad landing bound of issue 9) and moves it by 1 cm; the robot stands and walks
    on (measured: 160 N falls, tipping).
    """
    poses = primitive_poses(rmodel.robot, [(0.16, 0.25, 0.0)] * 3 + [(0.0, 0.25, 0.0)])
    grid = footstep_grid(poses, rmodel.robot.foot_size, "terraces")
    _, calm = _walk(rmodel, poses, grid)
    push = SimOptions(pushes=(Push(1.9, 0.1, (0.0, 140.0, 0.0)),))
    _, pushed = _walk(rmodel, poses, grid, push)
    assert pushed.fall is None and pushed.fall_cause is None
    assert pushed.metrics.steps_done == 4
    assert pushed.metrics.com_error_max_m > calm.metrics.com_error_max_m
    poor, good = landings(pushed.recording), landings(calm.recording)
    assert len(poor) == len(good) == 4
    assert good.yaw_error.max() < 0.03 and good.error.max() < 0.015
    assert poor.yaw_error.max() > 0.03  # a poor landing by the walk's own bound ...
    assert poor.error.max() > good.error.max() + 0.005
    assert pushed.metrics.landing_yaw_error_max_rad == pytest.approx(poor.yaw_error.max())


@pytest.mark.slow
def test_a_fall_with_no_sole_on_the_ground_replays(tmp_path):
    """A fall whose last ticks have no sole contact (measured ZMP NaN) is read back and
    rendered by ``stairkit replay``.

    building_stairs' optimal plan of the catalogue lattice (``data/building_stairs_catalogue.
    json``) walked in closed loop with the contact-rooted IK step
    (``ControllerOptions.contact_root``, off by default because it falls on the climbs:
    docs/simulation.md) tips at 5.9 s with no sole bearing weight for 0.2 s.
    """
    from dataclasses import replace
    from pathlib import Path

    from stairkit.cli.pipeline import prepare_world
    from stairkit.control.controller import KinematicController
    from stairkit.control.swing_shape import shape_plan_swings
    from stairkit.gait.ismpc import IsMpc
    from stairkit.planner.footsteps import load_plan
    from stairkit.sim import WalkSimulator
    from stairkit.sim.mpc_loop import MAX_ITER
    from stairkit.sim.scene_walk import prepare_walk

    root = Path(__file__).parents[2]
    prepared = prepare_world(root / "worlds" / "hard" / "building_stairs.yaml")
    shaped = shape_plan_swings(load_plan(Path(__file__).parent / "data"
                                         / "building_stairs_catalogue.json"),
                               prepared.emap, prepared.robot)
    gait = generate_gait(shaped.plan, prepared.robot)
    w = prepare_walk(prepared.emap, prepared.robot, prepared.world, gait, shaped.floors)

    def factory(rm, reference, q0, options):
        return KinematicController(rm, reference, q0, replace(options, contact_root=True))

    sim = WalkSimulator(w.scene, w.rmodel, SimOptions(mpc_loop="closed"), controller=factory)
    sim.feed(w.reference, mpc=IsMpc(shaped.plan, prepared.robot, max_iter=MAX_ITER))
    with pytest.raises(WalkFall) as info:
        sim.run()
    result = info.value.result
    assert "no sole bears weight" in str(info.value)
    assert np.isnan(result.recording.zmp).any()  # the ticks without sole contact
    replay = tmp_path / "fall.npz"
    write_replay_npz(replay, w.mjcf, result, result.summary())
    back = read_replay_npz(replay)
    assert np.array_equal(back.zmp, result.recording.zmp, equal_nan=True)
    if shutil.which("ffmpeg") is None:
        pytest.skip("needs the ffmpeg executable")
    video = tmp_path / "fall.mp4"
    assert main(["replay", str(replay), "--video", str(video), "--size", "160", "120",
                 "--fps", "5", "--fast"]) == 0
    assert video.read_bytes()[4:8] == b"ftyp"
