"""Offscreen video of a replay: one MuJoCo renderer reused, an elevated chase camera, ffmpeg.

:func:`render_video` sets ``qpos`` frame by frame on the model the replay's MJCF builds,
renders it with one offscreen renderer (one GL context, made once from ``MUJOCO_GL``: EGL
by default, or OSMesa), optionally lets an ``overlay`` callback draw on each frame (the
hook for a picture-in-picture map or a caption: ``overlay(index, time_s, rgb)`` edits the
uint8 frame in place), and pipes raw RGB frames to the ffmpeg
executable (H.264). The written file is then checked: ffmpeg's exit status, and the frame
count read back with ffprobe must equal the frames sent.

The default camera, :class:`ChaseCamera`, follows the robot's base from behind and above
(elevation -35 degrees, 4.5 m away), smoothing its heading, so that walls up to a couple of
metres never hide the robot; ``camera="NAME"`` renders a camera of the scene instead.

Rendering cost on a CPU (Mesa llvmpipe, which EGL gives on a machine without a GPU) is
dominated by shadows, reflections, the skybox and multisampling, then by geometry: the
fine tessellation of round geoms and box faces, and an infinite plane's grid.
:class:`VideoStyle` turns them off or coarsens them unless ``quality=True``
(``benchmarks/bench_video.py``: 53 frames per CPU second at 640x360 on the maze walk, 23
before the geometry cuts).
"""

from __future__ import annotations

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
from stairkit.export.verify import verify_video

__all__ = ["ChaseCamera", "Overlay", "VideoStyle", "VideoSummary",
           "frame_samples", "render_video", "robot_pixels"]

#: ``overlay(frame_index, time_s, rgb)``: draw on the (height, width, 3) uint8 frame in place.
Overlay = Callable[[int, float, np.ndarray], None]


@dataclass(frozen=True)
class VideoStyle:
    """What the renderer draws.

    Attributes:
        quality: Shadows, reflections, skybox and 4x multisampling (several times slower on
            a software renderer).
        preset: x264 preset of the encoder.
    """

    quality: bool = False
    preset: str = "veryfast"


@dataclass(frozen=True)
class VideoSummary:
    """What was written.

    Attributes:
        frames: Frames rendered and encoded (checked by reading the file back).
        seconds: Video duration [s].
        render_s: Wall time spent rendering (scene update and draw) [s].
        render_cpu_s: CPU time of this process (all its threads, the software rasterizer's
            included) spent rendering [s]: on a shared machine, frames / render_cpu_s is the
            rate one free core would sustain.
        encode_s: Wall time spent handing frames to the encoder and waiting for it [s].
        render_fps: Frames per second of rendering alone.
    """

    frames: int
    seconds: float
    render_s: float
    render_cpu_s: float
    encode_s: float

    @property
    def render_fps(self) -> float:
        """Frames rendered per second of rendering time."""
        return self.frames / self.render_s if self.render_s > 0 else math.inf

    @property
    def render_cpu_fps(self) -> float:
        """Frames rendered per second of CPU time."""
        return self.frames / self.render_cpu_s if self.render_cpu_s > 0 else math.inf


class ChaseCamera:
    """An elevated camera behind the robot's base, heading smoothed over about a second.

    Args:
        distance: Distance from the base [m].
        elevation: Angle below the horizon [deg] (negative looks down).
        smoothing: Weight of the new heading per frame, in (0, 1].
    """

    def __init__(self, distance: float = 4.5, elevation: float = -35.0,
                 smoothing: float = 0.08) -> None:
        import mujoco

        self.camera = mujoco.MjvCamera()
        self.camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        self.camera.distance = distance
        self.camera.elevation = elevation
        self.smoothing = smoothing
        self._azimuth: float | None = None
        self._lookat: np.ndarray | None = None

    def update(self, position: np.ndarray, quaternion: np.ndarray) -> Any:
        """Aim at a body at ``position`` [m] with orientation ``quaternion`` (w, x, y, z)."""
        base = np.asarray(position, dtype=np.float64).copy()
        w, x, y, z = (float(v) for v in quaternion)
        heading = math.degrees(math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)))
        if self._azimuth is None or self._lookat is None:
            self._azimuth, self._lookat = heading, base.copy()
        else:
            turn = (heading - self._azimuth + 180.0) % 360.0 - 180.0
            self._azimuth += self.smoothing * turn
            self._lookat += min(1.0, 3 * self.smoothing) * (base - self._lookat)
        self.camera.azimuth = self._azimuth
        self.camera.lookat[:] = self._lookat + np.array([0.0, 0.0, -0.2])
        return self.camera


def frame_samples(times: np.ndarray, fps: int, start: float = 0.0,
                  end: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Replay samples shown at each frame of [start, end] seconds.

    Returns:
        ``(frame times [s], sample indices)``, one of each per frame.

    Raises:
        ExportError: If the interval is empty or outside the replay.
    """
    last = float(times[-1])
    stop = last if end is None else min(float(end), last)
    if start < 0 or start > last or stop < start:
        raise ExportError(f"video: expected 0 <= --start <= --end <= {last:.2f} s (the walk), "
                          f"got start {start:g}, end {end if end is not None else 'end'}")
    n_frames = max(1, int(math.floor((stop - start) * fps + 1e-9)) + 1)
    at = start + np.arange(n_frames) / fps
    index = np.clip(np.searchsorted(times, at, side="left"), 0, len(times) - 1)
    return at, index


#: Fast-style tessellation: sides of a sphere or capsule (MuJoCo's default 28 x 16) and
#: quads per box face (default 4 x 4, which only matters under spot lights).
FAST_SLICES, FAST_STACKS, FAST_QUADS = 16, 8, 1


def _fast_geometry(model: Any) -> None:
    """Cut what a software rasterizer pays per frame without changing what the frame shows.

    Measured on Mesa llvmpipe at 640x360 (``benchmarks/bench_video.py``): no multisampling;
    coarser tessellation of spheres, capsules and box faces; and each infinite plane drawn
    as a finite one reaching the far clipping distance in one quad (MuJoCo tessellates an
    infinite plane into a fine grid every frame, which cost a third of the frame).
    """
    model.vis.quality.offsamples = 0
    model.vis.quality.numslices = min(int(model.vis.quality.numslices), FAST_SLICES)
    model.vis.quality.numstacks = min(int(model.vis.quality.numstacks), FAST_STACKS)
    model.vis.quality.numquads = FAST_QUADS
    import mujoco

    reach = float(model.vis.map.zfar) * float(model.stat.extent)
    for g in range(model.ngeom):
        infinite = model.geom_size[g, 0] <= 0 or model.geom_size[g, 1] <= 0
        if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE and infinite:
            model.geom_size[g] = (reach, reach, reach)


class _Renderer:
    """One offscreen GL context, MuJoCo render context and scene, reused for every frame.

    The GL context is created here from ``MUJOCO_GL`` (``egl`` by default, or ``osmesa``),
    whatever backend ``import mujoco`` picked for its own :class:`mujoco.Renderer`.
    """

    def __init__(self, model: Any, width: int, height: int, style: VideoStyle) -> None:
        import mujoco

        model.vis.global_.offwidth = width
        model.vis.global_.offheight = height
        if not style.quality:
            _fast_geometry(model)
        backend = os.environ.get("MUJOCO_GL", "egl").lower() or "egl"
        try:
            if backend == "osmesa":
                from mujoco.osmesa import GLContext
            else:
                from mujoco.egl import GLContext
            self._gl = GLContext(model.vis.global_.offwidth, model.vis.global_.offheight)
            self._gl.make_current()
            self._context = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_100)
        except Exception as exc:  # GL failures surface as assorted exception types
            raise ExportError(f"video: MuJoCo cannot render offscreen (MUJOCO_GL={backend}; "
                              f"install libegl1, or set MUJOCO_GL=osmesa): {exc}") from exc
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._context)
        self.model = model
        self.scene = mujoco.MjvScene(model, maxgeom=10000)
        self.option = mujoco.MjvOption()
        self.flags_off = () if style.quality else (mujoco.mjtRndFlag.mjRND_SHADOW,
                                                   mujoco.mjtRndFlag.mjRND_REFLECTION,
                                                   mujoco.mjtRndFlag.mjRND_SKYBOX)
        self._viewport = mujoco.MjrRect(0, 0, width, height)
        self._pixels = np.empty((height, width, 3), dtype=np.uint8)

    def render(self, data: Any, camera: Any, segmentation: bool = False) -> np.ndarray:
        """One RGB frame (height, width, 3), top row first (segmentation: ids in RGB)."""
        import mujoco

        if isinstance(camera, (int, np.integer)):
            fixed = mujoco.MjvCamera()
            fixed.type = mujoco.mjtCamera.mjCAMERA_FIXED
            fixed.fixedcamid = int(camera)
            camera = fixed
        mujoco.mjv_updateScene(self.model, data, self.option, None, camera,
                               mujoco.mjtCatBit.mjCAT_ALL, self.scene)
        for flag in self.flags_off:
            self.scene.flags[flag] = 0
        self.scene.flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = int(segmentation)
        self.scene.flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = int(segmentation)
        mujoco.mjr_render(self._viewport, self.scene, self._context)
        mujoco.mjr_readPixels(self._pixels, None, self._viewport, self._context)
        return np.flipud(self._pixels)

    def close(self) -> None:
        """Free the GL context."""
        self._context.free()
        self._gl.free()


def _scene_camera(model: Any, name: str) -> Any:
    import mujoco

    cam_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, name)
    if cam_id < 0:
        names = [model.camera(i).name for i in range(model.ncam)]
        raise ExportError(f"video: --camera {name}: no such camera in the scene (cameras: "
                          f"{', '.join(names) or 'none'}; default: the chase camera)")
    return cam_id


def render_video(path: Path | str, replay: Any, fps: int = 30, width: int = 640,
                 height: int = 360, camera: str | None = None, start: float = 0.0,
                 end: float | None = None, style: VideoStyle | None = None,
                 overlay: Overlay | None = None,
                 progress: Callable[[float, float], None] | None = None) -> VideoSummary:
    """Render a replay offscreen and encode it as an H.264 MP4, then check the file.

    Args:
        path: Output ``.mp4`` path.
        replay: A :class:`~stairkit.export.replay_files.Replay` (``mjcf``, ``time``,
            ``qpos``).
        fps: Frames per second of the video.
        width: Image width [px].
        height: Image height [px].
        camera: A named camera of the scene, or None for :class:`ChaseCamera`.
        start: First second of the walk shown.
        end: Last second shown (None: the end of the walk).
        style: :class:`VideoStyle` (default: fast).
        overlay: Called on each frame before encoding (see :data:`Overlay`).
        progress: Called as ``progress(frames_done, n_frames)``.

    Raises:
        ExportError: If ffmpeg is missing, MuJoCo cannot render, the interval is empty,
            encoding fails, or the file read back has another frame count.
    """
    import time

    style = style or VideoStyle()
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        raise ExportError("video: the ffmpeg executable is not installed (apt-get install ffmpeg)")
    at, samples = frame_samples(replay.time, fps, start, end)
    os.environ.setdefault("MUJOCO_GL", "egl")
    import mujoco

    try:
        model = mujoco.MjModel.from_xml_string(replay.mjcf)
    except ValueError as exc:
        raise ExportError(f"video: the replay's MJCF does not load: {exc}") from exc
    if replay.qpos.shape[1] != model.nq:
        raise ExportError(f"video: qpos has {replay.qpos.shape[1]} columns, the model nq = "
                          f"{model.nq}")
    chase = ChaseCamera() if camera is None else None
    fixed = _scene_camera(model, camera) if camera is not None else None
    data = mujoco.MjData(model)
    renderer = _Renderer(model, width, height, style)
    command = [ffmpeg, "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24",
               "-s", f"{width}x{height}", "-r", str(fps), "-i", "-", "-an", "-c:v", "libx264",
               "-preset", style.preset, "-pix_fmt", "yuv420p", "-f", "mp4", str(path)]
    proc = subprocess.Popen(command, stdin=subprocess.PIPE, stderr=subprocess.PIPE)
    assert proc.stdin is not None
    render_s = encode_s = render_cpu_s = 0.0
    try:
        for i, (t, k) in enumerate(zip(at, samples)):
            clock, cpu = time.perf_counter(), time.process_time()
            data.qpos[:] = replay.qpos[k]
            mujoco.mj_kinematics(model, data)
            cam = chase.update(data.xpos[1], data.xquat[1]) if chase is not None else fixed
            frame = renderer.render(data, cam)
            if overlay is not None:
                overlay(i, float(t), frame)
            tick = time.perf_counter()
            render_s += tick - clock
            render_cpu_s += time.process_time() - cpu
            proc.stdin.write(np.ascontiguousarray(frame, dtype=np.uint8).tobytes())
            encode_s += time.perf_counter() - tick
            if progress is not None:
                progress(i + 1, len(at))
        tick = time.perf_counter()
        proc.stdin.close()
        err = proc.stderr.read().decode(errors="replace") if proc.stderr else ""
        code = proc.wait()
        encode_s += time.perf_counter() - tick
        if code != 0:
            raise ExportError(f"video: ffmpeg exited with status {code}: "
                              f"{(err.strip().splitlines() or ['no message'])[-1]}")
    except BrokenPipeError as exc:
        proc.wait()
        raise ExportError("video: ffmpeg stopped reading frames") from exc
    finally:
        renderer.close()
        if proc.poll() is None:
            proc.kill()
    verify_video(path, len(at))
    return VideoSummary(frames=len(at), seconds=len(at) / fps, render_s=render_s,
                        render_cpu_s=render_cpu_s, encode_s=encode_s)


def robot_pixels(replay: Any, time_s: float, width: int = 320, height: int = 180,
                 camera: str | None = None) -> int:
    """Pixels showing the robot (a geom of a body other than the world) at ``time_s``.

    Renders a segmentation image from the camera :func:`render_video` would use (the chase
    camera settles over the frames before ``time_s`` as in the video).
    """
    os.environ.setdefault("MUJOCO_GL", "egl")
    import mujoco

    model = mujoco.MjModel.from_xml_string(replay.mjcf)
    data = mujoco.MjData(model)
    renderer = _Renderer(model, width, height, VideoStyle())
    chase = ChaseCamera() if camera is None else None
    cam: Any = _scene_camera(model, camera) if camera is not None else None
    try:
        _, samples = frame_samples(replay.time, 30, 0.0, time_s)
        for k in samples if chase is not None else samples[-1:]:
            data.qpos[:] = replay.qpos[k]
            mujoco.mj_kinematics(model, data)
            if chase is not None:
                cam = chase.update(data.xpos[1], data.xquat[1])
        seg = renderer.render(data, cam, segmentation=True).astype(np.int64)
        scene = renderer.scene
        index = seg[..., 0] + seg[..., 1] * 256 + seg[..., 2] * 65536 - 1
        robot = np.zeros(scene.ngeom + 1, dtype=bool)
        for i in range(scene.ngeom):
            g = scene.geoms[i]
            robot[i] = (g.objtype == int(mujoco.mjtObj.mjOBJ_GEOM)
                        and model.geom_bodyid[g.objid] > 0)
    finally:
        renderer.close()
    valid = (index >= 0) & (index < scene.ngeom)
    return int(np.count_nonzero(robot[np.where(valid, index, scene.ngeom)]))
