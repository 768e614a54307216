"""PLY writer: binary layout readable by open3d, chunked streaming, bad input."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.errors import ExportError
from stairkit.export.build_files import terrain_points, write_terrain_ply
from stairkit.export.ply import PlyStream, read_point_cloud_ply, write_point_cloud_ply
from stairkit.scene import HeightColors


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_round_trip_through_open3d(tmp_path, dtype) -> None:
    rng = np.random.default_rng(0)
    points = rng.normal(size=(500, 3)).astype(dtype)
    colours = rng.random((500, 4))
    write_point_cloud_ply(tmp_path / "c.ply", points, colours)
    back, rgb = read_point_cloud_ply(tmp_path / "c.ply")
    assert back.dtype == dtype
    np.testing.assert_array_equal(back, points)
    np.testing.assert_array_equal(rgb, np.round(colours[:, :3] * 255).astype(np.uint8))


def test_legacy_open3d_reader_agrees(tmp_path) -> None:
    import open3d as o3d

    points = np.arange(30, dtype=np.float64).reshape(10, 3)
    colours = np.full((10, 3), 255, dtype=np.uint8)
    write_point_cloud_ply(tmp_path / "c.ply", points, colours)
    cloud = o3d.io.read_point_cloud(str(tmp_path / "c.ply"))
    np.testing.assert_allclose(np.asarray(cloud.points), points)
    np.testing.assert_allclose(np.asarray(cloud.colors), 1.0)


def test_without_colours_and_empty(tmp_path) -> None:
    write_point_cloud_ply(tmp_path / "p.ply", np.ones((4, 3)))
    points, colours = read_point_cloud_ply(tmp_path / "p.ply")
    assert points.shape == (4, 3) and colours is None
    write_point_cloud_ply(tmp_path / "e.ply", np.zeros((0, 3), dtype=np.float32))
    points, _ = read_point_cloud_ply(tmp_path / "e.ply")
    assert points.shape[0] == 0


def test_bad_input_is_an_export_error(tmp_path) -> None:
    with pytest.raises(ExportError, match="shape"):
        write_point_cloud_ply(tmp_path / "x.ply", np.zeros((3, 2)))
    with pytest.raises(ExportError, match="colours"):
        write_point_cloud_ply(tmp_path / "x.ply", np.zeros((3, 3)), np.zeros((2, 3)))
    with pytest.raises(ExportError, match="2 of 3"):
        with PlyStream(tmp_path / "x.ply", 3, np.float32, False) as ply:
            ply.write(np.zeros((2, 3)))
    with pytest.raises(ExportError, match="not found"):
        read_point_cloud_ply(tmp_path / "missing.ply")


def test_streamed_terrain_equals_whole_map_points(tmp_path) -> None:
    heights = np.zeros((37, 23), dtype=np.float32)
    heights[5:20, 3:9] = 0.08
    heights[::7, ::5] = -np.inf
    heights[30:, :] = 1.2
    levels = HeightColors.from_heights(heights)
    n = write_terrain_ply(tmp_path / "t.ply", heights, (-1.0, 2.0), 0.05, levels,
                          rows_per_chunk=4)
    points, colours = read_point_cloud_ply(tmp_path / "t.ply")
    expected_points, expected_colours = terrain_points(heights, (-1.0, 2.0), 0.05, levels)
    assert n == int(np.isfinite(heights).sum()) == points.shape[0]
    np.testing.assert_array_equal(points, expected_points)
    np.testing.assert_array_equal(colours, expected_colours)
    # cell centres: the first finite cell of row 0 is column 1 ((0, 0) is a hole)
    np.testing.assert_allclose(points[0], [-1.0 + 1.5 * 0.05, 2.0 + 0.5 * 0.05, 0.0])
