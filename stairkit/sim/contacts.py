"""Ground reaction forces of the simulated robot: per-foot forces, total wrench, CoP.

Contacts are classified once per model: a contact between a robot geom and a terrain geom
(any geom outside the robot's subtree) is a *ground* contact; it is a *sole* contact when
the robot geom is one of the two sole boxes. Any other ground contact (a knee, a hand, the
pelvis touching the terrain) means the robot fell.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from stairkit.errors import SimulationError

__all__ = ["ContactModel", "GroundForces", "ground_forces"]


@dataclass(frozen=True)
class ContactModel:
    """Which geoms belong to the robot and which are its soles.

    Attributes:
        robot_geom: (ngeom,) bool, geom belongs to the robot.
        sole_of_geom: (ngeom,) int8: 0 left sole, 1 right sole, -1 neither.
    """

    robot_geom: np.ndarray
    sole_of_geom: np.ndarray

    @classmethod
    def build(cls, model: mujoco.MjModel, root_body: str,
              sole_geoms: tuple[str, str]) -> ContactModel:
        """Classify the geoms of ``model``.

        Args:
            model: Compiled model (scene with the robot).
            root_body: Name of the robot's floating-base body.
            sole_geoms: Names of the left and right sole geoms.

        Raises:
            SimulationError: If a body or geom is missing.
        """
        root = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, root_body)
        if root < 0:
            raise SimulationError(f"MuJoCo model: no robot body named {root_body!r}")
        robot_geom = model.body_rootid[model.geom_bodyid] == root
        sole = np.full(model.ngeom, -1, dtype=np.int8)
        for i, name in enumerate(sole_geoms):
            g = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name)
            if g < 0:
                raise SimulationError(f"MuJoCo model: no sole geom named {name!r}")
            sole[g] = i
        return cls(robot_geom=robot_geom, sole_of_geom=sole)


@dataclass(frozen=True)
class GroundForces:
    """Ground reaction on the robot at one instant (world frame).

    Attributes:
        force: (3,) total ground reaction force on the robot [N].
        foot_force: (2, 3) force on the left and right soles [N].
        cop: (3,) centre of pressure of the sole contacts (normal-force weighted mean of
            the contact points) [m]; NaN without sole contact.
        other_contact: Name-free flag: a non-sole robot geom touches the terrain.
        other_geom: Id of such a robot geom (-1 if none).
        other_terrain: Id of the terrain geom it touches (-1 if none).
        other_force: Largest force magnitude of such a contact [N].
    """

    force: np.ndarray
    foot_force: np.ndarray
    cop: np.ndarray
    other_contact: bool
    other_geom: int
    other_terrain: int = -1
    other_force: float = 0.0


def ground_forces(model: mujoco.MjModel, data: mujoco.MjData,
                  contacts: ContactModel) -> GroundForces:
    """Sum the contact forces between the robot and the terrain.

    Args:
        model: The model.
        data: Its data after a step (``efc_force`` up to date).
        contacts: Geom classification.

    Returns:
        The ground reaction.
    """
    wrench = np.zeros(6)
    feet = np.zeros((2, 3))
    moment_sum = np.zeros(3)
    normal_sum = 0.0
    other = terrain = -1
    other_force = 0.0
    robot, sole = contacts.robot_geom, contacts.sole_of_geom
    for i in range(data.ncon):
        con = data.contact[i]
        g1, g2 = con.geom1, con.geom2
        r1, r2 = robot[g1], robot[g2]
        if r1 == r2:  # robot-robot (excluded by contype) or terrain-terrain
            continue
        geom, sign = (g1, -1.0) if r1 else (g2, 1.0)
        mujoco.mj_contactForce(model, data, i, wrench)
        # The contact frame's first row is the normal, from geom1 to geom2; the force
        # acts on geom2 along +normal, so on the robot with ``sign``.
        force = sign * (con.frame.reshape(3, 3).T @ wrench[:3])
        foot = sole[geom]
        if foot < 0:
            magnitude = float(np.linalg.norm(force))
            if magnitude >= other_force:
                other, terrain, other_force = int(geom), int(g2 if r1 else g1), magnitude
            continue
        feet[foot] += force
        normal = abs(force[2])
        moment_sum += normal * con.pos
        normal_sum += normal
    cop = moment_sum / normal_sum if normal_sum > 1e-9 else np.full(3, np.nan)
    return GroundForces(force=feet.sum(axis=0), foot_force=feet, cop=cop,
                        other_contact=other >= 0, other_geom=other, other_terrain=terrain,
                        other_force=other_force)
