"""Fine stance field's ground test: may a sole of a given yaw stand in a 1 cm square?

Item 3 of :mod:`~stairkit.planner.kernels.fine_field`: a fine cell holds a footstep of a
point yaw when a sole of that yaw centred somewhere in the cell's closed square could pass
R1. :func:`square_feasible` decides it by subdividing the square ``levels`` times: a square
is out when every sole centred in it overlaps a cell of another height (the sole shrunk by
the square's extent along its axes, as :mod:`~stairkit.planner.kernels.yaw_footing`), in
when the sole at its centre passes R1, and kept when still undecided at the smallest size;
so only squares that no R1-passing footstep reaches are dropped. :func:`fine_walk` applies
it to every fine cell and point yaw. Each kernel has a readable twin (``*_reference``)
used by tests.
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.jit import entry_kernel, inner_kernel
from stairkit.planner.kernels.requirements import HEIGHT_TOL

__all__ = ["square_feasible", "square_feasible_reference", "fine_walk", "fine_walk_reference"]


@inner_kernel
def _all_at(heights: np.ndarray, x0: float, y0: float, res: float, x: float, y: float,
            c: float, s: float, hl: float, hw: float, z: float) -> bool:
    """Every cell overlapping the rectangle (centre x, y; yaw (c, s); half sides) is at z.

    The cells are those of :func:`~stairkit.planner.kernels.grid_cells.rect_scan`; off the
    map or NaN: not at z (R1's test, :func:`~stairkit.planner.kernels.requirements.
    r1_footstep_ok`, with its tolerance).
    """
    ac = abs(c)
    as_ = abs(s)
    half = 0.5 * res
    ext_x = hl * ac + hw * as_ + half
    ext_y = hl * as_ + hw * ac + half
    lim_u = hl + half * (ac + as_)
    lim_v = hw + half * (ac + as_)
    ny, nx = heights.shape
    for iy in range(int(math.floor((y - ext_y - y0) / res)),
                    int(math.floor((y + ext_y - y0) / res)) + 1):
        dy = y0 + (iy + 0.5) * res - y
        if abs(dy) >= ext_y:
            continue
        for ix in range(int(math.floor((x - ext_x - x0) / res)),
                        int(math.floor((x + ext_x - x0) / res)) + 1):
            dx = x0 + (ix + 0.5) * res - x
            if abs(dx) >= ext_x or abs(dx * c + dy * s) >= lim_u:
                continue
            if abs(-dx * s + dy * c) >= lim_v:
                continue
            if iy < 0 or ix < 0 or iy >= ny or ix >= nx:
                return False
            if not abs(heights[iy, ix] - z) <= HEIGHT_TOL:
                return False
    return True


@inner_kernel
def square_feasible(heights: np.ndarray, x0: float, y0: float, res: float, qx: float,
                    qy: float, size: float, c: float, s: float, hl: float, hw: float,
                    z: float, levels: int) -> bool:
    """Might a sole of yaw (c, s) centred in the closed square (centre q, side size) pass R1?

    False only when none can (module docstring, item 3); ``levels`` subdivisions.

    Args:
        heights: Elevation map (ny, nx) [m].
        x0: Map corner x [m].
        y0: Map corner y [m].
        res: Cell side [m].
        qx: Square centre x [m].
        qy: Square centre y [m].
        size: Square side [m].
        c: Cosine of the yaw.
        s: Sine of the yaw.
        hl: Half length of the enlarged sole [m].
        hw: Half width [m].
        z: Height of the map cell holding the square [m].
        levels: Subdivisions left.
    """
    shrink = 0.5 * size * (abs(c) + abs(s)) + 1e-9
    if hl > shrink and hw > shrink:
        if not _all_at(heights, x0, y0, res, qx, qy, c, s, hl - shrink, hw - shrink, z):
            return False  # every sole centred in the square overlaps another height
    if levels == 0:
        return True
    if _all_at(heights, x0, y0, res, qx, qy, c, s, hl, hw, z):
        return True  # the sole at the centre passes R1
    q = 0.25 * size
    for ey in (-1.0, 1.0):
        for ex in (-1.0, 1.0):
            if square_feasible(heights, x0, y0, res, qx + ex * q, qy + ey * q, 0.5 * size,
                               c, s, hl, hw, z, levels - 1):
                return True
    return False


def _all_at_reference(heights: np.ndarray, x0: float, y0: float, res: float, x: float,
                      y: float, yaw: float, hl: float, hw: float, z: float) -> bool:
    """Twin of :func:`_all_at`: every cell whose square meets the open rectangle is at z."""
    c, s = math.cos(yaw), math.sin(yaw)
    ny, nx = heights.shape
    reach = math.hypot(hl, hw) + res
    for iy in range(math.floor((y - reach - y0) / res), math.floor((y + reach - y0) / res) + 1):
        for ix in range(math.floor((x - reach - x0) / res),
                        math.floor((x + reach - x0) / res) + 1):
            dx, dy = x0 + (ix + 0.5) * res - x, y0 + (iy + 0.5) * res - y
            half = 0.5 * res
            # separating axes: the grid's two and the rectangle's two
            if abs(dx) >= hl * abs(c) + hw * abs(s) + half:
                continue
            if abs(dy) >= hl * abs(s) + hw * abs(c) + half:
                continue
            if abs(dx * c + dy * s) >= hl + half * (abs(c) + abs(s)):
                continue
            if abs(-dx * s + dy * c) >= hw + half * (abs(c) + abs(s)):
                continue
            if not (0 <= iy < ny and 0 <= ix < nx) or not abs(heights[iy, ix] - z) <= HEIGHT_TOL:
                return False
    return True


def square_feasible_reference(heights: np.ndarray, x0: float, y0: float, res: float,
                              qx: float, qy: float, size: float, yaw: float, hl: float,
                              hw: float, z: float, levels: int) -> bool:
    """Readable twin of :func:`square_feasible` (a stack of squares instead of recursion)."""
    c, s = math.cos(yaw), math.sin(yaw)
    todo = [(qx, qy, size, levels)]
    while todo:
        x, y, side, left = todo.pop()
        shrink = 0.5 * side * (abs(c) + abs(s)) + 1e-9
        if hl > shrink and hw > shrink and not _all_at_reference(
                heights, x0, y0, res, x, y, yaw, hl - shrink, hw - shrink, z):
            continue
        if left == 0 or _all_at_reference(heights, x0, y0, res, x, y, yaw, hl, hw, z):
            return True
        q = 0.25 * side
        todo.extend((x + ex * q, y + ey * q, 0.5 * side, left - 1)
                    for ey in (1.0, -1.0) for ex in (1.0, -1.0))
    return False


@entry_kernel
def fine_walk(heights: np.ndarray, footable: np.ndarray, flat: np.ndarray, x0: float,
              y0: float, res: float, m: int, points: np.ndarray, hl: float, hw: float,
              levels: int) -> np.ndarray:
    """(npts, m ny, m nx) bool: fine cells that may hold a footstep of each point yaw.

    Args:
        heights: Elevation map (ny, nx) [m].
        footable: (ny, nx) bool cells passing the disc test of R1 (necessary).
        flat: (ny, nx) bool cells where R1 holds at every yaw and point of the cell.
        x0: Map corner x [m].
        y0: Map corner y [m].
        res: Cell side [m].
        m: Fine cells per map cell along each axis.
        points: The point yaws [rad].
        hl: Half length of the enlarged sole [m].
        hw: Half width [m].
        levels: Subdivisions of :func:`square_feasible`.
    """
    ny, nx = heights.shape
    npts = points.shape[0]
    side = res / m
    out = np.zeros((npts, ny * m, nx * m), dtype=np.bool_)
    for iy in range(ny):
        for ix in range(nx):
            if not footable[iy, ix]:
                continue
            z = heights[iy, ix]
            for py in range(m):
                for px in range(m):
                    fy = iy * m + py
                    fx = ix * m + px
                    if flat[iy, ix]:
                        out[:, fy, fx] = True
                        continue
                    qx = x0 + (fx + 0.5) * side
                    qy = y0 + (fy + 0.5) * side
                    for j in range(npts):
                        out[j, fy, fx] = square_feasible(
                            heights, x0, y0, res, qx, qy, side, math.cos(points[j]),
                            math.sin(points[j]), hl, hw, z, levels)
    return out


def fine_walk_reference(heights: np.ndarray, footable: np.ndarray, flat: np.ndarray,
                        x0: float, y0: float, res: float, m: int, points: np.ndarray,
                        hl: float, hw: float, levels: int) -> np.ndarray:
    """Readable twin of :func:`fine_walk` (one fine cell at a time)."""
    ny, nx = heights.shape
    side = res / m
    out = np.zeros((len(points), ny * m, nx * m), dtype=np.bool_)
    for fy in range(ny * m):
        for fx in range(nx * m):
            iy, ix = fy // m, fx // m
            if not footable[iy, ix]:
                continue
            for j, yaw in enumerate(points):
                out[j, fy, fx] = bool(flat[iy, ix]) or square_feasible_reference(
                    heights, x0, y0, res, x0 + (fx + 0.5) * side, y0 + (fy + 0.5) * side,
                    side, float(yaw), hl, hw, float(heights[iy, ix]), levels)
    return out
