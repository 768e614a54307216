"""Ground reaction forces of the simulated robot: per-foot forces, total wrench, CoP.

Contacts are classified once per model: a contact between a robot geom and a terrain geom
(any geom outside the robot's subtree) is a *ground* contact; it is a *sole* contact when
the robot geom is one of the two sole boxes. Any other ground contact (a knee, a hand, the
pelvis touching the terrain) means the robot fell.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import mujoco
import numba
import numpy as np

from stairkit.errors import SimulationError

__all__ = ["CONTACT_FIELDS", "KERNELS", "ContactModel", "GroundForces", "contact_arrays",
           "ground_forces", "ground_forces_reference", "robot_geom_mask", "warm_up"]

#: numba options of the contact kernel: cached, no cfunc wrapper (no kernel takes it as a
#: first-class function; building the wrapper is part of the cold compile).
_KERNEL: dict[str, Any] = {"cache": True, "no_cfunc_wrapper": True}
CONTACT_FIELDS = ("geom", "frame", "pos", "efc_address", "dim")


def contact_arrays(contact: Any) -> tuple[np.ndarray, ...]:
    """The kernel's contact fields (:data:`CONTACT_FIELDS`) as C-contiguous arrays.

    MuJoCo's contact fields are views into its array of contact structs: C-contiguous with
    0 or 1 contact, strided with more, so the kernel, typed by layout, compiled a second
    specialization in the middle of a warm walk (the first tick with two contacts). Copies
    of a few dozen rows cost microseconds; one specialization serves every contact count.
    (One explicit signature of 'A' arrays compiles at import instead, and that eager compile
    inside ``stairkit test``'s imports tripped numba's registry: "duplicate registration
    for PolynomialType".)
    """
    return tuple(np.ascontiguousarray(getattr(contact, name)) for name in CONTACT_FIELDS)


def robot_geom_mask(model: mujoco.MjModel, root_body: str) -> np.ndarray:
    """(ngeom,) bool: the geoms of the robot whose floating base is ``root_body``.

    Raises:
        SimulationError: If there is no such body.
    """
    root = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, root_body)
    if root < 0:
        raise SimulationError(f"MuJoCo model: no robot body named {root_body!r}")
    return model.body_rootid[model.geom_bodyid] == root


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
        robot_geom = robot_geom_mask(model, root_body)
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
        foot_cop: (2, 3) centre of pressure of each sole's own contacts (world frame) [m];
            a row of NaN for a sole without contact force.
        other_contact: Name-free flag: a non-sole robot geom touches the terrain.
        other_geom: Id of such a robot geom (-1 if none).
        other_terrain: Id of the terrain geom it touches (-1 if none).
        other_force: Largest force magnitude of such a contact [N].
    """

    force: np.ndarray
    foot_force: np.ndarray
    cop: np.ndarray
    foot_cop: np.ndarray
    other_contact: bool
    other_geom: int
    other_terrain: int = -1
    other_force: float = 0.0


def ground_forces(model: mujoco.MjModel, data: mujoco.MjData,
                  contacts: ContactModel) -> GroundForces:
    """Sum the contact forces between the robot and the terrain.

    A robot on a terrain of many boxes touches it at tens of points, every physics read:
    with elliptic cones (the walks') the sum is one small numba kernel
    (:func:`_sum_elliptic`) over MuJoCo's contact arrays, where a contact's force in its
    frame is its ``efc_force`` rows (what ``mj_contactForce`` copies); other cones go
    through :func:`ground_forces_reference`, one ``mj_contactForce`` per contact.

    Args:
        model: The model.
        data: Its data after a step (``efc_force`` up to date).
        contacts: Geom classification.

    Returns:
        The ground reaction.
    """
    n = int(data.ncon)
    if int(model.opt.cone) != int(mujoco.mjtCone.mjCONE_ELLIPTIC):
        return ground_forces_reference(model, data, contacts)
    feet = np.zeros((2, 3))
    cop = np.full(3, np.nan)
    foot_cop = np.full((2, 3), np.nan)
    other = np.array([-1, -1], dtype=np.int64)
    if n == 0:
        return GroundForces(force=feet.sum(axis=0), foot_force=feet, cop=cop,
                            foot_cop=foot_cop, other_contact=False, other_geom=-1,
                            other_terrain=-1, other_force=0.0)
    other_force = _sum_elliptic(*contact_arrays(data.contact), data.efc_force,
                                contacts.robot_geom, contacts.sole_of_geom, feet, cop,
                                foot_cop, other)
    return GroundForces(force=feet.sum(axis=0), foot_force=feet, cop=cop, foot_cop=foot_cop,
                        other_contact=bool(other[0] >= 0), other_geom=int(other[0]),
                        other_terrain=int(other[1]), other_force=float(other_force))


@numba.njit(**_KERNEL)
def _sum_elliptic(geom: np.ndarray, frame: np.ndarray, pos: np.ndarray,
                  efc_address: np.ndarray, dim: np.ndarray, efc_force: np.ndarray,
                  robot: np.ndarray, sole: np.ndarray, feet: np.ndarray, cop: np.ndarray,
                  foot_cop: np.ndarray, other: np.ndarray) -> float:  # pragma: no cover
    """Kernel of :func:`ground_forces` (elliptic cones); its twin is the reference.

    Writes ``feet`` (2, 3), ``cop`` (3,) and ``foot_cop`` (2, 3) (rows left NaN without
    sole force) and ``other`` (robot geom, terrain geom) of the largest non-sole contact;
    returns its force [N].
    """
    moment = np.zeros(3)
    foot_moment = np.zeros((2, 3))
    foot_normal = np.zeros(2)
    normal_sum = 0.0
    other_force = 0.0
    local = np.zeros(3)
    force = np.zeros(3)
    for i in range(geom.shape[0]):
        g1, g2 = geom[i, 0], geom[i, 1]
        r1, r2 = robot[g1], robot[g2]
        if r1 == r2:  # robot-robot (excluded by contype) or terrain-terrain
            continue
        local[:] = 0.0
        adr = efc_address[i]
        if adr >= 0:
            for j in range(min(dim[i], 3)):
                local[j] = efc_force[adr + j]
        sign = -1.0 if r1 else 1.0
        rg, tg = (g1, g2) if r1 else (g2, g1)
        # The contact frame's first row is the normal, from geom1 to geom2; the force
        # acts on geom2 along +normal, so on the robot with ``sign``.
        for a in range(3):
            force[a] = sign * (frame[i, a] * local[0] + frame[i, 3 + a] * local[1]
                               + frame[i, 6 + a] * local[2])
        foot = sole[rg]
        if foot < 0:
            magnitude = np.sqrt(force[0] ** 2 + force[1] ** 2 + force[2] ** 2)
            if magnitude >= other_force:
                other[0], other[1], other_force = rg, tg, magnitude
            continue
        for a in range(3):
            feet[foot, a] += force[a]
        normal = abs(force[2])
        for a in range(3):
            moment[a] += normal * pos[i, a]
            foot_moment[foot, a] += normal * pos[i, a]
        normal_sum += normal
        foot_normal[foot] += normal
    if normal_sum > 1e-9:
        for a in range(3):
            cop[a] = moment[a] / normal_sum
    for f in range(2):
        if foot_normal[f] > 1e-9:
            for a in range(3):
                foot_cop[f, a] = foot_moment[f, a] / foot_normal[f]
    return other_force


def ground_forces_reference(model: mujoco.MjModel, data: mujoco.MjData,
                            contacts: ContactModel) -> GroundForces:
    """:func:`ground_forces` one contact at a time through ``mj_contactForce`` (any cone).

    The readable twin of the kernel (tests compare them).
    """
    wrench = np.zeros(6)
    feet = np.zeros((2, 3))
    moment_sum = np.zeros(3)
    normal_sum = 0.0
    foot_moment = np.zeros((2, 3))
    foot_normal = np.zeros(2)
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
        foot_moment[foot] += normal * con.pos
        foot_normal[foot] += normal
    cop = moment_sum / normal_sum if normal_sum > 1e-9 else np.full(3, np.nan)
    foot_cop = np.full((2, 3), np.nan)
    loaded = foot_normal > 1e-9
    foot_cop[loaded] = foot_moment[loaded] / foot_normal[loaded, None]
    return GroundForces(force=feet.sum(axis=0), foot_force=feet, cop=cop, foot_cop=foot_cop,
                        other_contact=other >= 0, other_geom=other, other_terrain=terrain,
                        other_force=other_force)


#: The numba kernels a physics walk compiles.
KERNELS = (_sum_elliptic,)

#: A box resting on a plane, elliptic cones: the smallest scene with a ground contact.
_WARM_SCENE = """<mujoco><option cone="elliptic"/><worldbody>
<geom type="plane" size="1 1 0.1"/>
<body pos="0 0 0.049"><freejoint/><geom type="box" size="0.05 0.05 0.05"/></body>
</worldbody></mujoco>"""


def warm_up() -> None:
    """Compile (or load from the numba cache) :data:`KERNELS` on a one-box scene.

    MuJoCo's own contact arrays give the kernel the argument types of a walk (a process
    that warms the cache before the physics starts, ``stairkit.cli.prewarm``).
    """
    model = mujoco.MjModel.from_xml_string(_WARM_SCENE)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    contacts = ContactModel(robot_geom=np.array([False, True]),
                            sole_of_geom=np.array([-1, 0], dtype=np.int8))
    ground_forces(model, data, contacts)
