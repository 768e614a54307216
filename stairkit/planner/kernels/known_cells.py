"""Footstep height on a partially known map (paper §4.3, "Updating").

The cells overlapping the enlarged footprint at ``f_sup`` (the overlap rule of
:mod:`stairkit.planner.kernels.grid_cells`) are split into ``n_k`` known and ``n_u`` unknown
(``NaN``) ones. When ``n_k / (n_k + n_u) > n_bar`` the footstep's z is the mean of the
known heights; otherwise z is *unspecified* and conjectured equal to the swing foot's z.
R1 then holds when every known height lies within ``z_bar`` of z. Holes (``-inf``, and
cells outside the grid) are known heights that can never satisfy R1. A ``+inf`` cell is a
*gap* (:mod:`stairkit.planner.online.gaps`: unknown, between known surfaces of different
heights): it counts as unknown, and a footstep whose z would be known but whose footprint
covers one is :data:`Z_GAP`: its unknown cell may lie at the other level, so its z is not
known; the planner makes it a frontier child (unspecified z, never walked) once the footstep
adjustment finds no pose off the gap, so that the robot goes closer and looks.

:func:`footstep_height` is the numba kernel, :func:`footstep_height_reference` its numpy
twin (built on :func:`~stairkit.planner.kernels.grid_cells.rect_height_range_reference`'s overlap
rule, written out with masks).
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.grid_cells import rect_scan
from stairkit.planner.kernels.jit import entry_kernel

__all__ = [
    "Z_GAP", "Z_KNOWN", "Z_UNKNOWN", "Z_VIOLATED", "footstep_height",
    "footstep_height_reference",
]

#: Status codes returned with the footstep height: :data:`Z_GAP` is a footstep whose known
#: cells pass the n-bar ratio and lie within z-bar of their mean (the z returned) but whose
#: footprint covers a gap cell, so its z is not known (not a violation of R1 on the map).
Z_KNOWN, Z_UNKNOWN, Z_VIOLATED, Z_GAP = 0, 1, 2, 3


@entry_kernel
def footstep_height(heights: np.ndarray, x0: float, y0: float, res: float, x: float,
                    y: float, yaw: float, half_length: float, half_width: float,
                    n_bar: float, z_bar: float, z_conjecture: float) -> tuple[float, int]:
    """Height and R1 status of a footstep on a map with unknown cells.

    Args:
        heights: Elevation map snapshot (ny, nx) [m] (-inf hole, NaN unknown).
        x0: Grid corner x [m].
        y0: Grid corner y [m].
        res: Cell side [m].
        x: Sole centre x [m].
        y: Sole centre y [m].
        yaw: Sole yaw [rad].
        half_length: Half length of the enlarged footprint [m].
        half_width: Half width of the enlarged footprint [m].
        n_bar: Known-cell ratio threshold.
        z_bar: Largest deviation of a known height from z for R1 [m].
        z_conjecture: z used when it is unspecified (the swing foot's z) [m].

    Returns:
        (z [m], status): :data:`Z_KNOWN` (R1 holds, z the mean of the known heights),
        :data:`Z_UNKNOWN` (R1 holds with z = ``z_conjecture``), :data:`Z_GAP` (as
        :data:`Z_KNOWN`, but a gap cell lies under the footprint: z, the known cells' mean,
        is not known) or :data:`Z_VIOLATED` (a known height differs from z by more than
        ``z_bar``, or a hole).
    """
    c, s, ext_x, ext_y, lim_u, lim_v, ix_lo, ix_hi, iy_lo, iy_hi = rect_scan(
        x, y, yaw, half_length, half_width, x0, y0, res)
    ny = heights.shape[0]
    nx = heights.shape[1]
    n_known = 0
    n_unknown = 0
    n_gap = 0
    total = 0.0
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
                return -np.inf, Z_VIOLATED
            h = heights[iy, ix]
            if math.isnan(h):
                n_unknown += 1
                continue
            if h == np.inf:
                n_unknown += 1
                n_gap += 1
                continue
            if not math.isfinite(h):
                return -np.inf, Z_VIOLATED
            n_known += 1
            total += h
            lowest = min(lowest, h)
            highest = max(highest, h)
    status = Z_UNKNOWN
    z = z_conjecture
    if n_known + n_unknown > 0 and n_known > n_bar * (n_known + n_unknown):
        z = total / n_known
        status = Z_GAP if n_gap > 0 else Z_KNOWN
    if n_known > 0 and (highest - z > z_bar or z - lowest > z_bar):
        return z, Z_VIOLATED
    return z, status


def footstep_height_reference(heights: np.ndarray, x0: float, y0: float, res: float,
                              x: float, y: float, yaw: float, half_length: float,
                              half_width: float, n_bar: float, z_bar: float,
                              z_conjecture: float) -> tuple[float, int]:
    """Numpy twin of :func:`footstep_height` (same arguments and result)."""
    c, s = math.cos(yaw), math.sin(yaw)
    half = 0.5 * res
    ext_x = half_length * abs(c) + half_width * abs(s) + half
    ext_y = half_length * abs(s) + half_width * abs(c) + half
    ix = np.arange(math.floor((x - ext_x - x0) / res), math.floor((x + ext_x - x0) / res) + 1)
    iy = np.arange(math.floor((y - ext_y - y0) / res), math.floor((y + ext_y - y0) / res) + 1)
    rows, cols = np.meshgrid(iy, ix, indexing="ij")
    dx = x0 + (cols + 0.5) * res - x
    dy = y0 + (rows + 0.5) * res - y
    slack = half * (abs(c) + abs(s))
    overlap = ((np.abs(dx) < ext_x) & (np.abs(dy) < ext_y)
               & (np.abs(dx * c + dy * s) < half_length + slack)
               & (np.abs(-dx * s + dy * c) < half_width + slack))
    rows, cols = rows[overlap], cols[overlap]
    inside = (rows >= 0) & (cols >= 0) & (rows < heights.shape[0]) & (cols < heights.shape[1])
    if not inside.all():
        return -math.inf, Z_VIOLATED
    values = heights[rows, cols].astype(np.float64)
    gaps = values == np.inf
    known = values[~np.isnan(values) & ~gaps]
    if np.isinf(known).any():
        return -math.inf, Z_VIOLATED
    if values.size and known.size > n_bar * values.size:
        z, status = float(known.mean()), (Z_GAP if gaps.any() else Z_KNOWN)
    else:
        z, status = float(z_conjecture), Z_UNKNOWN
    if known.size and (known.max() - z > z_bar or z - known.min() > z_bar):
        return z, Z_VIOLATED
    return z, status
