"""Clearance maps against brute force, the scipy twin, and the special-value rules."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy import ndimage

from stairkit.errors import DataFileError
from stairkit.maps import (
    ClearanceMap,
    ElevationMap,
    compute_clearance,
    height_groups,
    height_levels,
)
from stairkit.maps.edt import distance_to_obstacles, distance_to_obstacles_reference

THRESHOLD = 0.16
ORIGIN = np.zeros(2)


def _brute(heights: np.ndarray, r: float, t: float) -> np.ndarray:
    """Every cell against every cell centre, including a ring of holes outside the map."""
    ny, nx = heights.shape
    padded = np.full((ny + 2, nx + 2), -np.inf, np.float32)
    padded[1:-1, 1:-1] = heights
    yy, xx = np.mgrid[-1:ny + 1, -1:nx + 1]
    out = np.zeros((ny, nx))
    for iy in range(ny):
        for ix in range(nx):
            h = heights[iy, ix]
            if np.isnan(h):
                continue
            if np.isneginf(h):
                obstacle = ~np.isneginf(padded)
            else:
                obstacle = ~(np.abs(padded - h) <= t + 1e-6)
            d = np.hypot((yy - iy) * r, (xx - ix) * r)[obstacle]
            out[iy, ix] = d.min() if d.size else np.inf
    return out


def _one_pass_per_height(heights: np.ndarray, r: float, t: float) -> np.ndarray:
    """The plain algorithm: one scipy transform of the padded map per distinct height."""
    padded = np.pad(heights, 1, constant_values=-np.inf)
    out = np.zeros(heights.shape)
    for h in np.unique(heights[~np.isnan(heights)]):
        free = np.isneginf(padded) if np.isneginf(h) else np.abs(padded - h) <= t + 1e-6
        mine = heights == h
        out[mine] = ndimage.distance_transform_edt(free, sampling=r)[1:-1, 1:-1][mine]
    return out


def test_small_random_grids_match_brute_force() -> None:
    rng = np.random.default_rng(0)
    choices = np.array([0.0, 0.1, 0.2, 0.5, -np.inf, np.nan], np.float32)
    for _ in range(25):
        ny, nx = rng.integers(1, 18, 2)
        heights = rng.choice(choices, size=(ny, nx), p=[0.4, 0.2, 0.15, 0.1, 0.1, 0.05])
        got = compute_clearance(ElevationMap(heights, np.array([0.3, -2.0]), 0.05), THRESHOLD)
        assert got.clearance.dtype == np.float32
        np.testing.assert_allclose(got.clearance, _brute(heights, 0.05, THRESHOLD), atol=1e-6)


def test_patchy_map_with_windows_matches_the_plain_algorithm() -> None:
    # Large enough that small regions get their own windows, which must grow to be exact.
    rng = np.random.default_rng(1)
    for trial in range(4):
        heights = np.zeros((180, 240), np.float32)
        for _ in range(10):
            y0, x0 = rng.integers(0, 180), rng.integers(0, 240)
            h, w = rng.integers(1, 40, 2)
            heights[y0:y0 + h, x0:x0 + w] = rng.choice([0.1, 0.2, 0.5, -np.inf, np.nan])
        if trial % 2:
            heights[:, :4] = -np.inf
        got = compute_clearance(ElevationMap(heights, ORIGIN, 0.02), THRESHOLD).clearance
        np.testing.assert_allclose(got, _one_pass_per_height(heights, 0.02, THRESHOLD),
                                   atol=1e-5)


def test_a_block_far_from_its_obstacles_needs_the_window_to_grow() -> None:
    # A 0.1 m plateau inside a large 0 floor: no obstacle for it nearby (0.1 < threshold),
    # the nearest is the map edge, 150 cells away.
    heights = np.zeros((300, 300), np.float32)
    heights[140:160, 140:160] = 0.1
    got = compute_clearance(ElevationMap(heights, ORIGIN, 0.01), THRESHOLD).clearance
    assert got[150, 150] == pytest.approx(1.50, abs=1e-6)  # 150 cells to the hole ring
    np.testing.assert_allclose(got, _one_pass_per_height(heights, 0.01, THRESHOLD), atol=1e-5)


def test_threshold_semantics() -> None:
    heights = np.array([[0.0, 0.16, 0.33, 0.0, 0.0]], np.float32)
    got = compute_clearance(ElevationMap(heights, ORIGIN, 1.0), THRESHOLD).clearance
    # 0 and 0.16 differ by exactly the threshold: not obstacles to each other; 0.33 is.
    # Every cell is 1 m from the hole ring above and below.
    assert got.tolist() == [[1.0, 1.0, 1.0, 1.0, 1.0]]
    wide = np.zeros((5, 5), np.float32)
    wide[2, 2] = 0.33
    wide[2, 3] = 0.16
    got = compute_clearance(ElevationMap(wide, ORIGIN, 1.0), THRESHOLD).clearance
    assert got[2, 1] == 1.0 and got[2, 3] == 1.0 and got[2, 4] == 1.0
    assert got[1, 1] == pytest.approx(2**0.5)  # diagonal to the 0.33 cell
    assert got[2, 2] == 1.0  # 0.33 vs 0.16: 0.17 > threshold


def test_holes_unknown_cells_and_a_map_of_holes() -> None:
    heights = np.array([[-np.inf, -np.inf, 0.0, 0.0, np.nan]], np.float32)
    got = compute_clearance(ElevationMap(heights, ORIGIN, 0.5), THRESHOLD).clearance
    assert got.tolist() == [[1.0, 0.5, 0.5, 0.5, 0.0]]
    only_holes = np.full((3, 4), -np.inf, np.float32)
    got = compute_clearance(ElevationMap(only_holes, ORIGIN, 0.5), THRESHOLD).clearance
    assert np.isposinf(got).all()


def test_height_levels_boxes_and_counts() -> None:
    heights = np.zeros((6, 7), np.float32)
    heights[1:3, 2:5] = 0.4
    heights[5, 6] = 0.4
    heights[0, 0] = np.nan
    heights[4, 1] = -np.inf
    levels = height_levels(heights)
    assert [lv[0] for lv in levels] == [-np.inf, 0.0, pytest.approx(0.4)]
    assert levels[0][1:] == ((slice(4, 5), slice(1, 2)), 1)
    assert levels[1][2] == 42 - 1 - 7 - 1
    assert levels[2][1:] == ((slice(1, 6), slice(2, 7)), 7)


def test_height_groups_partition_the_cells_by_height() -> None:
    rng = np.random.default_rng(8)
    heights = rng.choice(np.array([0.0, 0.0, 0.0, 0.2, -np.inf, np.nan], np.float32), (30, 40))
    seen = np.zeros(heights.shape, np.int64)
    for level, region, mask in height_groups(heights):
        assert mask.shape == heights[region].shape and mask.any()
        assert (heights[region][mask] == np.float32(level)).all()
        seen[region] += mask
    assert (seen == ~np.isnan(heights)).all()


def test_numba_transform_matches_its_scipy_twin() -> None:
    rng = np.random.default_rng(2)
    for _ in range(60):
        shape = tuple(rng.integers(1, 50, 2))
        free = rng.random(shape) < rng.uniform(0.5, 1.0)
        got = distance_to_obstacles(free, 0.03, kernel=True)
        expected = distance_to_obstacles_reference(free, 0.03)
        assert got.dtype == np.float32
        np.testing.assert_allclose(got, expected, rtol=1e-6, atol=1e-7)
        rows, cols = slice(int(rng.integers(0, shape[0]))), slice(1, None)
        np.testing.assert_allclose(distance_to_obstacles(free, 0.03, rows, cols, kernel=True),
                                   expected[rows, cols], rtol=1e-6, atol=1e-7)
    assert np.isposinf(distance_to_obstacles(np.ones((3, 3), bool), 1.0, kernel=True)).all()
    assert (distance_to_obstacles(np.zeros((3, 3), bool), 1.0, kernel=True) == 0).all()


def test_npz_round_trip_and_queries(tmp_path: Path) -> None:
    heights = np.zeros((4, 6), np.float32)
    heights[1:3, 2:4] = 0.5
    cmap = compute_clearance(ElevationMap(heights, np.array([-1.0, 0.0]), 0.25), THRESHOLD)
    path = tmp_path / "clearance.npz"
    cmap.save_npz(path)
    with np.load(path) as data:
        assert sorted(data.files) == ["clearance", "origin", "resolution", "threshold"]
        assert data["threshold"].dtype == np.float64 and data["threshold"].shape == ()
    back = ClearanceMap.load_npz(path)
    np.testing.assert_array_equal(back.clearance, cmap.clearance)
    assert back.threshold == THRESHOLD and back.resolution == 0.25
    assert back.clearance_at(np.array([-0.9, 0.4, 5.0]), np.array([0.1, 0.6, 0.1])).tolist() == [
        0.25, 0.25, 0.0]
    np.savez(path, clearance=cmap.clearance, origin=cmap.origin, resolution=np.float64(0.25))
    with pytest.raises(DataFileError, match="threshold: missing"):
        ClearanceMap.load_npz(path)


def test_negative_threshold_is_refused() -> None:
    with pytest.raises(ValueError, match="threshold"):
        compute_clearance(ElevationMap(np.zeros((2, 2), np.float32), np.zeros(2), 1.0), -0.1)
