"""Swing-foot helpers of the controller: timing profiles, progress, the descent hold."""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from stairkit.control.reference import SUPPORT_DOUBLE, SUPPORT_LEFT

__all__ = ["smoothstep", "smoothstep_array", "bump", "bump_array", "swing_progress", "descent_hold",
           "DESCENT_SLACK", "DescentProfile", "descent_profile", "toe_off_pitch", "toe_offset",
           "pre_swing_phases", "fade_in_swing"]


def smoothstep(s: float) -> float:
    """Quintic smoothstep ``10 s^3 - 15 s^4 + 6 s^5``, clipped to [0, 1]."""
    s = min(max(s, 0.0), 1.0)
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)


def smoothstep_array(s: np.ndarray) -> np.ndarray:
    """:func:`smoothstep` of every element (the same arithmetic)."""
    s = np.minimum(np.maximum(np.asarray(s, dtype=np.float64), 0.0), 1.0)
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)


def bump(s: float) -> float:
    """Apex profile ``16 s^2 (1 - s)^2`` of the swing engine: 1 at mid-swing, 0 at the ends."""
    return 16.0 * s * s * (1.0 - s) * (1.0 - s)


def bump_array(s: np.ndarray) -> np.ndarray:
    """:func:`bump` of every element (the same arithmetic)."""
    s = np.asarray(s, dtype=np.float64)
    return 16.0 * s * s * (1.0 - s) * (1.0 - s)


def swing_progress(support: np.ndarray) -> np.ndarray:
    """Elapsed fraction of the current single support phase at every tick.

    Args:
        support: (T,) support codes of a :class:`~stairkit.control.reference.WalkReference`.

    Returns:
        (T,) in (0, 1] during single support (1 at its last tick), 0 in double support.
    """
    progress = np.zeros(len(support))
    k = 0
    while k < len(support):
        end = k
        while end + 1 < len(support) and support[end + 1] == support[k]:
            end += 1
        if support[k] != SUPPORT_DOUBLE:
            n = end - k + 1
            progress[k:end + 1] = (np.arange(n) + 1) / n
        k = end + 1
    return progress


#: Horizontal lag a swing sole may have before :func:`descent_hold` holds it up [m]. The
#: planned descent of a step down ends almost vertically, so without it a lag of 1 cm
#: (the servo lag of the swing leg) held the target up to 12 cm above the footstep in the
#: last ticks of the swing; the sole then dropped the 12 cm after the planned touchdown
#: and turned by 0.03-0.05 rad (hrp4, rises-0 of the robustness suite, footstep 11;
#: measured in ``docs/simulation.md``, descent hold). The planner's footprints keep 1 cm
#: of margin and more from the edges.
DESCENT_SLACK = 0.02


def descent_hold(points: np.ndarray, progress: float, measured_xy: np.ndarray,
                 offset_xy: np.ndarray, slack: float = DESCENT_SLACK) -> float:
    """Lowest safe height of a swing sole given its *measured* horizontal progress [m].

    After the apex, a sole that lags horizontally behind its timed reference must not
    descend yet: it is held at the planned height of the point of the swing it has
    reached horizontally (the planned swing clears the terrain there), so a late foot does
    not land on the edge it was meant to clear. (Holding it at the highest planned height
    of every sample not yet passed lifted a foot lagging 2.6 cm at the end of a 0.16 m
    descent by 10 cm just before touchdown, where the planned swing drops almost
    vertically; it then landed late, 5.8 cm and 0.14 rad off: measured by
    ``benchmarks/bench_landing.py``.)

    Args:
        points: (K, 3) planned swing sole positions, equally spaced in time [m].
        progress: Elapsed fraction of the swing, 0..1.
        measured_xy: Measured sole position (x, y) [m].
        offset_xy: Offset of the swing target from the plan at this tick (the lift-off
            offset, fading out over the swing) (x, y) [m].
        slack: Horizontal lag not held up [m] (:data:`DESCENT_SLACK`): the sole counts as
            this much further along the swing than measured.

    Returns:
        The height, or ``-inf`` before the apex or for an in-place step.
    """
    return descent_profile(points).hold(progress, measured_xy, offset_xy, slack)


@dataclass(frozen=True)
class DescentProfile:
    """What :func:`descent_hold` needs of a planned swing, computed once per swing.

    Attributes:
        apex: Index of the highest swing point.
        samples: Number of swing points.
        start: (2,) horizontal start of the swing [m].
        span: (2,) horizontal start-to-end vector [m]; ``None`` for an in-place step.
        length2: Its squared length [m^2].
        last: Horizontal progress (fraction of ``span``) of the last swing point.
        order: Horizontal progress along the descent, made non-decreasing.
        heights: Planned heights of the descent's points [m].
    """

    apex: int
    samples: int
    start: np.ndarray
    span: np.ndarray | None
    length2: float
    last: float
    order: np.ndarray
    heights: np.ndarray

    def hold(self, progress: float, measured_xy: np.ndarray, offset_xy: np.ndarray,
             slack: float = DESCENT_SLACK) -> float:
        """:func:`descent_hold` of this swing (the same arguments after ``points``)."""
        if progress * (self.samples - 1) < self.apex or self.span is None:
            return -np.inf
        measured = float((measured_xy - (self.start + offset_xy)) @ self.span / self.length2)
        measured += slack / math.sqrt(self.length2)
        if measured >= self.last:
            return -np.inf
        return float(np.interp(measured, self.order, self.heights))


def descent_profile(points: np.ndarray, floor: np.ndarray | None = None) -> DescentProfile:
    """The :class:`DescentProfile` of swing ``points`` ((K, 3), equally spaced in time).

    Args:
        points: The swing's sole positions [m].
        floor: (K,) least sole height at each point (the terrain under it plus clearance)
            [m]; the hold keeps a lagging sole above it. Default the points' own heights
            (a plan's descent is steeper at its end than the terrain needs: held at its
            heights, a sole lagging 2.6 cm was lifted 3 cm at the touchdown tick of a step
            down on ``building_stairs``, landed late and the support sole slipped).
    """
    points = np.asarray(points, dtype=np.float64)
    heights = points[:, 2] if floor is None else np.asarray(floor, dtype=np.float64)
    apex = int(np.argmax(points[:, 2]))
    start = points[0, :2].copy()
    span = points[-1, :2] - start
    length2 = float(span @ span)
    if length2 < 1e-6:
        return DescentProfile(apex, len(points), start, None, length2, 0.0, np.zeros(1),
                              np.zeros(1))
    after = ((points[:, :2] - start) @ span / length2)[apex:]
    return DescentProfile(apex, len(points), start, span, length2, float(after[-1]),
                          np.maximum.accumulate(after), heights[apex:].copy())


def toe_off_pitch(support: np.ndarray, left: np.ndarray, right: np.ndarray, pitch: float,
                  min_drop: float, min_reach: float, start: float = 0.0,
                  fade: float = 0.25) -> np.ndarray:
    """Heel-lift (toe-off) pitch of each sole at every tick [rad] (0: flat).

    In the double support after a long step down, the trailing sole, higher and far
    behind, cannot stay flat while the weight moves onto the lower foot: its ankle reaches
    its dorsiflexion limit (measured on ``worlds/hard/building_stairs.yaml`` with
    ``robots/hrp4-long``: 0.30 m treads, 0.16 m rises). There the trailing sole rolls
    about its toe edge: its pitch rises from 0 to ``pitch`` over the double support
    (smoothstep, from the fraction ``start`` of it), and fades back to 0 over the first
    ``fade`` of the swing that follows, in the air.

    Args:
        support: (T,) support codes of the reference.
        left: (T, 4) left sole reference (x, y, z, yaw) [m, rad].
        right: (T, 4) right sole reference.
        pitch: Largest heel-lift angle [rad].
        min_drop: The trailing footstep is at least this much higher than the leading
            one [m] ...
        min_reach: ... and at least this far behind it along the trailing sole's x [m].
        start: Fraction of the double support before the heel starts to rise.
        fade: Fraction of the swing over which the sole returns flat.

    Returns:
        (T, 2) pitch of the left and right soles (positive: heel up, about the toe).
    """
    n = len(support)
    out = np.zeros((n, 2))
    if pitch <= 0.0:
        return out
    poses = (left, right)
    for k, end, swing_end, trail in pre_swing_phases(support):
        back, front = poses[trail][end], poses[1 - trail][end]
        # Along the trailing sole's x: the plane its shank tilts in.
        c, s = np.cos(back[3]), np.sin(back[3])
        reach = c * (front[0] - back[0]) + s * (front[1] - back[1])
        if back[2] - front[2] >= min_drop and reach >= min_reach:
            m = end - k + 1
            frac = (np.arange(m) + 1) / m
            out[k:end + 1, trail] = pitch * smoothstep_array((frac - start) / (1.0 - start))
            fade_in_swing(out[:, trail], end, swing_end, pitch, fade)
    return out


def pre_swing_phases(support: np.ndarray) -> Iterator[tuple[int, int, int, int]]:
    """Every double support that a single support follows, with that swing.

    Args:
        support: (T,) support codes of the reference.

    Yields:
        (k, end, swing_end, trail): ticks ``k..end`` are the double support, ticks
        ``end + 1..swing_end`` the swing, ``trail`` the foot that swings (0 left, 1 right).
    """
    n = len(support)
    k = 0
    while k < n:
        end = k
        while end + 1 < n and support[end + 1] == support[k]:
            end += 1
        if support[k] == SUPPORT_DOUBLE and end + 1 < n and support[end + 1] != SUPPORT_DOUBLE:
            swing_end = end + 1
            while swing_end + 1 < n and support[swing_end + 1] == support[end + 1]:
                swing_end += 1
            yield k, end, swing_end, (1 if support[end + 1] == SUPPORT_LEFT else 0)
        k = end + 1


def fade_in_swing(pitch: np.ndarray, end: int, swing_end: int, value: float,
                  fade: float) -> None:
    """Bring a heel lift of ``value`` [rad] back to 0 over the first ``fade`` of the swing.

    Args:
        pitch: (T,) heel-lift pitch of the swinging sole [rad], written in place over
            ticks ``end + 1..swing_end``.
        end: Last tick of the double support.
        swing_end: Last tick of the swing.
        value: Heel lift at the end of the double support [rad].
        fade: Fraction of the swing over which the sole returns flat.
    """
    m = swing_end - end
    frac = (np.arange(m) + 1) / m
    pitch[end + 1:swing_end + 1] = value * (1.0 - smoothstep_array(frac / fade))


def toe_offset(yaw: float, pitch: float, half_length: float) -> np.ndarray:
    """Shift of the sole centre when the sole rolls about its toe edge by ``pitch`` [m].

    Args:
        yaw: Sole yaw [rad].
        pitch: Heel-lift angle [rad].
        half_length: Distance from the sole centre to its toe edge [m].

    Returns:
        (3,) world shift: the centre rises ``h sin(pitch)`` and moves ``h (1 - cos)``
        toward the toe.
    """
    forward = half_length * (1.0 - np.cos(pitch))
    return np.array([np.cos(yaw) * forward, np.sin(yaw) * forward,
                     half_length * np.sin(pitch)])
