"""Kinematic controller (paper Fig. 2): CoM and feet references to joint commands.

Each tick solves one weighted damped least squares problem on the Pinocchio model (the
normal equations of :func:`stairkit.robot.kinematics.solve_dls`, assembled in place into
preallocated rows) over the tasks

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

import math

import numpy as np
import pinocchio as pin

from stairkit.control.compliance_apply import (
    add_offset_rates,
    add_stance_rates,
    make_compliance,
    offset_target,
    update_from_ground,
)
from stairkit.control.dls import dls_step
from stairkit.control.leg_reach import LegReach
from stairkit.control.options import ControllerOptions
from stairkit.control.reference import SUPPORT_LEFT, SUPPORT_RIGHT, WalkReference
from stairkit.control.rooted_solve import RootedSolver, contact_roots
from stairkit.control.sole_targets import SoleTargets
from stairkit.control.swing import toe_offset
from stairkit.errors import ControlError
from stairkit.robot.kinematics import Task, clamp_joints, yaw_rotation
from stairkit.robot.model import RobotModel
from stairkit.robot.stance import mean_yaw

__all__ = ["ControllerOptions", "KinematicController"]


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
        self._stance_scale = float(np.sqrt(self.options.stance_weight))
        self._closed_loop = self.options.feedback
        reach = LegReach.from_model(rmodel) if self.options.climb_heel_lift else None
        self._targets = SoleTargets(reference, self.options, reach)
        self._held_yaw = np.zeros(2)  # commanded yaw of each sole at its touchdown [rad]
        self._in_contact, self._toe = self._targets.in_contact, self._targets.toe
        self._measured_soles: np.ndarray | None = None
        self._measured_yaws = np.zeros(2)
        self._measured_rotations = np.tile(np.eye(3), (2, 1, 1))
        self._measured_com: np.ndarray | None = None
        self._measured_zmp: np.ndarray | None = None
        self._zmp_error = np.zeros(2)
        # Each sole's contact as the controller treats it: the reference's, except that a
        # sole the reference puts down is treated as swinging until it bears weight
        # (``loaded`` of :meth:`step`; late touchdowns).
        self._landed = np.ones(2, dtype=bool)
        self._touchdown = np.ones(2, dtype=bool)  # landed at this tick
        margin = self.options.limit_margin
        self._lower = rmodel.lower + margin
        self._upper = rmodel.upper - margin
        # Preallocated per-tick buffers: the stacked rows of the CoM (3), soles (2 x 6),
        # torso, pelvis and head (3 each) tasks, scaled by the square roots of their
        # weights; the posture task is diagonal and kept apart.
        nv = self.model.nv
        self._soles = (rmodel.left_sole, rmodel.right_sole)
        self._half_length = 0.5 * float(rmodel.robot.foot_size[0])
        # Force-level compliance of the soles on the ground (closed loop only;
        # control/compliance_apply.py).
        self._compliance = make_compliance(self.options, rmodel.robot.foot_size, self.dt)
        self._rows = np.zeros((24, nv))
        # Contact-consistent step (closed loop, ``options.contact_root``;
        # control/rooted_solve.py): the raw LOCAL_WORLD_ALIGNED Jacobian of each sole and
        # the soles held as the kinematic root.
        self._sole_jac = np.zeros((2, 6, nv))
        self._roots: tuple[int, ...] = ()
        self._loaded: np.ndarray | None = None
        self._rooted = RootedSolver(nv, rmodel.v_index, self._half_length)
        self._rhs = np.zeros(24)
        self._hessian = np.zeros((nv, nv))
        self._shift = np.zeros(3)
        self._q_eval = np.zeros(self.model.nq)
        self._sqrt_w = np.sqrt([w.com, w.feet, w.torso, w.head])
        self._com_vertical = float(np.sqrt(self.options.com_vertical))
        self._damping = float(w.damping)
        self._posture_w = np.where(self._arm_rows, w.posture_arms, w.posture).astype(float)
        self._posture_rhs = np.zeros(len(rmodel.q_index))
        c, s = np.cos(self.options.head_pitch), np.sin(self.options.head_pitch)
        self._pitch = np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])

    def _set_reference(self, reference: WalkReference) -> None:
        self.reference = reference
        self._targets.set_reference(reference)
        self._in_contact, self._toe = self._targets.in_contact, self._targets.toe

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

    def _measure(self, q_measured: np.ndarray) -> None:
        """Kinematics of the measured configuration, once per tick (``_anchor_data``)."""
        model, data = self.model, self._anchor_data
        self._measured_com = pin.centerOfMass(model, data, q_measured).copy()
        pin.updateFramePlacements(model, data)
        soles = self._measured_soles
        if soles is None:
            soles = self._measured_soles = np.empty((2, 3))
        for foot, frame in enumerate(self._soles):
            placement = data.oMf[frame]
            soles[foot] = placement.translation
            rot = placement.rotation
            self._measured_yaws[foot] = np.arctan2(rot[1, 0], rot[0, 0])
            self._measured_rotations[foot] = rot

    def _evaluation_configuration(self, k: int, q_measured: np.ndarray | None) -> np.ndarray:
        """Commanded joints at the measured base pose (the anchoring shift not yet applied).

        The base orientation is the measured one; :meth:`_kinematics` then shifts its
        position so that the soles in contact, placed by the commanded joints, sit where the
        measured configuration puts them (servo compliance then does not show up as a
        support foot error).
        """
        q = self._q_eval
        q[:] = self.q_cmd
        if q_measured is None or not self.options.feedback:
            return q
        q[:7] = q_measured[:7]
        beta = self.options.joint_feedback
        if beta > 0.0:
            idx = self.rmodel.q_index
            q[idx] = (1.0 - beta) * self.q_cmd[idx] + beta * q_measured[idx]
        return q

    def _kinematics(self, k: int, q: np.ndarray, anchored: bool) -> None:
        """Joint Jacobians, frames and CoM of ``q``; the anchoring shift into ``_shift``.

        Translating the base moves every frame and the CoM by the same vector and leaves
        every Jacobian unchanged, so the kinematics are computed once, before the shift:
        positions read from ``data`` get :attr:`_shift` added (:meth:`frame_position`).
        """
        model, data = self.model, self.data
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        pin.jacobianCenterOfMass(model, data, False)
        shift = self._shift
        shift[:] = 0.0
        self._roots = ()
        if not anchored or self._measured_soles is None:
            return
        support = int(self.reference.support[k])
        feet = (0, 1) if support not in (SUPPORT_LEFT, SUPPORT_RIGHT) else (
            (0,) if support == SUPPORT_LEFT else (1,))
        if len(feet) == 2 and self._landed.any() and not self._landed.all():
            feet = (0,) if self._landed[0] else (1,)  # a late sole is not on the ground yet
        for foot in feet:
            shift += self._measured_soles[foot] - data.oMf[self._soles[foot]].translation
        shift /= len(feet)
        if self.options.contact_root:
            k1 = min(k + 1, len(self.reference) - 1)
            self._roots = contact_roots(feet, self._toe[k], self._toe[k1], self._loaded)

    def frame_position(self, frame: int) -> np.ndarray:
        """World position of a frame at the tick's evaluation configuration [m]."""
        return self.data.oMf[frame].translation + self._shift

    def _foot_target(self, k: int, foot: int) -> tuple[np.ndarray, np.ndarray]:
        """Sole target pose (x, y, z, yaw) at ticks ``k`` and ``k + 1`` (:class:`SoleTargets`)."""
        return self._targets.target(k, foot, self._measured_soles)

    def head_rotation(self, k: int, upright: np.ndarray) -> np.ndarray:
        """Wanted head-camera orientation at tick ``k``: the feet's yaw, pitched down.

        Subclasses aim the camera elsewhere (:class:`stairkit.sim.gaze.GazeController`).

        Args:
            k: Tick index.
            upright: (3, 3) yaw rotation of the feet (the torso's wanted orientation).
        """
        return upright @ self._pitch

    def _assemble(self, k: int, q: np.ndarray) -> None:
        """Fill the stacked task rows ``_rows``/``_rhs`` and the posture diagonal of tick ``k``.

        Each row block is a task's Jacobian and error scaled by the square root of its
        weight (so that ``A^T A`` and ``A^T b`` are the weighted sums of the DLS normal
        equations). Each error is the change wanted over one tick: the reference's own
        change (feedforward) plus a fraction ``gain * dt`` of the current error
        (feedback). In closed loop, a sole in contact keeps its horizontal position and
        yaw (it is on the ground where it landed; only its height and tilt are corrected).
        Requires :meth:`_kinematics` at ``q``.
        """
        k1 = min(k + 1, len(self.reference) - 1)
        self._com_rows(k)
        for foot in range(2):
            self._sole_rows(k, k1, foot)
        self._upright_rows(k, k1)
        # Posture (diagonal): pull toward the nominal posture, arms more.
        idx = self.rmodel.q_index
        self._posture_rhs[:] = self._posture_w * (self._alpha * (self.rmodel.q_nominal[idx]
                                                                 - q[idx]))

    def _com_rows(self, k: int) -> None:
        """Rows 0..2: the CoM task, with the stabilizer's feedback in closed loop."""
        ref, data = self.reference, self.data
        rows, rhs, sw = self._rows, self._rhs, self._sqrt_w
        a = self._alpha
        com_now = data.com[0] + self._shift
        com_err = a * (ref.com[k] - com_now) + ref.com_vel[k] * self.dt
        if self._closed_loop and self._measured_com is not None:
            # Stabilizer (Kajita et al. 2010): track the measured CoM, and move the CoM
            # along the measured ZMP error so that the ZMP returns to its reference.
            o = self.options
            com_err[:2] += o.com_feedback * a * (com_now[:2] - self._measured_com[:2])
            if self._measured_zmp is not None:
                # First-order low-pass: the centre of pressure jumps at each touchdown.
                blend = min(1.0, self.dt / max(o.zmp_filter, 1e-9))
                self._zmp_error += blend * (self._measured_zmp[:2] - ref.zmp[k, :2]
                                            - self._zmp_error)
                com_err[:2] += o.zmp_feedback * self.dt * self._zmp_error
        rows[0:3] = data.Jcom
        rows[0:3] *= sw[0]
        rhs[0:3] = com_err
        rhs[0:3] *= sw[0]
        if self._com_vertical != 1.0:
            rows[2] *= self._com_vertical
            rhs[2] *= self._com_vertical

    def _sole_rows(self, k: int, k1: int, foot: int) -> None:
        """Rows 3 + 6 foot .. 8 + 6 foot: the sole pose task of ``foot`` at tick ``k``."""
        model, data = self.model, self.data
        a, shift = self._alpha, self._shift
        lwa = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        frame = self._soles[foot]
        now, nxt = self._foot_target(k, foot)
        r0 = 3 + 6 * foot
        current = data.oMf[frame]
        rot = current.rotation
        err = self._rhs[r0:r0 + 6]
        target = yaw_rotation(float(now[3]))
        toe, toe_next = self._toe[k, foot], self._toe[k1, foot]
        if toe != 0.0 or toe_next != 0.0:
            # Heel lifted: the sole rolls about its toe edge (pitch about its y axis).
            now[:3] += toe_offset(float(now[3]), toe, self._half_length)
            nxt[:3] += toe_offset(float(nxt[3]), toe_next, self._half_length)
            c, s = math.cos(toe), math.sin(toe)
            target = target @ np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
        comply = self._compliance if self._closed_loop else None
        if comply is not None:
            # Force control of the soles (control/compliance_apply.py): the offsets to
            # the targets, and this tick's change of them as feedforward.
            target = offset_target(comply, foot, now, nxt, target)
        err[:3] = a * (now[:3] - (current.translation + shift)) + (nxt[:3] - now[:3])
        if comply is not None:
            add_offset_rates(comply, foot, err)
        err[3:] = a * (rot @ pin.log3(rot.T @ target))
        turn = float(nxt[3] - now[3])
        err[5] += math.atan2(math.sin(turn), math.cos(turn))
        if toe != toe_next:
            err[3:5] += (toe_next - toe) * target[:2, 1]
        block = self._rows[r0:r0 + 6]
        block[:] = pin.getFrameJacobian(model, data, frame, lwa)
        self._sole_jac[foot] = block
        if self._closed_loop and self._in_contact[k, foot] and self._landed[foot]:
            # (A heel lifting about the toe edge moves the centre forward: that
            # change only, so the toe edge stays where it is.)
            err[0:2] = nxt[:2] - now[:2] if toe != toe_next else 0.0
            if comply is not None:
                add_stance_rates(comply, foot, err, self._stance_scale)
            err[5] = 0.0
            yaw_now = math.atan2(rot[1, 0], rot[0, 0])
            if self._touchdown[foot]:
                self._held_yaw[foot] = yaw_now  # touchdown: latch the yaw
            if self._toe[k, 1 - foot] != 0.0:
                # While the other heel lifts (toe-off after a long step down), back to
                # the yaw of the touchdown: the trailing leg on its limits otherwise
                # turned this loaded sole by up to 0.12 rad (building_stairs).
                turn = self._held_yaw[foot] - yaw_now
                err[5] = a * math.atan2(math.sin(turn), math.cos(turn))
            # On the ground: no horizontal or yaw motion of the commanded sole, stiffly.
            block[0:2] *= self._stance_scale
            block[5] *= self._stance_scale
        elif self._closed_loop and self._measured_soles is not None:
            # Swing: the servos lag; correct the measured sole position as well.
            err[:3] += self.options.swing_feedback * a * (now[:3]
                                                          - self._measured_soles[foot])
        block *= self._sqrt_w[1]
        err *= self._sqrt_w[1]

    def _upright_rows(self, k: int, k1: int) -> None:
        """Rows 15..23: torso and pelvis upright with the feet's yaw, the head camera."""
        ref, model, data = self.reference, self.model, self.data
        rows, rhs, sw = self._rows, self._rhs, self._sqrt_w
        a = self._alpha
        lwa = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        yaw = mean_yaw(float(ref.left[k1, 3]), float(ref.right[k1, 3]))
        upright = yaw_rotation(yaw)
        for r0, frame, target, weight in (
                (15, self._torso, upright, sw[2]), (18, self._pelvis, upright, sw[2]),
                (21, self.rmodel.camera, self.head_rotation(k, upright), sw[3])):
            rot = data.oMf[frame].rotation
            rhs[r0:r0 + 3] = (weight * a) * (rot @ pin.log3(rot.T @ target))
            rows[r0:r0 + 3] = pin.getFrameJacobian(model, data, frame, lwa)[3:]
            rows[r0:r0 + 3] *= weight

    def tasks(self, k: int, q: np.ndarray) -> list[Task]:
        """The tasks of tick ``k`` at configuration ``q`` (for inspection; kinematics here).

        The same numbers as the control step solves (:meth:`_assemble`), one
        :class:`~stairkit.robot.kinematics.Task` per block: CoM, left sole, right sole,
        torso, pelvis, head camera, posture. ``q`` is taken as already anchored.
        """
        self._kinematics(k, q, anchored=False)
        self._assemble(k, q)
        w = self.rmodel.control.weights
        out = []
        for (r0, r1), weight in zip(((0, 3), (3, 9), (9, 15), (15, 18), (18, 21), (21, 24)),
                                    (w.com, w.feet, w.feet, w.torso, w.torso, w.head)):
            scale = float(np.sqrt(weight))
            out.append(Task(self._rhs[r0:r1] / scale, self._rows[r0:r1] / scale, weight))
        n = len(self.rmodel.q_index)
        jac = np.zeros((n, self.model.nv))
        jac[np.arange(n), self.rmodel.v_index] = np.sqrt(self._posture_w / w.posture)
        out.append(Task(self._posture_rhs / np.sqrt(self._posture_w * w.posture), jac,
                        w.posture))
        return out

    def _solve(self) -> np.ndarray:
        """The weighted DLS step of the assembled rows (:func:`dls_step`).

        With soles on the ground in closed loop (``options.contact_root``), the rooted
        step (:class:`~stairkit.control.rooted_solve.RootedSolver`) instead.
        """
        if self._roots:
            return self._rooted.solve(self._rows, self._rhs, self._sole_jac, self._roots,
                                      self._damping, self._posture_w, self._posture_rhs)
        return dls_step(self._rows, self._rhs, self._hessian, self._damping,
                        self.rmodel.v_index, self._posture_w, self._posture_rhs)

    def _latch_swing_offsets(self, k: int) -> None:
        """At lift-off, store where each lifted sole really is (after :meth:`_measure`)."""
        if self._closed_loop and self._measured_soles is not None:
            self._targets.latch(k, self._measured_soles, self._measured_yaws)

    def _update_landed(self, k: int, loaded: np.ndarray | None) -> None:
        """Which soles the reference puts down are on the ground (see ``_landed``)."""
        for foot in range(2):
            was = bool(self._landed[foot])
            if not self._in_contact[k, foot]:
                self._landed[foot] = False
            elif loaded is None or loaded[foot]:
                self._landed[foot] = True
            self._touchdown[foot] = bool(self._landed[foot]) and (not was or k == 0)

    def _update_compliance(self, k: int, loaded: np.ndarray | None,
                           foot_force: np.ndarray, foot_cop: np.ndarray) -> None:
        """The soles' compliance offsets of tick ``k`` (after :meth:`_measure`)."""
        comply, soles = self._compliance, self._measured_soles
        if comply is None or soles is None:
            return
        update_from_ground(comply, self.reference, k, self._in_contact, self._landed,
                           self._toe, loaded, soles, self._measured_yaws,
                           self._measured_rotations, foot_force, foot_cop)

    def step(self, k: int, q_measured: np.ndarray | None = None,
             zmp_measured: np.ndarray | None = None,
             loaded: np.ndarray | None = None, foot_force: np.ndarray | None = None,
             foot_cop: np.ndarray | None = None) -> np.ndarray:
        """One control tick: update and return the commanded configuration.

        Args:
            k: Tick index into the reference (time ``reference.time[k]``).
            q_measured: Measured Pinocchio configuration (base pose from localization,
                joints from the encoders); ``None`` for open loop.
            zmp_measured: Measured ZMP (centre of pressure of the contact forces) [m].
            loaded: (2,) bool, each sole bearing weight (left, right), or ``None``. A sole
                the reference puts down but that bears no weight yet (a late touchdown)
                keeps tracking its footstep like a swing sole, and the base is not
                anchored on it (measured on ``building_stairs``: a step-down sole held 3 cm
                up by the descent hold reached the touchdown tick 7 cm above its tread,
                was then held still horizontally as if it stood, drifted 22 cm forward
                in the air and turned the support sole by 0.6 rad through the anchoring).
            foot_force: (2, 3) measured ground force on each sole, world [N] (the
                compliance of ``options.compliance``; ignored without it).
            foot_cop: (2, 3) each sole's measured centre of pressure, world [m].

        Returns:
            The commanded Pinocchio configuration after the tick (its joints are the
            servo set points; its base is the predicted base pose).

        Raises:
            ControlError: If the solution is not finite.
        """
        closed = q_measured is not None and self._closed_loop
        self._loaded = loaded
        self._update_landed(k, loaded if closed and self.options.late_touchdown else None)
        if q_measured is not None and closed:
            self._measure(q_measured)
            self._latch_swing_offsets(k)
            self._measured_zmp = zmp_measured
            if foot_force is not None and foot_cop is not None:
                self._update_compliance(k, loaded, foot_force, foot_cop)
        q_eval = self._evaluation_configuration(k, q_measured)
        self._kinematics(k, q_eval, anchored=closed)
        self._assemble(k, q_eval)
        dv = self._solve()
        if not math.isfinite(float(dv @ dv)):
            raise ControlError(f"t = {self.reference.time[k]:.2f} s: inverse kinematics "
                               "produced a non-finite step")
        q_eval[:3] += self._shift
        q_next = pin.integrate(self.model, q_eval, dv)
        # Joints integrate from the command (servo set points), the base from q_eval.
        idx = self.rmodel.q_index
        q_next[idx] = self.q_cmd[idx] + (q_next[idx] - q_eval[idx])
        self.q_cmd = clamp_joints(q_next, idx, self._lower, self._upper)
        return self.q_cmd

    def joint_command(self) -> np.ndarray:
        """Servo set points of the actuated joints (Pinocchio order) [rad]."""
        return self.q_cmd[self.rmodel.q_index].copy()
