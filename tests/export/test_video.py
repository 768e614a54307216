"""Offscreen video: frame count read back, robot in view from the chase camera, no black band."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from stairkit.cli.main import build_parser
from stairkit.errors import ExportError
from stairkit.export.replay_files import Replay
from stairkit.export.video import frame_samples, render_video, robot_pixels

DATA = Path(__file__).resolve().parents[1] / "data"

pytestmark = pytest.mark.skipif(shutil.which("ffmpeg") is None, reason="needs ffmpeg")


@pytest.fixture(scope="module")
def replay() -> Replay:
    """2.5 s of the robot's start pose gliding 0.5 m forward over a small world."""
    import mujoco

    from stairkit.cli.pipeline import prepare_world
    from stairkit.scene import build_scene

    prepared = prepare_world(DATA / "flat_small.yaml")
    scene = build_scene(prepared.emap, prepared.robot, prepared.world.start, name="video")
    model = mujoco.MjModel.from_xml_string(scene.xml)
    times = np.arange(0.0, 2.5 + 1e-9, 0.01)
    qpos = np.tile(model.qpos0, (len(times), 1))
    qpos[:, 0] += 0.2 * times
    zeros = np.zeros((len(times), 3))
    return Replay(mjcf=scene.xml, mode="kinematic", time=times, qpos=qpos, com=zeros,
                  zmp=zeros, com_ref=zeros, zmp_ref=zeros, extra={})


def test_two_seconds_render_with_the_robot_in_view(replay: Replay, tmp_path: Path) -> None:
    frames: list[np.ndarray] = []

    def keep(index: int, time_s: float, rgb: np.ndarray) -> None:
        if index in (0, 60):
            frames.append(rgb.copy())
        rgb[:8, :8] = 255  # the overlay hook may draw on the frame

    seen: list[tuple[float, float]] = []
    out = tmp_path / "walk.mp4"
    summary = render_video(out, replay, fps=30, width=320, height=180, start=0.5, end=2.5,
                           overlay=keep, progress=lambda done, total: seen.append((done, total)))
    assert summary.frames == 61 and out.stat().st_size > 0
    assert seen[-1] == (61, 61)
    for rgb in frames:
        assert rgb.shape == (180, 320, 3)
        top = rgb[: 180 // 10].reshape(-1, 3)
        assert (top.max(axis=1) > 20).mean() > 0.9, "a dark band over the top of the frame"
    assert robot_pixels(replay, 2.0, 320, 180) > 300


def test_named_camera_and_bad_interval(replay: Replay, tmp_path: Path) -> None:
    summary = render_video(tmp_path / "o.mp4", replay, fps=10, width=160, height=96,
                           camera="overview", end=0.5)
    assert summary.frames == 6
    replay_parser = build_parser()._subparsers._group_actions[0].choices["replay"]
    text = next(a.help for a in replay_parser._actions if "--camera" in a.option_strings)
    names = re.search(r"for example ([\w ,]+)\)", text).group(1).replace(" or ", ", ")
    for name in names.split(", "):  # the cameras the help names are the scene's
        assert render_video(tmp_path / f"{name}.mp4", replay, camera=name, end=0.1,
                            width=64, height=36).frames == 4
    with pytest.raises(ExportError, match="no such camera"):
        render_video(tmp_path / "x.mp4", replay, camera="nope", end=0.1)
    with pytest.raises(ExportError, match="--start"):
        frame_samples(replay.time, 30, start=3.0)
