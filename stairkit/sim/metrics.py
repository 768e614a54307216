"""The recorded walk and its metrics (force ratio, landing errors, ZMP tracking).

* Peak force ratio: the largest ``|F_xy| / F_z`` of the total ground reaction force over
  the samples where ``F_z`` is at least half its median, after the first 0.1 s (contacts
  settling on the start stance). The paper's no-slipping check of Assumption A4 (§3.5)
  reports about 0.1 for its *generated* trajectories: ``force_ratio_ref_peak`` here.
  Measured peaks are single samples at touchdown impacts; ``force_ratio_p99`` is robust.
* Landing error of footstep ``i`` (``i >= 2``): horizontal distance between the sole
  centre and the planned footstep, measured at the last tick the foot stands there.
* ZMP tracking error: horizontal distance between the measured centre of pressure and
  the IS-MPC ZMP, over the samples with sole contact.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stairkit.control.reference import WalkReference

__all__ = ["SimulationResult", "finish_result", "reached_goal"]

_GRAVITY = 9.81  # [m/s^2], for the reference force ratio
_SETTLE = 0.1  # [s] contacts settle after the robot is placed on its start stance
_MIN_LOAD = 0.5  # fraction of the weight the vertical force must carry for the ratio


@dataclass(frozen=True)
class SimulationResult:
    """A walk, sampled at the control rate.

    Attributes:
        mode: ``physics`` or ``kinematic``.
        time: (T,) [s].
        qpos: (T, nq) MuJoCo configurations of the scene.
        com: (T, 3) measured CoM [m].
        zmp: (T, 3) measured ZMP (centre of pressure; the reference in kinematic mode),
            NaN without sole contact [m].
        com_ref: (T, 3) CoM reference [m].
        zmp_ref: (T, 3) ZMP reference [m].
        soles: (T, 2, 4) left and right sole (x, y, z, yaw) [m, rad].
        force: (T, 3) total ground reaction force [N] (zero in kinematic mode).
        landing_errors: (n - 2,) landing error of footsteps 2..n-1 [m] (NaN: not reached).
        force_ratio_peak: Peak |F_xy| / F_z of the simulated contacts [-] (NaN in
            kinematic mode).
        force_ratio_p99: 99th percentile of the same samples [-] (impacts excluded).
        force_ratio_ref_peak: Peak ratio of the reference gait, from the IS-MPC CoM
            acceleration ``F = m (c_ddot + g)`` (what the paper's §3.5 reports) [-].
        zmp_error_max: Max ZMP tracking error [m].
        zmp_error_rms: RMS ZMP tracking error [m].
        com_error_max: Max CoM tracking error (3D) [m].
        steps_done: Steps whose landing was reached.
        distance: Horizontal path length of the CoM [m].
        wall_time: Wall time of the loop [s].
        brush_time: Time during which a robot geom other than a sole touched the terrain
            lightly (below the fall threshold ``fall.contact_force``) [s].
        brush_force: Largest force of such a light contact [N].
        brush_first: The first such contact (geoms and time), or ``None``.
        control_time: Wall time spent in the controller [s].
        physics_time: Wall time spent stepping MuJoCo [s] (the rest of ``wall_time`` is
            state read-out, contact forces and fall checks).
    """

    mode: str
    time: np.ndarray
    qpos: np.ndarray
    com: np.ndarray
    zmp: np.ndarray
    com_ref: np.ndarray
    zmp_ref: np.ndarray
    soles: np.ndarray
    force: np.ndarray
    landing_errors: np.ndarray
    force_ratio_peak: float
    force_ratio_p99: float
    force_ratio_ref_peak: float
    zmp_error_max: float
    zmp_error_rms: float
    com_error_max: float
    steps_done: int
    distance: float
    wall_time: float
    brush_time: float = 0.0
    brush_force: float = 0.0
    brush_first: str | None = None
    control_time: float = 0.0
    physics_time: float = 0.0

    @property
    def sim_time(self) -> float:
        """Simulated duration [s]."""
        return float(self.time[-1]) if len(self.time) else 0.0

    @property
    def real_time_factor(self) -> float:
        """Simulated time over wall time."""
        return self.sim_time / self.wall_time if self.wall_time > 0 else float("inf")


def _landing_errors(plan_poses: np.ndarray, in_contact: np.ndarray,
                    soles: np.ndarray) -> np.ndarray:
    errors = np.full(max(len(plan_poses) - 2, 0), np.nan)
    for i in range(2, len(plan_poses)):
        for foot in range(2):
            ticks = np.flatnonzero(in_contact[: len(soles), foot] == i)
            if len(ticks):
                k = int(ticks[-1])
                errors[i - 2] = float(np.hypot(*(soles[k, foot, :2] - plan_poses[i, :2])))
    return errors


def finish_result(mode: str, reference: WalkReference, plan_poses: np.ndarray,
                  in_contact: np.ndarray, rec: dict[str, np.ndarray], n: int,
                  wall_time: float,
                  brushes: tuple[float, float, str | None] = (0.0, 0.0, None),
                  split: tuple[float, float] = (0.0, 0.0)) -> SimulationResult:
    """Cut the recording to the ``n`` ticks done and compute the metrics."""
    com, zmp, force = rec["com"][:n], rec["zmp"][:n], rec["force"][:n]
    com_ref, zmp_ref = reference.com[:n], reference.zmp[:n]
    ok = np.all(np.isfinite(zmp), axis=1)
    zmp_err = np.hypot(*(zmp[ok, :2] - zmp_ref[ok, :2]).T) if ok.any() else np.zeros(1)
    if mode == "physics" and n:
        loaded = force[:, 2] > _MIN_LOAD * max(float(np.median(force[:, 2])), 1e-9)
        loaded[: int(round(_SETTLE / reference.period))] = False
        ratio = np.hypot(force[loaded, 0], force[loaded, 1]) / force[loaded, 2]
        peak = float(ratio.max()) if len(ratio) else float("nan")
        p99 = float(np.percentile(ratio, 99)) if len(ratio) else float("nan")
    else:
        peak = p99 = float("nan")
    acc = np.gradient(reference.com_vel, reference.period, axis=0)
    ratio_ref = np.hypot(acc[:, 0], acc[:, 1]) / (acc[:, 2] + _GRAVITY)
    landing = _landing_errors(plan_poses, in_contact, rec["soles"][:n])
    path = np.hypot(*np.diff(com[:, :2], axis=0).T).sum() if n > 1 else 0.0
    return SimulationResult(
        mode=mode, time=reference.time[:n].copy(), qpos=rec["qpos"][:n].copy(), com=com.copy(),
        zmp=zmp.copy(), com_ref=com_ref.copy(), zmp_ref=zmp_ref.copy(),
        soles=rec["soles"][:n].copy(), force=force.copy(), landing_errors=landing,
        force_ratio_peak=peak, force_ratio_p99=p99,
        force_ratio_ref_peak=float(ratio_ref.max()),
        zmp_error_max=float(zmp_err.max()) if len(zmp_err) else 0.0,
        zmp_error_rms=float(np.sqrt(np.mean(zmp_err**2))) if len(zmp_err) else 0.0,
        com_error_max=float(np.linalg.norm(com - com_ref, axis=1).max()) if n else 0.0,
        steps_done=int(np.count_nonzero(np.isfinite(landing))), distance=float(path),
        wall_time=wall_time, brush_time=brushes[0], brush_force=brushes[1],
        brush_first=brushes[2], control_time=split[0], physics_time=split[1],
    )


def reached_goal(result: SimulationResult, center: np.ndarray, radius: float) -> bool:
    """True when, at the end, a sole centre lies inside the goal disc."""
    if not len(result.time):
        return False
    last = result.soles[-1]
    return bool(np.any(np.hypot(last[:, 0] - center[0], last[:, 1] - center[1]) <= radius))
