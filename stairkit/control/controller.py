"""Kinematic controller (paper Fig. 2): CoM and feet references to joint commands.

Each tick solves one weighted damped least squares problem on the Pinocchio model
(:func:`stairkit.robot.kinematics.solve_dls`) over the tasks

* CoM position (IS-MPC reference, velocity feedforward plus error feedback),
* both sole poses (the support foot on its footstep, the swing foot on its trajectory),
* pelvis and torso upright with the yaw of the feet,
* head camera looking ahead (yaw of the feet, pitched down by ``head_pitch``),
* a small pull toward the nominal posture (arms, redundancy),

and integrates the step into the commanded configuration, clipped to the joint limits.

Feedback (``docs/simulation.md``): the task errors are evaluated on the commanded joints
placed at the *measured* base pose (the localization estimate of §3.4; ground truth in
simulation, optional noise added by the caller), shifted so the soles in contact sit where
they are measured; swing soles correct their measured lag; the measured centre of pressure
moves the CoM (stabilizer). With ``feedback`` off the controller is open loop (pure
kinematic preview).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from stairkit.control.reference import SUPPORT_LEFT, SUPPORT_RIGHT, WalkReference
from stairkit.control.swing import bump, descent_hold, smoothstep, swing_progress
from stairkit.errors import ControlError
from stairkit.robot.control_params import ControlParams
from stairkit.robot.kinematics import (
    Task,
    clamp_joints,
    com_task,
    orientation_task,
    pose_from_footstep,
    pose_task,
    posture_task,
    solve_dls,
    yaw_rotation,
)
from stairkit.robot.model import RobotModel
from stairkit.robot.stance import mean_yaw

__all__ = ["ControllerOptions", "KinematicController"]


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
    """

    feedback: bool = True
    joint_feedback: float = 0.0
    head_pitch: float = 0.35
    limit_margin: float = 0.01
    swing_feedback: float = 1.0
    com_feedback: float = 0.0
    zmp_feedback: float = 5.0
    zmp_filter: float = 0.1
    swing_clearance: float = 0.0

    @classmethod
    def from_control(cls, control: ControlParams, feedback: bool = True) -> ControllerOptions:
        """Options with the gains of the robot's ``control.feedback`` section."""
        f = control.feedback
        return cls(feedback=feedback, head_pitch=f.head_pitch, swing_feedback=f.swing_gain,
                   com_feedback=f.com_gain, zmp_feedback=f.zmp_gain,
                   zmp_filter=f.zmp_filter, swing_clearance=f.swing_clearance)


_ARM_PREFIXES = ("shoulder", "elbow")


class KinematicController:
    """Tracks a :class:`WalkReference` with the whole body.

    Args:
        rmodel: The robot model.
        reference: The walk reference.
        q_start: Initial Pinocchio configuration (the start stance).
        options: Run-time options.
    """

    def __init__(self, rmodel: RobotModel, reference: WalkReference, q_start: np.ndarray,
                 options: ControllerOptions | None = None) -> None:
        self.rmodel = rmodel
        self.reference = reference
        self.options = options or ControllerOptions.from_control(rmodel.control)
        self.model = rmodel.model
        self.data = self.model.createData()
        self._anchor_data = self.model.createData()
        self.q_cmd = np.array(q_start, dtype=np.float64)
        self.dt = reference.period
        w = rmodel.control.weights
        self._alpha = min(1.0, w.gain * self.dt)  # error fraction corrected per tick
        self._torso = self.model.getFrameId(rmodel.torso_link)
        self._pelvis = self.model.getFrameId(rmodel.base_link)
        self._arm_rows = np.array([name.startswith(_ARM_PREFIXES) or "_shoulder" in name
                                   or "_elbow" in name for name in rmodel.joint_names])
        self._arm_scale = float(np.sqrt(w.posture_arms / w.posture))
        self._closed_loop = self.options.feedback
        self._set_reference(reference)
        self._swing_offset = np.zeros((2, 4))
        self._measured_soles: np.ndarray | None = None
        self._measured_com: np.ndarray | None = None
        self._measured_zmp: np.ndarray | None = None
        self._zmp_error = np.zeros(2)
        margin = self.options.limit_margin
        self._lower = rmodel.lower + margin
        self._upper = rmodel.upper - margin

    def _set_reference(self, reference: WalkReference) -> None:
        self.reference = reference
        self._in_contact = np.stack([reference.support != SUPPORT_RIGHT,
                                     reference.support != SUPPORT_LEFT], axis=1)
        self._progress = swing_progress(reference.support)

    def extend(self, reference: WalkReference) -> None:
        """Continue with ``reference`` appended (see :meth:`WalkReference.then`).

        The controller's state (commanded configuration, swing offsets, filtered ZMP
        error) carries over. Append at a phase boundary, or at least before the phase in
        progress ends, so that the swing progress of the running step stays right.
        """
        self._set_reference(self.reference.then(reference))

    def set_com_reference(self, k: int, com: np.ndarray, com_vel: np.ndarray) -> None:
        """Replace the CoM reference of tick ``k`` (closed-loop IS-MPC re-solved per tick).

        Args:
            k: Tick index.
            com: (3,) CoM position reference [m].
            com_vel: (3,) CoM velocity reference [m/s].
        """
        self.reference.com[k] = com
        self.reference.com_vel[k] = com_vel

    def _evaluation_configuration(self, k: int, q_measured: np.ndarray | None) -> np.ndarray:
        """Commanded joints at the measured base pose, anchored at the feet in contact.

        The base orientation is the measured one; its position is shifted so that the soles
        in contact, placed by the commanded joints, sit where the measured configuration
        puts them (servo compliance then does not show up as a support foot error).
        """
        if q_measured is None or not self.options.feedback:
            return self.q_cmd.copy()
        q = self.q_cmd.copy()
        q[:7] = q_measured[:7]
        beta = self.options.joint_feedback
        idx = self.rmodel.q_index
        if beta > 0.0:
            q[idx] = (1.0 - beta) * self.q_cmd[idx] + beta * q_measured[idx]
        support = int(self.reference.support[k])
        feet = [self.rmodel.left_sole, self.rmodel.right_sole]
        if support == SUPPORT_LEFT:
            feet = feet[:1]
        elif support == SUPPORT_RIGHT:
            feet = feet[1:]
        model, data = self.model, self._anchor_data
        pin.framesForwardKinematics(model, data, q_measured)
        measured = sum(data.oMf[f].translation for f in feet)
        pin.framesForwardKinematics(model, data, q)
        evaluated = sum(data.oMf[f].translation for f in feet)
        q[:3] += (measured - evaluated) / len(feet)
        return q

    def _foot_target(self, k: int, foot: int) -> tuple[np.ndarray, np.ndarray]:
        """Sole target pose (x, y, z, yaw) at ticks ``k`` and ``k + 1``.

        A swing starts from where the foot really is: the lift-off offset to the plan
        fades out over the swing (smoothstep), so the foot lands on the planned footstep.
        """
        ref = self.reference
        poses = ref.left if foot == 0 else ref.right
        k1 = min(k + 1, len(ref) - 1)
        now, nxt = poses[k].copy(), poses[k1].copy()
        if not self._in_contact[k, foot]:
            offset = self._swing_offset[foot]
            now += offset * (1.0 - smoothstep(self._progress[k]))
            nxt += offset * (1.0 - smoothstep(self._progress[k1]))
            lift = self.options.swing_clearance
            now[2] += lift * bump(self._progress[k])
            nxt[2] += lift * bump(self._progress[k1]) if not self._in_contact[k1, foot] else 0.0
            hold = self._descent_hold(k, foot, offset)
            if hold > now[2]:
                now[2] = nxt[2] = hold
        return now, nxt

    def _descent_hold(self, k: int, foot: int, offset: np.ndarray) -> float:
        """:func:`~stairkit.control.swing.descent_hold` of the sole swinging at tick ``k``."""
        step = int(self.reference.step[k])
        if self._measured_soles is None or not (0 <= step < len(self.reference.swings)):
            return -np.inf
        return descent_hold(self.reference.swings[step], float(self._progress[k]),
                            self._measured_soles[foot, :2], offset[:2])

    def tasks(self, k: int, q: np.ndarray) -> list[Task]:
        """The tasks of tick ``k`` at configuration ``q`` (kinematics updated here).

        Each error is the change wanted over one tick: the reference's own change
        (feedforward) plus a fraction ``gain * dt`` of the current error (feedback). In
        closed loop, a sole in contact keeps its horizontal position and yaw (it is on the
        ground where it landed; only its height and tilt are corrected).
        """
        ref, model, data, w = self.reference, self.model, self.data, self.rmodel.control.weights
        k1 = min(k + 1, len(ref) - 1)
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        a = self._alpha
        com = com_task(model, data, q, ref.com[k], w.com, gain=a,
                       feedforward=ref.com_vel[k] * self.dt)
        if self._closed_loop and self._measured_com is not None:
            # Stabilizer (Kajita et al. 2010): track the measured CoM, and move the CoM
            # along the measured ZMP error so that the ZMP returns to its reference.
            o = self.options
            com.error[:2] += o.com_feedback * a * (data.com[0][:2] - self._measured_com[:2])
            if self._measured_zmp is not None:
                # First-order low-pass: the centre of pressure jumps at each touchdown.
                blend = min(1.0, self.dt / max(o.zmp_filter, 1e-9))
                self._zmp_error += blend * (self._measured_zmp[:2] - ref.zmp[k, :2]
                                            - self._zmp_error)
                com.error[:2] += o.zmp_feedback * self.dt * self._zmp_error
        tasks = [com]
        for foot, frame in enumerate((self.rmodel.left_sole, self.rmodel.right_sole)):
            pose_now, pose_next = self._foot_target(k, foot)
            now, nxt = pose_from_footstep(pose_now), pose_from_footstep(pose_next)
            ff = np.zeros(6)
            ff[:3] = nxt.translation - now.translation
            ff[3:] = now.rotation @ pin.log3(now.rotation.T @ nxt.rotation)
            task = pose_task(model, data, frame, now, w.feet, gain=a, feedforward=ff)
            if self._closed_loop and self._in_contact[k, foot]:
                task.error[[0, 1, 5]] = 0.0
            elif self._closed_loop and self._measured_soles is not None:
                # Swing: the servos lag; correct the measured sole position as well.
                lag = now.translation - self._measured_soles[foot]
                task.error[:3] += self.options.swing_feedback * a * lag
            tasks.append(task)
        yaw = mean_yaw(float(ref.left[k1, 3]), float(ref.right[k1, 3]))
        upright = yaw_rotation(yaw)
        tasks.append(orientation_task(model, data, self._torso, upright, w.torso, gain=a))
        tasks.append(orientation_task(model, data, self._pelvis, upright, w.torso, gain=a))
        pitch = self.options.head_pitch
        c, s = np.cos(pitch), np.sin(pitch)
        look = upright @ np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
        tasks.append(orientation_task(model, data, self.rmodel.camera, look, w.head, gain=a))
        posture = posture_task(q, self.rmodel.q_nominal, self.rmodel.q_index,
                               self.rmodel.v_index, model.nv, w.posture, gain=a)
        posture.jacobian[self._arm_rows] *= self._arm_scale
        posture.error[self._arm_rows] *= self._arm_scale
        tasks.append(posture)
        return tasks

    def _latch_swing_offsets(self, k: int, q_measured: np.ndarray) -> None:
        """At lift-off, store where each lifted sole really is relative to the plan."""
        if k == 0 or not self._closed_loop:
            return
        for foot, frame in enumerate((self.rmodel.left_sole, self.rmodel.right_sole)):
            if self._in_contact[k - 1, foot] and not self._in_contact[k, foot]:
                pin.framesForwardKinematics(self.model, self._anchor_data, q_measured)
                placement = self._anchor_data.oMf[frame]
                planned = (self.reference.left if foot == 0 else self.reference.right)[k - 1]
                offset = np.zeros(4)
                offset[:3] = placement.translation - planned[:3]
                offset[2] = 0.0
                rot = placement.rotation
                actual_yaw = float(np.arctan2(rot[1, 0], rot[0, 0]))
                offset[3] = float(np.arctan2(np.sin(actual_yaw - planned[3]),
                                             np.cos(actual_yaw - planned[3])))
                self._swing_offset[foot] = offset

    def step(self, k: int, q_measured: np.ndarray | None = None,
             zmp_measured: np.ndarray | None = None) -> np.ndarray:
        """One control tick: update and return the commanded configuration.

        Args:
            k: Tick index into the reference (time ``reference.time[k]``).
            q_measured: Measured Pinocchio configuration (base pose from localization,
                joints from the encoders); ``None`` for open loop.
            zmp_measured: Measured ZMP (centre of pressure of the contact forces) [m].

        Returns:
            The commanded Pinocchio configuration after the tick (its joints are the
            servo set points; its base is the predicted base pose).

        Raises:
            ControlError: If the solution is not finite.
        """
        q_eval = self._evaluation_configuration(k, q_measured)
        if q_measured is not None and self._closed_loop:
            self._latch_swing_offsets(k, q_measured)
            pin.framesForwardKinematics(self.model, self._anchor_data, q_measured)
            self._measured_soles = np.array([
                self._anchor_data.oMf[self.rmodel.left_sole].translation,
                self._anchor_data.oMf[self.rmodel.right_sole].translation])
            self._measured_com = pin.centerOfMass(self.model, self._anchor_data, q_measured)
            self._measured_zmp = zmp_measured
        dv = solve_dls(self.tasks(k, q_eval), self.model.nv, self.rmodel.control.weights.damping)
        if not np.all(np.isfinite(dv)):
            raise ControlError(f"t = {self.reference.time[k]:.2f} s: inverse kinematics "
                               "produced a non-finite step")
        q_next = pin.integrate(self.model, q_eval, dv)
        # Joints integrate from the command (servo set points), the base from q_eval.
        idx = self.rmodel.q_index
        q_next[idx] = self.q_cmd[idx] + (q_next[idx] - q_eval[idx])
        self.q_cmd = clamp_joints(q_next, idx, self._lower, self._upper)
        return self.q_cmd

    def joint_command(self) -> np.ndarray:
        """Servo set points of the actuated joints (Pinocchio order) [rad]."""
        return self.q_cmd[self.rmodel.q_index].copy()
