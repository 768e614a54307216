"""Run-time options of the kinematic controller (:class:`ControllerOptions`).

The defaults are the robot file's (``control.feedback``, ``control.toe_off``: the key
tables of :mod:`stairkit.robot.control_params`), written once there;
:meth:`ControllerOptions.from_control` takes a robot's values.
"""

from __future__ import annotations

from dataclasses import dataclass

from stairkit.robot.control_params import (
    FEEDBACK_DEFAULTS,
    TOE_OFF_DEFAULTS,
    ComplianceParams,
    ControlParams,
)

__all__ = ["ControllerOptions"]


@dataclass(frozen=True)
class ControllerOptions:
    """Run-time options of the controller.

    Attributes:
        feedback: Use the measured base pose (closed loop) or not (open loop).
        joint_feedback: Weight in [0, 1] of the measured joints against the commanded
            ones when evaluating the task errors.
        head_pitch: Downward pitch of the head camera [rad] (looks at the ground ahead).
        limit_margin: Margin kept from every joint limit [rad].
        swing_feedback: Weight of the measured (rather than commanded) swing sole
            position error: makes up for the servo lag of the swing leg.
        com_feedback: Weight of the measured CoM error (makes up for servo compliance).
        zmp_feedback: Gain from the measured ZMP error to the CoM velocity [1/s].
        zmp_filter: Time constant of the low-pass filter on the ZMP error [s].
        swing_clearance: Extra apex added to every swing (servo lag margin) [m].
        stance_weight: Weight, relative to the feet task, of the horizontal and yaw rows of
            a sole in contact (held still; the other tasks push it less, see
            ``docs/simulation.md``, landing errors).
        com_vertical: Weight of the CoM task's vertical row relative to its horizontal
            rows. Where the legs cannot reach both the CoM height of the LIP and the
            footstep (a 0.16 m step down), the CoM height yields, not the foot.
        toe_off_pitch: Heel lift of the trailing sole in the double support after a long
            step down [rad] (:func:`~stairkit.control.swing.toe_off_pitch`); 0: off.
        toe_off_drop: Height of the trailing footstep above the leading one from which
            the heel lifts [m].
        toe_off_reach: Distance of the trailing footstep behind the leading one from
            which the heel lifts, along the trailing sole's x [m] (longer than hrp4's
            catalogue steps, 0.20 m: only hrp4-long's 0.30 m treads get it).
        late_touchdown: A sole the reference puts down is treated as swinging until it
            bears weight (``loaded`` of :meth:`KinematicController.step`).
        contact_root: Closed loop: the loaded soles on the ground are the kinematic root
            of the step, the base moving only as they imply (``docs/simulation.md``,
            contact-consistent IK). Off (the default): a free-floating base, whose motion
            the next measurement discards. Measured on building_stairs and the robust
            walks, the rooted step turns every whole-body attitude error into joint motion
            and falls on the climbs; kept as an option, not the default.
        climb_heel_lift: Before a climbing swing, the trailing heel lifts by the least
            angle (at most ``toe_off_pitch``) that brings its ankle within the leg's reach
            of the hip under the CoM reference (:func:`~stairkit.control.leg_reach.
            climb_heel_lift`); the robot file's ``control.toe_off.climb`` (hrp4-long: on
            since the sole force control, every building_stairs plan walks with it in both
            IS-MPC loops; ``docs/simulation.md``).
        compliance: Force-level compliance of the soles on the ground in closed loop
            (foot damping, force difference, horizontal admittance:
            :mod:`stairkit.control.compliance`); the robot file's ``control.compliance``.
    """

    feedback: bool = True
    joint_feedback: float = 0.0
    head_pitch: float = FEEDBACK_DEFAULTS["head_pitch"]
    limit_margin: float = 0.01
    swing_feedback: float = FEEDBACK_DEFAULTS["swing_gain"]
    com_feedback: float = FEEDBACK_DEFAULTS["com_gain"]
    zmp_feedback: float = FEEDBACK_DEFAULTS["zmp_gain"]
    zmp_filter: float = FEEDBACK_DEFAULTS["zmp_filter"]
    swing_clearance: float = FEEDBACK_DEFAULTS["swing_clearance"]
    com_vertical: float = 1.0
    stance_weight: float = 1.0
    toe_off_pitch: float = TOE_OFF_DEFAULTS["pitch"]
    toe_off_drop: float = TOE_OFF_DEFAULTS["drop"]
    toe_off_reach: float = TOE_OFF_DEFAULTS["reach"]
    late_touchdown: bool = True
    contact_root: bool = False
    climb_heel_lift: bool = False
    compliance: ComplianceParams = ComplianceParams()

    @classmethod
    def from_control(cls, control: ControlParams, feedback: bool = True,
                     closed_mpc: bool = False) -> ControllerOptions:
        """Options with the gains of the robot's ``control.feedback`` section.

        Args:
            control: The robot's control parameters.
            feedback: Closed loop on the measured robot (physics) or not.
            closed_mpc: IS-MPC is re-solved from the measured state every tick: the
                stabilizer's gain is ``zmp_gain * closed_zmp_scale``.
        """
        f = control.feedback
        zmp_gain = f.zmp_gain * (f.closed_zmp_scale if closed_mpc else 1.0)
        return cls(feedback=feedback, head_pitch=f.head_pitch, swing_feedback=f.swing_gain,
                   com_feedback=f.com_gain, zmp_feedback=zmp_gain,
                   zmp_filter=f.zmp_filter, swing_clearance=f.swing_clearance,
                   toe_off_pitch=control.toe_off.pitch, toe_off_drop=control.toe_off.drop,
                   toe_off_reach=control.toe_off.reach,
                   climb_heel_lift=control.toe_off.climb, compliance=control.compliance)
