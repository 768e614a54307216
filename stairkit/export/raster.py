"""Raster pictures without matplotlib: PNG encoding and a few drawing primitives.

For pictures that must be written in milliseconds (``plan.png`` of a goal the R2 field
proves unreachable: ``stairkit plan`` then exits within a second). An image is an
(h, w, 3) uint8 array, row 0 at the top. :func:`png_bytes` encodes it (8-bit RGB, zlib,
optional UTF-8 text chunks); :func:`height_rgb` colours heights like every other picture
(:class:`~stairkit.scene.colors.HeightColors`, the viridis ramp from
:data:`VIRIDIS_ANCHORS`); :func:`fill_convex` and :func:`ring` draw a sole and a disc.
"""

from __future__ import annotations

import struct
import zlib
from collections.abc import Mapping

import numpy as np

from stairkit.scene.colors import HeightColors

__all__ = ["VIRIDIS_ANCHORS", "fill_convex", "height_rgb", "png_bytes", "ramp", "ring"]

#: matplotlib's viridis at 33 equally spaced points of [0, 1], as RGB bytes (the height
#: colour map of :data:`stairkit.scene.colors.HEIGHT_COLORMAP`; tests compare them).
VIRIDIS_ANCHORS = np.array([
    [68, 1, 84], [71, 13, 96], [72, 24, 106], [72, 35, 116], [71, 45, 123], [69, 55, 129],
    [66, 64, 134], [62, 73, 137], [59, 82, 139], [55, 91, 141], [51, 99, 141], [47, 107, 142],
    [44, 114, 142], [41, 122, 142], [38, 130, 142], [35, 137, 142], [33, 145, 140], [31, 152, 139],
    [31, 160, 136], [34, 167, 133], [40, 174, 128], [50, 182, 122], [63, 188, 115], [78, 195, 107],
    [94, 201, 98], [112, 207, 87], [132, 212, 75], [152, 216, 62], [173, 220, 48], [194, 223, 35],
    [216, 226, 25], [236, 229, 27], [253, 231, 37]], dtype=np.float64)


def _chunk(tag: bytes, data: bytes) -> bytes:
    return (struct.pack(">I", len(data)) + tag + data
            + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF))


def png_bytes(rgb: np.ndarray, text: Mapping[str, str] | None = None) -> bytes:
    """Encode an (h, w, 3) uint8 image as PNG (8-bit RGB, no filter, zlib level 6).

    Args:
        rgb: The image, row 0 at the top.
        text: Key-value text chunks (``iTXt``, UTF-8), e.g. ``{"Title": ...}``.

    Raises:
        ValueError: If ``rgb`` is not (h, w, 3) uint8 with h, w >= 1.
    """
    rgb = np.asarray(rgb)
    if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8 or 0 in rgb.shape[:2]:
        raise ValueError(f"expected an (h, w, 3) uint8 image, got {rgb.shape} {rgb.dtype}")
    h, w = rgb.shape[:2]
    raw = np.zeros((h, 3 * w + 1), dtype=np.uint8)  # filter byte 0 (none) on each row
    raw[:, 1:] = rgb.reshape(h, 3 * w)
    out = [b"\x89PNG\r\n\x1a\n", _chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))]
    for key, value in (text or {}).items():
        out.append(_chunk(b"iTXt", key.encode("latin-1") + b"\x00\x00\x00\x00\x00"
                          + value.encode("utf-8")))
    out += [_chunk(b"IDAT", zlib.compress(raw.tobytes(), 6)), _chunk(b"IEND", b"")]
    return b"".join(out)


def ramp(unit: np.ndarray) -> np.ndarray:
    """RGB bytes of positions in [0, 1] on the viridis ramp (linear between anchors)."""
    t = np.clip(np.asarray(unit, dtype=np.float64), 0.0, 1.0) * (len(VIRIDIS_ANCHORS) - 1)
    i = np.minimum(t.astype(np.int64), len(VIRIDIS_ANCHORS) - 2)
    f = (t - i)[..., None]
    rgb = VIRIDIS_ANCHORS[i] * (1.0 - f) + VIRIDIS_ANCHORS[i + 1] * f
    return np.round(rgb).astype(np.uint8)


def height_rgb(heights: np.ndarray) -> np.ndarray:
    """(ny, nx, 3) RGB bytes of an elevation map; holes and unknown cells white.

    The colour of each finite height is that of the map pictures
    (:meth:`HeightColors.unit`: by rank for few distinct heights, else linear).
    """
    heights = np.asarray(heights, dtype=np.float64)
    out = np.full(heights.shape + (3,), 255, dtype=np.uint8)
    finite = np.isfinite(heights)
    if finite.any():
        out[finite] = ramp(HeightColors.from_heights(heights).unit(heights[finite]))
    return out


def fill_convex(image: np.ndarray, corners: np.ndarray, colour: tuple[int, int, int]) -> None:
    """Fill a convex polygon given in pixel coordinates (column, row) in place.

    Args:
        image: (h, w, 3) uint8 image.
        corners: (k, 2) vertices (x = column, y = row) [px], in order, k >= 3.
        colour: RGB bytes.
    """
    h, w = image.shape[:2]
    c0 = max(int(np.floor(corners[:, 0].min())), 0)
    c1 = min(int(np.ceil(corners[:, 0].max())) + 1, w)
    r0 = max(int(np.floor(corners[:, 1].min())), 0)
    r1 = min(int(np.ceil(corners[:, 1].max())) + 1, h)
    if c0 >= c1 or r0 >= r1:
        return
    cols, rows = np.meshgrid(np.arange(c0, c1) + 0.5, np.arange(r0, r1) + 0.5)
    side = []
    for a, b in zip(corners, np.roll(corners, -1, axis=0)):
        side.append((b[0] - a[0]) * (rows - a[1]) - (b[1] - a[1]) * (cols - a[0]))
    sides = np.stack(side)
    inside = (sides >= 0).all(axis=0) | (sides <= 0).all(axis=0)
    image[r0:r1, c0:c1][inside] = colour


def ring(image: np.ndarray, centre: tuple[float, float], radius: float, width: float,
         colour: tuple[int, int, int]) -> None:
    """Draw a circle of ``width`` pixels (centre as column, row; radius [px]) in place."""
    h, w = image.shape[:2]
    cx, cy = centre
    reach = radius + width
    c0, c1 = max(int(cx - reach), 0), min(int(cx + reach) + 2, w)
    r0, r1 = max(int(cy - reach), 0), min(int(cy + reach) + 2, h)
    if c0 >= c1 or r0 >= r1:
        return
    cols, rows = np.meshgrid(np.arange(c0, c1) + 0.5, np.arange(r0, r1) + 0.5)
    d = np.hypot(cols - cx, rows - cy)
    image[r0:r1, c0:c1][np.abs(d - radius) <= 0.5 * width] = colour
