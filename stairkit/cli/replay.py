"""``stairkit replay REPLAY.npz [--video OUT.mp4]``: watch or render a simulated walk."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

from stairkit.cli.common import RawFormatter, existing_file

__all__ = ["add_parser", "run"]

DESCRIPTION = """\
Play a replay.npz written by `stairkit simulate`: the file holds the full scene MJCF, so
it stands alone; each frame sets qpos on the model built from it.

Without --video, opens the interactive MuJoCo viewer (needs a display) and plays the walk
in real time (--speed scales it), looping. With --video, renders offscreen with one MuJoCo
renderer (EGL by default: MUJOCO_GL=egl; MUJOCO_GL=osmesa for OSMesa), from an elevated
chase camera behind the robot (or --camera NAME), without shadows, reflections or
multisampling unless --quality, and encodes an H.264 MP4 with the ffmpeg executable. The
file is read back (ffprobe) and its frame count checked before the command succeeds.

example:
  stairkit replay build/rod/replay.npz
  stairkit replay build/rod/replay.npz --video rod.mp4 --start 2 --end 8
  stairkit replay build/rod/replay.npz --video rod.mp4 --camera overview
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
    parser.add_argument("--camera", default=None, metavar="NAME",
                        help="scene camera name (for example head_camera, overview or "
                        "track); default: an elevated chase camera behind the robot")
    parser.add_argument("--start", type=float, default=0.0, metavar="S",
                        help="first second of the walk to render")
    parser.add_argument("--end", type=float, default=None, metavar="S",
                        help="last second of the walk to render (default: its end)")
    parser.add_argument("--seconds", type=float, default=None, metavar="S",
                        help="render at most S seconds from --start")
    parser.add_argument("--quality", action="store_true",
                        help="shadows, reflections, skybox and multisampling (several times "
                        "slower on a software renderer)")
    parser.add_argument("--fast", action="store_true",
                        help="kept for old scripts: the default is already fast rendering")
    parser.add_argument("--speed", type=float, default=1.0, help="viewer playback speed")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Render the video or open the viewer; return the exit code."""
    from stairkit.cli.common import check_range
    from stairkit.errors import InputError
    from stairkit.progress import current

    check_range("--fps", args.fps, 1, 240)
    check_range("--size", min(args.size), 16, 4096)
    check_range("--size", max(args.size), 16, 4096)
    check_range("--speed", args.speed, 0.01, 100.0)
    check_range("--start", args.start, 0.0, 1.0e6)
    if args.end is not None:
        check_range("--end", args.end, 0.0, 1.0e6, low_open=True)
    if args.seconds is not None:
        check_range("--seconds", args.seconds, 0.0, 3600.0, low_open=True)
    if args.video is not None and (Path(args.video).is_dir()
                                   or Path(args.video).suffix.lower() != ".mp4"):
        raise InputError(f"--video {args.video}: expected a file name ending in .mp4")
    reporter = current()
    with reporter.stage("load", what=str(args.replay)):
        from stairkit.export.replay_files import read_replay_npz

        replay = read_replay_npz(existing_file(args.replay, "replay file"))
    if args.video is None:
        return _view(replay, args.speed)
    video = Path(args.video)
    end = args.end
    if args.seconds is not None:
        end = args.start + args.seconds if end is None else min(end, args.start + args.seconds)
    from stairkit.export.atomic import AtomicOutput
    from stairkit.export.video import VideoStyle, render_video

    overlay = _map_overlay(Path(args.replay), args.size)
    start = time.perf_counter()
    reporter.begin("render", what=f"({args.size[0]}x{args.size[1]}, {args.fps} fps)")
    with AtomicOutput(video.parent if str(video.parent) else Path(".")) as out:
        summary = render_video(out.path(video.name), replay, fps=args.fps,
                               width=args.size[0], height=args.size[1], camera=args.camera,
                               start=args.start, end=end,
                               style=VideoStyle(quality=args.quality), overlay=overlay,
                               progress=reporter.bar())
    reporter.end()
    reporter.record(video=str(video), frames=summary.frames, seconds=summary.seconds,
                    render_s=summary.render_s, encode_s=summary.encode_s,
                    render_fps=summary.render_fps, render_cpu_fps=summary.render_cpu_fps,
                    mode=replay.mode)
    print(f"{video}: {summary.frames} frames checked, {summary.seconds:.1f} s of video "
          f"({replay.mode} replay); rendering {summary.render_fps:.1f} fps "
          f"({summary.render_cpu_fps:.1f} per CPU second), "
          f"{time.perf_counter() - start:.1f} s in all")
    return 0


def _map_overlay(replay: Path, size: tuple[int, int]) -> Any:
    """The growing map of an on-line walk as a picture-in-picture (None off-line).

    An on-line run writes ``map_sequence.npz`` beside its ``replay.npz``; its map at each
    frame's time is pasted into the frame's bottom-right corner.
    """
    sequence = replay.with_name("map_sequence.npz")
    if not sequence.is_file():
        return None
    from stairkit.export.online_files import MapOverlay, read_map_sequence

    panel = MapOverlay(read_map_sequence(sequence), size[0] // 3, size[1] // 2)

    def overlay(_: int, t: float, rgb: Any) -> None:
        rgb[:] = MapOverlay.paste(rgb, panel(t))

    return overlay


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
