"""Map configurations between Pinocchio and a MuJoCo model holding the robot.

Joints are matched by name (MuJoCo may order them differently, and the scene holds more
than the robot). Quaternions are converted (Pinocchio ``xyzw``, MuJoCo ``wxyz``), and the
free-flyer linear velocity is rotated (Pinocchio: base frame, MuJoCo: world frame).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from stairkit.errors import SimulationError
from stairkit.robot.model import FREEJOINT_NAME, RobotModel

__all__ = ["JointMap", "pin_quat_to_mj", "mj_quat_to_pin"]


def pin_quat_to_mj(quat_xyzw: np.ndarray) -> np.ndarray:
    """Pinocchio quaternion (x, y, z, w) to MuJoCo (w, x, y, z)."""
    return np.array([quat_xyzw[3], quat_xyzw[0], quat_xyzw[1], quat_xyzw[2]])


def mj_quat_to_pin(quat_wxyz: np.ndarray) -> np.ndarray:
    """MuJoCo quaternion (w, x, y, z) to Pinocchio (x, y, z, w)."""
    return np.array([quat_wxyz[1], quat_wxyz[2], quat_wxyz[3], quat_wxyz[0]])


@dataclass(frozen=True)
class JointMap:
    """Index maps between Pinocchio ``q``/``v`` and a MuJoCo model's ``qpos``/``qvel``.

    Attributes:
        free_qpos: qpos address of the robot's free joint.
        free_qvel: qvel address of the robot's free joint.
        qpos_index: qpos address of each actuated joint (Pinocchio order).
        qvel_index: qvel address of each actuated joint.
        actuator_index: Actuator id driving each actuated joint.
        pin_q_index: Pinocchio q index of each actuated joint.
        pin_v_index: Pinocchio v index of each actuated joint.
    """

    free_qpos: int
    free_qvel: int
    qpos_index: np.ndarray
    qvel_index: np.ndarray
    actuator_index: np.ndarray
    pin_q_index: np.ndarray
    pin_v_index: np.ndarray

    @classmethod
    def build(cls, mjmodel: mujoco.MjModel, rmodel: RobotModel, prefix: str = "") -> JointMap:
        """Match the robot's joints and servos in a MuJoCo model by name.

        Args:
            mjmodel: Compiled MuJoCo model (robot alone or a whole scene).
            rmodel: The robot's Pinocchio model.
            prefix: Name prefix used when the robot was attached.

        Raises:
            SimulationError: If a joint or actuator is missing.
        """
        def ident(kind: mujoco.mjtObj, name: str) -> int:
            i = mujoco.mj_name2id(mjmodel, kind, prefix + name)
            if i < 0:
                raise SimulationError(f"MuJoCo model: no {kind.name[6:].lower()} named "
                                      f"{prefix + name!r} (is the robot attached?)")
            return int(i)

        free = ident(mujoco.mjtObj.mjOBJ_JOINT, FREEJOINT_NAME)
        joints = [ident(mujoco.mjtObj.mjOBJ_JOINT, n) for n in rmodel.joint_names]
        acts = [ident(mujoco.mjtObj.mjOBJ_ACTUATOR, n) for n in rmodel.joint_names]
        return cls(
            free_qpos=int(mjmodel.jnt_qposadr[free]),
            free_qvel=int(mjmodel.jnt_dofadr[free]),
            qpos_index=np.asarray(mjmodel.jnt_qposadr[joints], dtype=np.intp),
            qvel_index=np.asarray(mjmodel.jnt_dofadr[joints], dtype=np.intp),
            actuator_index=np.asarray(acts, dtype=np.intp),
            pin_q_index=rmodel.q_index,
            pin_v_index=rmodel.v_index,
        )

    def to_mujoco(self, q_pin: np.ndarray, qpos: np.ndarray) -> np.ndarray:
        """Write a Pinocchio configuration into ``qpos`` (in place, also returned)."""
        a = self.free_qpos
        qpos[a:a + 3] = q_pin[:3]
        qpos[a + 3:a + 7] = pin_quat_to_mj(q_pin[3:7])
        qpos[self.qpos_index] = q_pin[self.pin_q_index]
        return qpos

    def from_mujoco(self, qpos: np.ndarray, nq: int) -> np.ndarray:
        """Pinocchio configuration (size ``nq``) of the robot in a MuJoCo ``qpos``."""
        q = np.zeros(nq)
        a = self.free_qpos
        q[:3] = qpos[a:a + 3]
        quat = mj_quat_to_pin(qpos[a + 3:a + 7])
        q[3:7] = quat / np.linalg.norm(quat)
        q[self.pin_q_index] = qpos[self.qpos_index]
        return q

    def velocity_from_mujoco(self, qvel: np.ndarray, q_pin: np.ndarray, nv: int) -> np.ndarray:
        """Pinocchio velocity (size ``nv``) from a MuJoCo ``qvel`` at configuration ``q_pin``."""
        import pinocchio as pin

        v = np.zeros(nv)
        a = self.free_qvel
        rot = pin.Quaternion(q_pin[6], q_pin[3], q_pin[4], q_pin[5]).toRotationMatrix()
        v[:3] = rot.T @ qvel[a:a + 3]
        v[3:6] = qvel[a + 3:a + 6]
        v[self.pin_v_index] = qvel[self.qvel_index]
        return v
