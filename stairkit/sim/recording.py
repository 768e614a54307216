"""The recording of a walk: one record of every sampled quantity, at the control rate.

:class:`WalkRecording` is what every walk result embeds (off-line physics or kinematic
walks, the on-line walk) and what :func:`stairkit.export.replay_files.write_replay_npz`
writes. :class:`Recorder` grows it tick by tick (amortized doubling, no per-tick lists).
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

__all__ = ["Recorder", "WalkRecording"]


@dataclass(frozen=True)
class WalkRecording:
    """A walk sampled at every control tick (row k at ``time[k]``, before its command).

    Attributes:
        mode: ``physics`` or ``kinematic``.
        time: (T,) [s].
        qpos: (T, nq) MuJoCo configurations of the scene.
        com: (T, 3) measured CoM [m].
        com_vel: (T, 3) measured CoM velocity [m/s].
        zmp: (T, 3) measured ZMP (centre of pressure of the sole contacts; the reference
            in kinematic mode), NaN without sole contact [m].
        com_ref: (T, 3) CoM reference the controller tracked at that tick [m].
        zmp_ref: (T, 3) ZMP reference [m].
        soles: (T, 2, 4) measured left and right sole (x, y, z, yaw) [m, rad].
        sole_ref: (T, 2, 4) their references (the footstep while in contact) [m, rad].
        footstep: (T, 2) index of the footstep each sole stands on, -1 while swinging.
        force: (T, 3) total ground reaction force on the soles [N] (zero in kinematic).
        foot_force: (T, 2, 3) force on the left and right soles [N].
        other_force: (T,) largest force on a non-sole robot geom touching the terrain [N].
    """

    mode: str
    time: np.ndarray
    qpos: np.ndarray
    com: np.ndarray
    com_vel: np.ndarray
    zmp: np.ndarray
    com_ref: np.ndarray
    zmp_ref: np.ndarray
    soles: np.ndarray
    sole_ref: np.ndarray
    footstep: np.ndarray
    force: np.ndarray
    foot_force: np.ndarray
    other_force: np.ndarray

    def __len__(self) -> int:
        return len(self.time)

    @property
    def sim_time(self) -> float:
        """Simulated duration [s]."""
        return float(self.time[-1]) if len(self.time) else 0.0

    def arrays(self) -> dict[str, np.ndarray]:
        """Every array by field name (``mode`` excluded)."""
        return {f.name: getattr(self, f.name) for f in fields(self) if f.name != "mode"}


_SHAPES: dict[str, tuple[int, ...]] = {
    "time": (), "com": (3,), "com_vel": (3,), "zmp": (3,), "com_ref": (3,), "zmp_ref": (3,),
    "soles": (2, 4), "sole_ref": (2, 4), "footstep": (2,), "force": (3,),
    "foot_force": (2, 3), "other_force": (),
}


class Recorder:
    """Appends one row per tick; :meth:`recording` returns the frozen record.

    Args:
        mode: ``physics`` or ``kinematic``.
        nq: Size of the MuJoCo configuration.
        capacity: Initial number of rows (grows as needed).
    """

    def __init__(self, mode: str, nq: int, capacity: int = 1024) -> None:
        self.mode = mode
        self.n = 0
        self._nq = nq
        self._buf = self._alloc(max(capacity, 16))

    def _alloc(self, rows: int) -> dict[str, np.ndarray]:
        buf = {k: np.zeros((rows, *shape)) for k, shape in _SHAPES.items()}
        buf["footstep"] = np.full((rows, 2), -1, dtype=np.int64)
        buf["qpos"] = np.zeros((rows, self._nq))
        return buf

    def append(self, **values: object) -> None:
        """Append one row: every field of :class:`WalkRecording` but ``mode``, by name."""
        if self.n == len(self._buf["time"]):
            bigger = self._alloc(2 * self.n)
            for k, v in self._buf.items():
                bigger[k][: self.n] = v
            self._buf = bigger
        for k, value in values.items():
            self._buf[k][self.n] = value  # type: ignore[call-overload]
        self.n += 1

    def recording(self) -> WalkRecording:
        """The rows recorded so far, copied."""
        n = self.n
        return WalkRecording(mode=self.mode, **{k: v[:n].copy() for k, v in self._buf.items()})
