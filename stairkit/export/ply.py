"""Point clouds as binary little-endian PLY files.

The writer streams numpy structured arrays straight to disk (one ``tofile`` per chunk, no
per-point Python and no copy of the whole cloud), in the layout open3d writes and reads:
``x, y, z`` as ``float`` (float32) or ``double`` (float64), then ``red, green, blue`` as
``uchar``. Reading goes through open3d's tensor API.
"""

from __future__ import annotations

from pathlib import Path
from types import TracebackType
from typing import BinaryIO

import numpy as np

from stairkit.errors import ExportError

__all__ = ["PlyStream", "write_point_cloud_ply", "read_point_cloud_ply"]

_PLY_TYPE = {np.dtype(np.float32): "float", np.dtype(np.float64): "double"}


def _colors_uint8(colors: np.ndarray, n: int) -> np.ndarray:
    colors = np.asarray(colors)
    if colors.ndim != 2 or colors.shape[0] != n or colors.shape[1] not in (3, 4):
        raise ExportError(f"PLY colours: expected ({n}, 3) or ({n}, 4), got {colors.shape}")
    rgb = colors[:, :3]
    if rgb.dtype == np.uint8:
        return rgb
    return np.round(np.clip(rgb, 0.0, 1.0) * 255.0).astype(np.uint8)


class PlyStream:
    """Write a PLY of a known number of points in chunks.

    Args:
        path: Output file (normally a staging path of
            :class:`~stairkit.export.atomic.AtomicOutput`).
        n_points: Total number of points that will be written.
        position_dtype: float32 or float64.
        colors: Whether each point carries an RGB colour.

    Example:
        >>> with PlyStream(path, n, np.float32, True) as ply:  # doctest: +SKIP
        ...     ply.write(points_chunk, colours_chunk)
    """

    def __init__(self, path: Path | str, n_points: int, position_dtype: type | np.dtype,
                 colors: bool) -> None:
        dtype = np.dtype(position_dtype)
        if dtype not in _PLY_TYPE:
            raise ExportError(f"PLY positions: expected float32 or float64, got {dtype}")
        byte = np.dtype(np.uint8)
        fields = [("x", dtype), ("y", dtype), ("z", dtype)]
        if colors:
            fields += [("red", byte), ("green", byte), ("blue", byte)]
        self.path = Path(path)
        self.n_points = int(n_points)
        self.record = np.dtype(fields).newbyteorder("<")
        self.colors = colors
        self._written = 0
        self._handle: BinaryIO | None = None
        props = "".join(f"property {_PLY_TYPE[dtype]} {axis}\n" for axis in "xyz")
        if colors:
            props += "".join(f"property uchar {c}\n" for c in ("red", "green", "blue"))
        self._header = (f"ply\nformat binary_little_endian 1.0\ncomment stairkit\n"
                        f"element vertex {self.n_points}\n{props}end_header\n")

    def __enter__(self) -> PlyStream:
        try:
            self._handle = open(self.path, "wb")
            self._handle.write(self._header.encode("ascii"))
        except OSError as exc:
            raise ExportError(f"{self.path}: cannot write PLY ({exc.strerror})") from exc
        return self

    def write(self, points: np.ndarray, colors: np.ndarray | None = None) -> None:
        """Append points (m, 3) [m] and, if the stream has colours, their colours (m, 3)."""
        if self._handle is None:
            raise ExportError("PlyStream.write() called outside its 'with' block")
        points = np.asarray(points)
        if points.ndim != 2 or points.shape[1] != 3:
            raise ExportError(f"PLY points: expected shape (n, 3), got {points.shape}")
        m = points.shape[0]
        if self._written + m > self.n_points:
            raise ExportError(f"{self.path}: more than the announced {self.n_points} points")
        chunk = np.empty(m, dtype=self.record)
        chunk["x"], chunk["y"], chunk["z"] = points[:, 0], points[:, 1], points[:, 2]
        if self.colors:
            if colors is None:
                raise ExportError(f"{self.path}: this PLY needs a colour per point")
            rgb = _colors_uint8(colors, m)
            chunk["red"], chunk["green"], chunk["blue"] = rgb[:, 0], rgb[:, 1], rgb[:, 2]
        chunk.tofile(self._handle)
        self._written += m

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        handle, self._handle = self._handle, None
        if handle is not None:
            handle.close()
        if exc_type is None and self._written != self.n_points:
            raise ExportError(f"{self.path}: wrote {self._written} of {self.n_points} points")


def write_point_cloud_ply(
    path: Path | str, points: np.ndarray, colors: np.ndarray | None = None
) -> None:
    """Write points (and per-point colours) as a binary little-endian PLY.

    Args:
        path: Output file (normally a staging path of
            :class:`~stairkit.export.atomic.AtomicOutput`).
        points: Positions (n, 3) in the world frame [m]; float32 stays ``float``, any
            other dtype is written as ``double``.
        colors: Colours (n, 3) or (n, 4), uint8 or floats in [0, 1] (alpha is dropped);
            ``None`` for none.

    Raises:
        ExportError: On bad shapes or if the file cannot be written.
    """
    points = np.asarray(points)
    if points.ndim != 2 or points.shape[1] != 3:
        raise ExportError(f"PLY points: expected shape (n, 3), got {points.shape}")
    dtype = np.float32 if points.dtype == np.float32 else np.float64
    with PlyStream(path, points.shape[0], dtype, colors is not None) as ply:
        ply.write(points, colors)


def read_point_cloud_ply(path: Path | str) -> tuple[np.ndarray, np.ndarray | None]:
    """Read a point cloud PLY with open3d.

    Args:
        path: PLY file.

    Returns:
        ``(points, colors)``: positions (n, 3) in their stored dtype and uint8 colours
        (n, 3), or ``None`` if the file has none.

    Raises:
        ExportError: If the file is missing or not a point cloud.
    """
    import open3d as o3d

    if not Path(path).is_file():
        raise ExportError(f"{path}: PLY file not found")
    cloud = o3d.t.io.read_point_cloud(Path(path))
    if "positions" not in cloud.point:
        if b"element vertex 0\n" in Path(path).read_bytes()[:4096]:
            return np.zeros((0, 3), dtype=np.float32), None
        raise ExportError(f"{path}: not a point cloud PLY")
    points = cloud.point.positions.numpy()
    colors = cloud.point.colors.numpy() if "colors" in cloud.point else None
    return points, colors
