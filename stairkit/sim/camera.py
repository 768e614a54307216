"""Offscreen images of a scene camera from the simulated state (MuJoCo's renderer)."""

from __future__ import annotations

import mujoco
import numpy as np

from stairkit.errors import SimulationError

__all__ = ["SceneCamera"]


class SceneCamera:
    """One offscreen renderer, re-made when the image size or the scene changes."""

    def __init__(self) -> None:
        self._renderer: mujoco.Renderer | None = None

    def close(self) -> None:
        """Release the renderer (the scene was replaced)."""
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    def render(self, model: mujoco.MjModel, data: mujoco.MjData, camera: str, width: int,
               height: int, depth: bool = False) -> np.ndarray:
        """An image of the named camera.

        Needs an OpenGL backend (``MUJOCO_GL=egl`` headless).

        Returns:
            (height, width, 3) uint8 RGB, or (height, width) depth [m] with ``depth``.

        Raises:
            SimulationError: If the camera is unknown or MuJoCo cannot render.
        """
        if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera) < 0:
            raise SimulationError(f"render: no camera named {camera!r} in the scene")
        try:
            r = self._renderer
            if r is None or (r.width, r.height) != (width, height):
                self.close()
                model.vis.global_.offwidth = max(model.vis.global_.offwidth, width)
                model.vis.global_.offheight = max(model.vis.global_.offheight, height)
                r = self._renderer = mujoco.Renderer(model, height, width)
            if depth:
                r.enable_depth_rendering()
            else:
                r.disable_depth_rendering()
            mujoco.mj_forward(model, data)
            r.update_scene(data, camera)
            return r.render().copy()
        except Exception as exc:  # GL failures surface as assorted exception types
            raise SimulationError(f"render: MuJoCo cannot render offscreen: {exc}") from exc
