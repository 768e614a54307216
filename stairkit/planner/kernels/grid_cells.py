"""Heights of the elevation-map cells under a sole rectangle or a disc.

A cell (iy, ix) is the square ``[xmin + ix*r, xmin + (ix+1)*r) x [ymin + iy*r, ...)``.
A cell *overlaps* a shape when their intersection has positive area (separating axis
test for the rotated rectangle, closest-point distance for the disc). Cells outside the
grid count as holes (``-inf``); unknown cells (``NaN``) count as both ``-inf`` and
``+inf`` so that a test can neither rely on them as ground nor as free space.

Each numba kernel has a readable numpy twin (``*_reference``) with the same rule; the
twins are the reference used by :mod:`stairkit.planner.checker` and by the tests.
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.jit import entry_kernel, inner_kernel

__all__ = [
    "rect_scan",
    "wrap_angle",
    "height_at_point",
    "rect_height_range",
    "rect_height_range_reference",
    "rect_all_at",
    "disc_max_height",
    "disc_max_height_reference",
]


@inner_kernel
def rect_scan(x: float, y: float, yaw: float, half_length: float, half_width: float,
              x0: float, y0: float, res: float) -> tuple[float, float, float, float, float,
                                                         float, int, int, int, int]:
    """Scan bounds of the cells overlapping a yawed rectangle (separating axes).

    A cell whose centre is at (dx, dy) from the rectangle's centre overlaps it when
    ``|dx| < ext_x``, ``|dy| < ext_y``, ``|dx c + dy s| < lim_u`` and ``|-dx s + dy c| < lim_v``
    (the cell square against the rectangle's two axes and the grid's two axes).

    Returns:
        (c, s, ext_x, ext_y, lim_u, lim_v, ix_lo, ix_hi, iy_lo, iy_hi): cos and sin of
        the yaw, the four half extents [m], and the inclusive index ranges to scan.
    """
    c = math.cos(yaw)
    s = math.sin(yaw)
    ac = abs(c)
    as_ = abs(s)
    half = 0.5 * res
    ext_x = half_length * ac + half_width * as_ + half
    ext_y = half_length * as_ + half_width * ac + half
    lim_u = half_length + half * (ac + as_)
    lim_v = half_width + half * (ac + as_)
    ix_lo = int(math.floor((x - ext_x - x0) / res))
    ix_hi = int(math.floor((x + ext_x - x0) / res))
    iy_lo = int(math.floor((y - ext_y - y0) / res))
    iy_hi = int(math.floor((y + ext_y - y0) / res))
    return c, s, ext_x, ext_y, lim_u, lim_v, ix_lo, ix_hi, iy_lo, iy_hi


@entry_kernel
def wrap_angle(angle: float) -> float:
    """Wrap an angle to [-pi, pi) [rad]."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


@inner_kernel
def height_at_point(heights: np.ndarray, x0: float, y0: float, res: float,
                    x: float, y: float) -> float:
    """Height of the cell containing (x, y) [m]; ``-inf`` outside the grid."""
    ix = int(math.floor((x - x0) / res))
    iy = int(math.floor((y - y0) / res))
    if ix < 0 or iy < 0 or iy >= heights.shape[0] or ix >= heights.shape[1]:
        return -np.inf
    return float(heights[iy, ix])


@inner_kernel
def rect_all_at(heights: np.ndarray, x0: float, y0: float, res: float, x: float, y: float,
                yaw: float, half_length: float, half_width: float, z: float,
                tol: float) -> bool:
    """True when every cell overlapping a rotated rectangle has a height within ``tol`` of z.

    :func:`rect_height_range`'s test ``|lowest - z| <= tol and |highest - z| <= tol``
    (cells outside the grid and NaN cells fail it; so does a rectangle overlapping no
    cell), answered without a full scan: the cells under the four corners (pulled a
    tenth of a cell inside, so they overlap it with positive area) are read first, and
    the scan stops at the first cell that fails (most R1 candidates on stairs fail).
    """
    c, s, ext_x, ext_y, lim_u, lim_v, ix_lo, ix_hi, iy_lo, iy_hi = rect_scan(
        x, y, yaw, half_length, half_width, x0, y0, res)
    ny = heights.shape[0]
    nx = heights.shape[1]
    inset = 0.1 * res
    if half_length > inset and half_width > inset:
        for corner in range(4):
            u = (half_length - inset) * (1.0 if corner & 1 else -1.0)
            v = (half_width - inset) * (1.0 if corner & 2 else -1.0)
            ix = int(math.floor((x + u * c - v * s - x0) / res))
            iy = int(math.floor((y + u * s + v * c - y0) / res))
            if iy < 0 or ix < 0 or iy >= ny or ix >= nx:
                return False
            if not abs(float(heights[iy, ix]) - z) <= tol:  # NaN fails too
                return False
    seen = False
    for iy in range(iy_lo, iy_hi + 1):
        dy = y0 + (iy + 0.5) * res - y
        if abs(dy) >= ext_y:
            continue
        for ix in range(ix_lo, ix_hi + 1):
            dx = x0 + (ix + 0.5) * res - x
            if abs(dx) >= ext_x:
                continue
            if abs(dx * c + dy * s) >= lim_u or abs(-dx * s + dy * c) >= lim_v:
                continue
            if iy < 0 or ix < 0 or iy >= ny or ix >= nx:
                return False
            if not abs(float(heights[iy, ix]) - z) <= tol:
                return False
            seen = True
    return seen


@inner_kernel
def rect_height_range(heights: np.ndarray, x0: float, y0: float, res: float,
                      x: float, y: float, yaw: float, half_length: float,
                      half_width: float) -> tuple[float, float]:
    """Lowest and highest height of the cells overlapping a rotated rectangle.

    Args:
        heights: Elevation map (ny, nx) [m].
        x0: Grid corner x [m].
        y0: Grid corner y [m].
        res: Cell side [m].
        x: Rectangle centre x [m].
        y: Rectangle centre y [m].
        yaw: Rectangle yaw [rad].
        half_length: Half side along the rectangle's x axis [m].
        half_width: Half side along its y axis [m].

    Returns:
        (lowest, highest) [m]: ``-inf`` counts for cells outside the grid, NaN cells
        make lowest ``-inf`` and highest ``+inf``.
    """
    c, s, ext_x, ext_y, lim_u, lim_v, ix_lo, ix_hi, iy_lo, iy_hi = rect_scan(
        x, y, yaw, half_length, half_width, x0, y0, res)
    ny = heights.shape[0]
    nx = heights.shape[1]
    lowest = np.inf
    highest = -np.inf
    for iy in range(iy_lo, iy_hi + 1):
        dy = y0 + (iy + 0.5) * res - y
        if abs(dy) >= ext_y:
            continue
        for ix in range(ix_lo, ix_hi + 1):
            dx = x0 + (ix + 0.5) * res - x
            if abs(dx) >= ext_x:
                continue
            if abs(dx * c + dy * s) >= lim_u or abs(-dx * s + dy * c) >= lim_v:
                continue
            if iy < 0 or ix < 0 or iy >= ny or ix >= nx:
                lowest = -np.inf
                continue
            h = heights[iy, ix]
            if math.isnan(h):
                lowest = -np.inf
                highest = np.inf
                continue
            if h < lowest:
                lowest = h
            if h > highest:
                highest = h
    return lowest, highest


@inner_kernel
def disc_max_height(heights: np.ndarray, x0: float, y0: float, res: float,
                    x: float, y: float, radius: float) -> float:
    """Highest height of the cells overlapping a disc [m] (outside: ``-inf``, NaN: ``+inf``)."""
    half = 0.5 * res
    ix_lo = int(math.floor((x - radius - half - x0) / res))
    ix_hi = int(math.floor((x + radius + half - x0) / res))
    iy_lo = int(math.floor((y - radius - half - y0) / res))
    iy_hi = int(math.floor((y + radius + half - y0) / res))
    ny = heights.shape[0]
    nx = heights.shape[1]
    r2 = radius * radius
    highest = -np.inf
    for iy in range(max(iy_lo, 0), min(iy_hi, ny - 1) + 1):
        gy = max(abs(y0 + (iy + 0.5) * res - y) - half, 0.0)
        for ix in range(max(ix_lo, 0), min(ix_hi, nx - 1) + 1):
            gx = max(abs(x0 + (ix + 0.5) * res - x) - half, 0.0)
            if gx * gx + gy * gy >= r2:
                continue
            h = heights[iy, ix]
            if math.isnan(h):
                return np.inf
            if h > highest:
                highest = h
    return highest


def _cell_grid(x0: float, y0: float, res: float, x: float, y: float,
               ext_x: float, ext_y: float) -> tuple[np.ndarray, np.ndarray]:
    """Integer cell indices (iy, ix) of the box |dx| <= ext_x, |dy| <= ext_y around (x, y)."""
    ix = np.arange(math.floor((x - ext_x - x0) / res), math.floor((x + ext_x - x0) / res) + 1)
    iy = np.arange(math.floor((y - ext_y - y0) / res), math.floor((y + ext_y - y0) / res) + 1)
    return np.meshgrid(iy, ix, indexing="ij")


def _lookup(heights: np.ndarray, iy: np.ndarray, ix: np.ndarray) -> np.ndarray:
    """Heights at integer indices, ``-inf`` outside the grid."""
    inside = (iy >= 0) & (ix >= 0) & (iy < heights.shape[0]) & (ix < heights.shape[1])
    values = np.full(iy.shape, -np.inf)
    values[inside] = heights[iy[inside], ix[inside]]
    return values


def _range(values: np.ndarray) -> tuple[float, float]:
    """(lowest, highest) of heights with the NaN convention of the module."""
    if values.size == 0:
        return math.inf, -math.inf
    if np.isnan(values).any():
        return -math.inf, math.inf
    return float(values.min()), float(values.max())


def rect_height_range_reference(heights: np.ndarray, x0: float, y0: float, res: float,
                                x: float, y: float, yaw: float, half_length: float,
                                half_width: float) -> tuple[float, float]:
    """Numpy twin of :func:`rect_height_range` (same arguments and result)."""
    c, s = math.cos(yaw), math.sin(yaw)
    half = 0.5 * res
    ext_x = half_length * abs(c) + half_width * abs(s) + half
    ext_y = half_length * abs(s) + half_width * abs(c) + half
    iy, ix = _cell_grid(x0, y0, res, x, y, ext_x, ext_y)
    dx = x0 + (ix + 0.5) * res - x
    dy = y0 + (iy + 0.5) * res - y
    # Separating axes: world x, world y, the rectangle's own x and y.
    slack = half * (abs(c) + abs(s))
    overlap = (
        (np.abs(dx) < ext_x) & (np.abs(dy) < ext_y)
        & (np.abs(dx * c + dy * s) < half_length + slack)
        & (np.abs(-dx * s + dy * c) < half_width + slack)
    )
    return _range(_lookup(heights, iy[overlap], ix[overlap]))


def disc_max_height_reference(heights: np.ndarray, x0: float, y0: float, res: float,
                              x: float, y: float, radius: float) -> float:
    """Numpy twin of :func:`disc_max_height`."""
    half = 0.5 * res
    iy, ix = _cell_grid(x0, y0, res, x, y, radius + half, radius + half)
    gap_x = np.maximum(np.abs(x0 + (ix + 0.5) * res - x) - half, 0.0)
    gap_y = np.maximum(np.abs(y0 + (iy + 0.5) * res - y) - half, 0.0)
    overlap = gap_x**2 + gap_y**2 < radius**2
    values = _lookup(heights, iy[overlap], ix[overlap])
    values = values[np.isfinite(values) | np.isnan(values)]
    return _range(values)[1] if values.size else -math.inf
