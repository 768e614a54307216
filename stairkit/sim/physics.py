"""The one place that compiles a walk's MuJoCo scene and applies the physics options.

Every simulated walk (off-line, on-line, tests) gets its model from :func:`compile_scene`
(or :meth:`PhysicsScene.from_scene` / :meth:`PhysicsScene.from_grid`): the robot's
physics time step, the implicit-fast integrator and elliptic cones
(:func:`stairkit.robot.model.apply_physics_options`) are set on the spec before it is
compiled, and the XML stored in ``replay.npz`` is written from that same spec.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from stairkit.errors import SceneError
from stairkit.robot.control_params import ControlParams
from stairkit.robot.model import apply_physics_options

__all__ = ["PhysicsScene", "compile_scene"]


def compile_scene(source: str | mujoco.MjSpec, control: ControlParams,
                  name: str = "scene") -> tuple[mujoco.MjModel, str]:
    """Apply the physics options to a scene and compile it.

    Args:
        source: Scene MJCF text or spec (terrain and robot, its free joint first).
        control: The robot's control parameters (time step, integrator).
        name: Scene name for error messages.

    Returns:
        ``(model, xml)``: the compiled model and the XML with the options written in.

    Raises:
        SceneError: If MuJoCo rejects the scene.
    """
    try:
        spec = mujoco.MjSpec.from_string(source) if isinstance(source, str) else source
        apply_physics_options(spec, control)
        model = spec.compile()
        xml = spec.to_xml()
    except (ValueError, mujoco.FatalError) as exc:
        raise SceneError(f"scene {name!r}: MuJoCo rejected the scene: {exc}") from exc
    return model, xml


@dataclass(frozen=True)
class PhysicsScene:
    """A compiled scene with the robot standing at its start.

    Attributes:
        model: The compiled model, physics options applied.
        mjcf: Its XML (what ``replay.npz`` stores).
        root_body: Name of the robot's floating-base body.
        start_qpos: (nq,) start configuration.
        start_feet: (2, 4) left and right sole poses (x, y, z, yaw) of the start stance,
            or ``None`` when unknown.
        floor_z: Height of the floor under the terrain [m] (NaN when unknown).
    """

    model: mujoco.MjModel
    mjcf: str
    root_body: str
    start_qpos: np.ndarray
    start_feet: np.ndarray | None = None
    floor_z: float = float("nan")

    @classmethod
    def from_scene(cls, scene: Any, control: ControlParams, name: str = "scene") -> PhysicsScene:
        """Compile a :class:`stairkit.scene.Scene` built with a robot.

        Raises:
            SceneError: If the scene has no robot or MuJoCo rejects it.
        """
        if scene.start_qpos is None or scene.root_body is None:
            raise SceneError(f"scene {name!r}: no robot in the scene")
        model, xml = compile_scene(scene.xml, control, name)
        feet = None
        if scene.feet is not None:
            feet = np.array([scene.feet.left, scene.feet.right], dtype=np.float64)
        return cls(model=model, mjcf=xml, root_body=scene.root_body,
                   start_qpos=np.asarray(scene.start_qpos, dtype=np.float64).copy(),
                   start_feet=feet, floor_z=float(scene.floor_z))

    @classmethod
    def from_grid(cls, grid: Any, robot: Any, start: Any, control: ControlParams,
                  name: str = "scene", stance_map: Any | None = None) -> PhysicsScene:
        """Build (:func:`stairkit.scene.build_scene`) and compile the scene of a height grid.

        Args:
            grid: Elevation map or any height grid (``heights``, ``origin``, ``resolution``).
            robot: The robot.
            start: The world's start stance (``left``/``right`` = (x, y, yaw)).
            control: The robot's control parameters.
            name: Scene name.
            stance_map: The map that places the start feet (default ``grid``: a world
                event's scene passes the world's first terrain).

        Raises:
            SceneError: If the scene cannot be built.
        """
        from stairkit.scene import build_scene

        return cls.from_scene(build_scene(grid, robot, start, name=name, stance_map=stance_map),
                              control, name)

    @classmethod
    def from_spec(cls, spec: mujoco.MjSpec, control: ControlParams, root_body: str,
                  start_qpos: np.ndarray, name: str = "scene") -> PhysicsScene:
        """Compile a hand-made spec (tests) with a given start configuration."""
        model, xml = compile_scene(spec, control, name)
        return cls(model=model, mjcf=xml, root_body=root_body,
                   start_qpos=np.asarray(start_qpos, dtype=np.float64).copy())
