"""Everything a simulated walk of a world needs, built once from its map, robot and gait."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from stairkit.control.reference import WalkReference, reference_from_gait
from stairkit.robot.model import RobotModel, load_robot_model
from stairkit.robot.params import Robot
from stairkit.sim.physics import PhysicsScene

__all__ = ["Walk", "prepare_walk", "start_mismatch"]


@dataclass(frozen=True)
class Walk:
    """A scene ready to simulate.

    Attributes:
        scene: The compiled scene with the robot at its start.
        rmodel: The robot model.
        reference: The controller reference of the gait.
    """

    scene: PhysicsScene
    rmodel: RobotModel
    reference: WalkReference

    @property
    def mjcf(self) -> str:
        """Scene XML with the simulation options applied (stored in ``replay.npz``)."""
        return self.scene.mjcf


def prepare_walk(emap: Any, robot: Robot, world: Any, gait: Any,
                 floors: tuple[np.ndarray, ...] = ()) -> Walk:
    """Build the world's scene (terrain and robot at its start) and the walk reference.

    Args:
        emap: The world's elevation map.
        robot: The robot.
        world: The world (``start``, ``name``).
        gait: The IS-MPC gait of the plan to walk.
        floors: Least sole height at each swing point (the terrain under the swings,
            :class:`~stairkit.control.swing_shape.ShapedPlan`); empty: the swings' own.

    Raises:
        SceneError: If the scene cannot be built.
    """
    rmodel = load_robot_model(robot)
    scene = PhysicsScene.from_grid(emap, robot, world.start, rmodel.control, name=world.name)
    reference = reference_from_gait(gait, rmodel.control.control_period)
    if floors:
        reference = replace(reference, floors=tuple(floors))
    return Walk(scene=scene, rmodel=rmodel, reference=reference)


def start_mismatch(reference: WalkReference, start_feet: np.ndarray | None) -> float:
    """Largest distance between the reference's first stance and the scene's start feet [m]."""
    if start_feet is None:
        return 0.0
    first = np.array([reference.left[0, :3], reference.right[0, :3]])
    return float(np.linalg.norm(first - start_feet[:, :3], axis=1).max())
