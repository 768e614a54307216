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

    Vectorized over the contacts (a robot on a terrain of many boxes touches it at tens
    of points): with elliptic cones a contact's force in its frame is its ``efc_force``
    rows (what ``mj_contactForce`` copies); pyramidal cones go through
    ``mj_contactForce``, one contact at a time.

    Args:
        model: The model.
        data: Its data after a step (``efc_force`` up to date).
        contacts: Geom classification.

    Returns:
        The ground reaction.
    """
    feet = np.zeros((2, 3))
    n = int(data.ncon)
    if n == 0:
        return GroundForces(force=feet.sum(axis=0), foot_force=feet, cop=np.full(3, np.nan),
                            other_contact=False, other_geom=-1, other_terrain=-1,
                            other_force=0.0)
    con = data.contact
    geoms = np.asarray(con.geom)[:n]
    robot = contacts.robot_geom[geoms]
    ground = np.flatnonzero(robot[:, 0] != robot[:, 1])  # robot-terrain pairs only
    first = robot[ground, 0]
    geom = np.where(first, geoms[ground, 0], geoms[ground, 1])
    terrain = np.where(first, geoms[ground, 1], geoms[ground, 0])
    # The contact frame's first row is the normal, from geom1 to geom2; the force acts on
    # geom2 along +normal, so on the robot with ``sign``.
    sign = np.where(first, -1.0, 1.0)
    local = _local_forces(model, data, ground)
    frames = np.asarray(con.frame)[ground].reshape(-1, 3, 3)
    force = sign[:, None] * np.einsum("nji,nj->ni", frames, local)
    foot = contacts.sole_of_geom[geom]
    other = terrain_id = -1
    other_force = 0.0
    others = np.flatnonzero(foot < 0)
    if len(others):
        magnitude = np.linalg.norm(force[others], axis=1)
        last = len(others) - 1 - int(np.argmax(magnitude[::-1]))  # the last largest
        other, terrain_id = int(geom[others[last]]), int(terrain[others[last]])
        other_force = float(magnitude[last])
    soles = np.flatnonzero(foot >= 0)
    for f in (0, 1):
        feet[f] = force[soles[foot[soles] == f]].sum(axis=0)
    normal = np.abs(force[soles, 2])
    normal_sum = float(normal.sum())
    if normal_sum > 1e-9:
        cop = normal @ np.asarray(con.pos)[ground[soles]] / normal_sum
    else:
        cop = np.full(3, np.nan)
    return GroundForces(force=feet.sum(axis=0), foot_force=feet, cop=cop,
                        other_contact=other >= 0, other_geom=other, other_terrain=terrain_id,
                        other_force=other_force)


def _local_forces(model: mujoco.MjModel, data: mujoco.MjData, which: np.ndarray) -> np.ndarray:
    """(len(which), 3) forces of contacts ``which`` in their contact frames [N]."""
    out = np.zeros((len(which), 3))
    if int(model.opt.cone) != int(mujoco.mjtCone.mjCONE_ELLIPTIC):
        wrench = np.zeros(6)
        for row, i in enumerate(which):
            mujoco.mj_contactForce(model, data, int(i), wrench)
            out[row] = wrench[:3]
        return out
    con = data.contact
    address = np.asarray(con.efc_address)[which]
    dim = np.asarray(con.dim)[which]
    efc = data.efc_force
    for j in range(3):
        use = (address >= 0) & (dim > j)
        out[use, j] = efc[address[use] + j]
    return out
