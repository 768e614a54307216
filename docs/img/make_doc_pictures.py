"""Draw the pictures of README.md and docs/architecture.md.

Run from the repository root: ``MUJOCO_GL=egl python docs/img/make_doc_pictures.py``.
It builds the five bundled worlds (``scenarios.png``: perspective views of their MJCF scenes,
as the paper's Fig. 7) and walks ``worlds/rod.yaml`` in physics (``walk_rod.png``: frames
of the replay).
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
from PIL import Image

from stairkit.cli.pipeline import plan_prepared, prepare_world
from stairkit.scene import build_scene
from stairkit.sim import run_walk

HERE = Path(__file__).resolve().parent
WORLDS = ["rod", "ditch", "corridor", "maze", "spacious"]


def _view(model: mujoco.MjModel, data: mujoco.MjData, lookat: np.ndarray, distance: float,
          azimuth: float, elevation: float, size: tuple[int, int] = (480, 640)) -> np.ndarray:
    renderer = mujoco.Renderer(model, *size)
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.lookat[:] = lookat
    camera.distance, camera.azimuth, camera.elevation = distance, azimuth, elevation
    renderer.update_scene(data, camera)
    image = renderer.render()
    renderer.close()
    return image


def scenarios() -> None:
    """The five worlds, each seen from above at an angle, with the robot at its start."""
    images = []
    for name in WORLDS:
        prepared = prepare_world(Path("worlds") / f"{name}.yaml")
        scene = build_scene(prepared.emap, prepared.robot, prepared.world.start)
        model = mujoco.MjModel.from_xml_string(scene.xml)
        data = mujoco.MjData(model)
        mujoco.mj_resetDataKeyframe(model, data, 0)
        mujoco.mj_forward(model, data)
        (x0, y0, x1, y1) = prepared.world.map.extent
        centre = np.array([(x0 + x1) / 2, (y0 + y1) / 2, 0.0])
        span = max(x1 - x0, y1 - y0)
        images.append(_view(model, data, centre, 1.3 * span, 120.0, -55.0, (420, 420)))
    Image.fromarray(np.concatenate(images, axis=1)).save(HERE / "scenarios.png")


def walk() -> None:
    """Frames of a physics walk of the rod world (deterministic plan)."""
    prepared = prepare_world(Path("worlds/rod.yaml"))
    outcome = plan_prepared(prepared, iterations=40000, seed=0)
    walked = run_walk(prepared, outcome.plan, mode="physics")
    model = mujoco.MjModel.from_xml_string(walked.walk.mjcf)
    data = mujoco.MjData(model)
    qpos = walked.result.recording.qpos
    frames = []
    for k in np.linspace(0, len(qpos) - 1, 5).astype(int):
        data.qpos[:] = qpos[k]
        mujoco.mj_forward(model, data)
        frames.append(_view(model, data, data.qpos[:3].copy(), 3.0, 140.0, -20.0, (360, 300)))
    Image.fromarray(np.concatenate(frames, axis=1)).save(HERE / "walk_rod.png")


if __name__ == "__main__":
    scenarios()
    walk()
