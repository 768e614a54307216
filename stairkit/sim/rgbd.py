"""Head-mounted depth camera (paper §4.2): MuJoCo depth images to world-frame points.

:class:`DepthCamera` renders the scene's ``head_camera`` (the camera the robot's spec puts
at its camera frame, :func:`stairkit.robot.model.robot_mjspec`) and sees only the terrain's
geom group (:data:`stairkit.scene.TERRAIN_GROUP`), so the robot never sees itself. Two
backends give the same depth image:

* ``renderer``: :class:`mujoco.Renderer` in depth mode (OpenGL; MuJoCo picks its GL
  backend when it is first imported, so ``MUJOCO_GL=egl`` or ``osmesa`` must be set
  before that on machines without a display);
* ``raycast``: one :func:`mujoco.mj_multiRay` per image through the pixel centres (CPU,
  no OpenGL, about 25 ms for 160 x 120 rays in the maze world);
* ``auto`` (default): the renderer if an OpenGL context can be made (``MUJOCO_GL`` or a
  display is set), else raycast.

The depth image
(distance along the optical axis [m]) is back-projected with the pinhole model of the
camera's ``fovy`` and placed in the world by the camera pose of ``MjData``
(``cam_xpos``, ``cam_xmat``; MuJoCo cameras look along -z with y up). Optional noise:
``sigma(d) = a + b (d - c)^2`` on the depth (Kinect-like, Nguyen et al. 2012).

Points whose surface is not horizontal (risers, walls; normal from the image-space
neighbours) are dropped by default: the world of stairs has horizontal patches only.
Set ``MUJOCO_GL=egl`` (or ``osmesa``) on machines without a display.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np

from stairkit.errors import SimulationError
from stairkit.robot.online_params import BACKENDS, CameraParams
from stairkit.scene import TERRAIN_GROUP

__all__ = ["BACKENDS", "FACE_MAX_NZ", "CameraParams", "DepthCamera", "Scan",
           "depth_to_points", "pixel_rays", "to_open3d"]

#: Free-space rays are taken on every RAY_STRIDE-th pixel of rows and columns.
RAY_STRIDE = 2
#: Free length kept short of a hit, besides 3 noise sigmas, along the optical axis [m].
RAY_MARGIN = 0.04
#: A point is on a steep face (a wall, a riser) when its normal's ``|n_z|`` is below this
#: (60 degrees from vertical): far floor, whose normals depth noise tilts past
#: ``normal_min_z``, stays out (measured on ``corridor_online`` with ``normal_min_z``
#: as the limit: floor cells got face bounds up to 7 mm above the floor).
FACE_MAX_NZ = 0.5


def pixel_rays(width: int, height: int, fovy_deg: float) -> np.ndarray:
    """(H, W, 3) ray of each pixel centre in the camera frame, with unit depth (z = -1)."""
    f = 0.5 * height / math.tan(0.5 * math.radians(fovy_deg))
    u = (np.arange(width) + 0.5 - 0.5 * width) / f
    v = (np.arange(height) + 0.5 - 0.5 * height) / f
    rays = np.empty((height, width, 3))
    rays[..., 0] = u[None, :]
    rays[..., 1] = -v[:, None]
    rays[..., 2] = -1.0
    return rays


def depth_to_points(depth: np.ndarray, fovy_deg: float, cam_pos: np.ndarray,
                    cam_mat: np.ndarray) -> np.ndarray:
    """Back-project a depth image to world points, image-shaped.

    Args:
        depth: (H, W) depth along the optical axis [m] (NaN: no return).
        fovy_deg: Vertical field of view [deg].
        cam_pos: (3,) camera position in the world [m].
        cam_mat: (3, 3) camera orientation (columns: camera x, y, z in the world).

    Returns:
        (H, W, 3) world points [m] (NaN where the depth is NaN).
    """
    h, w = depth.shape
    local = pixel_rays(w, h, fovy_deg) * depth[..., None]
    return local @ np.asarray(cam_mat).T + np.asarray(cam_pos)


def _normal_z(points: np.ndarray, step: int = 2) -> np.ndarray:
    """(H, W) |n_z| / |n| of each pixel's surface normal (NaN where it is not defined).

    The normal of a pixel is the cross product of the differences between its neighbours
    ``step`` pixels away on each side (a baseline of ``2 step`` pixels, so that depth noise
    hardly tilts the normal of a vertical riser into the horizontal ones). Pixels within
    ``step`` of the border, or with a neighbour without depth, have none.
    """
    du = points[step:-step, 2 * step:] - points[step:-step, :-2 * step]
    dv = points[2 * step:, step:-step] - points[:-2 * step, step:-step]
    normal = np.cross(du, dv)
    norm = np.linalg.norm(normal, axis=-1)
    out = np.full(points.shape[:2], np.nan)
    with np.errstate(invalid="ignore", divide="ignore"):
        out[step:-step, step:-step] = np.where(norm > 0, np.abs(normal[..., 2]) / norm, np.nan)
    return out


def _horizontal(points: np.ndarray, min_z: float, step: int = 2) -> np.ndarray:
    """(H, W) mask of pixels whose surface normal is near vertical (:func:`_normal_z`)."""
    with np.errstate(invalid="ignore"):
        return _normal_z(points, step) >= min_z


@dataclass(frozen=True)
class Scan:
    """What one depth image says about the terrain (world frame).

    Attributes:
        points: (N, 3) points on horizontal surfaces [m].
        variances: (N,) vertical variance of each point from the noise model [m^2]: the
            depth's ``sigma(d)^2`` times the squared world-z component of the pixel's
            unit-depth ray (a depth error moves the point along its ray).
        origin: (3,) camera position [m].
        ray_ends: (M, 3) a point on each free-space ray [m].
        ray_lengths: (M,) free length of each ray from ``origin`` [m].
        faces: (K, 3) points on steep surfaces (walls, risers, crates' sides: ``|n_z|``
            of the normal below :data:`FACE_MAX_NZ`) [m]; each is a lower bound of its
            cell's height.
        horizontal: (N,) horizontal variance of each point from the noise model [m^2]:
            ``sigma(d)^2`` times the squared horizontal length of the pixel's unit-depth
            ray (how far along its ray, horizontally, noise moves the point; None: not
            given).
    """

    points: np.ndarray
    variances: np.ndarray
    origin: np.ndarray
    ray_ends: np.ndarray
    ray_lengths: np.ndarray
    faces: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    horizontal: np.ndarray | None = None


class DepthCamera:
    """Depth images of the terrain from a named camera of a MuJoCo model.

    Args:
        model: The compiled scene.
        camera: Camera name (the robot's camera frame, ``head_camera``).
        params: Camera parameters.
        seed: Seed of the noise generator.

    Raises:
        SimulationError: If the camera is missing or no OpenGL context can be made.
    """

    def __init__(self, model: mujoco.MjModel, camera: str, params: CameraParams | None = None,
                 seed: int = 0) -> None:
        self.params = params or CameraParams()
        self.camera_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
        if self.camera_id < 0:
            raise SimulationError(f"scene: no camera named {camera!r}")
        self.fovy = float(model.cam_fovy[self.camera_id])
        self.model = model
        self.option = mujoco.MjvOption()
        self.option.geomgroup[:] = 0
        self.option.geomgroup[TERRAIN_GROUP] = 1
        self.rng = np.random.default_rng(seed)
        self.renderer: mujoco.Renderer | None = None
        backend = self.params.backend
        if backend == "auto" and not (os.environ.get("MUJOCO_GL") or os.environ.get("DISPLAY")):
            backend = "raycast"  # MuJoCo would try GLFW, which needs a display
        if backend in ("auto", "renderer"):
            try:
                self.renderer = mujoco.Renderer(model, self.params.height, self.params.width)
                self.renderer.enable_depth_rendering()
            except Exception as exc:  # GL failures surface as assorted exception types
                if self.params.backend == "renderer":
                    raise SimulationError(f"depth camera: cannot render offscreen ({exc}); "
                                          "set MUJOCO_GL=egl or osmesa before importing "
                                          "mujoco, or use the raycast backend") from exc
        self.backend = "renderer" if self.renderer is not None else "raycast"
        self._rays = pixel_rays(self.params.width, self.params.height, self.fovy)
        rays = self._rays.reshape(-1, 3)
        self._ray_norm = np.linalg.norm(rays, axis=1)
        self._rays_unit = rays / self._ray_norm[:, None]
        self._geomgroup = np.asarray(self.option.geomgroup, dtype=np.uint8)

    def _raycast_depth(self, data: mujoco.MjData) -> np.ndarray:
        """Depth along the optical axis by one ray per pixel centre [m] (NaN: no hit)."""
        n = self._rays_unit.shape[0]
        directions = self._rays_unit @ data.cam_xmat[self.camera_id].reshape(3, 3).T
        geom = np.zeros(n, dtype=np.int32)
        dist = np.zeros(n)
        mujoco.mj_multiRay(self.model, data, data.cam_xpos[self.camera_id].copy(),
                           directions.reshape(-1), self._geomgroup, 1, -1, geom, dist, None,
                           n, self.params.far * float(self._ray_norm.max()))
        depth = np.where(geom >= 0, dist / self._ray_norm, np.nan)
        return depth.reshape(self.params.height, self.params.width)

    def depth(self, data: mujoco.MjData) -> np.ndarray:
        """Depth image (H, W) [m] at the current ``data`` (NaN beyond ``far``), noise added."""
        if self.renderer is not None:
            self.renderer.update_scene(data, camera=self.camera_id, scene_option=self.option)
            depth = np.array(self.renderer.render(), dtype=np.float64)
        else:
            depth = self._raycast_depth(data)
        depth[~(depth < self.params.far) | (depth <= 0)] = np.nan
        if self.params.noise is not None:
            depth = depth + self.sigma(depth) * self.rng.standard_normal(depth.shape)
        return depth

    def points(self, data: mujoco.MjData) -> np.ndarray:
        """World-frame points (N, 3) [m] of the terrain seen now (horizontal surfaces)."""
        return self.scan(data).points

    def sigma(self, depth: np.ndarray) -> np.ndarray:
        """Standard deviation of the depth noise at ``depth`` [m] (0 without noise)."""
        if self.params.noise is None:
            return np.zeros_like(depth)
        a, b, c = self.params.noise
        return a + b * (depth - c) ** 2

    def scan(self, data: mujoco.MjData) -> Scan:
        """One depth image as surface points and free-space rays (world frame)."""
        depth = self.depth(data)
        cam_pos = np.array(data.cam_xpos[self.camera_id], dtype=np.float64)
        cam_mat = data.cam_xmat[self.camera_id].reshape(3, 3)
        grid = depth_to_points(depth, self.fovy, cam_pos, cam_mat)
        hit = np.isfinite(depth)
        keep = hit.copy()
        steep = np.zeros_like(hit)
        if self.params.normal_min_z > 0:
            nz = _normal_z(grid)
            with np.errstate(invalid="ignore"):
                keep &= nz >= self.params.normal_min_z
                steep = hit & (nz < FACE_MAX_NZ)
        # Free-space rays on every other pixel: up to the hit less 3 sigma and 4 cm along
        # the ray, or up to the far range when nothing was hit.
        s = RAY_STRIDE
        sub_depth = depth[::s, ::s]
        norm = np.linalg.norm(self._rays[::s, ::s], axis=-1)
        reach = np.where(np.isfinite(sub_depth), sub_depth, self.params.far)
        far_points = depth_to_points(np.full_like(sub_depth, self.params.far), self.fovy,
                                     cam_pos, cam_mat)
        ends = np.where(np.isfinite(sub_depth)[..., None], grid[::s, ::s], far_points)
        margin = np.where(np.isfinite(sub_depth), 3.0 * self.sigma(reach) + RAY_MARGIN, 0.0)
        lengths = reach * norm - margin * norm
        world_rays = self._rays @ np.asarray(cam_mat).T
        sigma = self.sigma(depth)
        variances = (sigma * world_rays[..., 2]) ** 2
        horizontal = sigma**2 * (world_rays[..., 0] ** 2 + world_rays[..., 1] ** 2)
        return Scan(points=grid[keep], variances=variances[keep], origin=cam_pos,
                    ray_ends=ends.reshape(-1, 3), ray_lengths=np.maximum(lengths, 0.0).reshape(-1),
                    faces=grid[steep], horizontal=horizontal[keep])

    def close(self) -> None:
        """Free the OpenGL context (renderer backend)."""
        if self.renderer is not None:
            self.renderer.close()


def to_open3d(points: np.ndarray) -> Any:
    """An ``open3d.geometry.PointCloud`` of ``points`` (N, 3), for PLY files and viewing."""
    import open3d as o3d

    cloud = o3d.geometry.PointCloud()
    cloud.points = o3d.utility.Vector3dVector(np.asarray(points, dtype=np.float64))
    return cloud
