"""``stairkit replay REPLAY.npz [--video OUT.mp4]``: watch or render a simulated walk."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from stairkit.cli.common import RawFormatter, existing_file

__all__ = ["add_parser", "run"]

DESCRIPTION = """\
Play a replay.npz written by `stairkit simulate`: the file holds the full scene MJCF, so
it stands alone; each frame sets qpos on the model built from it.

Without --video, opens the interactive MuJoCo viewer (needs a display) and plays the walk
in real time (--speed scales it), looping. With --video, renders offscreen (MuJoCo EGL
by default; set MUJOCO_GL=osmesa for software rendering) and encodes an H.264 MP4 with
the ffmpeg executable.

example:
  stairkit replay build/rod/replay.npz
  stairkit replay build/rod/replay.npz --video rod.mp4 --camera head_camera
"""


def add_parser(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Register ``replay`` on the command's subparsers."""
    parser = sub.add_parser("replay", help="play a replay.npz in the viewer or render a video",
                            description=DESCRIPTION, formatter_class=RawFormatter)
    parser.add_argument("replay", metavar="REPLAY.npz", help="file written by stairkit simulate")
    parser.add_argument("--video", metavar="OUT.mp4", type=Path, default=None,
                        help="render offscreen to this MP4 instead of opening the viewer")
    parser.add_argument("--fps", type=int, default=30, help="video frames per second")
    parser.add_argument("--size", type=int, nargs=2, default=(640, 360), metavar=("W", "H"),
                        help="video size in pixels")
    parser.add_argument("--camera", default=None,
                        help="scene camera name (for example head_camera or overview); "
                        "default: a camera tracking the robot")
    parser.add_argument("--seconds", type=float, default=None, metavar="S",
                        help="render only the first S seconds")
    parser.add_argument("--fast", action="store_true",
                        help="no shadows, reflections or skybox (faster software rendering)")
    parser.add_argument("--speed", type=float, default=1.0, help="viewer playback speed")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Render the video or open the viewer; return the exit code."""
    from stairkit.errors import InputError
    from stairkit.export.atomic import AtomicOutput
    from stairkit.export.replay_files import read_replay_npz, render_video

    replay = read_replay_npz(existing_file(args.replay, "replay file"))
    if args.fps <= 0 or min(args.size) <= 0 or args.speed <= 0:
        raise InputError("--fps, --size and --speed: expected positive numbers")
    if args.video is not None:
        video = Path(args.video)
        if video.suffix.lower() != ".mp4":
            raise InputError(f"--video {video}: expected a file name ending in .mp4")
        start = time.perf_counter()
        overlay = None
        sequence = Path(args.replay).with_name("map_sequence.npz")
        if sequence.is_file():  # an on-line walk: its growing map as a picture-in-picture
            from stairkit.export.online_files import MapOverlay, read_map_sequence

            overlay = MapOverlay(read_map_sequence(sequence), args.size[0] // 3,
                                 args.size[1] // 2)
        with AtomicOutput(video.parent if str(video.parent) else Path(".")) as out:
            frames = render_video(out.path(video.name), replay, fps=args.fps,
                                  width=args.size[0], height=args.size[1], camera=args.camera,
                                  max_seconds=args.seconds, fast=args.fast, overlay=overlay)
        print(f"{video}: {frames} frames, {frames / args.fps:.1f} s of video "
              f"({replay.mode} replay, rendered in {time.perf_counter() - start:.1f} s)")
        return 0
    return _view(replay, args.speed)


def _view(replay: object, speed: float) -> int:
    """Loop the replay in the passive MuJoCo viewer until it is closed."""
    import os

    from stairkit.errors import ExportError

    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY")
                                                 or os.environ.get("WAYLAND_DISPLAY")):
        raise ExportError("replay: no display for the MuJoCo viewer (DISPLAY is not set); "
                          "render a video with --video OUT.mp4 instead")
    import mujoco
    import mujoco.viewer

    try:
        model = mujoco.MjModel.from_xml_string(replay.mjcf)  # type: ignore[attr-defined]
    except ValueError as exc:
        raise ExportError(f"replay: the stored MJCF does not load: {exc}") from exc
    data = mujoco.MjData(model)
    times, qpos = replay.time, replay.qpos  # type: ignore[attr-defined]
    try:
        viewer = mujoco.viewer.launch_passive(model, data)
    except Exception as exc:  # no display, no GL: MuJoCo raises plain exceptions
        raise ExportError(f"replay: cannot open the MuJoCo viewer ({exc}); render a video "
                          "with --video OUT.mp4 instead") from exc
    with viewer:
        start = time.perf_counter()
        while viewer.is_running():
            t = ((time.perf_counter() - start) * speed) % max(float(times[-1]), 1e-6)
            k = min(int(times.searchsorted(t)), len(times) - 1)
            data.qpos[:] = qpos[k]
            mujoco.mj_forward(model, data)
            viewer.sync()
            time.sleep(1.0 / 60.0)
    print("viewer closed", file=sys.stderr)
    return 0
