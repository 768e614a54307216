"""Everything a simulated walk of a world needs, built once from its map, robot and gait."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from stairkit.control.reference import WalkReference, reference_from_gait
from stairkit.errors import SceneError
from stairkit.robot.model import RobotModel, apply_physics_options, load_robot_model
from stairkit.robot.params import Robot

__all__ = ["Walk", "prepare_walk", "start_mismatch"]


@dataclass(frozen=True)
class Walk:
    """A scene ready to simulate.

    Attributes:
        mjcf: Scene XML with the simulation options applied (stored in ``replay.npz``).
        model: The compiled scene.
        qpos_start: Start stance (nq,).
        rmodel: The robot model.
        reference: The controller reference of the gait.
        root_body: Name of the robot's floating-base body.
        start_feet: (2, 4) left and right sole poses of the scene's start stance.
    """

    mjcf: str
    model: mujoco.MjModel
    qpos_start: np.ndarray
    rmodel: RobotModel
    reference: WalkReference
    root_body: str
    start_feet: np.ndarray


def prepare_walk(emap: Any, robot: Robot, world: Any, gait: Any) -> Walk:
    """Build the world's scene (terrain and robot at its start) and the walk reference.

    Args:
        emap: The world's elevation map.
        robot: The robot.
        world: The world (``start``, ``name``).
        gait: The IS-MPC gait of the plan to walk.

    Raises:
        SceneError: If the scene cannot be built.
    """
    from stairkit.scene import build_scene

    rmodel = load_robot_model(robot)
    scene = build_scene(emap, robot, world.start, name=world.name)
    if scene.start_qpos is None or scene.root_body is None or scene.feet is None:
        raise SceneError(f"scene {world.name!r}: no robot in the scene")
    spec = mujoco.MjSpec.from_string(scene.xml)
    apply_physics_options(spec, rmodel.control)
    model = spec.compile()
    mjcf = spec.to_xml()
    reference = reference_from_gait(gait, rmodel.control.control_period)
    feet = np.array([scene.feet.left, scene.feet.right], dtype=np.float64)
    return Walk(mjcf=mjcf, model=model, qpos_start=np.asarray(scene.start_qpos),
                rmodel=rmodel, reference=reference, root_body=scene.root_body,
                start_feet=feet)


def start_mismatch(reference: WalkReference, start_feet: np.ndarray) -> float:
    """Largest distance between the reference's first stance and the scene's start feet [m]."""
    first = np.array([reference.left[0, :3], reference.right[0, :3]])
    return float(np.linalg.norm(first - start_feet[:, :3], axis=1).max())
