"""Points spilled over an edge by depth noise make no cell measurement (maps.mapping)."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest

from stairkit.cli.pipeline import prepare_world
from stairkit.maps.mapping import ElevationMapper, MappingParams, _at_edges
from stairkit.maps.spill import agrees_along_ray, own_points
from stairkit.scene import build_scene
from stairkit.sim.rgbd import CameraParams, DepthCamera

DATA = Path(__file__).resolve().parents[1] / "data"
RES = 0.02


def look_at(position: np.ndarray, target: np.ndarray) -> np.ndarray:
    """MuJoCo camera orientation (columns x, y, z; looking along -z) at ``target``."""
    forward = (target - position) / np.linalg.norm(target - position)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    return np.column_stack([right, np.cross(right, forward), -forward])


def stairs_scans(params: MappingParams, gaze: float) -> tuple[ElevationMapper, np.ndarray]:
    """Noisy images from a head 1.35 m above the ground walked over ``stairs_small``.

    The head moves along x in 5 cm steps over the three steps up, the landing and the
    three steps down, looking at the ground ``gaze`` metres ahead.
    """
    prepared = prepare_world(DATA / "stairs_small.yaml")
    scene = build_scene(prepared.emap, prepared.robot, prepared.world.start, name="t")
    model = scene.model()
    data = mujoco.MjData(model)
    data.qpos[:] = scene.start_qpos
    mujoco.mj_forward(model, data)
    camera = DepthCamera(model, "head_camera", CameraParams(backend="raycast"), seed=0)
    truth = prepared.emap
    mapper = ElevationMapper(tuple(truth.origin), truth.heights.shape, truth.resolution, params)

    def ground(x: float) -> float:
        iy, ix = truth.cell_index(np.array([min(x, 3.7)]), np.array([0.0]))
        return float(truth.heights[iy[0], ix[0]])

    for k, x in enumerate(np.arange(-0.3, 3.0, 0.1)):
        position = np.array([x, 0.03 * np.sin(k), ground(x) + 1.35])
        target = np.array([x + gaze, 0.0, ground(x + gaze)])
        data.cam_xpos[camera.camera_id] = position
        data.cam_xmat[camera.camera_id] = look_at(position, target).reshape(-1)
        mapper.integrate_scan(camera.scan(data))
    return mapper, truth.heights


def wrong_in_edge_band(mapper: ElevationMapper, truth: np.ndarray) -> tuple[int, int]:
    """(known cells within one cell of a level change wrong by > 2 cm, known cells)."""
    heights = mapper.snapshot().heights
    known = ~np.isnan(heights)
    with np.errstate(invalid="ignore"):
        wrong = known & ~(np.abs(heights - truth) <= 0.02)
    return int((wrong & _at_edges(truth, 0.02)).sum()), int(known.sum())


@pytest.mark.parametrize("gaze", [1.0, 3.0])
def test_no_cell_in_the_edge_band_is_known_wrong_over_a_staircase(gaze: float) -> None:
    spill, known = wrong_in_edge_band(*stairs_scans(MappingParams(), gaze))
    assert spill == 0
    # The rule before (every point its cell's own): the upper treads' height one cell
    # beyond each step down (the points spilled into the occlusion shadow).
    before, known_before = wrong_in_edge_band(*stairs_scans(MappingParams(spill_sigmas=0.0),
                                                            gaze))
    assert before >= 5
    # Away from the edges the map is as known as before (the neighbours agree there).
    assert known >= 0.9 * known_before


def test_own_points_lie_farther_from_the_border_along_the_ray_than_the_noise_moves_them() -> None:
    camera = np.array([-1.0, 0.01])
    # Points of cell (0, 0) at 2 mm and 10 mm from its border at x = 0 (camera side).
    xy = np.array([[0.002, 0.01], [0.010, 0.01], [0.010, 0.01]])
    sigma = np.array([0.001, 0.001, 0.005])
    own = own_points(xy, sigma, camera, np.zeros(2), RES, 2.5)
    assert own.tolist() == [False, True, False]
    # Along the border (the ray parallel to it) the noise moves no point across it.
    assert own_points(np.array([[0.01, 0.002]]), np.array([0.003]), np.array([-1.0, 0.002]),
                      np.zeros(2), RES, 2.5).tolist() == [True]


def test_a_cell_without_own_points_is_measured_only_between_agreeing_neighbours() -> None:
    image = np.full((3, 6), np.nan)
    image[1, :] = [0.24, 0.24, 0.237, np.nan, 0.16, 0.16]  # a step down, shadow at ix 3
    camera = np.array([-1.0, 0.03])
    cells = np.array([1 * 6 + 1, 1 * 6 + 2, 1 * 6 + 4])
    agree = agrees_along_ray(image, cells, camera, np.zeros(2), RES, 0.02)
    # ix 1: both neighbours on the upper tread; ix 2: the shadow beyond it; ix 4: the
    # shadow before it.
    assert agree.tolist() == [True, False, False]


def test_spilled_points_in_a_shadow_cell_make_no_measurement() -> None:
    rng = np.random.default_rng(3)
    mapper = ElevationMapper((0.0, 0.0), (5, 10), RES, MappingParams())
    camera = np.array([-1.0, 0.05, 1.4])
    # Upper tread x < 0.10 at 0.24 (points everywhere in its cells), three points of it
    # spilled 1-4 mm over its edge into cell ix 5 (the shadow beyond: no own points).
    upper = np.column_stack([rng.uniform(0.0, 0.1, 200), rng.uniform(0.04, 0.06, 200),
                             np.full(200, 0.24)])
    spilled = np.array([[0.101, 0.05, 0.238], [0.103, 0.05, 0.237], [0.104, 0.05, 0.237]])
    points = np.vstack([upper, spilled])
    variances = np.full(len(points), 0.003**2)
    horizontal = np.full(len(points), 0.003**2)
    mapper.integrate(points, variances, horizontal, camera)
    assert np.isnan(mapper.heights[2, 5])
    assert mapper.heights[2, 4] == pytest.approx(0.24)
    assert mapper.spilled >= 1
    # Without the camera's horizontal noise (the rule before) they measure the cell.
    before = ElevationMapper((0.0, 0.0), (5, 10), RES, MappingParams())
    before.integrate(points, variances)
    assert before.heights[2, 5] == pytest.approx(0.237, abs=1e-3)
