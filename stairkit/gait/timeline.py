"""Walk timeline: phases, moving box (17)-(18) and foot poses of a footstep plan.

Timing convention (see ``docs/gait.md``), with ``n`` footsteps and ``n - 2`` steps:

* ``[0, T_0 + T_ds)``: initial double support on ``footsteps[0]`` (the swing foot) and
  ``footsteps[1]`` (the support foot): the robot stands at rest with the box at the
  midpoint of the two feet for ``T_0 = gait.initial_rest``, then the box slides to
  ``footsteps[1]`` in ``T_ds``. (Starting from rest, the slide alone makes the first QP
  infeasible: the stability constraint (14) cannot be met within the box, see
  ``docs/gait.md``.)
* step ``j`` (``j = 0 .. n - 3``) starts its single support at
  ``t_j = T_0 + T_ds + j (T_ss + T_ds)``:
  ``T_ss`` on ``footsteps[j + 1]`` while the other foot moves ``footsteps[j] ->
  footsteps[j + 2]`` along ``swings[j]``, then ``T_ds`` of double support in which the box
  slides to ``footsteps[j + 2]``; after the last step it slides instead to the midpoint of
  the last two footsteps.
* a rest tail of ``gait.rest`` seconds with the box still at that midpoint.

``footsteps[k].t`` is the lift time ``t_k`` of step ``k`` for every footstep that is lifted.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from stairkit.errors import GaitError
from stairkit.gait.box_heights import vertical_box
from stairkit.planner.footsteps import FootstepPlan
from stairkit.robot.params import GaitParams

__all__ = ["Phase", "Timeline", "anglin"]


_SINGLE, _DOUBLE = "single", "double"


def anglin(theta_a: np.ndarray | float, theta_b: np.ndarray | float,
           alpha: np.ndarray | float) -> np.ndarray:
    """Linear combination of two angles that respects wrapping (paper footnote 11).

    ``atan2((1 - a) sin(theta_a) + a sin(theta_b), (1 - a) cos(theta_a) + a cos(theta_b))``
    (the paper prints the parenthesis of the first sine misplaced).

    Args:
        theta_a: Start angle(s) [rad].
        theta_b: End angle(s) [rad].
        alpha: Weight(s) in [0, 1].

    Returns:
        The combined angle(s) in (-pi, pi] [rad].
    """
    a = np.asarray(alpha, dtype=np.float64)
    sin = (1.0 - a) * np.sin(theta_a) + a * np.sin(theta_b)
    cos = (1.0 - a) * np.cos(theta_a) + a * np.cos(theta_b)
    return np.arctan2(sin, cos)


@dataclass(frozen=True)
class Phase:
    """One phase of the walk.

    Attributes:
        kind: ``"double"`` or ``"single"``.
        step: Index ``j`` of the step whose single support this is, or which the double
            support follows; -1 in the initial double support.
        support_index: Footstep index of the support foot (single support), else -1.
        swing_from: Footstep index the swing foot leaves (single support), else -1.
        swing_to: Footstep index the swing foot lands on (single support), else -1.
        progress: Elapsed fraction of the phase, in [0, 1].
        t_start: Start time of the phase [s].
        t_end: End time of the phase [s].
    """

    kind: str
    step: int
    support_index: int
    swing_from: int
    swing_to: int
    progress: float
    t_start: float
    t_end: float


@dataclass(frozen=True)
class _Segment:
    kind: str
    step: int
    t_start: float
    t_end: float
    box_from: np.ndarray  # (x, y, z, yaw) at t_start
    box_to: np.ndarray  # (x, y, z, yaw) at t_end


def _midpoint(pose_a: np.ndarray, pose_b: np.ndarray) -> np.ndarray:
    mid = 0.5 * (pose_a + pose_b)
    mid[3] = float(anglin(pose_a[3], pose_b[3], 0.5))
    return mid


class Timeline:
    """Phases of a footstep plan and the signals defined by them.

    Build it with :meth:`from_plan`. All times are seconds since the walk starts.

    Args:
        plan: The footstep plan.
        single_support: T_ss [s].
        double_support: T_ds [s].
        initial_rest: T_0, the rest at the start before the box slides [s].
        rest: Rest tail after the final double support [s].
        lift_z: Box height at the first lift-off [m], when the walk goes on from a step
            of an earlier plan (the on-line walk: a new plan from the state the previous
            step ended in, whose box height the previous plan's next footstep decided,
            :func:`~stairkit.gait.box_heights.vertical_box`); default:
            ``footsteps[1].z``, as from rest. The initial double support slides the box
            to that height.
        touch_z: Box height at the first touchdown [m] (default from the footsteps,
            :func:`~stairkit.gait.box_heights.vertical_box`): the height that catches the
            CoM's vertical motion of a walk that goes on
            (:func:`~stairkit.gait.vertical.catching_touch_z`).
    """

    def __init__(self, plan: FootstepPlan, single_support: float, double_support: float,
                 initial_rest: float, rest: float, lift_z: float | None = None,
                 touch_z: float | None = None) -> None:
        for name, value in (("single_support", single_support),
                            ("double_support", double_support)):
            if not (math.isfinite(value) and value > 0.0):
                raise GaitError(f"gait.{name}: expected a positive duration, got {value!r}")
        for name, value in (("initial_rest", initial_rest), ("rest", rest)):
            if not (math.isfinite(value) and value >= 0.0):
                raise GaitError(f"gait.{name}: expected a non-negative duration, got {value!r}")
        self.plan = plan
        self.single_support = float(single_support)
        self.double_support = float(double_support)
        self.initial_rest = float(initial_rest)
        self.rest = float(rest)
        if lift_z is not None and not math.isfinite(lift_z):
            raise GaitError(f"lift_z: expected a finite height, got {lift_z!r}")
        self.lift_z = None if lift_z is None else float(lift_z)
        if touch_z is not None and not math.isfinite(touch_z):
            raise GaitError(f"touch_z: expected a finite height, got {touch_z!r}")
        self.touch_z = None if touch_z is None else float(touch_z)
        self.poses = plan.poses()
        self.n_steps = len(self.poses) - 2
        if self.n_steps < 0 or plan.n_steps != self.n_steps:
            raise GaitError(f"plan has {len(self.poses)} footsteps and {plan.n_steps} swings: "
                            "expected n footsteps and n - 2 swings, n >= 2")
        again = [sw.to_index for j, sw in enumerate(plan.swings) if sw.from_index != j]
        if again:
            raise GaitError(f"footstep {again[0]} is the second step of the "
                            f"{plan.footsteps[again[0]].foot} foot in a row (the footsteps "
                            "of an on-line walk, the robot at rest between): a gait walks "
                            "footsteps whose feet alternate")
        self._segments = self._build_segments()
        self._starts = np.array([s.t_start for s in self._segments])
        self._box_from = np.array([s.box_from for s in self._segments])
        self._box_to = np.array([s.box_to for s in self._segments])
        self._durations = np.array([s.t_end - s.t_start for s in self._segments])
        self._swing_points = [np.asarray(sw.points, dtype=np.float64) for sw in plan.swings]

    @classmethod
    def from_plan(cls, plan: FootstepPlan, gait: GaitParams, lift_z: float | None = None,
                  touch_z: float | None = None) -> Timeline:
        """Timeline of ``plan`` with the durations of ``gait``.

        The rests before the first and after the last step are ``gait.initial_rest`` and
        ``gait.rest`` [s]; ``lift_z`` and ``touch_z`` as in the class.

        Raises:
            GaitError: On a non-positive duration or a plan whose swings do not match.
        """
        return cls(plan, gait.single_support, gait.double_support, gait.initial_rest, gait.rest,
                   lift_z, touch_z)

    # ------------------------------------------------------------------ phases
    def _build_segments(self) -> list[_Segment]:
        poses, n = self.poses, self.n_steps
        t_ss, t_ds = self.single_support, self.double_support
        final = _midpoint(poses[-2], poses[-1])
        start = _midpoint(poses[0], poses[1])
        first_to = (poses[1] if n > 0 else final).copy()
        if self.lift_z is not None and n > 0:
            first_to[2] = self.lift_z
        segs = []
        t = 0.0
        if self.initial_rest > 0.0:
            segs.append(_Segment(_DOUBLE, -1, 0.0, self.initial_rest, start, start.copy()))
            t = self.initial_rest
        segs.append(_Segment(_DOUBLE, -1, t, t + t_ds, start.copy(), first_to.copy()))
        t += t_ds
        heights = vertical_box(poses, float(final[2]), self.lift_z, self.touch_z)
        for j in range(n):
            support = poses[j + 1]
            target = (poses[j + 2] if j < n - 1 else final).copy()
            z_lift, z_touch, z_end = heights[j]
            lift, touch = support.copy(), support.copy()
            lift[2], touch[2], target[2] = z_lift, z_touch, z_end
            segs.append(_Segment(_SINGLE, j, t, t + t_ss, lift, touch))
            segs.append(_Segment(_DOUBLE, j, t + t_ss, t + t_ss + t_ds, touch.copy(), target))
            t += t_ss + t_ds
        if self.rest > 0.0:
            segs.append(_Segment(_DOUBLE, n - 1, t, t + self.rest, final.copy(), final.copy()))
        return segs

    @property
    def duration(self) -> float:
        """Total duration of the walk, rest tail included [s]."""
        return self._segments[-1].t_end

    @property
    def final_point(self) -> np.ndarray:
        """Rest point (x, y, z) of the box at the end: midpoint of the last two footsteps [m]."""
        return self._box_to[-1, :3].copy()

    def step_start(self, j: int) -> float:
        """Lift time of step ``j``: start of its single support [s]."""
        return self.initial_rest + self.double_support + j * (
            self.single_support + self.double_support)

    def step_at(self, t: float) -> int:
        """Index of the step in progress or last finished at ``t`` (-1 before step 0)."""
        return self._segments[self._segment_index(t)].step

    def _segment_index(self, t: float) -> int:
        # Times within 1e-9 s of a phase start belong to that phase (sample times k * delta).
        i = int(np.searchsorted(self._starts, t + 1e-9, side="right")) - 1
        return min(max(i, 0), len(self._segments) - 1)

    def phase(self, t: float) -> Phase:
        """The phase at time ``t`` [s] (clamped to the walk)."""
        seg = self._segments[self._segment_index(t)]
        span = seg.t_end - seg.t_start
        progress = min(max((t - seg.t_start) / span, 0.0), 1.0) if span > 0 else 1.0
        if seg.kind == _SINGLE:
            j = seg.step
            return Phase(_SINGLE, j, j + 1, j, j + 2, progress, seg.t_start, seg.t_end)
        return Phase(_DOUBLE, seg.step, -1, -1, -1, progress, seg.t_start, seg.t_end)

    def phases(self) -> list[Phase]:
        """Every phase of the walk, in order (``progress`` = 0)."""
        return [self.phase(s.t_start) for s in self._segments]

    # ------------------------------------------------------------- moving box
    def _box(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        t = np.atleast_1d(np.asarray(times, dtype=np.float64))
        idx = np.clip(np.searchsorted(self._starts, t, side="right") - 1, 0,
                      len(self._segments) - 1)
        alpha = np.clip((t - self._starts[idx]) / self._durations[idx], 0.0, 1.0)
        return self._box_from[idx], self._box_to[idx], alpha

    def box_center(self, times: np.ndarray | float) -> np.ndarray:
        """Centre p_mc of the moving box, eq. (17), z following the footstep heights.

        Args:
            times: (T,) times [s].

        Returns:
            (T, 3) world positions [m].
        """
        a, b, alpha = self._box(np.asarray(times))
        return (1.0 - alpha)[:, None] * a[:, :3] + alpha[:, None] * b[:, :3]

    def box_yaw(self, times: np.ndarray | float) -> np.ndarray:
        """Orientation theta_mc of the moving box, eq. (18) [rad], shape (T,)."""
        a, b, alpha = self._box(np.asarray(times))
        return anglin(a[:, 3], b[:, 3], alpha)

    # ------------------------------------------------------------------- feet
    def swing_foot_pose(self, t: float) -> tuple[np.ndarray, float]:
        """Pose of the swing foot at ``t``, sampled from ``swings[j].points``.

        Points are equally spaced in time over step j's single support (both ends
        included) and interpolated linearly; the yaw goes from ``footsteps[j].yaw`` to
        ``footsteps[j + 2].yaw`` by :func:`anglin` with the same linear timing law.

        Raises:
            GaitError: If ``t`` is not in a single support phase.
        """
        ph = self.phase(t)
        if ph.kind != _SINGLE:
            raise GaitError(f"t = {t:.3f} s: no swing foot in double support")
        points = np.asarray(self.plan.swings[ph.step].points, dtype=np.float64)
        s = ph.progress * (len(points) - 1)
        i = min(int(s), len(points) - 2)
        w = s - i
        position = (1.0 - w) * points[i] + w * points[i + 1]
        yaw = float(anglin(self.poses[ph.swing_from, 3], self.poses[ph.swing_to, 3], ph.progress))
        return position, yaw

    def foot_poses(self, t: float) -> dict[str, tuple[np.ndarray, float]]:
        """World pose of both soles at ``t``: ``{"left": (position (3,), yaw), "right": ...}``."""
        ph = self.phase(t)
        feet = self.plan.feet()
        if ph.kind == _SINGLE:
            out = {feet[ph.support_index]: (self.poses[ph.support_index, :3].copy(),
                                            float(self.poses[ph.support_index, 3]))}
            out[feet[ph.swing_from]] = self.swing_foot_pose(t)
            return out
        # Double support after step j: the feet stand on footsteps j + 1 and j + 2.
        first = ph.step + 1
        return {feet[k]: (self.poses[k, :3].copy(), float(self.poses[k, 3]))
                for k in (first, first + 1)}

    def sample_feet(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                       np.ndarray]:
        """:meth:`foot_poses`, :meth:`contact` and :meth:`step_at` at every time, at once.

        The same numbers as the per-time methods (the control reference samples every
        control tick of the walk through this).

        Args:
            times: (T,) times [s].

        Returns:
            ``(left, right, contact, step)``: (T, 4) left and right sole poses (x, y, z,
            yaw), (T, 2) bool contact of the left and right soles, (T,) int64 step index.
        """
        t = np.asarray(times, dtype=np.float64)
        n_seg = len(self._segments)
        index = np.clip(np.searchsorted(self._starts, t + 1e-9, side="right") - 1, 0,
                        n_seg - 1)
        is_left = np.array([f == "left" for f in self.plan.feet()])
        poses = self.poses
        out = np.empty((2, len(t), 4))
        contact = np.ones((len(t), 2), dtype=bool)
        step = np.empty(len(t), dtype=np.int64)
        for k, (tk, i) in enumerate(zip(t.tolist(), index.tolist(), strict=True)):
            seg = self._segments[i]
            step[k] = seg.step
            if seg.kind != _SINGLE:
                first = seg.step + 1
                for f in (first, first + 1):
                    out[0 if is_left[f] else 1, k] = poses[f]
                continue
            j = seg.step
            span = seg.t_end - seg.t_start
            progress = min(max((tk - seg.t_start) / span, 0.0), 1.0) if span > 0 else 1.0
            support, swing = j + 1, j
            out[0 if is_left[support] else 1, k] = poses[support]
            foot = 0 if is_left[swing] else 1
            contact[k, foot] = False
            points = self._swing_points[j]
            s = progress * (len(points) - 1)
            m = min(int(s), len(points) - 2)
            w = s - m
            out[foot, k, :3] = (1.0 - w) * points[m] + w * points[m + 1]
            out[foot, k, 3] = float(anglin(poses[swing, 3], poses[j + 2, 3], progress))
        return out[0], out[1], contact, step

    def contact(self, t: float) -> dict[str, bool]:
        """Which feet touch the ground at ``t``."""
        ph = self.phase(t)
        feet = self.plan.feet()
        if ph.kind == _SINGLE:
            return {feet[ph.support_index]: True, feet[ph.swing_from]: False}
        return {"left": True, "right": True}

    def stance_indices(self, t: float) -> tuple[int, ...]:
        """Footstep indices in contact at ``t`` (one in single, two in double support)."""
        ph = self.phase(t)
        if ph.kind == _SINGLE:
            return (ph.support_index,)
        return (ph.step + 1, ph.step + 2)
