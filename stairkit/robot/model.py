"""Kinematic and dynamic models of a robot's URDF: Pinocchio, yourdfpy and MuJoCo.

One URDF feeds three libraries. :func:`load_robot_model` builds the Pinocchio model with a
free-flyer root and the name maps the controller needs; :func:`robot_mjspec` builds the
MuJoCo model as an :class:`mujoco.MjSpec` (free joint first, position servos, sole
contact, sole sites, head camera) that the scene builder attaches into its world.

Quaternion conventions differ: Pinocchio stores ``(x, y, z, w)``, MuJoCo ``(w, x, y, z)``.
The free-flyer velocity is body-frame in Pinocchio; MuJoCo's free joint has a world-frame
linear velocity and a body-frame angular velocity.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin

from stairkit.errors import RobotError
from stairkit.robot.control_params import ControlParams, load_control_params
from stairkit.robot.params import Robot

__all__ = [
    "FREEJOINT_NAME",
    "RobotModel",
    "load_robot_model",
    "robot_mjspec",
    "urdf_link_masses",
    "pinocchio_link_masses",
    "mujoco_link_masses",
    "apply_physics_options",
    "sole_link",
    "sole_geom_name",
]

#: Name of the MuJoCo free joint of the floating base (the model's first joint).
FREEJOINT_NAME = "root"


@dataclass(frozen=True)
class RobotModel:
    """A robot's Pinocchio model and the names and indices the controller uses.

    Attributes:
        robot: The robot folder.
        control: Its ``control`` section.
        model: Pinocchio model with a free-flyer root (nq = 7 + n joints).
        joint_names: Actuated joint names in Pinocchio order.
        q_index: Index in Pinocchio ``q`` of each actuated joint.
        v_index: Index in Pinocchio ``v`` of each actuated joint.
        lower: Lower joint limits [rad], Pinocchio order.
        upper: Upper joint limits [rad].
        base_link: Name of the URDF root link (the floating base).
        torso_link: Name of the link whose orientation the controller keeps upright.
        left_sole: Frame id of the left sole.
        right_sole: Frame id of the right sole.
        camera: Frame id of the head camera.
        q_nominal: Nominal posture (base at the origin, identity orientation) [Pinocchio q].
    """

    robot: Robot
    control: ControlParams
    model: pin.Model
    joint_names: tuple[str, ...]
    q_index: np.ndarray
    v_index: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    base_link: str
    torso_link: str
    left_sole: int
    right_sole: int
    camera: int
    q_nominal: np.ndarray

    @property
    def n_joints(self) -> int:
        """Number of actuated joints."""
        return len(self.joint_names)

    @property
    def mass(self) -> float:
        """Total mass [kg]."""
        return float(sum(inertia.mass for inertia in self.model.inertias))

    def sole_frame(self, foot: str) -> int:
        """Frame id of the ``left`` or ``right`` sole."""
        return self.left_sole if foot == "left" else self.right_sole


def _frame_id(model: pin.Model, name: str, what: str, urdf: Path) -> int:
    if not model.existFrame(name):
        raise RobotError(f"{urdf}: {what} frame {name!r} not found in the URDF")
    return int(model.getFrameId(name))


_CACHE: dict[tuple[str, str, str], RobotModel] = {}


def _build_robot_model(robot: Robot) -> RobotModel:
    path = robot.urdf_path
    try:
        model = pin.buildModelFromUrdf(str(path), pin.JointModelFreeFlyer())
    except (RuntimeError, ValueError) as exc:
        raise RobotError(f"{path}: Pinocchio cannot load the URDF: {exc}") from exc
    control = load_control_params(robot)
    names, qi, vi = [], [], []
    for jid in range(2, model.njoints):  # 0: universe, 1: free flyer
        joint = model.joints[jid]
        if joint.nq != 1:
            raise RobotError(f"{path}: joint {model.names[jid]!r}: only 1-DoF joints supported")
        names.append(model.names[jid])
        qi.append(joint.idx_q)
        vi.append(joint.idx_v)
    q_index = np.asarray(qi, dtype=np.intp)
    q_nominal = pin.neutral(model)
    for name, angle in control.nominal_posture.items():
        if name not in names:
            raise RobotError(f"{robot.folder / 'robot.yaml'}: control.nominal_posture: "
                             f"no joint {name!r} in {path.name}")
        q_nominal[q_index[names.index(name)]] = angle
    base_link = next(f.name for f in model.frames
                     if f.parentJoint == 1 and f.type == pin.FrameType.BODY)
    torso = control.torso_link
    _frame_id(model, torso, "torso", path)
    return RobotModel(
        robot=robot,
        control=control,
        model=model,
        joint_names=tuple(names),
        q_index=q_index,
        v_index=np.asarray(vi, dtype=np.intp),
        lower=model.lowerPositionLimit[q_index].copy(),
        upper=model.upperPositionLimit[q_index].copy(),
        base_link=base_link,
        torso_link=torso,
        left_sole=_frame_id(model, robot.left_sole_frame, "left sole", path),
        right_sole=_frame_id(model, robot.right_sole_frame, "right sole", path),
        camera=_frame_id(model, robot.camera_frame, "camera", path),
        q_nominal=q_nominal,
    )


def load_robot_model(robot: Robot) -> RobotModel:
    """Build (once, cached) the Pinocchio model of a robot.

    Args:
        robot: A loaded robot folder.

    Returns:
        The model with its joint maps and nominal posture.

    Raises:
        RobotError: If the URDF does not load, a named frame is missing, or the nominal
            posture names an unknown joint.
    """
    key = (str(robot.urdf_path), robot.sha256, repr(robot.control))
    if key not in _CACHE:
        _CACHE[key] = _build_robot_model(robot)
    return _CACHE[key]


def urdf_link_masses(urdf_path: Path | str) -> dict[str, float]:
    """Mass of every URDF link that has an inertial, as yourdfpy reads it [kg]."""
    import yourdfpy

    urdf = yourdfpy.URDF.load(str(urdf_path), build_scene_graph=False, load_meshes=False)
    return {name: float(link.inertial.mass) for name, link in urdf.link_map.items()
            if link.inertial is not None and link.inertial.mass is not None}


def pinocchio_link_masses(model: pin.Model) -> dict[str, float]:
    """Mass of the body of every Pinocchio joint, named by its URDF link [kg]."""
    masses = {}
    for frame in model.frames:
        if frame.type == pin.FrameType.BODY and frame.parentJoint > 0:
            parent_body_frame = model.frames[frame.parentFrame]
            if parent_body_frame.type == pin.FrameType.JOINT:
                masses[frame.name] = float(model.inertias[frame.parentJoint].mass)
    return masses


def mujoco_link_masses(model: mujoco.MjModel) -> dict[str, float]:
    """Mass of every MuJoCo body with a non-zero mass, by name [kg]."""
    return {model.body(i).name: float(model.body_mass[i]) for i in range(1, model.nbody)
            if model.body_mass[i] > 0}


def _urdf_colours(urdf_path: Path) -> dict[str, list[float]]:
    """Visual colour of each link (first ``<color rgba>`` under its ``<visual>``)."""
    colours: dict[str, list[float]] = {}
    for link in ET.parse(urdf_path).getroot().iter("link"):
        colour = link.find("visual/material/color")
        if colour is not None and colour.get("rgba"):
            colours[link.get("name", "")] = [float(v) for v in colour.get("rgba", "").split()]
    return colours


def apply_physics_options(target: mujoco.MjSpec | mujoco.MjModel, control: ControlParams) -> None:
    """Set the simulation options the robot's servos were tuned for.

    Time step ``control.physics_timestep``, the implicit-fast integrator (the servo
    damping is integrated implicitly) and elliptic friction cones.

    Args:
        target: A spec (the scene's, after attaching the robot) or a compiled model.
        control: The robot's control parameters.
    """
    if isinstance(target, mujoco.MjModel):
        target.opt.timestep = control.physics_timestep
        target.opt.integrator = int(mujoco.mjtIntegrator.mjINT_IMPLICITFAST)
        target.opt.cone = int(mujoco.mjtCone.mjCONE_ELLIPTIC)
        return
    target.option.timestep = control.physics_timestep
    target.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    target.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC


def robot_mjspec(robot: Robot) -> mujoco.MjSpec:
    """The robot as a self-contained, mesh-free MuJoCo spec.

    The URDF is parsed by MuJoCo (``MjSpec.from_file``); then a free joint named
    :data:`FREEJOINT_NAME` is added to the root link, so it is the model's first joint
    when the robot is the first jointed body of the scene. Each revolute joint gets a
    position servo named like the joint (gains, damping and armature from
    ``control.actuators``; control range = joint range, force range = URDF effort). The
    sole geoms (the collision geoms of the sole frames' parent links) get the contact
    parameters of ``control.contact`` with priority over the terrain; every robot geom has
    ``contype=1, conaffinity=0``: it collides with terrain geoms (default
    ``conaffinity=1``) but never with the robot itself. Sites named like the sole frames
    (``l_sole``, ``r_sole``) and a camera named like the camera frame (``head_camera``,
    looking along the frame's x axis, image up along its z) are added.

    Attaching into a scene (MuJoCo >= 3.2 MjSpec API): place a frame at the world origin
    and attach the robot's root body without prefix, so that every name above stays as
    it is (the simulator finds joints, actuators, sites by these names)::

        scene = mujoco.MjSpec()              # terrain: static geoms of the worldbody
        robot_spec = robot_mjspec(robot)
        frame = scene.worldbody.add_frame()
        frame.attach_body(robot_spec.body(robot_base_link_name), "", "")
        apply_physics_options(scene, load_control_params(robot))

    (``scene.attach(robot_spec, prefix="", frame=frame)`` works as well.) Set the start
    stance with ``qpos0`` or a keyframe from :func:`stairkit.robot.stance.stance_qpos`;
    the free joint's ``qpos`` is ``(x, y, z, qw, qx, qy, qz)`` of the root link.

    Args:
        robot: The robot folder.

    Returns:
        A fresh spec (each call builds a new one; compile it or attach it).

    Raises:
        RobotError: If MuJoCo cannot parse the URDF or a named frame is missing.
    """
    rmodel = load_robot_model(robot)
    control = rmodel.control
    try:
        spec = mujoco.MjSpec.from_file(str(robot.urdf_path))
    except ValueError as exc:
        raise RobotError(f"{robot.urdf_path}: MuJoCo cannot parse the URDF: {exc}") from exc
    spec.modelname = robot.name
    spec.compiler.fusestatic = False  # keep the massless sole and camera links as bodies
    base = spec.body(rmodel.base_link)
    base.add_freejoint(name=FREEJOINT_NAME)
    colours = _urdf_colours(robot.urdf_path)
    sole_links = {sole_link(rmodel, rmodel.left_sole), sole_link(rmodel, rmodel.right_sole)}
    for body in spec.bodies:
        for index, geom in enumerate(body.geoms):
            if not geom.name:
                geom.name = f"{body.name}_geom{index if index else ''}"
            geom.contype = 1
            geom.conaffinity = 0
            if body.name in colours:
                geom.rgba = colours[body.name]
            if body.name in sole_links:
                geom.name = f"{body.name}_sole_geom"
                geom.friction = [control.contact.friction, 0.005, 0.0001]
                geom.solref = list(control.contact.solref)
                geom.solimp = list(control.contact.solimp) + [0.5, 2.0]
                geom.condim = 3
                geom.priority = 1
    for frame_name in (robot.left_sole_frame, robot.right_sole_frame):
        site = spec.body(frame_name).add_site(name=frame_name)
        site.size = [0.01, 0.01, 0.01]
    camera = spec.body(robot.camera_frame).add_camera(name=robot.camera_frame)
    # MuJoCo cameras look along -z with y up: camera x = -frame y, y = frame z.
    camera.quat = [0.5, 0.5, -0.5, -0.5]
    camera.fovy = 58.0
    for name in rmodel.joint_names:
        group = control.actuator_for(name)
        joint = spec.joint(name)
        joint.armature = group.armature
        act = spec.add_actuator(name=name, target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.set_to_position(kp=group.kp, kv=group.kv)
        act.ctrlrange = list(joint.range)
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.forcerange = list(joint.actfrcrange)
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
    return spec


def sole_link(rmodel: RobotModel, frame_id: int) -> str:
    """URDF link carrying a fixed frame (the body frame of the frame's parent joint).

    The sole geom of :func:`robot_mjspec` is named ``<that link>_sole_geom``.
    """
    model = rmodel.model
    parent = model.frames[frame_id].parentJoint
    for frame in model.frames:
        if frame.type == pin.FrameType.BODY and frame.parentJoint == parent \
                and model.frames[frame.parentFrame].type == pin.FrameType.JOINT:
            return str(frame.name)
    raise RobotError(f"no link carries frame {model.frames[frame_id].name!r}")


def sole_geom_name(rmodel: RobotModel, foot: str) -> str:
    """Name of the sole collision geom of the ``left`` or ``right`` foot in the MJCF."""
    return f"{sole_link(rmodel, rmodel.sole_frame(foot))}_sole_geom"
