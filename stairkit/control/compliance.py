"""Force-level compliance of the soles on the ground (foot damping, force difference).

A position-controlled robot whose two soles' commanded poses disagree with the ground
squeezes it: the servos hold the commanded leg lengths and sole tilts, the ground answers
with an internal force and with each sole's centre of pressure pushed to an edge
(measured on building_stairs' RRT* plan, docs/simulation.md: in the double support before
the two-tread descent both soles bear on their outer edges while the trailing sole still
carries 40 % of the weight that the reference has moved to the leading one). The remedies
of the LIP-tracking stabilizers of HRP-4-class robots (Kajita et al. 2010, "Biped walking
stabilization based on linear inverted pendulum tracking"; Caron et al. 2019, "Stair
climbing stabilization of the HRP-4 humanoid robot using whole-body admittance control"):

* the reference ZMP is split between the soles once (:func:`distribute_zmp`, the least
  ankle torques);
* **foot damping**, in the double support: each sole's commanded roll and pitch move at
  ``cop_admittance * (tau - tau_ref)``, ``tau`` the ground's torque about the sole centre
  (its measured CoP times its normal force) and ``tau_ref`` the same at the sole's share of
  the reference ZMP, so the sole yields toward lying flat at that CoP instead of pivoting
  (in the single support the CoP is where the balance of the whole body puts it: driving
  it to the reference ZMP rolled the support sole against the stabilizer and fell within
  3 s on building_stairs, docs/simulation.md);
* **foot force difference**: in the double support the soles' commanded heights move
  apart at ``dfz_admittance * (dfz - dfz_ref)`` (``dfz = f_left - f_right``, vertical),
  the over-loaded sole up, the other down;
* **horizontal admittance**: in the double support each sole's commanded horizontal
  position moves at ``horizontal_admittance`` times its horizontal force less its share
  of the net one: the internal force relaxes instead of squeezing the soles.

Every offset leaks back to zero with the time constant ``leak`` (``swing_leak`` while its
sole is in the air) and is clipped to ``tilt_limit`` / ``height_limit`` /
``horizontal_limit``. The offsets are added to the sole targets of
:class:`~stairkit.control.controller.KinematicController` (closed loop only).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from stairkit.robot.control_params import ComplianceParams

__all__ = ["SoleCompliance", "ZmpShare", "distribute_zmp", "left_share", "sole_support_point",
           "support_centre"]


@dataclass(frozen=True)
class ZmpShare:
    """The reference ZMP split between the two soles.

    Attributes:
        ratio: (2,) fraction of the vertical force on the left and right sole (sums to 1
            over the soles in contact; 0 for a sole in the air).
        cop: (2, 2) reference centre of pressure of each sole in its own frame (x forward,
            y left) [m]: the point of its support region nearest to the ZMP.
    """

    ratio: np.ndarray
    cop: np.ndarray


def sole_support_point(zmp: np.ndarray, sole: np.ndarray, half: np.ndarray,
                       heel_lift: bool) -> np.ndarray:
    """The point of a sole's support region nearest to ``zmp``, in the sole's frame.

    Args:
        zmp: (2,) the point (x, y), world [m].
        sole: (4,) the sole pose (x, y, z, yaw) [m, rad].
        half: (2,) half length and half width of the sole [m].
        heel_lift: The heel is lifted: the support is the toe edge only.

    Returns:
        (2,) the nearest point (x, y) in the sole frame [m].
    """
    c, s = np.cos(sole[3]), np.sin(sole[3])
    dx, dy = zmp[0] - sole[0], zmp[1] - sole[1]
    x = min(max(c * dx + s * dy, half[0] if heel_lift else -half[0]), half[0])
    y = min(max(-s * dx + c * dy, -half[1]), half[1])
    return np.array([x, y])


def support_centre(x: float, y: float, yaw: float, half_length: float,
                   heel_lift: bool) -> tuple[float, float]:
    """A sole's support centre, world (x, y) [m]: its centre; its toe edge's for a lifted heel.

    Args:
        x: Sole centre x [m].
        y: Sole centre y [m].
        yaw: Sole yaw [rad].
        half_length: Half the sole length [m].
        heel_lift: The heel is lifted.
    """
    if not heel_lift:
        return x, y
    return x + half_length * math.cos(yaw), y + half_length * math.sin(yaw)


def left_share(px: float, py: float, left: tuple[float, float],
               right: tuple[float, float]) -> float:
    """The left sole's share of the weight: the ZMP projected between the support centres.

    Args:
        px: ZMP x [m].
        py: ZMP y [m].
        left: Support centre (x, y) of the left sole (:func:`support_centre`) [m].
        right: The right sole's [m].

    Returns:
        ``alpha`` in [0, 1] (0.5 for coincident centres).
    """
    gx, gy = left[0] - right[0], left[1] - right[1]
    length2 = gx * gx + gy * gy
    if length2 < 1e-12:
        return 0.5
    alpha = ((px - right[0]) * gx + (py - right[1]) * gy) / length2
    return min(1.0, max(0.0, alpha))


def distribute_zmp(zmp: np.ndarray, soles: np.ndarray, contact: np.ndarray,
                   heel_lift: np.ndarray, half: np.ndarray) -> ZmpShare:
    """Split the reference ZMP between the soles in contact, with the least ankle torques.

    In the double support the left sole's share ``alpha`` is the ZMP ``p`` projected on
    the segment between the two soles' support centres ``c_L``, ``c_R`` (the sole centre;
    the middle of the toe edge for a lifted heel), clipped to [0, 1]; the part of ``p``
    off that segment, ``r = p - (alpha c_L + (1 - alpha) c_R)``, goes to both soles'
    reference CoPs ``c_i + r``, each clipped into its support region (the sole rectangle;
    its toe edge for a lifted heel), so that ``alpha p_L + (1 - alpha) p_R = p`` wherever
    the soles can realize it. This is the minimum of the ankle torques of the force
    distribution of Caron et al. 2019 (without its friction cones); with the ZMP on one
    sole the whole weight is on it, its CoP on the ZMP; between the soles the CoPs stay
    at the centres and the weight is split by distance (Kajita et al. 2010's ratio).

    Args:
        zmp: (2,) or (3,) reference ZMP, world [m] (its height is not used).
        soles: (2, 4) sole poses (x, y, z, yaw) [m, rad].
        contact: (2,) bool, the sole is on the ground.
        heel_lift: (2,) bool, the sole's heel is lifted (toe-edge support).
        half: (2,) half length and half width of the sole [m].

    Returns:
        The split; both ratios 0 when no sole is in contact.
    """
    p = np.asarray(zmp, dtype=np.float64)[:2]
    left, right = (support_centre(float(soles[f, 0]), float(soles[f, 1]), float(soles[f, 3]),
                                  float(half[0]), bool(heel_lift[f])) for f in (0, 1))
    centre = np.array([left, right])
    ratio = np.zeros(2)
    if contact[0] and contact[1]:
        alpha = left_share(float(p[0]), float(p[1]), left, right)
        ratio[:] = (alpha, 1.0 - alpha)
        residual = p - (alpha * centre[0] + (1.0 - alpha) * centre[1])
    elif contact[0] or contact[1]:
        foot = 0 if contact[0] else 1
        ratio[foot] = 1.0
        residual = p - centre[foot]
    else:
        residual = np.zeros(2)
    cop = np.stack([sole_support_point(centre[foot] + residual, soles[foot], half,
                                       bool(heel_lift[foot])) for foot in range(2)])
    return ZmpShare(ratio=ratio, cop=cop)


class SoleCompliance:
    """The compliance offsets of the two sole targets, updated once per control tick.

    Args:
        params: The robot's gains (``control.compliance``).
        half: (2,) half length and half width of the sole [m].
        period: Control period [s].

    Attributes:
        tilt: (2, 2) commanded roll and pitch offset of each sole about its own x and y
            axes [rad].
        tilting: Whether ``tilt`` is not zero.
        shifting: Whether ``shift`` or its change in ``rate`` is not zero.
        height: (2,) commanded height offset of each sole [m].
        shift: (2, 2) commanded horizontal offset of each sole, world (x, y) [m].
        rate: (2, 3) this tick's change of ``shift`` (x, y) and ``height`` [m].
        share: The last :class:`ZmpShare`.
    """

    def __init__(self, params: ComplianceParams, half: np.ndarray, period: float) -> None:
        self.params = params
        self.half = np.asarray(half, dtype=np.float64)
        self.period = float(period)
        self.tilt = np.zeros((2, 2))
        self.height = np.zeros(2)
        self.shift = np.zeros((2, 2))
        self.rate = np.zeros((2, 3))
        self.share: ZmpShare | None = None
        self.tilting = False  # a tilt offset is not zero
        self.shifting = False  # a horizontal offset, or its change, is not zero

    def update(self, zmp: np.ndarray, soles: np.ndarray, yaws: np.ndarray,
               rotations: np.ndarray, contact: np.ndarray, heel_lift: np.ndarray,
               force: np.ndarray, cop: np.ndarray) -> None:
        """Integrate the offsets over one tick from the measured sole wrenches.

        Args:
            zmp: (2,) or (3,) reference ZMP, world [m].
            soles: (2, 3) measured sole positions [m].
            yaws: (2,) measured sole yaws [rad].
            rotations: (2, 3, 3) measured sole orientations (world from sole).
            contact: (2,) bool, the sole is on the ground (the reference puts it down and
                it bears weight).
            heel_lift: (2,) bool, the sole's heel is lifted (toe-edge support).
            force: (2, 3) ground force on each sole, world [N].
            cop: (2, 3) each sole's measured centre of pressure, world [m] (NaN rows for
                a sole without force).
        """
        p, dt = self.params, self.period
        both = bool(contact[0] and contact[1])
        # Normal force of each sole: the ground force along the sole's own z axis.
        normal = [max(0.0, float(rotations[f][0, 2] * force[f][0] + rotations[f][1, 2]
                                 * force[f][1] + rotations[f][2, 2] * force[f][2]))
                  for f in (0, 1)]
        leak = [p.leak if contact[f] else p.swing_leak for f in (0, 1)]
        rate = self.rate
        rate[:] = 0.0
        if p.cop_admittance > 0.0 or p.horizontal_admittance > 0.0:
            poses = np.concatenate([soles, np.asarray(yaws)[:, None]], axis=1)
            self._damp_and_shift(zmp, poses, rotations, contact, heel_lift, force, cop,
                                 normal, leak, both)
            self.tilting = bool(self.tilt.any())
            self.shifting = bool(self.shift.any() or rate[:, :2].any())
        # Force difference: the over-loaded sole up, the other down, symmetrically.
        dfz_rate = 0.0
        if both and p.dfz_admittance > 0.0:
            half = float(self.half[0])
            centre = [support_centre(float(soles[f][0]), float(soles[f][1]), float(yaws[f]),
                                     half, bool(heel_lift[f])) for f in (0, 1)]
            alpha = left_share(float(zmp[0]), float(zmp[1]), centre[0], centre[1])
            total = normal[0] + normal[1]
            dfz_error = (normal[0] - normal[1]) - (2.0 * alpha - 1.0) * total
            dfz_rate = p.dfz_admittance * dfz_error
        height, limit = self.height, p.height_limit
        for f, sign in ((0, 0.5), (1, -0.5)):
            old = float(height[f])
            new = min(limit, max(-limit, old + dt * (sign * dfz_rate - old / leak[f])))
            height[f] = new
            rate[f, 2] = new - old

    def _damp_and_shift(self, zmp: np.ndarray, soles: np.ndarray, rotations: np.ndarray,
                        contact: np.ndarray, heel_lift: np.ndarray, force: np.ndarray,
                        cop: np.ndarray, normal: list[float], leak: list[float],
                        both: bool) -> None:
        """Foot damping and horizontal admittance of :meth:`update` (double support)."""
        p, dt = self.params, self.period
        share = self.share = distribute_zmp(zmp, soles, contact, heel_lift, self.half)
        horizontal = force[:, :2].sum(axis=0)
        for foot in range(2):
            tilt_rate = -self.tilt[foot] / leak[foot]
            if (both and p.cop_admittance > 0.0 and normal[foot] > 0.0
                    and bool(np.all(np.isfinite(cop[foot])))):
                local = rotations[foot].T @ (cop[foot] - soles[foot, :3])
                err = local[:2] - share.cop[foot]
                # The ground's torque about the sole centre less the reference's (the
                # measured normal force at the reference CoP): x from y, y from -x.
                tilt_rate += p.cop_admittance * normal[foot] * np.array([err[1], -err[0]])
            self.tilt[foot] = np.clip(self.tilt[foot] + dt * tilt_rate, -p.tilt_limit,
                                      p.tilt_limit)
            shift_rate = -self.shift[foot] / leak[foot]
            if both:
                internal = force[foot, :2] - share.ratio[foot] * horizontal
                shift_rate += p.horizontal_admittance * internal
            before = self.shift[foot].copy()
            self.shift[foot] = np.clip(self.shift[foot] + dt * shift_rate,
                                       -p.horizontal_limit, p.horizontal_limit)
            self.rate[foot, :2] = self.shift[foot] - before
