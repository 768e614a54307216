"""Task-space kinematics on the Pinocchio model: task errors, Jacobians, a weighted DLS step.

A *task* is a residual ``e`` (what should become zero) and its Jacobian ``J`` with respect
to the Pinocchio velocity ``v`` (free flyer first, in the base frame). One step of weighted
damped least squares solves

    min_dv  sum_i w_i |J_i dv - e_i|^2 + lambda |dv|^2

which is ``(sum_i w_i J_i^T J_i + lambda I) dv = sum_i w_i J_i^T e_i``. Used by the stance
solver (iterated to convergence) and by the kinematic controller (one step per tick).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

__all__ = [
    "Task",
    "pose_task",
    "orientation_task",
    "com_task",
    "posture_task",
    "solve_dls",
    "yaw_rotation",
    "pose_from_footstep",
    "clamp_joints",
]


@dataclass(frozen=True)
class Task:
    """A weighted residual with its Jacobian.

    Attributes:
        error: Residual e (m,) to drive to zero (desired minus current) [m or rad].
        jacobian: d(current)/dv (m, nv).
        weight: Scalar weight of the task.
    """

    error: np.ndarray
    jacobian: np.ndarray
    weight: float


def yaw_rotation(yaw: float) -> np.ndarray:
    """Rotation matrix of a yaw angle about +z [rad]."""
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def pose_from_footstep(pose: np.ndarray) -> pin.SE3:
    """Sole frame placement of a footstep ``(x, y, z, yaw)`` (flat sole, z up)."""
    return pin.SE3(yaw_rotation(float(pose[3])), np.asarray(pose[:3], dtype=np.float64))


def pose_task(model: pin.Model, data: pin.Data, frame: int, target: pin.SE3,
              weight: float, gain: float = 1.0, feedforward: np.ndarray | None = None) -> Task:
    """Full 6D placement task of a frame, in the world-aligned frame at the frame origin.

    Requires ``computeJointJacobians`` and ``updateFramePlacements`` on ``data``.

    Args:
        model: Pinocchio model.
        data: Its data, kinematics up to date.
        frame: Frame id.
        target: Desired placement in the world.
        weight: Task weight.
        gain: Multiplies the error (feedback gain times the step time).
        feedforward: Desired spatial velocity times the step time, (6,) (linear, angular).

    Returns:
        The task (error: position then rotation vector).
    """
    current = data.oMf[frame]
    error = np.empty(6)
    error[:3] = target.translation - current.translation
    error[3:] = current.rotation @ pin.log3(current.rotation.T @ target.rotation)
    error *= gain
    if feedforward is not None:
        error += feedforward
    jac = pin.getFrameJacobian(model, data, frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
    return Task(error, jac, weight)


def orientation_task(model: pin.Model, data: pin.Data, frame: int, target: np.ndarray,
                     weight: float, gain: float = 1.0, mask: np.ndarray | None = None) -> Task:
    """Orientation task of a frame (world-aligned rotation-vector error).

    Args:
        model: Pinocchio model.
        data: Its data, kinematics up to date.
        frame: Frame id.
        target: Desired rotation matrix (3, 3) in the world.
        weight: Task weight.
        gain: Multiplies the error.
        mask: Optional (3,) weights per world axis (for example ignore yaw).

    Returns:
        The task.
    """
    rot = data.oMf[frame].rotation
    error = gain * (rot @ pin.log3(rot.T @ target))
    jac = pin.getFrameJacobian(model, data, frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)[3:]
    if mask is not None:
        error = error * mask
        jac = jac * mask[:, None]
    return Task(error, jac, weight)


def com_task(model: pin.Model, data: pin.Data, q: np.ndarray, target: np.ndarray,
             weight: float, gain: float = 1.0, feedforward: np.ndarray | None = None) -> Task:
    """CoM position task (world frame). Computes the CoM Jacobian (and ``data.com[0]``)."""
    jac = pin.jacobianCenterOfMass(model, data, q, False)
    error = gain * (np.asarray(target) - data.com[0])
    if feedforward is not None:
        error = error + feedforward
    return Task(error, jac, weight)


def posture_task(q: np.ndarray, q_ref: np.ndarray, q_index: np.ndarray, v_index: np.ndarray,
                 nv: int, weight: float, gain: float = 1.0) -> Task:
    """Joint-space regularization toward a reference posture (joints only)."""
    jac = np.zeros((len(q_index), nv))
    jac[np.arange(len(q_index)), v_index] = 1.0
    return Task(gain * (q_ref[q_index] - q[q_index]), jac, weight)


def solve_dls(tasks: list[Task], nv: int, damping: float) -> np.ndarray:
    """One weighted damped least squares step over all tasks.

    Args:
        tasks: The tasks.
        nv: Velocity dimension.
        damping: Levenberg-Marquardt damping lambda.

    Returns:
        The step dv (nv,), in Pinocchio's tangent space.
    """
    hessian = damping * np.eye(nv)
    gradient = np.zeros(nv)
    for task in tasks:
        jw = task.weight * task.jacobian.T
        hessian += jw @ task.jacobian
        gradient += jw @ task.error
    return np.linalg.solve(hessian, gradient)


def clamp_joints(q: np.ndarray, q_index: np.ndarray, lower: np.ndarray,
                 upper: np.ndarray) -> np.ndarray:
    """Clip the actuated joints of a Pinocchio configuration to their limits (in place)."""
    q[q_index] = np.clip(q[q_index], lower, upper)
    return q
