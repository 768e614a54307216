"""ElevationMap: indexing, point queries, footprint overlap queries, npz files."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from stairkit.errors import DataFileError
from stairkit.maps import ElevationMap


def _map() -> ElevationMap:
    # 4 x 5 cells of 0.5 m from (-1, 2): heights 10*iy + ix.
    heights = (10 * np.arange(4)[:, None] + np.arange(5)[None, :]).astype(np.float32)
    return ElevationMap(heights, np.array([-1.0, 2.0]), 0.5)


def test_grid_properties_and_cell_centres() -> None:
    emap = _map()
    assert (emap.ny, emap.nx, emap.shape) == (4, 5, (4, 5))
    assert emap.extent == (-1.0, 2.0, 1.5, 4.0)
    xs, ys = emap.cell_centers()
    assert xs.tolist() == [-0.75, -0.25, 0.25, 0.75, 1.25]
    assert ys.tolist() == [2.25, 2.75, 3.25, 3.75]


def test_cell_index_follows_the_half_open_rule() -> None:
    emap = _map()
    iy, ix = emap.cell_index(np.array([-1.0, -0.5, -0.5 - 1e-6, 1.5, np.nan]),
                             np.array([2.0, 2.5, 2.0, 3.99, 3.0]))
    assert ix.tolist()[:4] == [0, 1, 0, 5] and iy.tolist()[:4] == [0, 1, 0, 3]
    assert emap.in_grid(iy, ix).tolist() == [True, True, True, False, False]


def test_height_at_and_outside_is_a_hole() -> None:
    emap = _map()
    got = emap.height_at(np.array([-0.9, 1.4, 1.5, -1.01, 0.0]),
                         np.array([2.1, 3.9, 3.0, 3.0, 3.0]))
    assert got.tolist()[:2] == [0.0, 34.0]
    assert np.isneginf(got[2:4]).all() and got[4] == 22.0
    assert emap.height_at(0.3, 2.6).shape == ()
    xs = [-1.0, -0.5 - 1e-13, 1.4999, 1.5, -1.01, 0.26, float("nan")]
    ys = [2.0, 2.5, 3.999, 3.0, 3.0, 2.76, 3.0]
    vector = emap.height_at(np.array(xs), np.array(ys))
    scalar = [float(emap.height_at(x, y)) for x, y in zip(xs, ys, strict=True)]
    assert scalar == vector.tolist()


def test_rect_exactly_on_cell_edges_does_not_take_touching_neighbours() -> None:
    emap = _map()
    iy, ix, leaves = emap.rect_mask((0.0, 3.0), 0.0, (1.0, 1.0))
    assert sorted(zip(iy.tolist(), ix.tolist(), strict=True)) == [(1, 1), (1, 2), (2, 1), (2, 2)]
    assert not leaves
    grown = emap.cells_in_rect((0.0, 3.0), 0.0, (1.0 + 1e-6, 1.0))
    assert sorted(grown.tolist()) == [10, 11, 12, 13, 20, 21, 22, 23]


def test_rect_leaving_the_map_sees_a_hole() -> None:
    emap = _map()
    values = emap.cells_in_rect((1.4, 3.9), 0.3, (0.3, 0.2))
    assert np.isneginf(values[-1]) and 34.0 in values.tolist()
    assert np.isneginf(emap.cells_in_rect((10.0, 10.0), 0.0, (0.2, 0.2))).tolist() == [True]


def _clip_area(square: np.ndarray, polygon: np.ndarray) -> float:
    """Area of a convex polygon clipped to an axis-aligned square (Sutherland-Hodgman)."""
    (x0, y0), (x1, y1) = square
    pts = [tuple(p) for p in polygon]
    for axis, bound, keep_less in ((0, x0, False), (0, x1, True), (1, y0, False), (1, y1, True)):
        out: list[tuple[float, float]] = []
        for i, cur in enumerate(pts):
            prev = pts[i - 1]
            cur_in = cur[axis] <= bound if keep_less else cur[axis] >= bound
            prev_in = prev[axis] <= bound if keep_less else prev[axis] >= bound
            if cur_in != prev_in:
                t = (bound - prev[axis]) / (cur[axis] - prev[axis])
                out.append((prev[0] + t * (cur[0] - prev[0]), prev[1] + t * (cur[1] - prev[1])))
            if cur_in:
                out.append(cur)
        pts = out
        if not pts:
            return 0.0
    p = np.array(pts)
    cross = np.dot(p[:, 0], np.roll(p[:, 1], -1)) - np.dot(p[:, 1], np.roll(p[:, 0], -1))
    return 0.5 * abs(float(cross))


def test_yawed_rect_cells_match_polygon_clipping() -> None:
    emap = ElevationMap(np.arange(12 * 14, dtype=np.float32).reshape(12, 14), np.zeros(2), 0.1)
    rng = np.random.default_rng(3)
    for _ in range(40):
        center = rng.uniform(0.2, 1.2, 2)
        size = rng.uniform(0.05, 0.6, 2)
        yaw = rng.uniform(-math.pi, math.pi)
        c, s = math.cos(yaw), math.sin(yaw)
        local = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * size / 2
        corners = local @ np.array([[c, -s], [s, c]]).T + center
        expected = set()
        for iy in range(emap.ny):
            for ix in range(emap.nx):
                square = np.array([[ix * 0.1, iy * 0.1], [(ix + 1) * 0.1, (iy + 1) * 0.1]])
                if _clip_area(square, corners) > 1e-12:
                    expected.add((iy, ix))
        rows, cols, _ = emap.rect_mask(center, yaw, size)
        assert set(zip(rows.tolist(), cols.tolist(), strict=True)) == expected


def test_disc_cells() -> None:
    emap = _map()
    # Disc centred on a cell corner: the four cells sharing it, not those it only nears.
    values = emap.cells_in_disc((0.0, 3.0), 0.5)
    assert sorted(values.tolist()) == [11, 12, 21, 22]
    values = emap.cells_in_disc((0.0, 3.0), 0.5 + 1e-6)
    assert sorted(values.tolist()) == [1, 2, 10, 11, 12, 13, 20, 21, 22, 23, 31, 32]
    assert np.isneginf(emap.cells_in_disc((-0.9, 2.1), 0.2)[-1])


def test_disc_cells_match_the_nearest_point_rule() -> None:
    emap = ElevationMap(np.zeros((20, 20), np.float32), np.zeros(2), 0.05)
    rng = np.random.default_rng(5)
    for _ in range(30):
        center, radius = rng.uniform(0.1, 0.9, 2), rng.uniform(0.01, 0.3)
        iy, ix, _ = emap.disc_mask(center, radius)
        expected = set()
        for jy in range(20):
            for jx in range(20):
                near_x = min(max(center[0], jx * 0.05), (jx + 1) * 0.05)
                near_y = min(max(center[1], jy * 0.05), (jy + 1) * 0.05)
                if math.hypot(near_x - center[0], near_y - center[1]) < radius:
                    expected.add((jy, jx))
        assert set(zip(iy.tolist(), ix.tolist(), strict=True)) == expected


def test_npz_round_trip(tmp_path: Path) -> None:
    emap = _map()
    heights = emap.heights.copy()
    heights[0, 0], heights[1, 1] = -np.inf, np.nan
    emap = ElevationMap(heights, emap.origin, emap.resolution)
    path = tmp_path / "elevation.npz"
    emap.save_npz(path)
    with np.load(path) as data:
        assert sorted(data.files) == ["heights", "origin", "resolution"]
        assert data["heights"].dtype == np.float32 and data["origin"].dtype == np.float64
        assert data["resolution"].dtype == np.float64 and data["resolution"].shape == ()
    back = ElevationMap.load_npz(path)
    np.testing.assert_array_equal(back.heights, heights)
    assert back.origin.tolist() == [-1.0, 2.0] and back.resolution == 0.5


@pytest.mark.parametrize(("arrays", "message"), [
    ({"heights": np.zeros((2, 2)), "origin": np.zeros(2), "resolution": np.float64(0.1)},
     "heights: expected a non-empty float32"),
    ({"heights": np.zeros((2, 2), np.float32), "resolution": np.float64(0.1)}, "origin: missing"),
    ({"heights": np.zeros((2, 2), np.float32), "origin": np.zeros(3),
      "resolution": np.float64(0.1)}, "origin: expected 2 finite floats"),
    ({"heights": np.zeros((2, 2), np.float32), "origin": np.zeros(2),
      "resolution": np.float64(-1)}, "resolution: expected a number in"),
    ({"heights": np.zeros(4, np.float32), "origin": np.zeros(2), "resolution": np.float64(1)},
     "heights: expected 2 dimension"),
])
def test_malformed_npz_is_rejected(tmp_path: Path, arrays: dict[str, np.ndarray],
                                   message: str) -> None:
    path = tmp_path / "elevation.npz"
    np.savez(path, **arrays)  # type: ignore[arg-type]
    with pytest.raises(DataFileError, match=message):
        ElevationMap.load_npz(path)


def test_unreadable_npz_is_rejected(tmp_path: Path) -> None:
    with pytest.raises(DataFileError, match="cannot read"):
        ElevationMap.load_npz(tmp_path / "missing.npz")
    path = tmp_path / "text.npz"
    path.write_text("not a zip")
    with pytest.raises(DataFileError, match="cannot read"):
        ElevationMap.load_npz(path)
    pickled = tmp_path / "pickled.npz"
    np.savez(pickled, heights=np.array([{"a": 1}], dtype=object), origin=np.zeros(2),
             resolution=np.float64(1))
    with pytest.raises(DataFileError):
        ElevationMap.load_npz(pickled)
