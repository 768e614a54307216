"""The terrain cover: rotated boxes over flat areas, exact boxes elsewhere, rays = the map."""

from __future__ import annotations

import math
from types import SimpleNamespace

import mujoco
import numpy as np
import pytest

from stairkit.robot import load_robot
from stairkit.robot.model import load_robot_model
from stairkit.scene import TERRAIN_GROUP, build_scene, decompose_boxes
from stairkit.scene.cover import RotatedBoxes, cover_heights, cover_terrain
from stairkit.sim.physics import PhysicsScene

HOLE = -np.inf


def rotated_patches(rng: np.random.Generator, shape=(120, 160)) -> np.ndarray:
    """A grid painted with random rotated rectangles, holes and unknown cells (cell units)."""
    ny, nx = shape
    heights = np.full(shape, rng.choice([0.0, HOLE]), dtype=np.float32)
    gy, gx = np.mgrid[0:ny, 0:nx] + 0.5
    for _ in range(int(rng.integers(3, 12))):
        cx, cy = rng.uniform(0, nx), rng.uniform(0, ny)
        hu, hv = rng.uniform(3, 30), rng.uniform(3, 20)
        yaw = rng.uniform(-math.pi, math.pi)
        c, s = math.cos(yaw), math.sin(yaw)
        u, v = c * (gx - cx) + s * (gy - cy), -s * (gx - cx) + c * (gy - cy)
        z = rng.choice([HOLE, -0.16, 0.08, 0.16, 0.32]) if rng.random() < 0.9 else np.nan
        heights[(np.abs(u) <= hu) & (np.abs(v) <= hv)] = z
    return heights


@pytest.mark.parametrize("seed", range(25))
def test_a_ray_at_every_cell_centre_meets_its_height(seed: int) -> None:
    heights = rotated_patches(np.random.default_rng(seed))
    cover = cover_terrain(heights)
    want = np.where(np.isfinite(heights), heights, -np.inf)  # holes and unknown: no box
    np.testing.assert_array_equal(cover_heights(cover, heights.shape), want)
    assert len(cover) <= len(decompose_boxes(heights))


def test_a_rotated_tread_is_one_box() -> None:
    heights = np.zeros((100, 100), dtype=np.float32)
    gy, gx = np.mgrid[0:100, 0:100] + 0.5
    c, s = math.cos(0.6), math.sin(0.6)
    u, v = c * (gx - 50) + s * (gy - 50), -s * (gx - 50) + c * (gy - 50)
    heights[(np.abs(u) <= 15.5) & (np.abs(v) <= 9.5)] = 0.16
    cover = cover_terrain(heights)
    tread = np.flatnonzero(np.isclose(cover.rotated.top, 0.16))
    assert len(tread) == 1  # the tread is one rotated box
    k = int(tread[0])
    assert cover.rotated.yaw[k] % (math.pi / 2) == pytest.approx(0.6, abs=0.02)
    np.testing.assert_allclose(np.sort(cover.rotated.half[k]), [9.5, 15.5], atol=0.5)
    # what is left to exact boxes: the ground, and a few border cells of the tread
    assert len(cover.cells) < len(decompose_boxes(heights)) / 3
    np.testing.assert_array_equal(cover_heights(cover, heights.shape), heights)


def test_axis_aligned_staircase_keeps_its_exact_boxes() -> None:
    heights = np.zeros((50, 40), dtype=np.float32)
    for k in range(1, 4):
        heights[:, 10 * k:] = 0.08 * k
    cover = cover_terrain(heights)
    assert len(cover.rotated) == 0 and len(cover.cells) == 4


def test_rotated_boxes_check_their_shapes() -> None:
    with pytest.raises(ValueError, match="RotatedBoxes"):
        RotatedBoxes(np.zeros((2, 2)), np.zeros((1, 2)), np.zeros(2), np.zeros(2))
    with pytest.raises(ValueError, match="2-D"):
        cover_terrain(np.zeros(4))


# --- a sole on a rotated stair: few boxes, few contacts -------------------------------------

YAW = 0.6  # [rad], the stairs' heading against the grid
TREAD, RISE, RES = 0.30, 0.16, 0.01  # [m]


def rotated_stairs_grid() -> SimpleNamespace:
    """Three 0.30 m x 0.16 m treads at a yaw of 0.6 rad, rasterized at 1 cm."""
    n = 260
    heights = np.zeros((n, n), dtype=np.float32)
    gy, gx = (np.mgrid[0:n, 0:n] + 0.5) * RES - 1.3
    u = math.cos(YAW) * gx + math.sin(YAW) * gy  # along the stairs
    v = -math.sin(YAW) * gx + math.cos(YAW) * gy
    for k in range(1, 4):
        heights[(u >= (k - 1) * TREAD - 0.15) & (np.abs(v) <= 0.6)] = RISE * k
    return SimpleNamespace(heights=heights, origin=(-1.3, -1.3), resolution=RES)


def test_a_sole_on_a_rotated_stair_touches_one_or_two_boxes() -> None:
    robot = load_robot("hrp4")
    grid = rotated_stairs_grid()
    # both feet on the second tread (its centre at u = 0.30 m), along the stairs
    c, s = math.cos(YAW), math.sin(YAW)
    ell = robot.planner.ell / 2
    feet = {side: (c * 0.30 - s * off, s * 0.30 + c * off, YAW)
            for side, off in (("left", ell), ("right", -ell))}
    start = SimpleNamespace(left=feet["left"], right=feet["right"], support="left")
    scene = build_scene(grid, robot, start)
    assert scene.n_boxes < len(decompose_boxes(grid.heights)) / 3
    physics = PhysicsScene.from_scene(scene, load_robot_model(robot).control)
    model, data = physics.model, mujoco.MjData(physics.model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    joints = model.actuator_trnid[:, 0]
    data.ctrl[:] = data.qpos[model.jnt_qposadr[joints]]
    terrain = model.geom_group == TERRAIN_GROUP
    counts = []
    for _ in range(int(0.3 / model.opt.timestep)):
        mujoco.mj_step(model, data)
        contacts = data.contact[:data.ncon]
        ground = [g for g in set(contacts.geom1) | set(contacts.geom2) if terrain[g]]
        counts.append((len(ground), data.ncon))
    boxes, ncon = np.array(counts).T
    assert boxes[-1] <= 2 and boxes.max() <= 3  # one box under each sole (old cover: 40+)
    assert ncon[-1] <= 16
