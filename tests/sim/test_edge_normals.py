"""The last pixels of a tread before a step down keep their points (sim.edge_normals)."""

from __future__ import annotations

import mujoco
import numpy as np

from stairkit.cli.pipeline import prepare_world
from stairkit.maps.mapping import ElevationMapper, MappingParams
from stairkit.maps.spill import past_near_border
from stairkit.scene import build_scene
from stairkit.sim.edge_normals import occluding_edge_normal_z
from stairkit.sim.rgbd import CameraParams, DepthCamera
from tests.sim.test_online_map_spill import DATA, look_at, stairs_scans

#: stairs_small's steps down: the last cell of each upper level before them (x) [m].
NOSINGS = (1.98, 2.28, 2.58)


def _image_from_the_landing() -> tuple[np.ndarray, np.ndarray]:
    """(points, truth heights) of one noisy image from a head over stairs_small's landing
    (x 1.9 m, 1.35 m up) looking at the floor 1 m ahead, past the three steps down."""
    prepared = prepare_world(DATA / "stairs_small.yaml")
    scene = build_scene(prepared.emap, prepared.robot, prepared.world.start, name="t")
    model = scene.model()
    data = mujoco.MjData(model)
    data.qpos[:] = scene.start_qpos
    mujoco.mj_forward(model, data)
    camera = DepthCamera(model, "head_camera", CameraParams(backend="raycast"), seed=0)
    position, target = np.array([1.9, 0.0, 0.24 + 1.35]), np.array([2.9, 0.0, 0.0])
    data.cam_xpos[camera.camera_id] = position
    data.cam_xmat[camera.camera_id] = look_at(position, target).reshape(-1)
    return camera.scan(data).points, prepared.emap.heights


def test_the_nosing_cells_of_a_descent_get_points_at_their_height() -> None:
    """Before, the central normal of those pixels reached over the edge onto the lower
    tread: 1.1 and 0 points per nosing cell of the second and third step down."""
    points, _ = _image_from_the_landing()
    middle = np.abs(points[:, 1]) < 0.1
    for x, z in zip(NOSINGS[1:], (0.16, 0.08)):
        cell = middle & (points[:, 0] >= x) & (points[:, 0] < x + 0.02)
        assert cell.sum() >= 3 * 10, (x, int(cell.sum()))  # 10 rows of cells
        assert np.all(np.abs(points[cell, 2] - z) < 0.01)
    # the occlusion shadow behind each edge holds none
    for x in NOSINGS[1:]:
        shadow = middle & (points[:, 0] >= x + 0.02) & (points[:, 0] < x + 0.04)
        assert shadow.sum() == 0


def test_a_scan_over_the_staircase_measures_the_nosings_and_nothing_wrong() -> None:
    """Noisy images walked over stairs_small (gaze 1 m): the nosing cells are known (2, 3
    and 1 of the 70 of each step down unknown; before 7, 15 and 2: gap cells to the
    planner) and none is wrong."""
    mapper, truth = stairs_scans(MappingParams(), 1.0)
    heights = mapper.snapshot().heights
    ys = mapper.origin[1] + (np.arange(heights.shape[0]) + 0.5) * mapper.resolution
    rows = np.abs(ys) < 0.7
    unknown = 0
    for x in NOSINGS:
        column = int(round((x - mapper.origin[0]) / mapper.resolution))
        unknown += int(np.isnan(heights[rows, column]).sum())
    assert unknown <= 10
    known = np.isfinite(heights)
    assert not (np.abs(heights[known] - truth[known]) > 0.02).any()


def test_a_depth_jump_away_takes_the_near_side_normal_and_a_face_does_not() -> None:
    """A synthetic image: a floor row of pixels receding along v, then a jump away (a step
    down beyond); the last floor pixels get a vertical normal from their near side. A
    vertical face (depth growing smoothly) gets none."""
    h, w = 20, 12
    rows = np.arange(h, dtype=np.float64)
    x = np.where(rows < 10, 1.0 + 0.01 * rows, 1.2 + 0.01 * rows)  # a 10 cm gap beyond row 9
    z = np.where(rows < 10, 0.2, 0.1)
    points = np.zeros((h, w, 3))
    points[..., 0] = x[:, None]
    points[..., 1] = np.arange(w)[None, :] * 0.01
    points[..., 2] = z[:, None]
    depth = np.hypot(points[..., 0], 1.4 - points[..., 2])
    nz = occluding_edge_normal_z(points, depth, np.full(depth.shape, 0.002))
    assert np.all(nz[6:10, 4:8] > 0.99)  # the last 4 rows before the jump
    assert np.isnan(nz[:6, 4:8]).all() and np.isnan(nz[10:, 4:8]).all()
    face = points.copy()
    face[..., 0], face[..., 2] = 1.0, 0.3 - 0.01 * rows[:, None]
    depth = np.hypot(face[..., 0], 1.4 - face[..., 2])
    assert np.isnan(occluding_edge_normal_z(face, depth, np.full(depth.shape, 0.002))).all()


def test_edge_points_measure_a_cell_only_beyond_half_a_cell_from_the_camera_side() -> None:
    """The scene's boxes may reach up to half a cell over a lower cell (scene.cover: on
    ditch the platform's box reaches x 3.192 m over the ditch cell [3.18, 3.20) m): the
    last pixels before that physical edge are kept by the edge rule and fell in the lower
    cell, measured at the platform's height (36 wrong cells in static scans, a footstep
    breaking R1 at its landing). Such points count only in a cell's far half."""
    mapper = ElevationMapper((0.0, 0.0), (10, 10), 0.02, MappingParams())
    camera = np.array([0.5, 0.1, 1.4])  # east of the cells, looking west
    rng = np.random.default_rng(0)
    ys = 0.1 + rng.uniform(-0.009, 0.009, 20)
    near_half = np.column_stack([0.099 - rng.uniform(0.0, 0.008, 20), ys, np.zeros(20)])
    far_half = np.column_stack([0.069 - rng.uniform(0.0, 0.008, 20), ys, np.zeros(20)])
    points = np.vstack([near_half, far_half])
    edge = np.ones(len(points), dtype=bool)
    var = np.full(len(points), 1e-6)
    cells, _, _, _ = mapper.measure(points, var, np.full(len(points), 1e-8), camera, edge)
    measured = {int(c) for c in cells}
    assert 5 * 10 + 3 in measured  # x [0.06, 0.08): its points in the far half
    assert 5 * 10 + 4 not in measured  # x [0.08, 0.10): within half a cell of x 0.10
    # the same points as ordinary points measure both cells
    cells, _, _, _ = mapper.measure(points, var, np.full(len(points), 1e-8), camera, None)
    assert {5 * 10 + 3, 5 * 10 + 4} <= {int(c) for c in cells}
    assert past_near_border(points[:2, :2], camera[:2], np.zeros(2), 0.02).tolist() == [False,
                                                                                      False]
