"""Head-mounted depth camera (paper §4.2): MuJoCo depth images to world-frame points.

:class:`DepthCamera` renders the scene's ``head_camera`` (the camera the robot's spec puts
at its camera frame, :func:`stairkit.robot.model.robot_mjspec`) with
:class:`mujoco.Renderer` in depth mode, drawing only the terrain's geom group
(:data:`stairkit.scene.TERRAIN_GROUP`), so the robot never sees itself. The depth image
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
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from stairkit.errors import SimulationError
from stairkit.scene import TERRAIN_GROUP

__all__ = ["CameraParams", "DepthCamera", "depth_to_points", "to_open3d"]


@dataclass(frozen=True)
class CameraParams:
    """Numbers of the depth camera (``online.camera`` of ``robot.yaml``).

    Attributes:
        width: Image width [px].
        height: Image height [px].
        far: Depths beyond this are dropped [m].
        noise: (a, b, c) of ``sigma(d) = a + b (d - c)^2`` [m, 1/m, m]; None: no noise.
        normal_min_z: Keep points whose unit normal has ``|n_z|`` at least this (0: all).
    """

    width: int = 160
    height: int = 120
    far: float = 8.0
    noise: tuple[float, float, float] | None = (0.0012, 0.0019, 0.4)
    normal_min_z: float = 0.9

    @classmethod
    def from_sections(cls, camera: dict[str, Any], mapping: dict[str, Any]) -> CameraParams:
        """Read ``online.camera`` (and ``normal_min_z`` of ``online.mapping``).

        Raises:
            SimulationError: On a non-positive size or range.
        """
        try:
            noise = camera.get("noise", cls.noise)
            params = cls(width=int(camera.get("width", 160)),
                         height=int(camera.get("height", 120)),
                         far=float(camera.get("far", 8.0)),
                         noise=None if noise is None else tuple(float(v) for v in noise),
                         normal_min_z=float(mapping.get("normal_min_z", 0.9)))
        except (TypeError, ValueError) as exc:
            raise SimulationError(f"online.camera: expected numbers ({exc})") from exc
        if params.width < 2 or params.height < 2 or not params.far > 0:
            raise SimulationError("online.camera: expected width, height >= 2 and far > 0")
        return params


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
    f = 0.5 * h / math.tan(0.5 * math.radians(fovy_deg))
    u = (np.arange(w) + 0.5 - 0.5 * w) / f
    v = (np.arange(h) + 0.5 - 0.5 * h) / f
    x_cam = u[None, :] * depth
    y_cam = -v[:, None] * depth
    local = np.stack([x_cam, y_cam, -depth], axis=-1)
    return local @ np.asarray(cam_mat).T + np.asarray(cam_pos)


def _horizontal(points: np.ndarray, min_z: float) -> np.ndarray:
    """(H, W) mask of pixels whose surface normal (image neighbours) is near vertical."""
    du = points[:-1, 1:] - points[:-1, :-1]
    dv = points[1:, :-1] - points[:-1, :-1]
    normal = np.cross(du, dv)
    norm = np.linalg.norm(normal, axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        ok = np.abs(normal[..., 2]) >= min_z * norm
    mask = np.zeros(points.shape[:2], dtype=bool)
    mask[:-1, :-1] = ok & (norm > 0)
    return mask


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
        try:
            self.renderer = mujoco.Renderer(model, self.params.height, self.params.width)
        except Exception as exc:  # mujoco raises plain RuntimeError/FatalError subclasses
            raise SimulationError(f"depth camera: cannot render offscreen ({exc}); set "
                                  "MUJOCO_GL=egl or MUJOCO_GL=osmesa") from exc
        self.renderer.enable_depth_rendering()
        self.option = mujoco.MjvOption()
        self.option.geomgroup[:] = 0
        self.option.geomgroup[TERRAIN_GROUP] = 1
        self.rng = np.random.default_rng(seed)

    def depth(self, data: mujoco.MjData) -> np.ndarray:
        """Depth image (H, W) [m] at the current ``data`` (NaN beyond ``far``), noise added."""
        self.renderer.update_scene(data, camera=self.camera_id, scene_option=self.option)
        depth = np.array(self.renderer.render(), dtype=np.float64)
        depth[(depth >= self.params.far) | (depth <= 0)] = np.nan
        noise = self.params.noise
        if noise is not None:
            a, b, c = noise
            sigma = a + b * (depth - c) ** 2
            depth = depth + sigma * self.rng.standard_normal(depth.shape)
        return depth

    def points(self, data: mujoco.MjData) -> np.ndarray:
        """World-frame points (N, 3) [m] of the terrain seen now (horizontal surfaces)."""
        depth = self.depth(data)
        cam_pos = data.cam_xpos[self.camera_id]
        cam_mat = data.cam_xmat[self.camera_id].reshape(3, 3)
        grid = depth_to_points(depth, self.fovy, cam_pos, cam_mat)
        keep = np.isfinite(depth)
        if self.params.normal_min_z > 0:
            keep &= _horizontal(grid, self.params.normal_min_z)
        return grid[keep]

    def close(self) -> None:
        """Free the OpenGL context."""
        self.renderer.close()


def to_open3d(points: np.ndarray) -> Any:
    """An ``open3d.geometry.PointCloud`` of ``points`` (N, 3), for PLY files and viewing."""
    import open3d as o3d

    cloud = o3d.geometry.PointCloud()
    cloud.points = o3d.utility.Vector3dVector(np.asarray(points, dtype=np.float64))
    return cloud
