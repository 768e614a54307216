"""The two tests of the R2 reachability field: a cell's footing box, and a hop between two.

:func:`footing_box`: the sub-cells of a cell where a footstep of a yaw bin can satisfy R1
(the cell's own test of the bin, then each sub-cell's added cells, from
:func:`~stairkit.planner.kernels.sole_cells.sub_cell_offsets`), kept as their bounding
box, coded in 16 bits (:func:`box_code`). :func:`hop_ok`: whether an R2 step of the bin
(:func:`~stairkit.planner.kernels.r2_steps.step_boxes`) joins a point of one box to a point
of the other (separating axes on the box of their differences). Each has a Python twin.
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.jit import inner_kernel
from stairkit.planner.kernels.r2_steps import _sat, sat
from stairkit.planner.kernels.r2_tables import R2Geometry

__all__ = ["HEIGHT_TOL", "EMPTY", "box_code", "flat_at", "footing_box",
           "footing_box_reference", "hop_ok", "hop_ok_reference"]

#: R1's height tolerance (float32 maps; HEIGHT_TOL of the requirements) [m].
HEIGHT_TOL = 1e-6
#: Code of an empty footing box.
EMPTY = -2


def box_code(i0: int, i1: int, j0: int, j1: int) -> int:
    """A footing box code: first and last sub-cell row and column, 4 bits each."""
    return i0 | (i1 << 4) | (j0 << 8) | (j1 << 12)


@inner_kernel
def flat_at(heights: np.ndarray, iy: int, ix: int, z: float, off: np.ndarray, lo: int,
          hi: int) -> bool:
    """Every cell at ``off[lo:hi]`` from (iy, ix) lies in the map with height ``z`` (R1 tol)."""
    ny, nx = heights.shape
    for r in range(lo, hi):
        jy = iy + off[r, 0]
        jx = ix + off[r, 1]
        if jy < 0 or jy >= ny or jx < 0 or jx >= nx or not abs(heights[jy, jx] - z) <= HEIGHT_TOL:
            return False
    return True


@inner_kernel
def footing_box(heights: np.ndarray, iy: int, ix: int, b: int, geo: R2Geometry) -> int:
    """Bounding box of the sub-cells of cell (iy, ix) that can hold a footstep of bin b.

    The cell's own test of the bin first (a centre anywhere in the cell), then each
    sub-cell's added cells; the four corner sub-cells first (all four: the whole cell).

    Returns:
        The box's code (:func:`box_code`), or -2 when no sub-cell passes.
    """
    z = heights[iy, ix]
    m = geo.m
    if not math.isfinite(z):
        return EMPTY
    if not flat_at(heights, iy, ix, z, geo.cell_off, geo.cell_start[b], geo.cell_start[b + 1]):
        return EMPTY
    corners = 0
    for si in (0, m - 1):
        for sj in (0, m - 1):
            q = (b * m + si) * m + sj
            if flat_at(heights, iy, ix, z, geo.sub_off, geo.sub_start[q], geo.sub_start[q + 1]):
                corners += 1
    if corners == 4:
        return 0 | ((m - 1) << 4) | 0 | ((m - 1) << 12)
    i0, i1, j0, j1 = m, -1, m, -1
    for si in range(m):
        for sj in range(m):
            q = (b * m + si) * m + sj
            if flat_at(heights, iy, ix, z, geo.sub_off, geo.sub_start[q], geo.sub_start[q + 1]):
                i0, i1 = min(i0, si), max(i1, si)
                j0, j1 = min(j0, sj), max(j1, sj)
    if i1 < 0:
        return EMPTY
    return i0 | (i1 << 4) | (j0 << 8) | (j1 << 12)


def footing_box_reference(heights: np.ndarray, iy: int, ix: int, b: int,
                          geo: R2Geometry) -> int:
    """Python twin of :func:`footing_box`: the sub-cells that pass, boxed (no shortcut)."""
    ny, nx = heights.shape
    z = float(heights[iy, ix])

    def flat(rows: np.ndarray) -> bool:
        return all(0 <= iy + di < ny and 0 <= ix + dj < nx
                   and abs(float(heights[iy + di, ix + dj]) - z) <= HEIGHT_TOL
                   for di, dj in rows.tolist())

    if not math.isfinite(z) or not flat(geo.cell_off[geo.cell_start[b]:geo.cell_start[b + 1]]):
        return EMPTY
    m = geo.m
    passing = [(si, sj) for si in range(m) for sj in range(m)
               if flat(geo.sub_off[geo.sub_start[(b * m + si) * m + sj]:
                                   geo.sub_start[(b * m + si) * m + sj + 1]])]
    if not passing:
        return EMPTY
    rows_, cols = [p[0] for p in passing], [p[1] for p in passing]
    return box_code(min(rows_), max(rows_), min(cols), max(cols))


@inner_kernel
def hop_ok(geo: R2Geometry, ay: int, ax: int, code_a: int, cy: int, cx: int, code_c: int,
           b: int) -> bool:
    """Whether a step from the footing box ``code_a`` of cell a (bin b) reaches box ``code_c``.

    The step's yaw is one of bin b's samples (``geo.obb[b]``), its box ``geo.box`` grown
    by the sample's margin, on either lateral side; the boxes of differences of the two
    footing boxes meet it (separating axes).
    """
    res = geo.res
    sub = res / geo.m
    a_i0, a_i1 = code_a & 15, (code_a >> 4) & 15
    a_j0, a_j1 = (code_a >> 8) & 15, (code_a >> 12) & 15
    c_i0, c_i1 = code_c & 15, (code_c >> 4) & 15
    c_j0, c_j1 = (code_c >> 8) & 15, (code_c >> 12) & 15
    dx0 = (cx - ax) * res + c_j0 * sub - (a_j1 + 1) * sub
    dx1 = (cx - ax) * res + (c_j1 + 1) * sub - a_j0 * sub
    dy0 = (cy - ay) * res + c_i0 * sub - (a_i1 + 1) * sub
    dy1 = (cy - ay) * res + (c_i1 + 1) * sub - a_i0 * sub
    obb, box = geo.obb, geo.box
    for k in range(obb.shape[1]):
        if obb[b, k, 3] == 0.0:
            break
        c = obb[b, k, 0]
        s = obb[b, k, 1]
        hx = box[2] + obb[b, k, 2]
        hy = box[3] + obb[b, k, 2]
        for sign in (1.0, -1.0):
            ly = sign * box[1]
            if sat(dx0, dx1, dy0, dy1, c * box[0] - s * ly, s * box[0] + c * ly, c, s,
                           hx, hy):
                return True
    return False


def hop_ok_reference(geo: R2Geometry, a: tuple[int, int], code_a: int, c: tuple[int, int],
                     code_c: int, b: int) -> bool:
    """Python twin of :func:`hop_ok` (cells as (row, column), boxes by their corners)."""
    sub = geo.res / geo.m

    def corners(cell: tuple[int, int], code: int) -> tuple[float, float, float, float]:
        i0, i1, j0, j1 = code & 15, (code >> 4) & 15, (code >> 8) & 15, (code >> 12) & 15
        x, y = cell[1] * geo.res, cell[0] * geo.res
        return x + j0 * sub, x + (j1 + 1) * sub, y + i0 * sub, y + (i1 + 1) * sub

    ax0, ax1, ay0, ay1 = corners(a, code_a)
    cx0, cx1, cy0, cy1 = corners(c, code_c)
    fx, fy, hx, hy = (float(v) for v in geo.box)
    for c_, s_, margin, used in geo.obb[b]:
        if not used:
            break
        for ly in (fy, -fy):
            if _sat(cx0 - ax1, cx1 - ax0, cy0 - ay1, cy1 - ay0, c_ * fx - s_ * ly,
                    s_ * fx + c_ * ly, c_, s_, hx + margin, hy + margin):
                return True
    return False
