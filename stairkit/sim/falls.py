"""Fall detection: what ends a simulated walk, told apart from a poor landing.

A *fall* (checked every control tick, :func:`check_fall`) is one of:

* ``drop``: the CoM is more than ``fall.base_drop`` below its reference (the robot sank
  or collapsed);
* ``tilt``: the torso tilts more than ``fall.max_tilt`` from the vertical;
* ``contact``: a robot geom other than a sole bears on the terrain with more than
  ``fall.contact_force`` (a knee, a hand, the pelvis on the ground);
* ``tipping``: the instantaneous capture point ``c + c_dot / omega`` stays more than
  :data:`TIP_MARGIN` outside the convex hull of the loaded soles for :data:`TIP_TIME`
  (past recovery for a position-controlled robot that keeps its footsteps).

A *poor landing* (a sole landed off its footstep, even on the wrong patch) is not a fall:
it is measured (:mod:`stairkit.sim.metrics`, landing error, yaw error, height error,
slip) and bounded by the caller; if it makes the robot fall, one of the four causes above
ends the walk, and the message then names the last footstep landed on, its landing error
and the cause.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from stairkit.errors import FallError
from stairkit.robot.control_params import FallParams

__all__ = ["FALL_CAUSES", "TIP_MARGIN", "TIP_TIME", "Fall", "FallCheck", "LastLanding",
           "check_fall", "geom_pair", "support_hull_distance"]

#: Causes named by a fall message.
FALL_CAUSES = ("drop", "tilt", "contact", "tipping")
#: Capture point this far outside the loaded soles' hull counts toward tipping [m].
TIP_MARGIN = 0.15
#: ... for this long [s].
TIP_TIME = 0.2


@dataclass(frozen=True)
class LastLanding:
    """The last footstep landed on before a tick (for fall messages).

    Attributes:
        footstep: Footstep index.
        foot: ``left`` or ``right``.
        error: Horizontal distance of the sole centre to the footstep [m].
        height_error: Sole centre height minus the footstep's [m].
    """

    footstep: int
    foot: str
    error: float
    height_error: float

    def describe(self) -> str:
        """``footstep 11 (right sole 0.062 m off, +0.030 m high)``."""
        return (f"footstep {self.footstep} ({self.foot} sole {self.error:.3f} m off, "
                f"{self.height_error:+.3f} m in height)")


@dataclass(frozen=True)
class FallCheck:
    """What the fall detector reads at one tick.

    Attributes:
        time: Simulated time [s].
        com: Measured CoM [m].
        com_ref: Reference CoM [m].
        torso_z_axis: World z axis of the torso frame (unit vector).
        other_contact: Name of a non-sole robot geom bearing on the terrain (above
            ``fall.contact_force``), or ``None``.
        tip_time: How long the capture point has been past :data:`TIP_MARGIN` [s].
        tip_distance: Its current distance outside the loaded soles' hull [m] (``inf``
            when no sole bears weight).
        last_landing: The last footstep landed on, or ``None``.
    """

    time: float
    com: np.ndarray
    com_ref: np.ndarray
    torso_z_axis: np.ndarray
    other_contact: str | None
    tip_time: float = 0.0
    tip_distance: float = 0.0
    last_landing: LastLanding | None = None


class Fall(FallError):
    """A fall, with its cause (one of :data:`FALL_CAUSES`)."""

    def __init__(self, message: str, cause: str, time: float) -> None:
        super().__init__(message)
        self.cause = cause
        self.time = time


def check_fall(check: FallCheck, params: FallParams) -> None:
    """Raise :class:`FallError` if the robot fell.

    Raises:
        FallError: The message names the time, the cause and the last footstep landed on
            with its landing error; its ``cause`` attribute is one of :data:`FALL_CAUSES`.
    """
    t = check.time

    def fall(cause: str, what: str) -> Fall:
        where = "" if check.last_landing is None else f" after {check.last_landing.describe()}"
        return Fall(f"robot fell at t = {t:.2f} s ({cause}): {what}{where}", cause, t)

    drop = float(check.com_ref[2] - check.com[2])
    if drop > params.base_drop:
        raise fall("drop", f"CoM {drop:.2f} m below its reference (limit "
                   f"{params.base_drop:.2f} m)")
    tilt = math.acos(min(max(float(check.torso_z_axis[2]), -1.0), 1.0))
    if tilt > params.max_tilt:
        raise fall("tilt", f"torso tilted {tilt:.2f} rad from the vertical (limit "
                   f"{params.max_tilt:.2f} rad)")
    if check.other_contact is not None:
        raise fall("contact", f"{check.other_contact} bears on the terrain (only the soles "
                   "may)")
    if check.tip_time >= TIP_TIME:
        if not np.isfinite(check.tip_distance):
            raise fall("tipping", f"no sole bears weight for {check.tip_time:.2f} s")
        raise fall("tipping", f"capture point {check.tip_distance:.2f} m outside the soles "
                   f"for {check.tip_time:.2f} s (limits {TIP_MARGIN:.2f} m, {TIP_TIME:.2f} s)")


def support_hull_distance(point: np.ndarray, soles: np.ndarray, loaded: np.ndarray,
                          half: np.ndarray) -> float:
    """Distance of a point outside the convex hull of the loaded soles (0 inside) [m].

    Checked every control tick: plain floats (at most 8 corners), no arrays.

    Args:
        point: (2,) horizontal point [m].
        soles: (2, 4) sole poses (x, y, z, yaw).
        loaded: (2,) bool, which soles bear weight.
        half: (2,) half length and width of a sole [m].

    Returns:
        The distance; ``inf`` when no sole is loaded.
    """
    px, py = float(point[0]), float(point[1])
    hx, hy = float(half[0]), float(half[1])
    corners: list[tuple[float, float]] = []
    for foot in range(2):
        if not loaded[foot]:
            continue
        x, y, _, yaw = (float(v) for v in soles[foot])
        c, s = math.cos(yaw), math.sin(yaw)
        # Inside a loaded sole: inside the hull (most ticks; the hull is then not built).
        u = c * (px - x) + s * (py - y)
        v = -s * (px - x) + c * (py - y)
        if abs(u) <= hx and abs(v) <= hy:
            return 0.0
        for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
            dx, dy = sx * hx, sy * hy
            corners.append((x + c * dx - s * dy, y + s * dx + c * dy))
    if not corners:
        return float("inf")
    return _hull_distance_xy((px, py), corners)


def _cross(o: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _hull_distance_xy(p: tuple[float, float], points: list[tuple[float, float]]) -> float:
    """Distance from ``p`` to the convex hull of ``points`` (0 inside), monotone chain."""
    pts = sorted(points)
    lower: list[tuple[float, float]] = []
    upper: list[tuple[float, float]] = []
    for q in pts:
        while len(lower) >= 2 and _cross(lower[-2], lower[-1], q) <= 0:
            lower.pop()
        lower.append(q)
    for q in reversed(pts):
        while len(upper) >= 2 and _cross(upper[-2], upper[-1], q) <= 0:
            upper.pop()
        upper.append(q)
    hull = lower[:-1] + upper[:-1]
    inside = True
    best = float("inf")
    for i in range(len(hull)):
        a, b = hull[i], hull[(i + 1) % len(hull)]
        if _cross(a, b, p) < 0:
            inside = False
        abx, aby = b[0] - a[0], b[1] - a[1]
        u = ((p[0] - a[0]) * abx + (p[1] - a[1]) * aby) / max(abx * abx + aby * aby, 1e-12)
        u = min(max(u, 0.0), 1.0)
        best = min(best, math.hypot(p[0] - (a[0] + u * abx), p[1] - (a[1] + u * aby)))
    return 0.0 if inside else best


def geom_pair(model: mujoco.MjModel, robot_geom: int, terrain_geom: int) -> str:
    """``<robot geom> (on <terrain geom>)`` for fall messages."""
    def name(i: int) -> str:
        return mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, i) or f"geom {i}"

    if terrain_geom < 0:
        return name(robot_geom)
    top = float(model.geom_pos[terrain_geom][2] + model.geom_size[terrain_geom][2])
    return f"{name(robot_geom)} ({name(terrain_geom)}, top at z = {top:.2f} m)"
