"""The MJCF scene: rays equal the map everywhere, the robot stands on its soles."""

from __future__ import annotations

import math
from pathlib import Path
from types import SimpleNamespace

import mujoco
import numpy as np
import pytest

from stairkit.errors import SceneError
from stairkit.maps import rasterize
from stairkit.robot import load_robot
from stairkit.scene import (
    HOLE_DEPTH,
    START_KEY,
    TERRAIN_CHUNK,
    TERRAIN_GROUP,
    build_scene,
    cast_terrain_heights,
)
from stairkit.world import load_world

from .conftest import BUNDLED_WORLDS

RAY_TOL = 1e-4  # [m]: MJCF text keeps about 7 significant digits


def grid(heights: np.ndarray, origin=(-0.5, -0.3), resolution=0.02) -> SimpleNamespace:
    return SimpleNamespace(heights=np.asarray(heights, dtype=np.float32), origin=origin,
                           resolution=resolution)


def assert_rays_match(scene, emap) -> None:
    model = mujoco.MjModel.from_xml_string(scene.xml)
    heights = np.asarray(emap.heights)
    hits = cast_terrain_heights(model, tuple(emap.origin), float(emap.resolution),
                                heights.shape, scene.top_z + 1.0)
    finite = np.isfinite(heights)
    np.testing.assert_allclose(hits[finite], heights[finite], atol=RAY_TOL)
    # holes: nothing within 5 m below z = 0, only the deep floor
    assert np.all(hits[~finite] <= -5.0)
    np.testing.assert_allclose(hits[~finite], scene.floor_z, atol=RAY_TOL)


def test_terrain_only_scene_with_holes_and_steps() -> None:
    heights = np.zeros((30, 40), dtype=np.float32)
    heights[:, 10:20] = 0.08
    heights[5:12, 25:32] = -np.inf
    heights[20:25, 30:40] = 1.2
    heights[0, 0] = -0.5
    emap = grid(heights)
    scene = build_scene(emap, None, None, name="synthetic")
    assert scene.start_qpos is None and scene.root_body is None
    assert scene.floor_z == pytest.approx(-0.5 - HOLE_DEPTH)
    assert scene.n_boxes < 12
    assert_rays_match(scene, emap)
    assert "file=" not in scene.xml  # self-contained: no external assets


def test_many_boxes_are_attached_in_chunks() -> None:
    heights = np.full((40, 120), 0.08, dtype=np.float32)
    heights[(np.indices(heights.shape).sum(axis=0) % 2) == 1] = -np.inf  # a box per cell
    emap = grid(heights)
    scene = build_scene(emap, None, None)
    n = int(np.isfinite(heights).sum())
    assert scene.n_boxes == n > 2 * TERRAIN_CHUNK
    model = scene.model()
    names = [model.geom(g).name for g in range(model.ngeom)]
    assert len(set(names)) == len(names) == n + 1
    assert "terrain2/box2399" in names and "terrain_floor" in names
    assert "<default" not in scene.xml
    assert_rays_match(scene, emap)


def test_floor_is_deeper_than_five_metres_even_for_high_maps() -> None:
    scene = build_scene(grid(np.full((4, 4), 3.0)), None, None)
    assert scene.floor_z <= -5.0


def test_scene_has_cameras_light_and_coloured_boxes() -> None:
    heights = np.zeros((10, 10), dtype=np.float32)
    heights[:, 5:] = 0.16
    model = mujoco.MjModel.from_xml_string(build_scene(grid(heights), None, None).xml)
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, "overview") >= 0
    assert model.nlight >= 1
    boxes = [g for g in range(model.ngeom) if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX]
    assert len(boxes) == 2
    assert not np.allclose(model.geom_rgba[boxes[0]], model.geom_rgba[boxes[1]])
    assert set(model.geom_group[boxes]) == {TERRAIN_GROUP}


@pytest.fixture(scope="module")
def hrp4():
    return load_robot("hrp4")


@pytest.mark.parametrize("path", BUNDLED_WORLDS, ids=[p.stem for p in BUNDLED_WORLDS])
def test_rays_hit_every_cell_height_on_bundled_worlds(path: Path, hrp4) -> None:
    world = load_world(path)
    emap = rasterize(world)
    scene = build_scene(emap, hrp4, world.start, name=world.name)
    assert_rays_match(scene, emap)
    # the robot starts standing on its soles, at the map height under each foot
    model = scene.model()
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_kinematics(model, data)
    for side, frame in (("left", hrp4.left_sole_frame), ("right", hrp4.right_sole_frame)):
        x, y, _ = getattr(world.start, side)
        r = world.map.resolution
        iy = int((y - world.map.extent[1]) // r)
        ix = int((x - world.map.extent[0]) // r)
        np.testing.assert_allclose(data.site(frame).xpos, [x, y, emap.heights[iy, ix]],
                                   atol=3e-3)


@pytest.fixture(scope="module")
def stairs_scene(hrp4):
    world = load_world(Path(__file__).resolve().parents[1] / "data" / "stairs_small.yaml")
    # start on the first tread, so the feet are not at z = 0
    start = SimpleNamespace(left=(0.65, 0.125, 0.0), right=(0.65, -0.125, 0.0), support="left")
    emap = rasterize(world)
    return emap, start, build_scene(emap, hrp4, start, name=world.name)


def test_robot_free_joint_is_first_and_start_key_is_the_stance(stairs_scene, hrp4) -> None:
    _, _, scene = stairs_scene
    model = scene.model()
    assert model.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
    assert model.njnt > 1 and np.all(model.jnt_type[1:] != mujoco.mjtJoint.mjJNT_FREE)
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, START_KEY)
    assert key == 0
    # the MJCF text keeps about 6 significant digits
    np.testing.assert_allclose(model.key_qpos[key], scene.start_qpos, atol=1e-5)
    # qpos0 already places the floating base at the stance
    np.testing.assert_allclose(model.qpos0[:7], scene.start_qpos[:7], atol=1e-5)
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, "track") >= 0
    robot_geoms = model.geom_bodyid > 0
    assert TERRAIN_GROUP not in set(model.geom_group[robot_geoms])


def test_robot_stands_on_its_soles_at_the_map_height(stairs_scene, hrp4) -> None:
    emap, start, scene = stairs_scene
    model = mujoco.MjModel.from_xml_string(scene.xml)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_forward(model, data)
    for side, frame in (("left", hrp4.left_sole_frame), ("right", hrp4.right_sole_frame)):
        x, y, yaw = getattr(start, side)
        site = data.site(frame)
        assert site.xpos[0] == pytest.approx(x, abs=3e-3)
        assert site.xpos[1] == pytest.approx(y, abs=3e-3)
        assert site.xpos[2] == pytest.approx(0.08, abs=3e-3)  # first tread
        heading = math.atan2(site.xmat[3], site.xmat[0])
        assert heading == pytest.approx(yaw, abs=1e-2)
    # holding the stance for 0.5 s keeps the soles in place, in contact with the tread
    soles0 = {f: data.site(f).xpos.copy() for f in (hrp4.left_sole_frame, hrp4.right_sole_frame)}
    joints = model.actuator_trnid[:, 0]
    data.ctrl[:] = data.qpos[model.jnt_qposadr[joints]]
    for _ in range(int(0.5 / model.opt.timestep)):
        mujoco.mj_step(model, data)
    for frame, p0 in soles0.items():
        assert np.linalg.norm(data.site(frame).xpos - p0) < 0.01
    terrain = {g for g in range(model.ngeom) if model.geom_group[g] == TERRAIN_GROUP}
    touching = {c.geom1 for c in data.contact[:data.ncon]} | {
        c.geom2 for c in data.contact[:data.ncon]}
    assert touching & terrain


def test_robot_needs_a_start_on_finite_ground(hrp4) -> None:
    heights = np.zeros((20, 20), dtype=np.float32)
    heights[:, :10] = -np.inf
    emap = grid(heights, origin=(0.0, 0.0))
    hole = SimpleNamespace(left=(0.1, 0.2, 0.0), right=(0.1, 0.0, 0.0), support="left")
    with pytest.raises(SceneError, match="finite ground"):
        build_scene(emap, hrp4, hole)
    outside = SimpleNamespace(left=(5.0, 0.2, 0.0), right=(5.0, 0.0, 0.0), support="left")
    with pytest.raises(SceneError, match="outside"):
        build_scene(emap, hrp4, outside)
    with pytest.raises(SceneError, match="start"):
        build_scene(emap, hrp4, None)
