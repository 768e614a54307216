"""Point clouds as binary PLY files (open3d's tensor API, any number of points)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from stairkit.errors import ExportError

__all__ = ["write_point_cloud_ply", "read_point_cloud_ply"]


def _colors_uint8(colors: np.ndarray, n: int) -> np.ndarray:
    colors = np.asarray(colors)
    if colors.ndim != 2 or colors.shape[0] != n or colors.shape[1] not in (3, 4):
        raise ExportError(f"PLY colours: expected ({n}, 3) or ({n}, 4), got {colors.shape}")
    rgb = colors[:, :3]
    if rgb.dtype == np.uint8:
        return np.ascontiguousarray(rgb)
    return np.ascontiguousarray(np.round(np.clip(rgb, 0.0, 1.0) * 255.0).astype(np.uint8))


def write_point_cloud_ply(
    path: Path | str, points: np.ndarray, colors: np.ndarray | None = None
) -> None:
    """Write points (and per-point colours) as a binary little-endian PLY.

    Positions keep their dtype if float32 or float64 (other dtypes become float64);
    colours are stored as ``uchar`` red, green, blue.

    Args:
        path: Output file (normally a staging path of
            :class:`~stairkit.export.atomic.AtomicOutput`).
        points: Positions (n, 3) in the world frame [m].
        colors: Colours (n, 3) or (n, 4), either uint8 or floats in [0, 1]; ``None`` for
            none (alpha is dropped).

    Raises:
        ExportError: On bad shapes or if open3d cannot write the file.
    """
    import open3d as o3d

    points = np.asarray(points)
    if points.ndim != 2 or points.shape[1] != 3:
        raise ExportError(f"PLY points: expected shape (n, 3), got {points.shape}")
    if points.dtype not in (np.float32, np.float64):
        points = points.astype(np.float64)
    if points.shape[0] == 0:  # open3d refuses an empty cloud: write the bare header
        kind = "float" if points.dtype == np.float32 else "double"
        props = "".join(f"property {kind} {a}\n" for a in "xyz")
        if colors is not None:
            props += "".join(f"property uchar {c}\n" for c in ("red", "green", "blue"))
        header = f"ply\nformat binary_little_endian 1.0\nelement vertex 0\n{props}end_header\n"
        Path(path).write_bytes(header.encode("ascii"))
        return
    cloud = o3d.t.geometry.PointCloud()
    cloud.point.positions = o3d.core.Tensor.from_numpy(np.ascontiguousarray(points))
    if colors is not None:
        cloud.point.colors = o3d.core.Tensor.from_numpy(_colors_uint8(colors, points.shape[0]))
    if not o3d.t.io.write_point_cloud(Path(path), cloud, write_ascii=False, compressed=False):
        raise ExportError(f"{path}: open3d could not write the point cloud")


def read_point_cloud_ply(path: Path | str) -> tuple[np.ndarray, np.ndarray | None]:
    """Read a PLY written by :func:`write_point_cloud_ply`.

    Args:
        path: PLY file.

    Returns:
        ``(points, colors)``: positions (n, 3) in their stored dtype and uint8 colours
        (n, 3), or ``None`` if the file has none.

    Raises:
        ExportError: If the file cannot be read.
    """
    import open3d as o3d

    if not Path(path).is_file():
        raise ExportError(f"{path}: PLY file not found")
    cloud = o3d.t.io.read_point_cloud(Path(path))
    if "positions" not in cloud.point:
        header = Path(path).read_bytes()[:4096]
        if b"element vertex 0\n" in header:
            return np.zeros((0, 3)), None
        raise ExportError(f"{path}: not a point cloud PLY")
    points = cloud.point.positions.numpy()
    colors = cloud.point.colors.numpy() if "colors" in cloud.point else None
    return points, colors
