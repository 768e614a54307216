"""Visual task generation (paper §4.4): point the head camera at the subgoal.

:class:`GazeController` is the kinematic controller with its head-camera orientation
task aimed at a target point (the subgoal footstep) instead of the fixed downward pitch:
the wanted camera frame has its x axis (optical axis of the URDF frame) along the line
from the camera to the target and no roll, so in effect only yaw and pitch are set.
"""

from __future__ import annotations

import numpy as np

from stairkit.control.controller import KinematicController
from stairkit.robot.kinematics import Task, orientation_task

__all__ = ["look_at_rotation", "GazeController"]

#: Position of the head-camera task in :meth:`KinematicController.tasks` (com, left sole,
#: right sole, torso, pelvis, head, posture).
_HEAD_TASK = 5


def look_at_rotation(eye_world: np.ndarray, target_world: np.ndarray) -> np.ndarray:
    """Rotation whose x axis points from ``eye_world`` to ``target_world``, z up-ish, no roll."""
    forward = np.asarray(target_world, dtype=np.float64) - np.asarray(eye_world, dtype=np.float64)
    norm = np.linalg.norm(forward)
    forward = forward / norm if norm > 1e-9 else np.array([1.0, 0.0, 0.0])
    left = np.cross(np.array([0.0, 0.0, 1.0]), forward)
    if np.linalg.norm(left) < 1e-9:
        left = np.array([0.0, 1.0, 0.0])
    left /= np.linalg.norm(left)
    up = np.cross(forward, left)
    return np.stack([forward, left, up], axis=1)


class GazeController(KinematicController):
    """Kinematic controller whose head camera looks at :attr:`target` (world, [m])."""

    target: np.ndarray | None = None

    def tasks(self, k: int, q: np.ndarray) -> list[Task]:
        """The controller's tasks with the head task aimed at :attr:`target`."""
        tasks = super().tasks(k, q)
        if self.target is None:
            return tasks
        eye = self.data.oMf[self.rmodel.camera].translation
        look = look_at_rotation(eye, self.target)
        a = min(1.0, self.rmodel.control.weights.gain * self.dt)
        tasks[_HEAD_TASK] = orientation_task(self.model, self.data, self.rmodel.camera, look,
                                             self.rmodel.control.weights.head, gain=a)
        return tasks
