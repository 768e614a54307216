"""Visual task generation (paper §4.4): point the head camera at the subgoal.

:class:`GazeController` is the kinematic controller with its head-camera orientation
task aimed at a target point (the subgoal footstep) instead of the fixed downward pitch:
the wanted camera frame has its x axis (optical axis of the URDF frame) along the line
from the camera to the target and no roll, so in effect only yaw and pitch are set.
"""

from __future__ import annotations

import numpy as np

from stairkit.control.controller import KinematicController

__all__ = ["look_at_rotation", "GazeController"]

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

    def head_rotation(self, k: int, upright: np.ndarray) -> np.ndarray:
        """The head camera's wanted orientation: looking at :attr:`target` when set."""
        if self.target is None:
            return super().head_rotation(k, upright)
        return look_at_rotation(self.frame_position(self.rmodel.camera), self.target)
