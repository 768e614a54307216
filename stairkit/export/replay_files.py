"""Replay files: ``replay.npz`` (contract §3), ``trajectory.ply`` and offscreen video.

``replay.npz`` holds the full scene MJCF so that it stands alone: replaying compiles it
and sets ``qpos`` frame by frame. Videos are rendered with MuJoCo's offscreen renderer
(``MUJOCO_GL=egl`` on headless machines, or ``osmesa``) and encoded to H.264 by the
``ffmpeg`` executable, fed raw RGB frames on its standard input.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from stairkit.errors import ExportError
from stairkit.export.ply import write_point_cloud_ply

__all__ = [
    "REPLAY_FORMAT",
    "Replay",
    "write_replay_npz",
    "read_replay_npz",
    "write_trajectory_ply",
    "render_video",
    "TRAJECTORY_COLOURS",
]

REPLAY_FORMAT = "stairkit.replay/1"

#: Colour of each path in ``trajectory.ply`` (RGB in [0, 1]).
TRAJECTORY_COLOURS = {
    "com": (0.9, 0.1, 0.1),
    "zmp": (0.1, 0.7, 0.1),
    "left_sole": (0.1, 0.3, 0.9),
    "right_sole": (0.95, 0.75, 0.1),
}


@dataclass(frozen=True)
class Replay:
    """A replay file's content.

    Attributes:
        mjcf: Full scene XML.
        mode: ``physics`` or ``kinematic``.
        time: (T,) [s].
        qpos: (T, nq).
        com: (T, 3) [m].
        zmp: (T, 3) [m].
        com_ref: (T, 3) [m].
        zmp_ref: (T, 3) [m].
        extra: Every other array of the file (``soles``, ``force``, ``metrics`` ...).
    """

    mjcf: str
    mode: str
    time: np.ndarray
    qpos: np.ndarray
    com: np.ndarray
    zmp: np.ndarray
    com_ref: np.ndarray
    zmp_ref: np.ndarray
    extra: dict[str, Any]


#: Arrays of a walk recording written besides the contract's (when the walk has them).
_RECORDING_EXTRA = ("com_vel", "soles", "sole_ref", "footstep", "force", "foot_force",
                    "other_force", "landing_errors")


def write_replay_npz(path: Path | str, mjcf: str, walk: Any,
                     metrics: dict[str, Any] | None = None) -> None:
    """Write ``replay.npz`` from a walk's recording.

    Args:
        path: Output path (a staging path of ``AtomicOutput``).
        mjcf: The scene XML the walk ran in.
        walk: A :class:`stairkit.sim.recording.WalkRecording`, or any result that embeds
            one as ``recording`` (:class:`stairkit.sim.options.WalkResult`, the on-line
            walk's result).
        metrics: Summary numbers, stored as JSON text under ``metrics``.
    """
    rec = getattr(walk, "recording", walk)
    extra: dict[str, Any] = {k: np.asarray(getattr(rec, k)) for k in _RECORDING_EXTRA
                             if hasattr(rec, k)}
    if hasattr(rec, "footstep") and hasattr(rec, "sole_ref"):
        from stairkit.sim.metrics import landings

        land = landings(rec)
        extra.update(landing_errors=land.error, landing_yaw_errors=land.yaw_error,
                     landing_footsteps=land.footstep)
    np.savez_compressed(
        path, format=np.array(REPLAY_FORMAT), mjcf=np.array(mjcf), mode=np.array(rec.mode),
        time=rec.time, qpos=rec.qpos, com=rec.com, zmp=rec.zmp,
        com_ref=rec.com_ref, zmp_ref=rec.zmp_ref, **extra,
        metrics=np.array(json.dumps(metrics or {}, allow_nan=True)),
    )


def read_replay_npz(path: Path | str) -> Replay:
    """Read and check a replay file.

    Raises:
        ExportError: If the file is missing, not a replay, or its arrays disagree.
    """
    path = Path(path)
    try:
        with np.load(path, allow_pickle=False) as npz:
            arrays = {k: npz[k] for k in npz.files}
    except (OSError, ValueError) as exc:
        raise ExportError(f"{path}: cannot read replay: {exc}") from exc
    fmt = str(arrays.get("format", ""))
    if fmt != REPLAY_FORMAT:
        raise ExportError(f"{path}: format: expected {REPLAY_FORMAT!r}, got {fmt!r}")
    for key in ("mjcf", "mode", "time", "qpos", "com", "zmp", "com_ref", "zmp_ref"):
        if key not in arrays:
            raise ExportError(f"{path}: missing array {key!r}")
    n = len(arrays["time"])
    if arrays["qpos"].ndim != 2 or len(arrays["qpos"]) != n:
        raise ExportError(f"{path}: qpos: expected ({n}, nq), got {arrays['qpos'].shape}")
    known = {"format", "mjcf", "mode", "time", "qpos", "com", "zmp", "com_ref", "zmp_ref"}
    return Replay(
        mjcf=str(arrays["mjcf"]), mode=str(arrays["mode"]), time=arrays["time"],
        qpos=arrays["qpos"], com=arrays["com"], zmp=arrays["zmp"], com_ref=arrays["com_ref"],
        zmp_ref=arrays["zmp_ref"], extra={k: v for k, v in arrays.items() if k not in known},
    )


def write_trajectory_ply(path: Path | str, result: Any) -> None:
    """CoM, ZMP and both soles' paths as coloured points (see :data:`TRAJECTORY_COLOURS`).

    ``result``: a walk recording or a result embedding one as ``recording``.
    """
    result = getattr(result, "recording", result)
    paths = {
        "com": result.com, "zmp": result.zmp,
        "left_sole": result.soles[:, 0, :3], "right_sole": result.soles[:, 1, :3],
    }
    points, colours = [], []
    for name, xyz in paths.items():
        xyz = np.asarray(xyz, dtype=np.float64)
        xyz = xyz[np.all(np.isfinite(xyz), axis=1)]
        points.append(xyz)
        colours.append(np.tile(TRAJECTORY_COLOURS[name], (len(xyz), 1)))
    write_point_cloud_ply(path, np.concatenate(points), np.concatenate(colours))


def render_video(path: Path | str, replay: Replay, fps: int = 30, width: int = 640,
                 height: int = 360, camera: str | None = None, max_seconds: float | None = None,
                 progress: Callable[[int, int], None] | None = None, fast: bool = False,
                 overlay: Callable[[float], np.ndarray] | None = None) -> int:
    """Render a replay offscreen and encode it as an H.264 MP4 with ``ffmpeg``.

    The default camera tracks the robot's base from behind and above.

    Args:
        path: Output ``.mp4`` path.
        replay: The replay.
        fps: Frames per second of the video (frames are picked from the replay's samples).
        width: Image width [px].
        height: Image height [px].
        camera: A named camera of the scene (for example ``head_camera``), or ``None``.
        max_seconds: Render only the first seconds of the walk.
        progress: Called as ``progress(frame, n_frames)``.
        fast: Skip shadows, reflections and the skybox (software GL renders several
            times faster).
        overlay: Picture-in-picture: ``overlay(t)`` gives an RGB picture pasted into the
            bottom-right corner of the frame at time ``t`` [s] (an on-line walk's map,
            :class:`stairkit.export.online_files.MapOverlay`).

    Returns:
        The number of frames written.

    Raises:
        ExportError: If ffmpeg is missing, MuJoCo cannot render, or encoding fails.
    """
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        raise ExportError("video: the ffmpeg executable is not installed (apt-get install ffmpeg)")
    # MuJoCo picks its GL backend when first imported: headless EGL unless told otherwise.
    os.environ.setdefault("MUJOCO_GL", "egl")
    import mujoco
    try:
        model = mujoco.MjModel.from_xml_string(replay.mjcf)
    except ValueError as exc:
        raise ExportError(f"video: the replay's MJCF does not load: {exc}") from exc
    if replay.qpos.shape[1] != model.nq:
        raise ExportError(f"video: qpos has {replay.qpos.shape[1]} columns, the model nq = "
                          f"{model.nq}")
    model.vis.global_.offwidth = max(model.vis.global_.offwidth, width)
    model.vis.global_.offheight = max(model.vis.global_.offheight, height)
    data = mujoco.MjData(model)
    end = replay.time[-1] if max_seconds is None else min(replay.time[-1], max_seconds)
    n_frames = max(1, int(math.floor(end * fps)) + 1)
    samples = np.searchsorted(replay.time, np.arange(n_frames) / fps, side="left")
    samples = np.clip(samples, 0, len(replay.time) - 1)
    renderer = _OffscreenRenderer(model, width, height)
    tracking = mujoco.MjvCamera()
    tracking.type = mujoco.mjtCamera.mjCAMERA_TRACKING
    tracking.trackbodyid = 1
    tracking.distance, tracking.elevation, tracking.azimuth = 3.0, -20.0, 135.0
    command = [ffmpeg, "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24",
               "-s", f"{width}x{height}", "-r", str(fps), "-i", "-", "-an", "-c:v", "libx264",
               "-pix_fmt", "yuv420p", "-f", "mp4", str(path)]
    proc = subprocess.Popen(command, stdin=subprocess.PIPE, stderr=subprocess.PIPE)
    assert proc.stdin is not None
    try:
        for i, k in enumerate(samples):
            data.qpos[:] = replay.qpos[k]
            mujoco.mj_forward(model, data)
            image = renderer.render(data, camera if camera is not None else tracking, fast)
            if overlay is not None:
                from stairkit.export.online_files import MapOverlay

                image = MapOverlay.paste(image, overlay(float(replay.time[k])))
            proc.stdin.write(image.tobytes())
            if progress is not None:
                progress(i + 1, n_frames)
        proc.stdin.close()
        err = proc.stderr.read().decode(errors="replace") if proc.stderr else ""
        if proc.wait() != 0:
            raise ExportError(f"video: ffmpeg failed: {err.strip().splitlines()[-1:] or err}")
    except BrokenPipeError as exc:
        proc.wait()
        raise ExportError("video: ffmpeg stopped reading frames") from exc
    finally:
        renderer.close()
        if proc.poll() is None:
            proc.kill()
    return n_frames


class _OffscreenRenderer:
    """MuJoCo offscreen rendering on an explicitly created EGL or OSMesa context.

    ``mujoco.Renderer`` picks its GL backend when ``mujoco`` is first imported; creating
    the context here honours ``MUJOCO_GL`` (``egl`` by default) whatever was imported before.
    """

    def __init__(self, model: Any, width: int, height: int) -> None:
        import mujoco

        backend = os.environ.get("MUJOCO_GL", "egl").lower() or "egl"
        try:
            if backend == "osmesa":
                from mujoco.osmesa import GLContext
            else:
                from mujoco.egl import GLContext
            self._gl = GLContext(width, height)
            self._gl.make_current()
            self._context = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_100)
        except Exception as exc:  # GL failures surface as assorted exception types
            raise ExportError(f"video: MuJoCo cannot render offscreen (MUJOCO_GL={backend}): "
                              f"{exc}") from exc
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._context)
        self._model = model
        self._scene = mujoco.MjvScene(model, maxgeom=10000)
        self._option = mujoco.MjvOption()
        self._viewport = mujoco.MjrRect(0, 0, width, height)
        self._pixels = np.empty((height, width, 3), dtype=np.uint8)

    def render(self, data: Any, camera: Any, fast: bool) -> np.ndarray:
        """One RGB frame (height, width, 3), top row first."""
        import mujoco

        if isinstance(camera, str):
            cam = mujoco.MjvCamera()
            cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
            cam.fixedcamid = mujoco.mj_name2id(self._model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
            if cam.fixedcamid < 0:
                raise ExportError(f"video: no camera named {camera!r} in the scene")
            camera = cam
        mujoco.mjv_updateScene(self._model, data, self._option, None, camera,
                               mujoco.mjtCatBit.mjCAT_ALL, self._scene)
        if fast:
            for flag in (mujoco.mjtRndFlag.mjRND_SHADOW, mujoco.mjtRndFlag.mjRND_REFLECTION,
                         mujoco.mjtRndFlag.mjRND_SKYBOX):
                self._scene.flags[flag] = 0
        mujoco.mjr_render(self._viewport, self._scene, self._context)
        mujoco.mjr_readPixels(self._pixels, None, self._viewport, self._context)
        return np.flipud(self._pixels)

    def close(self) -> None:
        """Free the GL context."""
        self._context.free()
        self._gl.free()
