"""Standing configurations: the nominal posture with the soles on given footstep poses.

The stance is solved by inverse kinematics on the Pinocchio model (iterated weighted DLS):
both soles exactly on their footstep poses (flat, yawed), the CoM above the midpoint of
the soles at the height ``g / eta^2`` of the gait, the torso upright with the mean yaw of
the feet, the other joints close to the nominal posture of ``control.nominal_posture``.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pinocchio as pin

from stairkit.errors import RobotError
from stairkit.robot.joint_map import JointMap
from stairkit.robot.kinematics import (
    clamp_joints,
    com_task,
    orientation_task,
    pose_from_footstep,
    pose_task,
    posture_task,
    solve_dls,
    yaw_rotation,
)
from stairkit.robot.model import RobotModel, load_robot_model, robot_mjspec
from stairkit.robot.params import Robot

__all__ = ["mean_yaw", "stance_configuration", "stance_qpos"]

_TOLERANCE = 1e-7  # sole position residual [m]


def mean_yaw(yaw_a: float, yaw_b: float) -> float:
    """Mean of two yaw angles, on the short arc [rad]."""
    return float(yaw_a + 0.5 * np.arctan2(np.sin(yaw_b - yaw_a), np.cos(yaw_b - yaw_a)))


def stance_configuration(rmodel: RobotModel, left_pose: np.ndarray, right_pose: np.ndarray,
                         com_height: float | None = None, iterations: int = 100) -> np.ndarray:
    """Pinocchio configuration standing on two footstep poses.

    Args:
        rmodel: The robot model.
        left_pose: Left sole (x, y, z, yaw) [m, m, m, rad].
        right_pose: Right sole (x, y, z, yaw).
        com_height: CoM height above the mean sole height [m] (default g / eta^2).
        iterations: Maximum Gauss-Newton iterations.

    Returns:
        Pinocchio q (free flyer first).

    Raises:
        RobotError: If the soles cannot both be reached (feet too far apart).
    """
    model = rmodel.model
    data = model.createData()
    left = np.asarray(left_pose, dtype=np.float64)
    right = np.asarray(right_pose, dtype=np.float64)
    height = rmodel.robot.gait.com_height if com_height is None else com_height
    yaw = mean_yaw(float(left[3]), float(right[3]))
    com_target = np.array([(left[0] + right[0]) / 2, (left[1] + right[1]) / 2,
                           (left[2] + right[2]) / 2 + height])
    torso_target = yaw_rotation(yaw)
    targets = {rmodel.left_sole: pose_from_footstep(left),
               rmodel.right_sole: pose_from_footstep(right)}
    torso = model.getFrameId(rmodel.torso_link)
    q = rmodel.q_nominal.copy()
    q[3:7] = pin.Quaternion(torso_target).coeffs()
    pin.framesForwardKinematics(model, data, q)
    # Start with the base above the soles' midpoint so the nominal legs are near their goal.
    mid_sole = 0.5 * (data.oMf[rmodel.left_sole].translation
                      + data.oMf[rmodel.right_sole].translation)
    q[:3] += 0.5 * (left[:3] + right[:3]) - mid_sole
    residual = np.inf
    for _ in range(iterations):
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        tasks = [pose_task(model, data, f, t, 1000.0) for f, t in targets.items()]
        tasks.append(com_task(model, data, q, com_target, 10.0))
        tasks.append(orientation_task(model, data, torso, torso_target, 1.0))
        tasks.append(posture_task(q, rmodel.q_nominal, rmodel.q_index, rmodel.v_index,
                                  model.nv, 1e-3))
        residual = max(float(np.abs(t.error).max()) for t in tasks[:2])
        if residual < _TOLERANCE:
            break
        dv = solve_dls(tasks, model.nv, 1e-8)
        q = pin.integrate(model, q, dv)
        clamp_joints(q, rmodel.q_index, rmodel.lower, rmodel.upper)
    if residual > 1e-4:
        raise RobotError(f"stance: soles at {left[:3].round(3).tolist()} and "
                         f"{right[:3].round(3).tolist()} cannot both be reached "
                         f"(residual {residual:.3g} m)")
    # Touch, never penetrate: lift by the deepest sole's remaining error.
    pin.framesForwardKinematics(model, data, q)
    sink = max(t.translation[2] - data.oMf[f].translation[2] for f, t in targets.items())
    q[2] += max(0.0, sink)
    return q


def stance_qpos(robot: Robot, left_pose: np.ndarray, right_pose: np.ndarray) -> np.ndarray:
    """Full MuJoCo ``qpos`` of the robot standing on two footstep poses.

    The soles lie exactly on the poses (sole bottom at the footstep height: touching, not
    penetrating); the posture is the nominal walking posture with the CoM at the gait's
    height g / eta^2 above the soles' mean height.

    Args:
        robot: The robot folder.
        left_pose: Left sole (x, y, z, yaw) [m, m, m, rad].
        right_pose: Right sole (x, y, z, yaw).

    Returns:
        qpos of the model compiled from :func:`~stairkit.robot.model.robot_mjspec` (free
        joint first: position, then quaternion w, x, y, z; then the joints in MuJoCo order).
        In a scene where the robot is attached without prefix and is the only jointed body,
        the same vector is the scene's qpos.
    """
    rmodel = load_robot_model(robot)
    q = stance_configuration(rmodel, np.asarray(left_pose), np.asarray(right_pose))
    mjmodel = _robot_mjmodel(robot)
    jmap = JointMap.build(mjmodel, rmodel)
    return jmap.to_mujoco(q, mjmodel.qpos0.copy())


_MJMODELS: dict[str, mujoco.MjModel] = {}


def _robot_mjmodel(robot: Robot) -> mujoco.MjModel:
    key = str(robot.urdf_path)
    if key not in _MJMODELS:
        _MJMODELS[key] = robot_mjspec(robot).compile()
    return _MJMODELS[key]
