"""Dense stance field on the lattice's own points: no block slack (planner18).

The dense stance field of :mod:`~stairkit.planner.kernels.dense_field` keys its states by
4 cm blocks, and an edge joins two blocks when some point of one plus some R2 offset lies in
the other: every step may gain up to a block side in each axis. On stairs that is the
difference between climbing and not: R2's longest forward step (0.24 m for HRP-4) plus the
slack exceeds the enlarged sole's 0.27 m, so the field lets the feet climb 0.30 m treads
facing forward, one tread a step, which the lattice cannot (start bound 10 on
stairs_head_on, whose lattice optimum is 20 steps).

But every stance of the dense lattice other than the root stands **on the lattice's
points**: its support footstep is snapped to the 2 cm grid (``x = i q``, ``y = j q``) and
to the 0.1 rad yaw grid (:func:`~stairkit.planner.offline.optimal_dense_kernel.snap_pose`),
and every step of a lattice plan passes R2 between two such poses (``step_test``). So this
field keys its states by (support foot f, yaw point a, lattice point P) and joins
(f, a, P) to (1 - f, b, Q) when

1. the turn ``b - a`` lies in R2's yaw bounds (:func:`~stairkit.planner.kernels.
   dense_field_edges.turn_sources`, as the block field);
2. ``Q - P``, turned into the support's frame by a, lies in R2's rectangle
   (:func:`point_offsets`: exact grid offsets, R2's tolerance and :data:`~stairkit.planner.
   kernels.dense_field_edges.EPS` included; no slack);
3. **footing**: a sole of yaw a fits centred in the map cell holding P (the block field's
   test, :mod:`~stairkit.planner.kernels.yaw_footing`, read at that one cell: the cell R1
   reads, found with the lattice's own arithmetic) and, where the points are the map's
   cell corners (2 cm cells, the map's corner on the grid: every hard world), the cells the
   sole of yaw a centred **exactly at P** overlaps are level (:func:`point_footing`: R1
   itself, but for R1's tolerance doubled); the per-cell test lets the centre move over
   its cell and the yaw over its bin, a slack of 1-1.4 cm per side of the sole that on
   0.30 m treads is a tread's whole margin; the two points' map heights admit R2's rise or
   fall, and the body rule of :mod:`~stairkit.planner.kernels.body_field` holds for the
   squares of one grid step centred on the points (a superset of the exact midpoints).

Every step of a lattice plan between non-root stances is an edge (the relaxation drops
only the swing, the footstep adjustment's origin and the exact body test: every lattice
stance passes R1 at its own pose), and every goal stance's point
lies in the goal disc (the seeds), so the breadth-first distance from the seeds over the
reversed edges bounds the steps left from every non-root stance, and is consistent along
the lattice's edges. The search is :func:`~stairkit.planner.kernels.dense_field.dense_bfs`
itself (the points as blocks of one grid step), its twin
:func:`~stairkit.planner.kernels.dense_field.dense_bfs_reference`; the field is returned as
a :class:`~stairkit.planner.kernels.dense_field.DenseField` (block side one grid step,
corner half a step before the first point), so
:func:`~stairkit.planner.kernels.dense_field.dense_field_hops` reads it unchanged. A pose
off the points (the root's, in general) must not be looked up (:func:`on_points`).
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage

from stairkit.planner.kernels.body_axis import no_axis_rule, point_body_rule
from stairkit.planner.kernels.dense_field import DenseField, body_rule, dense_bfs
from stairkit.planner.kernels.dense_field_edges import (
    EPS,
    grid_yaws,
    step_rectangle,
    turn_sources,
)
from stairkit.planner.kernels.jit import entry_kernel
from stairkit.planner.kernels.requirements import BOUND_TOL, HEIGHT_TOL
from stairkit.planner.kernels.yaw_bins import YawBins
from stairkit.planner.kernels.yaw_footing import bin_cell_offsets, yaw_footable

__all__ = ["point_offsets", "point_offsets_reference", "point_table", "on_points",
           "point_grid", "corner_sole_cells", "point_footing", "point_footing_kernel",
           "build_point_field", "search_points"]


def point_offsets(rect: tuple[float, float, float, float], yaw: float, q: float
                  ) -> np.ndarray:
    """Grid offsets (di, dj) (rows, columns) whose displacement, turned by -yaw, lies in ``rect``.

    Args:
        rect: (xlo, xhi, ylo, yhi) R2's landing offsets in the support's frame [m]
            (:func:`~stairkit.planner.kernels.dense_field_edges.step_rectangle`).
        yaw: The support's yaw [rad].
        q: The lattice's position quantum [m].

    Returns:
        (m, 2) int64 offsets, rows di then columns dj in increasing order; the bounds are
        widened by :data:`~stairkit.planner.kernels.dense_field_edges.EPS`.
    """
    xlo, xhi, ylo, yhi = rect
    c, s = math.cos(yaw), math.sin(yaw)
    reach = max(abs(xlo), abs(xhi)) + max(abs(ylo), abs(yhi))
    n = int(math.ceil(reach / q)) + 1
    di, dj = (a.ravel() for a in np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1),
                                             indexing="ij"))
    ex, ey = dj * q, di * q
    lx = c * ex + s * ey
    ly = -s * ex + c * ey
    keep = (lx >= xlo - EPS) & (lx <= xhi + EPS) & (ly >= ylo - EPS) & (ly <= yhi + EPS)
    return np.stack([di[keep], dj[keep]], axis=1).astype(np.int64).reshape(-1, 2)


def point_offsets_reference(rect: tuple[float, float, float, float], yaw: float,
                            q: float) -> list[tuple[int, int]]:
    """:func:`point_offsets` one offset at a time, over a wider square (the tests' twin)."""
    xlo, xhi, ylo, yhi = rect
    n = int(math.ceil(math.hypot(max(abs(xlo), abs(xhi)), max(abs(ylo), abs(yhi))) / q)) + 3
    out = []
    for di in range(-n, n + 1):
        for dj in range(-n, n + 1):
            lx = math.cos(yaw) * dj * q + math.sin(yaw) * di * q
            ly = -math.sin(yaw) * dj * q + math.cos(yaw) * di * q
            if xlo - EPS <= lx <= xhi + EPS and ylo - EPS <= ly <= yhi + EPS:
                out.append((di, dj))
    return out


def point_table(points: np.ndarray, r2: np.ndarray, q: float
                ) -> tuple[np.ndarray, np.ndarray]:
    """:func:`point_offsets` of every (support foot, yaw point): (rows, starts).

    Those of (f, a) are ``rows[starts[f * npts + a] : starts[f * npts + a + 1]]``.
    """
    chunks = [point_offsets(step_rectangle(r2, f), float(a), q) for f in range(2)
              for a in points]
    starts = np.zeros(len(chunks) + 1, dtype=np.int64)
    starts[1:] = np.cumsum([len(c) for c in chunks])
    return np.ascontiguousarray(np.concatenate(chunks)), starts


def on_points(q: float, quantum: float, x: float, y: float, yaw: float) -> bool:
    """Is (x, y, yaw) exactly a lattice pose (position quantum ``q``, yaw quantum ``quantum``)?

    Bit for bit the lattice's snapped values (a whole number times the quantum): a pose a
    rounding error away may lie in another map cell than the point (the cell R1 reads).
    """
    return (x == round(x / q) * q and y == round(y / q) * q
            and yaw == round(yaw / quantum) * quantum)


def point_grid(origin: tuple[float, float], res: float, shape: tuple[int, int], q: float
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The lattice points over a map and the map cell holding each.

    Args:
        origin: Map corner (x0, y0) [m].
        res: Map cell side [m].
        shape: Map shape (ny, nx).
        q: The lattice's position quantum [m].

    Returns:
        (px, py, cx, cy): the points' x (columns) and y (rows) [m], computed as the
        lattice's ``snap_pose`` computes them (a whole number times ``q``), and their map
        cell columns and rows (``floor((x - x0) / res)``, as R1 reads them; may lie off
        the map).
    """
    ny, nx = shape
    x0, y0 = origin
    j0 = int(math.ceil(x0 / q - 1e-9))
    j1 = int(math.floor((x0 + nx * res) / q + 1e-9))
    i0 = int(math.ceil(y0 / q - 1e-9))
    i1 = int(math.floor((y0 + ny * res) / q + 1e-9))
    px = np.arange(j0, j1 + 1).astype(np.float64) * q
    py = np.arange(i0, i1 + 1).astype(np.float64) * q
    cx = np.floor((px - x0) / res).astype(np.int64)
    cy = np.floor((py - y0) / res).astype(np.int64)
    return px, py, cx, cy


#: The sole is shrunk by this much for :func:`corner_sole_cells` [m] (rounding of a point).
SOLE_MARGIN = 1e-6


def corner_sole_cells(yaw: float, res: float, half_length: float, half_width: float
                      ) -> np.ndarray:
    """Cells a sole of ``yaw`` centred on a cell corner overlaps with positive area.

    Offsets (di, dj) from the cell whose lower-left corner is the sole's centre; the
    overlap is R1's separating-axis test (:func:`~stairkit.planner.kernels.grid_cells.
    rect_scan`) on the sole shrunk by :data:`SOLE_MARGIN`, so every cell listed is one
    R1 reads for a centre within that margin of the corner.

    Returns:
        (m, 2) int64 offsets.
    """
    c, s = math.cos(yaw), math.sin(yaw)
    hl, hw = half_length - SOLE_MARGIN, half_width - SOLE_MARGIN
    half = 0.5 * res
    ac, as_ = abs(c), abs(s)
    n = int(math.ceil((half_length + half_width) / res)) + 2
    di, dj = np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1), indexing="ij")
    dx, dy = (dj + 0.5) * res, (di + 0.5) * res
    keep = ((np.abs(dx) < hl * ac + hw * as_ + half) & (np.abs(dy) < hl * as_ + hw * ac + half)
            & (np.abs(dx * c + dy * s) < hl + half * (ac + as_))
            & (np.abs(-dx * s + dy * c) < hw + half * (ac + as_)))
    return np.stack([di[keep], dj[keep]], axis=1).astype(np.int64).reshape(-1, 2)


@entry_kernel
def point_footing_kernel(heights: np.ndarray, rows: np.ndarray, cols: np.ndarray,
                         offsets: np.ndarray, starts: np.ndarray, tol: float,
                         flat: np.ndarray) -> np.ndarray:
    """(npts, len(rows), len(cols)) bool: the cells of each yaw's sole have one height.

    Point (p, r) has the lower-left cell (rows[p], cols[r]); yaw point b's cells are
    ``offsets[starts[b]:starts[b + 1]]`` from it; they pass when all are on the map,
    finite and within ``2 tol`` of each other. ``flat[p, r]``: every yaw passes (known).
    """
    nb = starts.shape[0] - 1
    ny, nx = heights.shape
    out = np.zeros((nb, rows.shape[0], cols.shape[0]), dtype=np.bool_)
    for p in range(rows.shape[0]):
        for r in range(cols.shape[0]):
            if flat[p, r]:
                out[:, p, r] = True
                continue
            iy, ix = rows[p], cols[r]
            for b in range(nb):
                lo, hi = np.inf, -np.inf
                ok = True
                for k in range(starts[b], starts[b + 1]):
                    jy, jx = iy + offsets[k, 0], ix + offsets[k, 1]
                    if jy < 0 or jx < 0 or jy >= ny or jx >= nx:
                        ok = False
                        break
                    h = heights[jy, jx]
                    if not math.isfinite(h):  # NaN too
                        ok = False
                        break
                    lo = min(lo, h)
                    hi = max(hi, h)
                    if hi - lo > 2.0 * tol:
                        ok = False
                        break
                out[b, p, r] = ok
    return out


def point_footing(heights: np.ndarray, origin: tuple[float, float], res: float, q: float,
                  yaws: np.ndarray, half_footprint: tuple[float, float], px: np.ndarray,
                  py: np.ndarray) -> np.ndarray | None:
    """R1 relaxed to the points: the sole's cells at each (yaw point, lattice point) level.

    R1 at a footstep asks every cell its enlarged sole overlaps to lie within
    :data:`~stairkit.planner.kernels.requirements.HEIGHT_TOL` of the centre cell's height
    (on the map, finite), so those of :func:`corner_sole_cells` lie within twice that of
    each other: a necessary condition, exact to the sole's cells where the lattice's
    points are the map's cell corners (map cells of one grid step, the map's corner on the
    grid). A point whose whole neighbourhood (every yaw's cells) is level passes at once.

    Returns:
        (npts, len(py), len(px)) bool, or None where the points are not the cell corners.
    """
    x0, y0 = origin
    if (abs(res - q) > 1e-12 or abs(x0 / q - round(x0 / q)) > 1e-9
            or abs(y0 / q - round(y0 / q)) > 1e-9):
        return None
    rows = np.rint((py - y0) / res).astype(np.int64)
    cols = np.rint((px - x0) / res).astype(np.int64)
    cells = [corner_sole_cells(float(a), res, float(half_footprint[0]),
                               float(half_footprint[1])) for a in yaws]
    starts = np.zeros(len(cells) + 1, dtype=np.int64)
    starts[1:] = np.cumsum([len(c) for c in cells])
    offsets = np.ascontiguousarray(np.concatenate(cells))
    union = np.unique(offsets, axis=0)
    n = int(np.abs(union).max())
    foot_print = np.zeros((2 * n + 1, 2 * n + 1), dtype=bool)
    foot_print[union[:, 0] + n, union[:, 1] + n] = True
    h = np.where(np.isfinite(heights), heights, np.nan)
    top = ndimage.maximum_filter(np.nan_to_num(h, nan=1e9), footprint=foot_print,
                                 mode="constant", cval=1e9)
    low = ndimage.minimum_filter(np.nan_to_num(h, nan=-1e9), footprint=foot_print,
                                 mode="constant", cval=-1e9)
    ny, nx = heights.shape
    inside = ((rows >= 0) & (rows < ny))[:, None] & ((cols >= 0) & (cols < nx))[None, :]
    level = (top - low) <= 2.0 * HEIGHT_TOL
    flat = inside & level[np.clip(rows, 0, ny - 1)[:, None], np.clip(cols, 0, nx - 1)[None, :]]
    return point_footing_kernel(np.ascontiguousarray(heights, dtype=np.float64), rows, cols,
                                offsets, starts, HEIGHT_TOL, np.ascontiguousarray(flat))


def build_point_field(heights: np.ndarray, footable: np.ndarray, origin: tuple[float, float],
                      res: float, q: float, quantum: float, r2: np.ndarray,
                      half_footprint: tuple[float, float], goal_center: tuple[float, float],
                      goal_radius: float, body: tuple[float, ...] | None = None
                      ) -> DenseField:
    """The dense stance field on the lattice points of a map (module docstring).

    Args:
        heights: Elevation map (ny, nx) [m].
        footable: (ny, nx) bool cells passing the disc test of R1.
        origin: Map corner (x0, y0) [m].
        res: Cell side [m].
        q: The dense lattice's position quantum [m].
        quantum: Its yaw quantum [rad].
        r2: R2 bounds (dx-, dx+, dy-, dy+, dz-, dz+, dtheta-, dtheta+, ell) [m, rad].
        half_footprint: Half length and half width of the enlarged sole [m].
        goal_center: Goal disc centre [m].
        goal_radius: Goal disc radius [m] (at least the search's).
        body: (r_b, z_b) of the body cylinder [m]: the block fields' midpoint rule; (r_b,
            z_b, ahead, behind): R3's volume, by the exact midpoints and the axis discs of
            :mod:`~stairkit.planner.kernels.body_axis` where the points are the map's cell
            corners (planner22); None: no body rule.

    Returns:
        A :class:`~stairkit.planner.kernels.dense_field.DenseField` whose blocks are the
        points (``k`` 1, ``res`` q), read by ``dense_field_hops`` at lattice poses only.
    """
    ny, nx = heights.shape
    px, py, cx, cy = point_grid(origin, res, heights.shape, q)
    inside = ((cy >= 0) & (cy < ny))[:, None] & ((cx >= 0) & (cx < nx))[None, :]
    cxc, cyc = np.clip(cx, 0, nx - 1), np.clip(cy, 0, ny - 1)
    points = grid_yaws(quantum)
    bins = YawBins(points=points, n_bins=2 * len(points))
    offsets = bin_cell_offsets(bins, res, float(half_footprint[0]), float(half_footprint[1]))
    cells = yaw_footable(heights, footable, offsets[0::2])
    walk = cells[:, cyc[:, None], cxc[None, :]] & inside[None]
    level = point_footing(heights, origin, res, q, points, half_footprint, px, py)
    if level is not None:
        walk &= level
    walk = np.ascontiguousarray(walk)
    z = heights[cyc[:, None], cxc[None, :]]
    foot = footable[cyc[:, None], cxc[None, :]] & inside
    zmin = np.where(foot, z, np.inf).astype(np.float64)
    zmax = np.where(foot, z, -np.inf).astype(np.float64)
    return search_points(walk, zmin, zmax, heights, origin, res, q, quantum, points, (px, py),
                         r2, goal_center, goal_radius, body, volume=True)


def search_points(walk: np.ndarray, zmin: np.ndarray, zmax: np.ndarray, heights: np.ndarray,
                  origin: tuple[float, float], res: float, q: float, quantum: float,
                  points: np.ndarray, grid: tuple[np.ndarray, np.ndarray], r2: np.ndarray,
                  goal_center: tuple[float, float], seed_radius: float,
                  body: tuple[float, ...] | None, volume: bool = False) -> DenseField:
    """The breadth-first search of a stance field on the lattice's points, from the goal.

    Shared by :func:`build_point_field` and the snapped field (``dense_field_snap``), which
    give it their own walk table ``walk`` (n_yaw, ny_q, nx_q), height windows ``zmin`` /
    ``zmax`` at the points [m], R2 bounds ``r2`` and seed radius around the goal centre
    [m]; ``grid`` is ``point_grid``'s (px, py) [m]; ``volume``: a ``body`` of four numbers
    is read as R3's volume (:mod:`~stairkit.planner.kernels.body_axis`; the snapped field's
    midpoints are not the exact ones); the other arguments as there.
    """
    px, py = grid
    gx, gy = goal_center
    seeds = np.hypot(py[:, None] - gy, px[None, :] - gx) <= seed_radius + EPS
    rows, starts = point_table(points, r2, q)
    bx0, by0 = float(px[0]) - 0.5 * q, float(py[0]) - 0.5 * q
    disc = None if body is None else (float(body[0]), float(body[1]))
    mid_top, z_b = body_rule(heights, origin, res, (bx0, by0), q, zmin.shape, disc)
    axis = no_axis_rule(len(points))
    if volume and body is not None and len(body) == 4:
        turn = 0.5 * (max(float(r2[6]), float(r2[7])) + BOUND_TOL) + EPS
        exact = point_body_rule(heights, origin, res, q, (float(px[0]), float(py[0])),
                                mid_top.shape, points, float(body[0]), float(body[2]),
                                float(body[3]), turn)
        if exact is not None:
            mid_top, axis = exact
    dist = dense_bfs(walk, zmin, zmax, seeds, turn_sources(points, r2), rows, starts,
                     float(r2[5]) + HEIGHT_TOL, float(r2[4]) + HEIGHT_TOL, mid_top, z_b, axis)
    offset = int(round(-float(points[0]) / quantum))
    return DenseField(dist=dist, quantum=float(quantum), offset=offset, ox=bx0, oy=by0,
                      res=float(q), k=1, sx=0, sy=0)

