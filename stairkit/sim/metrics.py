"""Metrics of a recorded walk (force ratio, landing errors, ZMP tracking), computed once.

Every walk result (off-line, on-line, benchmark rows, ``replay.npz``'s ``metrics``) gets
its numbers from :func:`walk_metrics` of its :class:`~stairkit.sim.recording.WalkRecording`.

* Landing error of footstep ``i`` (``i >= 2``, the footsteps a swing lands on): distance
  between the sole centre (horizontal) and yaw and the footstep, measured ``SETTLE`` after
  its planned touchdown (the foot has landed; the impact has passed). Its *slip* is how
  far the sole then moves horizontally until it lifts off again (or the walk ends).
* Peak force ratio: the largest ``|F_xy| / F_z`` of the total ground reaction force over
  the samples where ``F_z`` is at least half its median, after the first 0.1 s (contacts
  settling on the start stance). The paper's no-slipping check of Assumption A4 (§3.5)
  reports about 0.1 for its *generated* trajectories: ``force_ratio_ref_peak`` here.
  Measured peaks are single samples at touchdown impacts; ``force_ratio_p99`` is robust.
* ZMP tracking error: horizontal distance between the measured centre of pressure and
  the ZMP reference, over the samples with sole contact; the *ZMP margin* is the
  smallest distance of the measured centre of pressure inside the support polygon's
  bounding soles (negative: on or past an edge), over single-support samples.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from stairkit.sim.recording import WalkRecording

__all__ = ["Landings", "WalkMetrics", "landings", "reached_goal", "walk_metrics"]

_GRAVITY = 9.81  # [m/s^2], for the reference force ratio
_SETTLE = 0.1  # [s] contacts settle after the robot is placed on its start stance
_MIN_LOAD = 0.5  # fraction of the weight the vertical force must carry for the ratio
SETTLE = 0.1  # [s] after a planned touchdown, the landing is measured


def _wrap(a: np.ndarray) -> np.ndarray:
    return np.arctan2(np.sin(a), np.cos(a))


@dataclass(frozen=True)
class Landings:
    """One row per footstep landed on (``footstep >= 2``), in landing order.

    Attributes:
        footstep: (m,) footstep index.
        foot: (m,) 0 left, 1 right.
        time: (m,) planned touchdown time [s].
        error: (m,) horizontal distance of the settled sole centre to the footstep [m].
        yaw_error: (m,) absolute yaw error of the settled sole [rad].
        height_error: (m,) sole centre height minus the footstep's [m].
        slip: (m,) horizontal displacement of the sole from settling to lift-off [m].
    """

    footstep: np.ndarray
    foot: np.ndarray
    time: np.ndarray
    error: np.ndarray
    yaw_error: np.ndarray
    height_error: np.ndarray
    slip: np.ndarray

    def __len__(self) -> int:
        return len(self.footstep)


def landings(rec: WalkRecording) -> Landings:
    """The landings of a recording (see the module docstring)."""
    period = float(rec.time[1] - rec.time[0]) if len(rec) > 1 else 0.01
    settle = max(1, int(round(SETTLE / period)))
    rows: list[tuple[float, ...]] = []
    for foot in range(2):
        ids = rec.footstep[:, foot]
        k = 0
        n = len(ids)
        while k < n:
            i = int(ids[k])
            end = k
            while end + 1 < n and ids[end + 1] == i:
                end += 1
            if i >= 2 and (k == 0 or ids[k - 1] < 0):
                s = min(k + settle, end)
                d = rec.soles[s, foot] - rec.sole_ref[s, foot]
                slip = float(np.hypot(*(rec.soles[end, foot, :2] - rec.soles[s, foot, :2])))
                rows.append((i, foot, float(rec.time[k]), float(np.hypot(d[0], d[1])),
                             float(abs(_wrap(d[3]))), float(d[2]), slip))
            k = end + 1
    rows.sort(key=lambda r: r[2])
    a = np.array(rows, dtype=np.float64).reshape(-1, 7)
    return Landings(footstep=a[:, 0].astype(np.int64), foot=a[:, 1].astype(np.int64),
                    time=a[:, 2], error=a[:, 3], yaw_error=a[:, 4], height_error=a[:, 5],
                    slip=a[:, 6])


@dataclass(frozen=True)
class WalkMetrics:
    """Summary numbers of a walk (``None``/NaN where a quantity does not apply).

    Attributes:
        mode: ``physics`` or ``kinematic``.
        steps_done: Footsteps landed on.
        sim_time_s: Simulated duration [s].
        distance_m: Horizontal path length of the CoM [m].
        landing_error_max_m: Largest landing error [m].
        landing_error_mean_m: Mean landing error [m].
        landing_yaw_error_max_rad: Largest landing yaw error [rad].
        slip_max_m: Largest stance slip [m].
        zmp_error_max_m: Max ZMP tracking error [m].
        zmp_error_rms_m: RMS ZMP tracking error [m].
        zmp_margin_min_m: Smallest ZMP margin inside the support sole (single support) [m].
        com_error_max_m: Max 3D CoM tracking error [m].
        force_ratio_peak: Peak measured |F_xy| / F_z [-].
        force_ratio_p99: Its 99th percentile [-].
        force_ratio_ref_peak: Peak ratio of the reference, ``m (c_ddot + g)`` [-].
        brush_time_s: Time a non-sole robot geom touched the terrain [s].
        brush_force_n: Largest force of such a touch [N].
    """

    mode: str
    steps_done: int
    sim_time_s: float
    distance_m: float
    landing_error_max_m: float | None
    landing_error_mean_m: float | None
    landing_yaw_error_max_rad: float | None
    slip_max_m: float | None
    zmp_error_max_m: float
    zmp_error_rms_m: float
    zmp_margin_min_m: float | None
    com_error_max_m: float
    force_ratio_peak: float
    force_ratio_p99: float
    force_ratio_ref_peak: float
    brush_time_s: float
    brush_force_n: float

    def as_dict(self) -> dict[str, Any]:
        """The metrics as JSON-ready numbers."""
        return asdict(self)


def _max(a: np.ndarray) -> float | None:
    return float(a.max()) if len(a) else None


def _zmp_margin(rec: WalkRecording, half: np.ndarray, weight: float) -> float | None:
    """Smallest distance of the CoP inside the sole rectangle, while one sole bears it [m].

    A sole bears the robot when at least 10 % of its weight (or of the median vertical
    force, without a robot mass at hand) is on it.
    """
    loaded = rec.foot_force[:, :, 2] > 0.1 * weight
    single = loaded.sum(axis=1) == 1
    ok = single & np.all(np.isfinite(rec.zmp), axis=1)
    if not ok.any():
        return None
    foot = np.argmax(loaded[ok], axis=1)
    sole = rec.soles[ok][np.arange(int(ok.sum())), foot]
    d = rec.zmp[ok, :2] - sole[:, :2]
    c, s = np.cos(sole[:, 3]), np.sin(sole[:, 3])
    local = np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], axis=1)
    margin = np.min(half[None, :] - np.abs(local), axis=1)
    return float(margin.min())


def walk_metrics(rec: WalkRecording, foot_size: tuple[float, float] = (0.25, 0.13),
                 contact_force: float = 40.0) -> WalkMetrics:
    """Compute the metrics of a recording.

    Args:
        rec: The recording.
        foot_size: Sole length and width [m] (ZMP margin).
        contact_force: Force above which a non-sole touch is a fall, below a brush [N].
    """
    n = len(rec)
    period = float(rec.time[1] - rec.time[0]) if n > 1 else 0.01
    ok = np.all(np.isfinite(rec.zmp), axis=1) & np.all(np.isfinite(rec.zmp_ref), axis=1)
    zmp_err = np.hypot(*(rec.zmp[ok, :2] - rec.zmp_ref[ok, :2]).T) if ok.any() else np.zeros(1)
    force = rec.force
    if rec.mode == "physics" and n:
        loaded = force[:, 2] > _MIN_LOAD * max(float(np.median(force[:, 2])), 1e-9)
        loaded[: int(round(_SETTLE / period))] = False
        ratio = np.hypot(force[loaded, 0], force[loaded, 1]) / force[loaded, 2]
        peak = float(ratio.max()) if len(ratio) else float("nan")
        p99 = float(np.percentile(ratio, 99)) if len(ratio) else float("nan")
        weight = float(np.median(force[:, 2])) if n else 0.0
        margin = _zmp_margin(rec, 0.5 * np.asarray(foot_size, dtype=np.float64), weight)
    else:
        peak = p99 = float("nan")
        margin = None
    if n > 2:
        acc = np.gradient(np.gradient(rec.com_ref, period, axis=0), period, axis=0)
        ratio_ref = float(np.max(np.hypot(acc[:, 0], acc[:, 1]) / (acc[:, 2] + _GRAVITY)))
    else:
        ratio_ref = float("nan")
    land = landings(rec)
    path = float(np.hypot(*np.diff(rec.com[:, :2], axis=0).T).sum()) if n > 1 else 0.0
    brushing = (rec.other_force > 0.0) & (rec.other_force <= contact_force)
    return WalkMetrics(
        mode=rec.mode, steps_done=len(land), sim_time_s=rec.sim_time, distance_m=path,
        landing_error_max_m=_max(land.error),
        landing_error_mean_m=float(land.error.mean()) if len(land) else None,
        landing_yaw_error_max_rad=_max(land.yaw_error), slip_max_m=_max(land.slip),
        zmp_error_max_m=float(zmp_err.max()) if len(zmp_err) else 0.0,
        zmp_error_rms_m=float(np.sqrt(np.mean(zmp_err**2))) if len(zmp_err) else 0.0,
        zmp_margin_min_m=margin,
        com_error_max_m=float(np.linalg.norm(rec.com - rec.com_ref, axis=1).max()) if n else 0.0,
        force_ratio_peak=peak, force_ratio_p99=p99, force_ratio_ref_peak=ratio_ref,
        brush_time_s=float(brushing.sum() * period),
        brush_force_n=float(rec.other_force[brushing].max()) if brushing.any() else 0.0,
    )


def reached_goal(rec: WalkRecording, center: np.ndarray, radius: float,
                 tolerance: float = 0.0) -> bool:
    """True when, at the end, a sole centre lies within ``radius + tolerance`` of ``center``.

    The contract's ``reaches_goal`` ("ends with a support foot in the goal") is the default,
    ``tolerance`` 0. The planners keep the walk's landing error inside the disc instead: they
    aim at the disc shrunk by the planner key ``goal_margin`` (docs/planner.md).

    Args:
        rec: The walk's recording.
        center: (2,) goal centre [m].
        radius: Goal radius [m].
        tolerance: Distance added to the radius [m] (0: the goal disc itself).
    """
    if not len(rec):
        return False
    last = rec.soles[-1]
    distance = np.hypot(last[:, 0] - center[0], last[:, 1] - center[1])
    return bool(np.any(distance <= radius + tolerance))
