"""The MJCF scene: terrain boxes, floor, light, cameras and the robot at its start stance.

Scene building is kept apart from physics (as in dm_control's ``mjcf``): this module only
describes the world with :class:`mujoco.MjSpec` and returns self-contained XML text. The
robot's own spec is the base of the scene, so its options, defaults and assets are kept,
and its floating base stays the model's first joint (the terrain has no joints).

Cameras: ``overview`` (fixed, the whole extent from the south) and, with a robot,
``track`` (follows the robot's centre of mass from behind its start heading).

Terrain geoms (``terrain_floor``, ``terrain{j}/box{k}``) are boxes in geom group
:data:`TERRAIN_GROUP`, each reaching from its top
down to the floor at ``floor_z = min(0, lowest finite height) - HOLE_DEPTH``; a plane at
``floor_z`` closes holes and the outside of the extent, deeper than any step can reach.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Protocol

import mujoco
import numpy as np

from stairkit.errors import SceneError
from stairkit.scene.colors import HeightColors
from stairkit.scene.cover import TerrainCover, cover_terrain
from stairkit.scene.start import START_KEY, StanceFeet, feet_on_map, mount_robot_spec

__all__ = [
    "TERRAIN_GROUP",
    "HOLE_DEPTH",
    "START_KEY",
    "Scene",
    "build_scene_spec",
    "build_scene",
]

#: Geom group of every terrain geom (boxes and floor); robot geoms use other groups.
TERRAIN_GROUP = 2
#: Terrain boxes per attached chunk spec (see :func:`_add_terrain`).
TERRAIN_CHUNK = 1000
#: Depth of the floor below ``min(0, lowest finite height)`` [m]; no step reaches it.
HOLE_DEPTH = 6.0


class HeightGrid(Protocol):
    """What the scene needs of an elevation map (read-only attributes)."""

    @property
    def heights(self) -> np.ndarray:
        """Elevation map (ny, nx) [m]."""

    @property
    def origin(self) -> Any:
        """Grid corner (xmin, ymin) [m]."""

    @property
    def resolution(self) -> float:
        """Cell side [m]."""


@dataclass(frozen=True)
class Scene:
    """A built scene.

    Attributes:
        xml: Self-contained MJCF text (loads with :func:`mujoco.MjModel.from_xml_string`).
        n_boxes: Number of terrain boxes.
        floor_z: Height of the common floor under every box and of the hole floor [m].
        top_z: Highest terrain height [m] (``floor_z`` if no cell is finite).
        levels: The distinct finite heights of the map, sorted [m].
        start_qpos: Start stance (nq,), also the keyframe :data:`START_KEY` (which the
            XML text holds to about 6 significant digits); ``None`` without a robot.
        root_body: Name of the robot's floating-base body; ``None`` without a robot.
        feet: Start feet poses ``(x, y, z, yaw)`` on the map; ``None`` without a start.
    """

    xml: str
    n_boxes: int
    floor_z: float
    top_z: float
    levels: np.ndarray
    start_qpos: np.ndarray | None = None
    root_body: str | None = None
    feet: StanceFeet | None = None

    def model(self) -> mujoco.MjModel:
        """Compile :attr:`xml` into a MuJoCo model."""
        return mujoco.MjModel.from_xml_string(self.xml)


def _look_at_quat(eye: np.ndarray, target: np.ndarray) -> np.ndarray:
    """Quaternion (w, x, y, z) of a camera at ``eye`` looking at ``target`` (x right, z back)."""
    back = eye - target
    back /= np.linalg.norm(back)
    right = np.cross(np.array([0.0, 0.0, 1.0]), back)
    if np.linalg.norm(right) < 1e-9:
        right = np.array([1.0, 0.0, 0.0])
    right /= np.linalg.norm(right)
    up = np.cross(back, right)
    mat = np.stack([right, up, back], axis=1)
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, mat.reshape(-1))
    return quat


def _add_visuals(spec: mujoco.MjSpec) -> None:
    """Skybox, floor material, light and offscreen size."""
    spec.add_texture(
        name="stairkit_sky", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT,
        rgb1=[0.45, 0.62, 0.85], rgb2=[0.9, 0.93, 0.97], width=512, height=3072,
    )
    spec.add_texture(
        name="stairkit_grid", type=mujoco.mjtTexture.mjTEXTURE_2D,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
        rgb1=[0.25, 0.27, 0.3], rgb2=[0.18, 0.2, 0.22], width=300, height=300,
    )
    spec.add_material(
        name="stairkit_floor", textures=["", "stairkit_grid"], texrepeat=[1.0, 1.0],
        texuniform=True, reflectance=0.05,
    )
    spec.visual.global_.offwidth = max(spec.visual.global_.offwidth, 1280)
    spec.visual.global_.offheight = max(spec.visual.global_.offheight, 720)


def _add_terrain(
    spec: mujoco.MjSpec, cover: TerrainCover, origin: tuple[float, float], resolution: float,
    floor_z: float,
) -> None:
    """Add one box geom per box of the cover, from its top down to ``floor_z``, and the floor.

    Rotated boxes (:attr:`TerrainCover.rotated`) come first, then the exact cell boxes.
    Boxes are added to small specs of :data:`TERRAIN_CHUNK` geoms each, then attached to
    the world body: :meth:`mujoco.MjsBody.add_geom` slows down with the number of
    elements already in a spec (MuJoCo 4.0.1), so 35 000 boxes take 1.4 s this way
    instead of 4 s. Chunk ``j`` holds geoms ``terrain{j}/box{k}`` (``k`` counts all
    boxes); the empty default class each attach brings is deleted.
    """
    spec.worldbody.add_geom(
        name="terrain_floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0.0, 0.0, 1.0],
        pos=[0.0, 0.0, floor_z], material="stairkit_floor", group=TERRAIN_GROUP,
    )
    rot, cells = cover.rotated, cover.cells
    xy_min, xy_max = cells.bounds_world(origin, resolution)
    centre = np.concatenate([np.asarray(origin) + resolution * rot.centre,
                             0.5 * (xy_min + xy_max)])
    half = np.concatenate([resolution * rot.half, 0.5 * (xy_max - xy_min)])
    yaw = np.concatenate([rot.yaw, np.zeros(len(cells))])
    top = cover.tops
    z_centre = 0.5 * (top + floor_z)
    z_half = 0.5 * (top - floor_z)
    rgba = HeightColors(np.unique(top)).rgba(top)
    for j, first in enumerate(range(0, len(top), TERRAIN_CHUNK)):
        chunk = mujoco.MjSpec()
        for k in range(first, min(first + TERRAIN_CHUNK, len(top))):
            geom = chunk.worldbody.add_geom(
                name=f"box{k}", type=mujoco.mjtGeom.mjGEOM_BOX,
                size=[half[k, 0], half[k, 1], z_half[k]],
                pos=[centre[k, 0], centre[k, 1], z_centre[k]],
                rgba=rgba[k], group=TERRAIN_GROUP,
            )
            if yaw[k] != 0.0:
                geom.quat = [math.cos(0.5 * yaw[k]), 0.0, 0.0, math.sin(0.5 * yaw[k])]
        prefix = f"terrain{j}/"
        spec.attach(chunk, frame=spec.worldbody.add_frame(), prefix=prefix)
        spec.delete(spec.find_default(f"{prefix}main"))


def _add_overview_camera(
    spec: mujoco.MjSpec, origin: tuple[float, float], size_xy: tuple[float, float], top_z: float
) -> None:
    """A fixed camera looking at the whole extent from the south, 55 degrees up."""
    target = np.array([origin[0] + 0.5 * size_xy[0], origin[1] + 0.5 * size_xy[1], top_z])
    span = max(size_xy[0], size_xy[1], 1.0)
    distance = 1.5 * span  # the default 45 degree field of view holds the whole extent
    elevation = np.deg2rad(55.0)
    eye = target + distance * np.array([0.0, -np.cos(elevation), np.sin(elevation)])
    spec.worldbody.add_camera(name="overview", pos=eye, quat=_look_at_quat(eye, target))
    spec.worldbody.add_light(
        name="sun", pos=[target[0], target[1], top_z + span + 5.0], dir=[0.3, 0.4, -1.0],
        type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL, castshadow=True,
        diffuse=[0.8, 0.8, 0.8], ambient=[0.25, 0.25, 0.25],
    )


def _add_tracking_camera(spec: mujoco.MjSpec, feet: StanceFeet) -> None:
    """A camera behind, left of and above the start stance that follows the robot's CoM.

    High enough (2.5 m above the feet) to look over the bundled worlds' 1.2 m walls.
    """
    (lx, ly, lz, lyaw), (rx, ry, rz, ryaw) = feet.left, feet.right
    centre = np.array([0.5 * (lx + rx), 0.5 * (ly + ry), 0.5 * (lz + rz) + 0.8])
    yaw = math.atan2(math.sin(lyaw) + math.sin(ryaw), math.cos(lyaw) + math.cos(ryaw))
    c, s = math.cos(yaw), math.sin(yaw)
    back, side, up = -1.9, 1.0, 1.7
    eye = centre + np.array([c * back - s * side, s * back + c * side, up])
    spec.worldbody.add_camera(
        name="track", pos=eye, quat=_look_at_quat(eye, centre),
        mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
    )


def build_scene_spec(
    emap: HeightGrid, robot: Any | None = None, start: Any | None = None, name: str = "stairkit",
    stance_map: HeightGrid | None = None,
) -> tuple[mujoco.MjSpec, TerrainCover, float, StanceFeet | None]:
    """Describe the scene as an :class:`mujoco.MjSpec` (nothing compiled yet).

    Args:
        emap: Elevation map (``heights`` (ny, nx), ``origin`` (xmin, ymin), ``resolution``).
        robot: A :class:`~stairkit.robot.Robot`, or ``None`` for the terrain alone.
        start: The world's ``start`` (``left``/``right`` = (x, y, yaw)), or ``None``.
        name: Model name.
        stance_map: The map whose heights place the start feet (default ``emap``): a world
            event's scene keeps the stance of the world's first terrain, whatever the
            event put at the start since (the walk carries the robot's state over anyway).

    Returns:
        ``(spec, cover, floor_z, feet)``: the terrain's boxes are
        :func:`~stairkit.scene.cover.cover_terrain`'s.

    Raises:
        SceneError: If a start foot is not on finite ground or the robot spec is unusable.
    """
    heights = np.asarray(emap.heights)
    origin = (float(emap.origin[0]), float(emap.origin[1]))
    resolution = float(emap.resolution)
    cover = cover_terrain(heights)
    tops = cover.tops
    lowest = float(tops.min()) if len(cover) else 0.0
    top_z = float(tops.max()) if len(cover) else 0.0
    floor_z = min(0.0, lowest) - HOLE_DEPTH
    feet = feet_on_map(emap if stance_map is None else stance_map, start) \
        if start is not None else None
    if robot is not None:
        spec = mount_robot_spec(robot, feet)
    else:
        spec = mujoco.MjSpec()
    spec.modelname = name
    _add_visuals(spec)
    _add_terrain(spec, cover, origin, resolution, floor_z)
    ny, nx = heights.shape
    _add_overview_camera(spec, origin, (nx * resolution, ny * resolution), top_z)
    if robot is not None and feet is not None:
        _add_tracking_camera(spec, feet)
    return spec, cover, floor_z, feet


def build_scene(
    emap: HeightGrid, robot: Any | None = None, start: Any | None = None, name: str = "stairkit",
    stance_map: HeightGrid | None = None,
) -> Scene:
    """Build the self-contained MJCF scene of a world.

    Args:
        emap: Elevation map (``heights``, ``origin``, ``resolution``).
        robot: A :class:`~stairkit.robot.Robot` (placed at its start stance), or ``None``.
        start: The world's ``start``; required with a robot.
        name: Model name (the world's name).
        stance_map: The map that places the start feet (default ``emap``;
            :func:`build_scene_spec`).

    Returns:
        The :class:`Scene`.

    Raises:
        SceneError: If the scene cannot be built or MuJoCo rejects it.
    """
    if robot is not None and start is None:
        raise SceneError("build_scene: a robot needs a start stance")
    spec, cover, floor_z, feet = build_scene_spec(emap, robot, start, name, stance_map)
    try:
        # The XML is a faithful dump of the compiled spec (no attached prefixes, builtin
        # textures only); tests reload it for every bundled world. Parsing it again here
        # would triple the time on large maps.
        model = spec.compile()
        xml = spec.to_xml()
    except (ValueError, mujoco.FatalError) as exc:
        raise SceneError(f"scene {name!r}: MuJoCo rejected the scene: {exc}") from exc
    start_qpos = None
    root_body = None
    if robot is not None:
        key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, START_KEY)
        start_qpos = np.array(model.key_qpos[key], dtype=np.float64)
        root_body = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, int(model.jnt_bodyid[0]))
    tops = cover.tops
    top_z = float(tops.max()) if len(cover) else floor_z
    return Scene(
        xml=xml, n_boxes=len(cover), floor_z=floor_z, top_z=top_z,
        levels=np.unique(tops),
        start_qpos=start_qpos, root_body=root_body, feet=feet,
    )
