"""The start stance: feet poses on the map, and the robot's spec placed at them."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from stairkit.errors import SceneError

__all__ = ["StanceFeet", "height_at", "feet_on_map", "mount_robot_spec"]

#: Name of the keyframe holding the start stance.
START_KEY = "start"


@dataclass(frozen=True)
class StanceFeet:
    """Both sole poses of a stance, z from the map.

    Attributes:
        left: Left sole centre ``(x, y, z, yaw)`` in the world frame [m, m, m, rad].
        right: Right sole centre ``(x, y, z, yaw)`` in the world frame [m, m, m, rad].
        support: ``"left"`` or ``"right"``: the initial support foot.
    """

    left: tuple[float, float, float, float]
    right: tuple[float, float, float, float]
    support: str


def height_at(emap: Any, x: float, y: float) -> float:
    """Height of the cell holding the point ``(x, y)`` [m] (``-inf`` hole, ``NaN`` unknown).

    Raises:
        SceneError: If the point lies outside the map's extent.
    """
    heights = np.asarray(emap.heights)
    r = float(emap.resolution)
    ix = math.floor((x - float(emap.origin[0])) / r)
    iy = math.floor((y - float(emap.origin[1])) / r)
    ny, nx = heights.shape
    if not (0 <= ix < nx and 0 <= iy < ny):
        raise SceneError(f"point ({x:.3f}, {y:.3f}) lies outside the map extent")
    return float(heights[iy, ix])


def feet_on_map(emap: Any, start: Any) -> StanceFeet:
    """Lift the start feet ``(x, y, yaw)`` onto the map.

    Args:
        emap: Elevation map (``heights``, ``origin``, ``resolution``).
        start: The world's ``start`` with ``left``, ``right`` = (x, y, yaw) and ``support``.

    Returns:
        The feet poses with z from the map.

    Raises:
        SceneError: If a foot is outside the map or not on finite ground.
    """
    poses = []
    for side in ("left", "right"):
        x, y, yaw = (float(v) for v in getattr(start, side))
        z = height_at(emap, x, y)
        if not math.isfinite(z):
            raise SceneError(f"start.{side}: ({x:.3f}, {y:.3f}) is not on finite ground")
        poses.append((x, y, z, yaw))
    return StanceFeet(left=poses[0], right=poses[1], support=str(getattr(start, "support", "")))


def mount_robot_spec(robot: Any, feet: StanceFeet | None) -> mujoco.MjSpec:
    """The robot's MuJoCo spec with its floating base at the start stance.

    The root body (the one holding the free joint, the spec's first joint) is moved to the
    stance's base pose, so ``qpos0`` already places the base, and a keyframe
    :data:`START_KEY` holds the full stance (base and joint angles). The physics options
    the robot's servos were tuned for (time step, integrator, cone) are set on the spec.

    Args:
        robot: A :class:`~stairkit.robot.Robot`.
        feet: The start stance feet.

    Returns:
        The robot spec, ready to receive the terrain.

    Raises:
        SceneError: If the robot spec has no free joint first or the stance does not fit.
    """
    from stairkit.robot.control_params import load_control_params
    from stairkit.robot.model import apply_physics_options, robot_mjspec
    from stairkit.robot.stance import stance_qpos

    if feet is None:
        raise SceneError("a robot needs a start stance")
    spec = robot_mjspec(robot)
    joints = list(spec.joints)
    if not joints or joints[0].type != mujoco.mjtJoint.mjJNT_FREE:
        raise SceneError(f"robot {robot.name!r}: its MuJoCo spec must start with a free joint")
    qpos = stance_qpos(robot, np.asarray(feet.left), np.asarray(feet.right))
    qpos = np.asarray(qpos, dtype=np.float64).reshape(-1)
    root = joints[0].parent
    root.pos = qpos[0:3]
    root.quat = qpos[3:7]
    spec.add_key(name=START_KEY, qpos=qpos)
    apply_physics_options(spec, load_control_params(robot))
    return spec
