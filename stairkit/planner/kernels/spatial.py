"""Uniform grid hash over planar points, updated incrementally (numba).

The tree keeps two of these: one over support-foot positions (for the neighbourhoods of
eq. (4); support footsteps never move) and one over stance midpoints (for the nearest
vertex under mu; a midpoint moves when rewiring relocates the swing foot). Each grid is
a singly linked list per cell: ``head[cell]`` is the first vertex, ``nxt[v]`` the next
one, ``cell_of[v]`` the cell holding ``v`` (-1: none).

``geo`` is ``(x0, y0, cell, nx, ny)`` as float64: grid corner [m], cell side [m], counts.
Points outside the grid are clamped into the border cells, which keeps queries exact
because they only use the cells as buckets and compare true distances.
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.jit import entry_kernel, inner_kernel

__all__ = [
    "make_grid_geometry",
    "grid_cell",
    "grid_insert",
    "grid_remove",
    "grid_collect",
    "grid_collect_disc",
    "grid_collect_disc_reference",
    "nearest_by_mu",
]


def make_grid_geometry(xmin: float, ymin: float, xmax: float, ymax: float,
                       cell: float) -> np.ndarray:
    """``geo`` array of a grid covering [xmin, xmax] x [ymin, ymax] with square cells."""
    nx = max(1, int(math.ceil((xmax - xmin) / cell)))
    ny = max(1, int(math.ceil((ymax - ymin) / cell)))
    return np.array([xmin, ymin, cell, nx, ny], dtype=np.float64)


@inner_kernel
def _cell_xy(geo: np.ndarray, x: float, y: float) -> tuple[int, int]:
    nx = int(geo[3])
    ny = int(geo[4])
    ix = min(max(int(math.floor((x - geo[0]) / geo[2])), 0), nx - 1)
    iy = min(max(int(math.floor((y - geo[1]) / geo[2])), 0), ny - 1)
    return ix, iy


@inner_kernel
def grid_cell(geo: np.ndarray, x: float, y: float) -> int:
    """Flat index of the (clamped) cell containing (x, y)."""
    ix, iy = _cell_xy(geo, x, y)
    return iy * int(geo[3]) + ix


@entry_kernel
def grid_insert(head: np.ndarray, nxt: np.ndarray, cell_of: np.ndarray, geo: np.ndarray,
                v: int, x: float, y: float) -> None:
    """Insert vertex ``v`` at (x, y) at the front of its cell's list."""
    cell = grid_cell(geo, x, y)
    nxt[v] = head[cell]
    head[cell] = v
    cell_of[v] = cell


@inner_kernel
def grid_remove(head: np.ndarray, nxt: np.ndarray, cell_of: np.ndarray, v: int) -> None:
    """Unlink vertex ``v`` from its cell's list (no-op if it is in none)."""
    cell = cell_of[v]
    if cell < 0:
        return
    prev = -1
    cur = head[cell]
    while cur != -1:
        if cur == v:
            if prev == -1:
                head[cell] = nxt[cur]
            else:
                nxt[prev] = nxt[cur]
            break
        prev = cur
        cur = nxt[cur]
    nxt[v] = -1
    cell_of[v] = -1


@inner_kernel
def grid_collect(head: np.ndarray, nxt: np.ndarray, geo: np.ndarray, x: float, y: float,
                 radius: float, out: np.ndarray) -> int:
    """Write into ``out`` every vertex of the cells meeting the square of half side ``radius``.

    The caller filters by the true metric. Returns the number written.
    """
    ix_lo, iy_lo = _cell_xy(geo, x - radius, y - radius)
    ix_hi, iy_hi = _cell_xy(geo, x + radius, y + radius)
    nx = int(geo[3])
    count = 0
    for iy in range(iy_lo, iy_hi + 1):
        for ix in range(ix_lo, ix_hi + 1):
            v = head[iy * nx + ix]
            while v != -1:
                if count < out.shape[0]:
                    out[count] = v
                    count += 1
                v = nxt[v]
    return count


@inner_kernel
def _axis_gap(lo_edge: float, hi_edge: float, first: bool, last: bool, t: float) -> float:
    """Distance from ``t`` to the cell interval [lo_edge, hi_edge] along one axis [m].

    A border cell (``first``/``last``) extends to infinity outwards, since points outside
    the grid are clamped into it.
    """
    if t < lo_edge and not first:
        return lo_edge - t
    if t > hi_edge and not last:
        return t - hi_edge
    return 0.0


@inner_kernel
def grid_collect_disc(head: np.ndarray, nxt: np.ndarray, geo: np.ndarray, x: float, y: float,
                      radius: float, out: np.ndarray) -> int:
    """Like :func:`grid_collect`, but only from the cells meeting the disc of ``radius``.

    Every vertex within planar distance ``radius`` of (x, y) is written, in the order
    :func:`grid_collect` writes it (the corner cells of its square are skipped).
    Returns the number written.
    """
    ix_lo, iy_lo = _cell_xy(geo, x - radius, y - radius)
    ix_hi, iy_hi = _cell_xy(geo, x + radius, y + radius)
    nx = int(geo[3])
    ny = int(geo[4])
    cell = geo[2]
    r2 = radius * radius
    count = 0
    for iy in range(iy_lo, iy_hi + 1):
        gy = _axis_gap(geo[1] + iy * cell, geo[1] + (iy + 1) * cell, iy == 0, iy == ny - 1, y)
        for ix in range(ix_lo, ix_hi + 1):
            gx = _axis_gap(geo[0] + ix * cell, geo[0] + (ix + 1) * cell, ix == 0,
                           ix == nx - 1, x)
            if gx * gx + gy * gy > r2:
                continue
            v = head[iy * nx + ix]
            while v != -1:
                if count < out.shape[0]:
                    out[count] = v
                    count += 1
                v = nxt[v]
    return count


def grid_collect_disc_reference(points: np.ndarray, x: float, y: float,
                                radius: float) -> set[int]:
    """Twin of :func:`grid_collect_disc`'s guarantee: the points within ``radius`` [m].

    Args:
        points: (n, 2) planar points, indexed by vertex.
        x: Query x [m].
        y: Query y [m].
        radius: Disc radius [m].
    """
    dist = np.hypot(points[:, 0] - x, points[:, 1] - y)
    return {int(v) for v in np.flatnonzero(dist <= radius)}


@inner_kernel
def nearest_by_mu(head: np.ndarray, nxt: np.ndarray, geo: np.ndarray, mid: np.ndarray,
                  px: float, py: float, k_mu: float) -> int:
    """Vertex minimizing mu(v, p), searching rings of cells outwards (exact).

    ``mid[v] = (x, y, yaw, cos yaw, sin yaw)`` of the stance midpoint and sagittal axis;
    the heading error is ``atan2(h x d, h . d)`` for the axis h and the direction d to p,
    the same angle as in :func:`~stairkit.planner.kernels.metrics.mu_metric`. Since mu is at
    least the planar distance, a ring stops the search, a cell is skipped and a vertex's
    heading term is not computed as soon as their distance exceeds the best mu found.
    Ties go to the lower vertex index. Returns -1 for an empty grid.
    """
    nx = int(geo[3])
    ny = int(geo[4])
    cell = geo[2]
    cx, cy = _cell_xy(geo, px, py)
    best = -1
    best_mu = np.inf
    for ring in range(max(nx, ny) + 1):
        if best != -1 and (ring - 1) * cell > best_mu:
            break
        for iy in range(cy - ring, cy + ring + 1):
            if iy < 0 or iy >= ny:
                continue
            step = 1 if (iy == cy - ring or iy == cy + ring) else 2 * ring
            gy = max(geo[1] + iy * cell - py, py - (geo[1] + (iy + 1) * cell), 0.0)
            ix = cx - ring
            while ix <= cx + ring:
                if 0 <= ix < nx:
                    gx = max(geo[0] + ix * cell - px, px - (geo[0] + (ix + 1) * cell), 0.0)
                    if gx * gx + gy * gy <= best_mu * best_mu:
                        v = head[iy * nx + ix]
                        while v != -1:
                            dx = px - mid[v, 0]
                            dy = py - mid[v, 1]
                            dist = math.sqrt(dx * dx + dy * dy)
                            if dist <= best_mu:
                                hx = mid[v, 3]
                                hy = mid[v, 4]
                                mu = dist + k_mu * abs(math.atan2(hx * dy - hy * dx,
                                                                  hx * dx + hy * dy))
                                if mu < best_mu or (mu == best_mu and v < best):
                                    best_mu = mu
                                    best = v
                            v = nxt[v]
                ix += step
    return best
