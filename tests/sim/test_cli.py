"""``stairkit simulate`` and ``stairkit replay`` end to end on a small staircase world."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import mujoco
import numpy as np
import pytest

from stairkit.cli.main import main
from stairkit.export.replay_files import read_replay_npz
from tests.fixtures.walks import stairs_plan

WORLD = Path(__file__).parent / "data" / "stairs_walk.yaml"


@pytest.fixture(scope="module")
def footsteps(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("plan") / "footsteps.json"
    path.write_text(stairs_plan()[0].to_json())
    return path


@pytest.fixture(scope="module")
def physics_run(tmp_path_factory, footsteps) -> Path:
    out = tmp_path_factory.mktemp("physics")
    code = main(["simulate", str(WORLD), "--footsteps", str(footsteps), "-o", str(out)])
    assert code == 0
    return out


def test_physics_walk_up_and_down_reaches_goal(physics_run, footsteps, capsys):
    for name in ("replay.npz", "trajectory.ply", "gait.png", "plan.png", "footsteps.json"):
        assert (physics_run / name).stat().st_size > 0
    # footsteps.json is the plan walked (here the --footsteps file), plan.png draws it.
    walked = json.loads((physics_run / "footsteps.json").read_text())
    assert walked["footsteps"] == json.loads(footsteps.read_text())["footsteps"]
    replay = read_replay_npz(physics_run / "replay.npz")
    metrics = json.loads(str(replay.extra["metrics"]))
    assert metrics["reached_goal"] and metrics["fall"] is None
    assert metrics["steps_done"] == metrics["steps"] == 18
    assert metrics["landing_error_max_m"] < 0.04
    # The robot climbed: its CoM went up by the three rises and came back down.
    assert replay.com[:, 2].max() - replay.com[0, 2] == pytest.approx(0.24, abs=0.03)
    assert abs(replay.com[-1, 2] - replay.com[0, 2]) < 0.02


def test_replay_round_trip(physics_run):
    replay = read_replay_npz(physics_run / "replay.npz")
    assert replay.mode == "physics"
    model = mujoco.MjModel.from_xml_string(replay.mjcf)
    assert replay.qpos.shape == (len(replay.time), model.nq)
    assert model.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
    data = mujoco.MjData(model)
    data.qpos[:] = replay.qpos[-1]
    mujoco.mj_kinematics(model, data)
    assert np.linalg.norm(data.qpos[:2] - [3.225, 0.0]) < 0.3  # base near the goal
    for key in ("com", "zmp", "com_ref", "zmp_ref"):
        assert getattr(replay, key).shape == (len(replay.time), 3)


@pytest.mark.skipif(shutil.which("ffmpeg") is None, reason="needs the ffmpeg executable")
def test_short_video_renders(physics_run, tmp_path):
    video = tmp_path / "walk.mp4"
    code = main(["replay", str(physics_run / "replay.npz"), "--video", str(video),
                 "--seconds", "0.5", "--size", "160", "120", "--fps", "10", "--fast"])
    assert code == 0
    data = video.read_bytes()
    assert len(data) > 1000 and data[4:8] == b"ftyp"


def test_kinematic_mode(tmp_path, footsteps):
    code = main(["simulate", str(WORLD), "--footsteps", str(footsteps), "--mode", "kinematic",
                 "-o", str(tmp_path)])
    assert code == 0
    replay = read_replay_npz(tmp_path / "replay.npz")
    assert replay.mode == "kinematic"


def test_bad_replay_file_is_exit_2(tmp_path, capsys):
    bad = tmp_path / "replay.npz"
    np.savez(bad, format=np.array("something/else"))
    assert main(["replay", str(bad), "--video", str(tmp_path / "x.mp4")]) == 2
    assert "format" in capsys.readouterr().err


def test_viewer_without_display_is_exit_2(physics_run, monkeypatch, capsys):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["replay", str(physics_run / "replay.npz")]) == 2
    assert "--video" in capsys.readouterr().err
