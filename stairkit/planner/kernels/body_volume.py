"""R3's body volume: the paper's body cylinder B stretched along the stance heading.

The paper's B (§3.2.1) is a vertical cylinder of radius ``r_b`` whose axis stands on the
midpoint ``m`` of the stance's two footsteps, from ``z_b`` above their mean height. The
walking robot is longer than it is wide: its thighs swing ahead of and behind ``m`` (the
measured reach is in docs/planning.md, "Body volume", and ``benchmarks/body_reach.py``).
R3's body here is the **volume V**: the points within ``r_b`` of the horizontal segment
from ``m - behind * h`` to ``m + ahead * h``, ``h`` the unit vector of the stance heading
(:func:`stance_heading`: the mean yaw of the two soles), from the same ``z_b`` up. Its
ground projection is a stadium (a capsule): ``ahead = behind = 0`` is B exactly, and V
always contains B, so a relaxation that tests only B's disc (the body, stance, dense and
fine fields) rejects no stance that V accepts.

A cell (the square of :mod:`~stairkit.planner.kernels.grid_cells`) overlaps V when it
overlaps, with positive area, one of the four pieces V is the union of: the disc of radius
``r_b`` around the midpoint (B's own, tested as
:func:`~stairkit.planner.kernels.grid_cells.disc_max_height` tests it, so that V holds B
in floating point too) or around either end of the segment (closest-point distance), or
the rectangle of the segment's length and width ``2 r_b`` (separating axes, the rule of
:func:`~stairkit.planner.kernels.grid_cells.rect_scan`); without a segment
(``ahead + behind = 0``) only B's disc. Cells outside the grid do not count; an unknown
(NaN) cell makes the height ``+inf``.

:func:`volume_max_height` is the numba kernel, :func:`volume_max_height_reference` its
numpy twin; :func:`~stairkit.planner.kernels.requirements.body_clear` (and its twin) is
the R3 test every planner and the checker run on it.
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.grid_cells import (
    disc_max_height,
    disc_max_height_reference,
    wrap_angle,
)
from stairkit.planner.kernels.jit import inner_kernel

__all__ = [
    "stance_heading",
    "stance_heading_reference",
    "volume_max_height",
    "volume_max_height_reference",
    "volume_radius",
]


@inner_kernel
def stance_heading(ayaw: float, byaw: float) -> float:
    """Heading of a stance: the mean yaw of its two soles [rad], in [-pi, pi).

    Args:
        ayaw: Yaw of one footstep [rad].
        byaw: Yaw of the other [rad].
    """
    return wrap_angle(ayaw + 0.5 * wrap_angle(byaw - ayaw))


def stance_heading_reference(ayaw: float, byaw: float) -> float:
    """Numpy twin of :func:`stance_heading`."""
    two_pi = 2.0 * math.pi
    half_turn = ((byaw - ayaw + math.pi) % two_pi - math.pi) / 2.0
    return (ayaw + half_turn + math.pi) % two_pi - math.pi


def volume_radius(r_b: float, ahead: float, behind: float) -> float:
    """Radius of the smallest disc around the stance midpoint that holds V's projection [m].

    Args:
        r_b: Radius of B [m].
        ahead: Length of V's axis ahead of the midpoint [m].
        behind: Length of V's axis behind the midpoint [m].
    """
    return float(r_b) + max(float(ahead), float(behind), 0.0)


@inner_kernel
def volume_max_height(heights: np.ndarray, x0: float, y0: float, res: float, x: float,
                      y: float, heading: float, radius: float, ahead: float,
                      behind: float) -> float:
    """Highest height of the cells overlapping V's ground projection [m].

    Args:
        heights: Elevation map (ny, nx) [m] (NaN: unknown).
        x0: Grid corner x [m].
        y0: Grid corner y [m].
        res: Cell side [m].
        x: Stance midpoint x [m].
        y: Stance midpoint y [m].
        heading: Stance heading [rad].
        radius: ``r_b`` [m].
        ahead: Length of V's axis ahead of the midpoint along the heading [m] (>= 0).
        behind: Length of V's axis behind the midpoint [m] (>= 0).

    Returns:
        The highest overlapped cell [m]; ``-inf`` when none is on the grid, ``+inf`` when
        one is unknown.
    """
    if ahead + behind <= 0.0:
        return disc_max_height(heights, x0, y0, res, x, y, radius)
    c = math.cos(heading)
    s = math.sin(heading)
    fx, fy = x + ahead * c, y + ahead * s  # front end of the axis
    bx, by = x - behind * c, y - behind * s  # back end
    half = 0.5 * res
    half_len = 0.5 * (ahead + behind)
    cx, cy = 0.5 * (fx + bx), 0.5 * (fy + by)
    ac = abs(c)
    as_ = abs(s)
    ext_x = half_len * ac + radius * as_ + half
    ext_y = half_len * as_ + radius * ac + half
    lim_u = half_len + half * (ac + as_)
    lim_v = radius + half * (ac + as_)
    reach = radius + res  # half a cell more than needed: rounding never drops a cell
    ix_lo = int(math.floor((min(fx, bx) - reach - x0) / res))
    ix_hi = int(math.floor((max(fx, bx) + reach - x0) / res))
    iy_lo = int(math.floor((min(fy, by) - reach - y0) / res))
    iy_hi = int(math.floor((max(fy, by) + reach - y0) / res))
    ny = heights.shape[0]
    nx = heights.shape[1]
    r2 = radius * radius
    highest = -np.inf
    for iy in range(max(iy_lo, 0), min(iy_hi, ny - 1) + 1):
        yc = y0 + (iy + 0.5) * res
        gfy = max(abs(yc - fy) - half, 0.0)
        gby = max(abs(yc - by) - half, 0.0)
        gmy = max(abs(yc - y) - half, 0.0)
        dy = yc - cy
        for ix in range(max(ix_lo, 0), min(ix_hi, nx - 1) + 1):
            xc = x0 + (ix + 0.5) * res
            gfx = max(abs(xc - fx) - half, 0.0)
            gbx = max(abs(xc - bx) - half, 0.0)
            gmx = max(abs(xc - x) - half, 0.0)
            if (gfx * gfx + gfy * gfy >= r2 and gbx * gbx + gby * gby >= r2
                    and gmx * gmx + gmy * gmy >= r2):
                dx = xc - cx
                if (abs(dx) >= ext_x or abs(dy) >= ext_y or abs(dx * c + dy * s) >= lim_u
                        or abs(-dx * s + dy * c) >= lim_v):
                    continue
            h = heights[iy, ix]
            if math.isnan(h):
                return np.inf
            if h > highest:
                highest = h
    return highest


def volume_max_height_reference(heights: np.ndarray, x0: float, y0: float, res: float,
                                x: float, y: float, heading: float, radius: float,
                                ahead: float, behind: float) -> float:
    """Numpy twin of :func:`volume_max_height` (same arguments and result)."""
    if ahead + behind <= 0.0:
        return disc_max_height_reference(heights, x0, y0, res, x, y, radius)
    c, s = math.cos(heading), math.sin(heading)
    front = np.array([x + ahead * c, y + ahead * s])
    back = np.array([x - behind * c, y - behind * s])
    half = 0.5 * res
    lo = np.minimum(front, back) - radius - res
    hi = np.maximum(front, back) + radius + res
    cols = np.arange(math.floor((lo[0] - x0) / res), math.floor((hi[0] - x0) / res) + 1)
    rows = np.arange(math.floor((lo[1] - y0) / res), math.floor((hi[1] - y0) / res) + 1)
    grid_y, grid_x = np.meshgrid(rows, cols, indexing="ij")
    on_grid = ((grid_y >= 0) & (grid_x >= 0) & (grid_y < heights.shape[0])
               & (grid_x < heights.shape[1]))
    iy, ix = grid_y[on_grid], grid_x[on_grid]
    xc = x0 + (ix + 0.5) * res
    yc = y0 + (iy + 0.5) * res

    def near_disc(centre: np.ndarray) -> np.ndarray:
        gap_x = np.maximum(np.abs(xc - centre[0]) - half, 0.0)
        gap_y = np.maximum(np.abs(yc - centre[1]) - half, 0.0)
        return gap_x**2 + gap_y**2 < radius**2

    mid = 0.5 * (front + back)
    half_len = 0.5 * (ahead + behind)
    dx, dy = xc - mid[0], yc - mid[1]
    slack = half * (abs(c) + abs(s))
    in_rect = ((np.abs(dx) < half_len * abs(c) + radius * abs(s) + half)
               & (np.abs(dy) < half_len * abs(s) + radius * abs(c) + half)
               & (np.abs(dx * c + dy * s) < half_len + slack)
               & (np.abs(-dx * s + dy * c) < radius + slack))
    overlap = near_disc(np.array([x, y])) | near_disc(front) | near_disc(back) | in_rect
    values = heights[iy[overlap], ix[overlap]].astype(np.float64)
    if np.isnan(values).any():
        return math.inf
    return float(values.max()) if values.size else -math.inf
