"""Heel lift of the trailing sole before a climb, sized from the leg's reach.

On a climb the trailing foot lifts off from the lower tread while the CoM reference is
already over the upper one: with that sole flat its ankle is farther from the hip than the
straight leg reaches (``benchmarks/ik_reach.py --swings``: 22-25 cm of sole residual at
the trailing lift-off of hrp4-long's 0.30-0.32 m x 0.16 m climbs). Rolling the sole about
its toe edge brings the ankle up and forward. :func:`climb_heel_lift` lifts it, over the
double support before such a swing, by the least angle that puts the ankle within the leg's
reach of the hip under the CoM reference (:class:`LegReach`: the hip's place relative to
the CoM and the leg's length, both from the robot model in its walking posture); the lift
never decreases within the double support, and fades out over the first part of the swing,
in the air, as the heel lift after a step down does (:func:`~stairkit.control.swing.
toe_off_pitch`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from stairkit.control.swing import fade_in_swing, pre_swing_phases

if TYPE_CHECKING:
    from stairkit.robot.model import RobotModel

__all__ = ["LegReach", "climb_heel_lift"]

#: The straight knee is singular (the IK stalls there): the reach counted is the hip-ankle
#: distance with the knee bent this much [rad] (2 cm short of hrp4's straight 0.64 m leg).
MIN_KNEE = 0.5
#: Angles tried between 0 and the largest lift (the least one that reaches is taken).
_ANGLES = 41


@dataclass(frozen=True)
class LegReach:
    """The leg geometry that decides whether a sole is within reach of its hip.

    Attributes:
        hip: (2, 3) left and right hip centres relative to the CoM, in the frame of the
            feet's mean yaw, in the walking posture [m].
        length: Distance from the hip centre to the ankle centre with the knee bent
            :data:`MIN_KNEE` [m].
        ankle: (3,) ankle centre relative to its sole centre, in the sole frame [m].
        half_length: Distance from the sole centre to its toe edge [m].
    """

    hip: np.ndarray
    length: float
    ankle: np.ndarray
    half_length: float

    def __post_init__(self) -> None:
        hip, ankle = np.asarray(self.hip, dtype=float), np.asarray(self.ankle, dtype=float)
        if hip.shape != (2, 3) or ankle.shape != (3,):
            raise ValueError(f"LegReach: hip (2, 3) and ankle (3,) expected, got "
                             f"{hip.shape} and {ankle.shape}")
        if not (self.length > 0.0 and self.half_length > 0.0):
            raise ValueError(f"LegReach: length and half_length must be > 0, got "
                             f"{self.length}, {self.half_length}")
        object.__setattr__(self, "hip", hip)
        object.__setattr__(self, "ankle", ankle)

    @classmethod
    def from_model(cls, rmodel: RobotModel) -> LegReach:
        """The geometry of a :class:`~stairkit.robot.model.RobotModel` at ``q_nominal``.

        The hip centre is the hip pitch joint's origin, the ankle centre the ankle pitch
        joint's, the knee the knee joint's (``l_``/``r_`` joint names of the hrp4 family);
        the leg's reach is the hip-ankle distance at a knee bend of :data:`MIN_KNEE`.
        """
        model = rmodel.model
        data = model.createData()
        q = rmodel.q_nominal
        pin.framesForwardKinematics(model, data, q)
        com = pin.centerOfMass(model, data, q)
        base = data.oMi[1].rotation  # the floating base (upright, yaw 0 in q_nominal)
        hips, lengths, ankles = [], [], []
        for side, sole in (("l", rmodel.left_sole), ("r", rmodel.right_sole)):
            hip, knee, ankle = (data.oMi[model.getJointId(f"{side}_{name}")].translation
                                for name in ("hip_p", "knee", "ankle_p"))
            hips.append(base.T @ (hip - com))
            thigh, shank = np.linalg.norm(knee - hip), np.linalg.norm(ankle - knee)
            lengths.append(np.sqrt(thigh ** 2 + shank ** 2
                                   + 2.0 * thigh * shank * np.cos(MIN_KNEE)))
            placement = data.oMf[sole]
            ankles.append(placement.rotation.T @ (ankle - placement.translation))
        return cls(hip=np.array(hips), length=float(min(lengths)),
                   ankle=np.mean(ankles, axis=0),
                   half_length=0.5 * float(rmodel.robot.foot_size[0]))

    def ankle_positions(self, sole: np.ndarray, angles: np.ndarray) -> np.ndarray:
        """Ankle centres of a sole rolled about its toe edge by each angle [m].

        Args:
            sole: (4,) sole pose on the ground (x, y, z, yaw) [m, rad].
            angles: (m,) heel-lift angles [rad].

        Returns:
            (m, 3) world ankle positions.
        """
        c, s = np.cos(sole[3]), np.sin(sole[3])
        toe = np.array([sole[0] + c * self.half_length, sole[1] + s * self.half_length,
                        sole[2]])
        x, y, z = self.ankle[0] - self.half_length, self.ankle[1], self.ankle[2]
        ca, sa = np.cos(angles), np.sin(angles)
        lx, lz = ca * x + sa * z, -sa * x + ca * z  # about the toe edge (its y axis)
        return toe + np.stack([c * lx - s * y, s * lx + c * y, lz], axis=1)


def climb_heel_lift(support: np.ndarray, left: np.ndarray, right: np.ndarray,
                    com: np.ndarray, reach: LegReach, max_pitch: float,
                    fade: float = 0.25) -> np.ndarray:
    """Heel lift of each sole before every climbing swing, sized from the reach [rad].

    Args:
        support: (T,) support codes of the reference.
        left: (T, 4) left sole reference (x, y, z, yaw) [m, rad].
        right: (T, 4) right sole reference.
        com: (T, 3) CoM reference [m].
        reach: The leg geometry.
        max_pitch: Largest heel lift [rad]; 0: off.
        fade: Fraction of the swing over which the sole returns flat.

    Returns:
        (T, 2) pitch of the left and right soles (positive: heel up, about the toe edge);
        nonzero only in the double support before a swing whose foot starts lower than
        the other (and early in that swing), and only where the flat sole is out of reach.
    """
    n = len(support)
    out = np.zeros((n, 2))
    if max_pitch <= 0.0:
        return out
    angles = np.linspace(0.0, max_pitch, _ANGLES)
    limit = reach.length
    poses = (left, right)
    for k, end, swing_end, trail in pre_swing_phases(support):
        back, front = poses[trail][end], poses[1 - trail][end]
        if back[2] < front[2]:
            ankles = reach.ankle_positions(back, angles)
            lift = 0.0
            for t in range(k, end + 1):
                yaw = 0.5 * (left[t, 3] + right[t, 3])
                c, s = np.cos(yaw), np.sin(yaw)
                h = reach.hip[trail]
                hip = com[t] + np.array([c * h[0] - s * h[1], s * h[0] + c * h[1], h[2]])
                far = np.linalg.norm(ankles - hip, axis=1) > limit
                need = max_pitch if far.all() else float(angles[np.argmin(far)])
                lift = max(lift, need)  # the heel does not come down again
                out[t, trail] = lift
            fade_in_swing(out[:, trail], end, swing_end, lift, fade)
    return out
