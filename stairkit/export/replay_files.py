"""Replay files: ``replay.npz`` (contract §3), ``trajectory.ply`` and offscreen video.

``replay.npz`` holds the full scene MJCF so that it stands alone: replaying compiles it
and sets ``qpos`` frame by frame. Videos: :mod:`stairkit.export.video` (``render_video``
is re-exported here).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from stairkit.export.gait_files import MAX_DURATION_S
from stairkit.export.ply import write_point_cloud_ply
from stairkit.export.video import render_video
from stairkit.maps.npzfile import ArraySpec, check_time, npz_error, read_arrays

__all__ = [
    "REPLAY_FORMAT",
    "Replay",
    "write_replay_npz",
    "read_replay_npz",
    "REPLAY_ARRAYS",
    "REPLAY_MODES",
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
        zmp: (T, 3) [m]; NaN rows at ticks without sole contact.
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


#: Modes a replay was recorded in.
REPLAY_MODES = ("physics", "kinematic")
REPLAY_ARRAYS = (
    ArraySpec("format", "text"),
    ArraySpec("mjcf", "text"),
    ArraySpec("mode", "text"),
    ArraySpec("time", "float", ("T",)),
    ArraySpec("qpos", "float", ("T", "nq"), bound=1.0e5),
    *(ArraySpec(name, "float", ("T", 3), bound=1.0e5)
      for name in ("com", "com_ref", "zmp_ref")),
    # The measured ZMP is NaN at ticks without sole contact (a fall, a jump of the
    # physics): such a walk's replay is read back and played like any other.
    ArraySpec("zmp", "float", ("T", 3), bound=1.0e5, nan=True),
)


def read_replay_npz(path: Path | str) -> Replay:
    """Read and check a replay file (docs/formats.md, "replay.npz").

    Raises:
        DataFileError: If the file is missing, not a replay, or an array is missing, of
            the wrong dtype or shape, or not finite; ``time`` must increase strictly over
            at most an hour. Each line names the array.
    """
    path = Path(path)
    arrays = read_arrays(path, REPLAY_ARRAYS, "a replay file", keep_others=True,
                         file_format=REPLAY_FORMAT)
    mode = str(arrays["mode"])
    if mode not in REPLAY_MODES:
        raise npz_error(path, "mode", f"expected one of {', '.join(REPLAY_MODES)}, got "
                        f"{mode[:80]!r}")
    if arrays["qpos"].shape[1] < 7:
        raise npz_error(path, "qpos", f"expected (T, nq) with nq >= 7 (free joint first), got "
                        f"{arrays['qpos'].shape}")
    check_time(path, arrays["time"], MAX_DURATION_S)
    known = {"format", "mjcf", "mode", "time", "qpos", "com", "zmp", "com_ref", "zmp_ref"}
    return Replay(
        mjcf=str(arrays["mjcf"]), mode=mode, time=arrays["time"],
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
