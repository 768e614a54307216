"""Where each sole should be at a control tick: the plan, corrected for the real lift-off.

A swing starts from where the foot really lifted off: the offset to the plan (latched at
lift-off from the measured sole) fades out over the swing (smoothstep), so the foot lands
on the planned footstep. Every swing gets ``swing_clearance`` of extra apex; after the
apex a lagging foot is not lowered below the planned height of the part of the swing not
yet passed horizontally (:class:`~stairkit.control.swing.DescentProfile`). After a long
step down the trailing heel lifts about its toe edge
(:func:`~stairkit.control.swing.toe_off_pitch`), and before a climb as far as the leg's
reach needs (:func:`~stairkit.control.leg_reach.climb_heel_lift`).
"""

from __future__ import annotations

import numpy as np

from stairkit.control.leg_reach import LegReach, climb_heel_lift
from stairkit.control.options import ControllerOptions
from stairkit.control.reference import SUPPORT_LEFT, SUPPORT_RIGHT, WalkReference
from stairkit.control.swing import (
    bump_array,
    descent_profile,
    smoothstep_array,
    swing_progress,
    toe_off_pitch,
)

__all__ = ["SoleTargets"]


class SoleTargets:
    """Per-tick sole targets of a walk reference, and the lift-off offsets they carry.

    Args:
        reference: The walk reference.
        options: Controller options (``swing_clearance``, ``toe_off_*``).
        reach: The leg geometry for the heel lift before a climb (``None``: none).

    Attributes:
        in_contact: (n, 2) bool, each sole in contact in the reference (left, right).
        toe: (n, 2) heel lift about the toe edge [rad].
        offset: (2, 4) lift-off offset of each sole to the plan (x, y, 0, yaw) [m, rad].
    """

    def __init__(self, reference: WalkReference, options: ControllerOptions,
                 reach: LegReach | None = None) -> None:
        self.options = options
        self.reach = reach
        self.offset = np.zeros((2, 4))
        self.set_reference(reference)

    def set_reference(self, reference: WalkReference) -> None:
        """Recompute the per-tick arrays for ``reference`` (the offsets carry over)."""
        self.reference = reference
        self.in_contact = np.stack([reference.support != SUPPORT_RIGHT,
                                    reference.support != SUPPORT_LEFT], axis=1)
        self._progress = swing_progress(reference.support)
        # Per tick: the lift-off offset's remaining fraction and the apex profile.
        self._fade = 1.0 - smoothstep_array(self._progress)
        self._bump = bump_array(self._progress)
        floors = reference.floors or (None,) * len(reference.swings)
        self._profiles = [descent_profile(points, floor)
                          for points, floor in zip(reference.swings, floors, strict=True)]
        o = self.options
        self.toe = toe_off_pitch(reference.support, reference.left, reference.right,
                                 o.toe_off_pitch, o.toe_off_drop, o.toe_off_reach)
        if self.reach is not None:
            # The two lifts never overlap: after a step down the trailing sole is higher,
            # before a climb lower.
            self.toe = np.maximum(self.toe, climb_heel_lift(
                reference.support, reference.left, reference.right, reference.com,
                self.reach, o.toe_off_pitch))

    def latch(self, k: int, soles: np.ndarray, yaws: np.ndarray) -> None:
        """At lift-off (tick ``k``), store where each lifted sole is relative to the plan.

        Args:
            k: Tick index.
            soles: (2, 3) measured sole positions [m].
            yaws: (2,) measured sole yaws [rad].
        """
        if k == 0:
            return
        for foot in range(2):
            if self.in_contact[k - 1, foot] and not self.in_contact[k, foot]:
                planned = (self.reference.left if foot == 0 else self.reference.right)[k - 1]
                offset = np.zeros(4)
                offset[:3] = soles[foot] - planned[:3]
                offset[2] = 0.0
                actual_yaw = float(yaws[foot])
                offset[3] = float(np.arctan2(np.sin(actual_yaw - planned[3]),
                                             np.cos(actual_yaw - planned[3])))
                self.offset[foot] = offset

    def target(self, k: int, foot: int, soles: np.ndarray | None
               ) -> tuple[np.ndarray, np.ndarray]:
        """Sole target pose (x, y, z, yaw) at ticks ``k`` and ``k + 1``.

        Args:
            k: Tick index.
            foot: 0 left, 1 right.
            soles: (2, 3) measured sole positions [m], or ``None`` (open loop: no hold).
        """
        ref = self.reference
        poses = ref.left if foot == 0 else ref.right
        k1 = min(k + 1, len(ref) - 1)
        now, nxt = poses[k].copy(), poses[k1].copy()
        if not self.in_contact[k, foot]:
            offset = self.offset[foot]
            now += offset * self._fade[k]
            lift = self.options.swing_clearance
            now[2] += lift * self._bump[k]
            if not self.in_contact[k1, foot]:
                # (At the last swing tick the next one is a touchdown: the offset has faded
                # out; adding it back there made the touchdown command jump by the whole
                # lift-off offset, the previous landing's error, measured up to 0.06 rad.)
                nxt += offset * self._fade[k1]
                nxt[2] += lift * self._bump[k1]
            hold = self._descent_hold(k, foot, offset, soles)
            if hold > now[2]:
                now[2] = nxt[2] = hold
        return now, nxt

    def _descent_hold(self, k: int, foot: int, offset: np.ndarray,
                      soles: np.ndarray | None) -> float:
        """:func:`~stairkit.control.swing.descent_hold` of the sole swinging at tick ``k``."""
        step = int(self.reference.step[k])
        if soles is None or not (0 <= step < len(self._profiles)):
            return -np.inf
        # The swing target is the plan shifted by the lift-off offset fading out: measure
        # the progress against that, with the offset left at this tick (the whole offset
        # made an on-time foot that had lifted off 3 cm ahead of its footstep read as 3 cm
        # late, and the hold lifted it 12 cm just before a 0.16 m step-down touchdown).
        return self._profiles[step].hold(float(self._progress[k]), soles[foot, :2],
                                         offset[:2] * self._fade[k])
