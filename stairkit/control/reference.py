"""The walk reference of the kinematic controller, sampled once at the control rate.

Fig. 2 of the paper: IS-MPC gives the CoM reference ``p_c^r`` (and the ZMP), the footstep
plan gives the swing foot reference ``phi^r`` sampled from its swing trajectory, the
support foot stays on its footstep. Everything is sampled here once for the whole walk, so
the control loop only reads rows.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stairkit.errors import ControlError

__all__ = ["SUPPORT_DOUBLE", "SUPPORT_LEFT", "SUPPORT_RIGHT", "WalkReference",
           "hold_reference", "reference_from_timeline", "reference_from_gait"]

#: Support codes of :attr:`WalkReference.support`.
SUPPORT_DOUBLE, SUPPORT_LEFT, SUPPORT_RIGHT = 0, 1, 2


@dataclass(frozen=True)
class WalkReference:
    """Reference signals at the control rate (row k at ``time[k]``).

    Attributes:
        time: (T,) sample times, equally spaced by the control period [s].
        com: (T, 3) CoM reference in the world [m].
        com_vel: (T, 3) CoM velocity reference [m/s].
        zmp: (T, 3) ZMP reference [m].
        left: (T, 4) left sole reference (x, y, z, yaw) [m, rad].
        right: (T, 4) right sole reference (x, y, z, yaw).
        support: (T,) int8: :data:`SUPPORT_DOUBLE`, :data:`SUPPORT_LEFT` (right foot
            swinging) or :data:`SUPPORT_RIGHT`.
        step: (T,) int: index of the step in progress or last finished (-1 before the
            first).
        swings: Swing sole positions of every step, (K, 3) each, equally spaced in time
            over its single support (the plan's ``swings[j].points``).
        floors: Least height of each swing's sole at its points, (K,) each: the terrain
            under it plus clearance (:func:`stairkit.control.swing_shape.swing_floors`),
            what the descent hold keeps a lagging sole above; empty: the swings' own
            heights.
    """

    time: np.ndarray
    com: np.ndarray
    com_vel: np.ndarray
    zmp: np.ndarray
    left: np.ndarray
    right: np.ndarray
    support: np.ndarray
    step: np.ndarray
    swings: tuple[np.ndarray, ...] = ()
    floors: tuple[np.ndarray, ...] = ()

    def __post_init__(self) -> None:
        n = len(self.time)
        for name in ("com", "com_vel", "zmp", "left", "right", "support", "step"):
            if len(getattr(self, name)) != n:
                raise ControlError(f"walk reference: {name} has {len(getattr(self, name))} "
                                   f"samples, time has {n}")
        if n < 2:
            raise ControlError("walk reference: expected at least two samples")
        if self.floors and len(self.floors) != len(self.swings):
            raise ControlError(f"walk reference: {len(self.floors)} swing floors for "
                               f"{len(self.swings)} swings")

    @property
    def period(self) -> float:
        """Sampling period [s]."""
        return float(self.time[1] - self.time[0])

    @property
    def duration(self) -> float:
        """Time of the last sample [s]."""
        return float(self.time[-1])

    def __len__(self) -> int:
        return len(self.time)

    def then(self, other: WalkReference) -> WalkReference:
        """This reference followed by ``other`` (appended plan of the next steps).

        ``other``'s time restarts one period after this one's last sample whatever its
        own start; its step indices are shifted past this reference's swings, so that
        :attr:`step` still indexes :attr:`swings`.

        Raises:
            ControlError: If the periods differ.
        """
        if abs(other.period - self.period) > 1e-9:
            raise ControlError(f"walk reference: cannot append a reference sampled every "
                               f"{other.period:g} s to one sampled every {self.period:g} s")
        shift = len(self.swings)
        step = np.where(other.step >= 0, other.step + shift, self.step[-1])
        time = self.time[-1] + self.period + (other.time - other.time[0])
        return WalkReference(
            time=np.concatenate([self.time, time]),
            com=np.concatenate([self.com, other.com]),
            com_vel=np.concatenate([self.com_vel, other.com_vel]),
            zmp=np.concatenate([self.zmp, other.zmp]),
            left=np.concatenate([self.left, other.left]),
            right=np.concatenate([self.right, other.right]),
            support=np.concatenate([self.support, other.support]),
            step=np.concatenate([self.step, step]),
            swings=self.swings + other.swings,
            floors=(self._floors() + other._floors()) if (self.floors or other.floors)
            else (),
        )

    def _floors(self) -> tuple[np.ndarray, ...]:
        """:attr:`floors`, or the swings' own heights where there are none."""
        return self.floors or tuple(np.asarray(sw)[:, 2] for sw in self.swings)


def hold_reference(last: WalkReference, ticks: int) -> WalkReference:
    """``ticks`` samples standing still on ``last``'s final row (double support).

    Args:
        last: The reference to continue (its final CoM, ZMP and soles are held).
        ticks: Number of samples (at least 2).
    """
    n = max(int(ticks), 2)
    k = len(last) - 1

    def rows(a: np.ndarray) -> np.ndarray:
        return np.repeat(a[k:k + 1], n, axis=0)

    return WalkReference(
        time=np.arange(n) * last.period, com=rows(last.com), com_vel=np.zeros((n, 3)),
        zmp=rows(last.zmp), left=rows(last.left), right=rows(last.right),
        support=np.full(n, SUPPORT_DOUBLE, dtype=np.int8),
        step=np.full(n, -1, dtype=np.int64), swings=())


def _resample(t_src: np.ndarray, values: np.ndarray, t_dst: np.ndarray) -> np.ndarray:
    return np.stack([np.interp(t_dst, t_src, values[:, i]) for i in range(values.shape[1])],
                    axis=1)


def reference_from_timeline(timeline: object, gait_time: np.ndarray, com: np.ndarray,
                            com_vel: np.ndarray, zmp: np.ndarray,
                            period: float) -> WalkReference:
    """Sample the gait and the plan's feet at the control rate.

    Args:
        timeline: A :class:`stairkit.gait.timeline.Timeline` (phases and foot poses).
        gait_time: (N,) times of the gait samples [s].
        com: (N, 3) CoM of the gait [m].
        com_vel: (N, 3) CoM velocity [m/s].
        zmp: (N, 3) ZMP [m].
        period: Control period [s].

    Returns:
        The reference from 0 to the end of the gait.
    """
    end = float(gait_time[-1])
    time = np.arange(0.0, end + 0.5 * period, period)
    time = time[time <= end + 1e-9]
    left, right, contact, step = timeline.sample_feet(time)  # type: ignore[attr-defined]
    support = np.where(contact[:, 0] & contact[:, 1], SUPPORT_DOUBLE,
                       np.where(contact[:, 0], SUPPORT_LEFT, SUPPORT_RIGHT)).astype(np.int8)
    return WalkReference(
        time=time,
        com=_resample(gait_time, com, time),
        com_vel=_resample(gait_time, com_vel, time),
        zmp=_resample(gait_time, zmp, time),
        left=left, right=right, support=support, step=step,
        swings=tuple(np.asarray(sw.points, dtype=np.float64)
                     for sw in timeline.plan.swings),  # type: ignore[attr-defined]
    )


def reference_from_gait(gait: object, period: float) -> WalkReference:
    """Sample a :class:`stairkit.gait.Gait` (which carries its timeline) for the controller.

    Args:
        gait: The IS-MPC gait (``time``, ``com``, ``com_vel``, ``zmp``, ``timeline``).
        period: Control period [s].
    """
    return reference_from_timeline(
        gait.timeline, gait.time, gait.com, gait.com_vel, gait.zmp,  # type: ignore[attr-defined]
        period)
