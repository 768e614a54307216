"""Everything IS-MPC needs from the plan, sampled once every delta for the whole walk.

The moving box (17)-(18), the anticipative tail (15) and the constant parts of the
stability constraint (14) are computed here once; each MPC tick reads slices of them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from stairkit.errors import GaitError
from stairkit.gait.model import LipModel, max_zmp_velocity, stability_weights, tail_integrals
from stairkit.gait.timeline import Timeline
from stairkit.planner.footsteps import FootstepPlan
from stairkit.robot.params import GaitParams, Robot

__all__ = ["MpcSchedule", "TickData"]


@dataclass(frozen=True)
class TickData:
    """What changes from one MPC tick to the next.

    Attributes:
        k: Tick index (time ``k * delta``).
        box_center: (C, 3) moving box centres at samples ``k + 1 .. k + C`` [m].
        box_yaw: (C,) moving box yaws at the same samples [rad].
        tail: (3,) anticipative tail term c~^k of (15) [m].
    """

    k: int
    box_center: np.ndarray
    box_yaw: np.ndarray
    tail: np.ndarray


def _ticks(duration: float, delta: float, name: str) -> int:
    count = duration / delta
    if abs(count - round(count)) > 1e-6:
        raise GaitError(f"gait.{name} = {duration} s is not a multiple of delta = {delta} s")
    return int(round(count))


@dataclass(frozen=True)
class MpcSchedule:
    """Sampled plan signals and the constant data of the QP.

    Build it with :meth:`from_plan`.

    Attributes:
        timeline: Phases of the walk.
        model: Discretized prediction model (10).
        horizon: Control horizon C [samples].
        beta: Weight of the box-centre term of the cost.
        v_max: ZMP velocity bound of (16), from eq. (21) [m/s].
        box_size: Moving box size d~ [m].
        n_ticks: Number of MPC ticks of the walk (``duration / delta``).
        box_center: (n_ticks + C + 1, 3) box centre at ``m * delta`` (constant after the end).
        box_yaw: (n_ticks + C + 1,) box yaw [rad].
        tail_sums: (n_ticks + C + 1, 3) the integrals S_m of :func:`tail_integrals`.
        stability_row: (C + 1,) coefficients of ``p_z^{k+i}``, i = 0..C, in the left side of
            (14).
    """

    timeline: Timeline
    model: LipModel
    horizon: int
    beta: float
    v_max: float
    box_size: np.ndarray
    n_ticks: int
    box_center: np.ndarray
    box_yaw: np.ndarray
    tail_sums: np.ndarray
    stability_row: np.ndarray

    @classmethod
    def from_plan(cls, plan: FootstepPlan, robot: Robot,
                  lift_z: float | None = None,
                  touch_z: float | None = None) -> MpcSchedule:
        """Sample ``plan`` with the robot's gait parameters.

        ``lift_z``, ``touch_z``: the box height at the first lift-off and touchdown [m]
        (:class:`Timeline`).

        Raises:
            GaitError: On durations that are not multiples of delta, or on a step whose
                moving box moves faster than v_max (the step index and time are named).
        """
        gait: GaitParams = robot.gait
        timeline = Timeline.from_plan(plan, gait, lift_z, touch_z)
        model = LipModel.from_params(gait)
        delta, c = gait.delta, gait.horizon
        for name, value in (("single_support", timeline.single_support),
                            ("double_support", timeline.double_support),
                            ("initial_rest", timeline.initial_rest),
                            ("rest", timeline.rest)):
            _ticks(value, delta, name)
        try:
            v_max = max_zmp_velocity(gait, robot.foot_size)
        except ValueError as exc:
            raise GaitError(f"robot {robot.name}: {exc}") from exc
        n_ticks = _ticks(timeline.duration, delta, "duration")
        times = np.arange(n_ticks + c + 1) * delta
        box_center = timeline.box_center(times)
        box_yaw = timeline.box_yaw(times)
        _check_box_speed(timeline, box_center, delta, v_max)
        w0, w1 = stability_weights(gait.eta, delta)
        decay = np.exp(-gait.eta * delta * np.arange(c))
        row = np.zeros(c + 1)
        row[:-1] += w0 * decay
        row[1:] += w1 * decay
        return cls(
            timeline=timeline, model=model, horizon=c, beta=gait.beta, v_max=v_max,
            box_size=np.asarray(gait.box_size, dtype=np.float64), n_ticks=n_ticks,
            box_center=box_center, box_yaw=box_yaw,
            tail_sums=tail_integrals(box_center, gait.eta, delta), stability_row=row,
        )

    @property
    def delta(self) -> float:
        """Sampling time [s]."""
        return self.model.delta

    def tick(self, k: int) -> TickData:
        """The time-varying QP data of tick ``k`` (clamped to the end of the walk)."""
        k = min(max(int(k), 0), self.n_ticks)
        c = self.horizon
        tail = math.exp(-self.model.eta * c * self.delta) * self._tail_at(k + c)
        return TickData(k, self.box_center[k + 1:k + c + 1], self.box_yaw[k + 1:k + c + 1], tail)

    def _tail_at(self, m: int) -> np.ndarray:
        return self.tail_sums[min(m, len(self.tail_sums) - 1)]

    def gait_error(self, k: int, what: str) -> GaitError:
        """A :class:`GaitError` for tick ``k`` that names the step and the time."""
        t = k * self.delta
        step = self.timeline.step_at(t)
        where = "initial double support" if step < 0 else f"step {step}"
        return GaitError(f"{where} at t = {t:.2f} s: IS-MPC {what} (no ZMP trajectory "
                         "satisfies (14), (16) and (19))")

    def initial_state(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Static equilibrium at the box centre of t = 0: (com, com_vel, zmp) [m, m/s, m]."""
        zmp = self.box_center[0].copy()
        com = zmp + np.array([0.0, 0.0, self.model.com_offset])
        return com, np.zeros(3), zmp


def _check_box_speed(timeline: Timeline, box_center: np.ndarray, delta: float,
                     v_max: float) -> None:
    """Raise if the box centre, the tail's conjectured ZMP, moves faster than v_max."""
    speed = np.abs(np.diff(box_center, axis=0)) / delta
    over = np.nonzero(speed.max(axis=1) > v_max * (1.0 + 1e-9))[0]
    if over.size:
        m = int(over[0])
        t = m * delta
        step = timeline.step_at(t)
        axis = "xyz"[int(np.argmax(speed[m]))]
        raise GaitError(
            f"step {step} at t = {t:.2f} s: the moving box moves at {speed[m].max():.3f} m/s "
            f"along {axis}, more than v_max = {v_max:.3f} m/s of eq. (21); the step is too "
            "long for its double support"
        )
