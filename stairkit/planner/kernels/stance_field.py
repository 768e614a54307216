"""Stance field: fewest catalogue steps to the goal over a relaxed lattice with headings.

The distance field of :mod:`stairkit.planner.kernels.distance_field` lets a footstep hop
``s_max`` in any direction, so it bounds a plan that turns around or walks sideways far
below its length. The stance field keeps the heading and the catalogue: its states are
(support foot, yaw bin, coarse block) and its edges are the catalogue's primitives,
each from *every* pose of its source state, so that every step of a real plan is an edge
between the states of its two support footsteps (the relaxation only adds edges). The
breadth-first distance from the goal states over the reversed edges is then a lower
bound on the steps left from any stance whose support lies in the state (admissible,
and consistent: an edge changes it by at most one).

Relaxed, in order:

1. **Heading.** A state holds every yaw of its bin (:mod:`~stairkit.planner.kernels.
   yaw_bins`); a primitive sends the bin's arc, turned by its yaw change, onto the bins
   it meets, and its displacement, turned by every yaw of the arc, onto the arc's
   bounding box.
2. **Position.** A state holds every point of its block (``k x k`` map cells); an edge
   reaches every block meeting the block plus that box.
3. **Ground.** A state exists where the block holds a cell that a footstep with a yaw of
   the bin could be centred on (:mod:`~stairkit.planner.kernels.yaw_footing`); the heights
   of two blocks an edge joins must admit the R2 rise or fall (their intervals of footable
   heights). With ``body`` (the optimal planner's), an edge is left out when no step
   between its two blocks can clear the body cylinder (:mod:`~stairkit.planner.kernels.
   body_field`; sound for R3's body volume too, which holds the cylinder). Swing and the
   other R2 bounds are left out.

A goal state is one whose block meets the goal disc. The bounds are those of exact
arithmetic: a footstep computed within rounding (about 1e-15 m, 1e-9 rad) of a block
edge or of a point yaw could, in principle, be counted in the neighbouring state; the
block grid is shifted so that the start support sits mid-block (footsteps the catalogue
places at multiples of the block side from it stay mid-block too). Each kernel has a
readable twin (``*_reference``) used by tests.
"""

from __future__ import annotations

import math
from collections import deque
from typing import NamedTuple

import numpy as np

from stairkit.planner.kernels.body_field import midpoint_floor
from stairkit.planner.kernels.distance_field import coarse_blocks, goal_blocks
from stairkit.planner.kernels.jit import entry_kernel, inner_kernel
from stairkit.planner.kernels.yaw_bins import (
    YawBins,
    bin_arc,
    bin_of,
    bin_of_reference,
    image_table,
)
from stairkit.planner.kernels.yaw_footing import block_walk

#: Margin of the body rule of an edge [m] (it only drops fewer edges).
_BODY_TOL = 1e-9

__all__ = ["StanceField", "build_stance_field", "predecessor_table", "stance_bfs",
           "stance_bfs_reference", "stance_hops", "stance_hops_reference", "block_offsets",
           "seed_goal_states", "block_step_ok", "block_step_ok_reference"]


class StanceField(NamedTuple):
    """Lower bound on the steps to the goal per (support foot, yaw bin, block).

    Attributes:
        dist: (2, nbins, bny, bnx) int16 steps; -1: the goal is unreachable.
        x0: Grid corner x [m].
        y0: Grid corner y [m].
        side: Block side [m].
        points: Point yaws of the bins [rad] (:class:`~stairkit.planner.kernels.yaw_bins.
            YawBins`).
    """

    dist: np.ndarray
    x0: float
    y0: float
    side: float
    points: np.ndarray


def arc_boxes(disp: np.ndarray, start: np.ndarray, length: np.ndarray) -> np.ndarray:
    """Bounding boxes of displacements turned by every yaw of arcs [m].

    Args:
        disp: (n, 2) displacements (dx, dy) in the support frame [m].
        start: (nb,) arc starts [rad].
        length: (nb,) arc lengths [rad].

    Returns:
        (4, nb, n): xlo, xhi, ylo, yhi of displacement j turned by arc i.
    """
    r = np.hypot(disp[:, 0], disp[:, 1])[None, :]
    a0 = np.arctan2(disp[:, 1], disp[:, 0])[None, :] + start[:, None]
    a1 = a0 + length[:, None]
    xs = [np.cos(a0), np.cos(a1)]
    ys = [np.sin(a0), np.sin(a1)]
    for m, (cx, cy) in enumerate(((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))):
        inside = np.mod(m * 0.5 * math.pi - a0, 2.0 * math.pi) <= length[:, None]
        xs.append(np.where(inside, cx, np.nan))
        ys.append(np.where(inside, cy, np.nan))
    x, y = np.stack(xs), np.stack(ys)
    return np.stack([r * np.nanmin(x, axis=0), r * np.nanmax(x, axis=0),
                     r * np.nanmin(y, axis=0), r * np.nanmax(y, axis=0)])


def block_offsets(dx: float, dy: float, start: float, length: float,
                  side: float) -> list[tuple[int, int]]:
    """Block offsets (di, dj) (rows, columns) a primitive can reach from any point of a block.

    Args:
        dx: Primitive's forward displacement [m].
        dy: Its lateral displacement [m].
        start: Start of the yaw arc of the source bin [rad].
        length: Length of the arc [rad].
        side: Block side [m].
    """
    xlo, xhi, ylo, yhi = arc_boxes(np.array([[dx, dy]]), np.array([start]),
                                   np.array([length]))[:, 0, 0]
    cols = range(math.floor(xlo / side), math.ceil((side + xhi) / side))
    rows = range(math.floor(ylo / side), math.ceil((side + yhi) / side))
    return [(i, j) for i in rows for j in cols]


def predecessor_table(bins: YawBins, prim_right: np.ndarray, prim_left: np.ndarray,
                      side: float) -> tuple[np.ndarray, np.ndarray]:
    """Reversed edges by target (foot, bin): rows (source bin, di, dj) and their starts.

    A state (f, b, B) precedes (1 - f, b', B + (di, dj)) when a primitive of foot f's
    support catalogue sends bin b onto b' (:func:`~stairkit.planner.kernels.yaw_bins.
    arc_image`) and the block by (di, dj) (:func:`block_offsets`).

    Returns:
        (rows, starts): rows (m, 3) int64; the rows of target (f', b') are
        ``rows[starts[f' * count + b'] : starts[f' * count + b' + 1]]``.
    """
    arcs = np.array([bin_arc(bins, b) for b in range(bins.n_bins)])
    found = []
    for foot, prims in ((1, prim_right), (0, prim_left)):
        xlo, xhi, ylo, yhi = arc_boxes(prims[:, :2], arcs[:, 0], arcs[:, 1])
        c0 = np.floor(xlo / side).astype(np.int64)
        r0 = np.floor(ylo / side).astype(np.int64)
        nc = np.ceil((side + xhi) / side).astype(np.int64) - c0
        nr = np.ceil((side + yhi) / side).astype(np.int64) - r0
        images = image_table(bins, prims[:, 2])  # (nb, n, m) target bins, -1 padded
        b, p, m, u, v = np.meshgrid(np.arange(bins.n_bins), np.arange(prims.shape[0]),
                                    np.arange(images.shape[2]), np.arange(nr.max()),
                                    np.arange(nc.max()), indexing="ij")
        keep = (images[b, p, m] >= 0) & (u < nr[b, p]) & (v < nc[b, p])
        b, p, m, u, v = b[keep], p[keep], m[keep], u[keep], v[keep]
        found.append(np.stack([(1 - foot) * bins.n_bins + images[b, p, m], b,
                               r0[b, p] + u, c0[b, p] + v], axis=1))
    table = np.unique(np.concatenate(found).astype(np.int64), axis=0)
    starts = np.searchsorted(table[:, 0], np.arange(2 * bins.n_bins + 1)).astype(np.int64)
    return np.ascontiguousarray(table[:, 1:]), starts


@inner_kernel
def seed_goal_states(walk: np.ndarray, seeds: np.ndarray, dist: np.ndarray,
                     queue: np.ndarray) -> int:
    """Distance 0 for every state (foot, bin, block) of a seed block whose bin fits there.

    Shared by the breadth-first searches over (foot, bin, block) states (this module's and
    :mod:`~stairkit.planner.kernels.dense_field`'s).

    Args:
        walk: (nbins, bny, bnx) bool: a footstep of the bin fits in the block.
        seeds: (bny, bnx) bool: blocks meeting the goal disc.
        dist: (2, nbins, bny, bnx) distances, written 0 at the seed states.
        queue: Flat state indices ``((f * nbins + b) * bny + iy) * bnx + ix``, filled from 0.

    Returns:
        The number of states queued.
    """
    nb, bny, bnx = walk.shape
    tail = 0
    for f in range(2):
        for b in range(nb):
            for iy in range(bny):
                for ix in range(bnx):
                    if seeds[iy, ix] and walk[b, iy, ix]:
                        dist[f, b, iy, ix] = 0
                        queue[tail] = ((f * nb + b) * bny + iy) * bnx + ix
                        tail += 1
    return tail


@inner_kernel
def block_step_ok(zmin: np.ndarray, zmax: np.ndarray, mid_top: np.ndarray, iy: int, ix: int,
                  jy: int, jx: int, up: float, down: float, z_b: float) -> bool:
    """Whether a relaxed step from block j to block i passes the height and body rules.

    The step rises from block j to block i by z_i - z_j, which must lie in [-down, up] for
    some footable heights of the two blocks; and the body disc of every such step must not
    overlap a cell at ``mid_top`` or higher (:func:`~stairkit.planner.kernels.body_field.
    midpoint_floor`). Arguments as in :func:`stance_bfs`; (iy, ix) and (jy, jx) are block
    indices.
    """
    if zmin[iy, ix] - zmax[jy, jx] > up or zmax[iy, ix] - zmin[jy, jx] < -down:
        return False
    base = 0.5 * (zmax[iy, ix] + zmax[jy, jx]) + z_b
    return not mid_top[iy + jy, ix + jx] >= base + _BODY_TOL


def block_step_ok_reference(zmin: np.ndarray, zmax: np.ndarray, mid_top: np.ndarray, iy: int,
                            ix: int, jy: int, jx: int, up: float, down: float,
                            z_b: float) -> bool:
    """Python twin of :func:`block_step_ok` (used by the searches' Python twins)."""
    if zmin[iy, ix] - zmax[jy, jx] > up or zmax[iy, ix] - zmin[jy, jx] < -down:
        return False
    base = 0.5 * (zmax[iy, ix] + zmax[jy, jx]) + z_b
    return not mid_top[iy + jy, ix + jx] >= base + _BODY_TOL


@entry_kernel
def stance_bfs(walk: np.ndarray, zmin: np.ndarray, zmax: np.ndarray, seeds: np.ndarray,
               rows: np.ndarray, starts: np.ndarray, up: float, down: float,
               mid_top: np.ndarray, z_b: float) -> np.ndarray:
    """Breadth-first steps to the seed blocks over the reversed edges of the stance field.

    Args:
        walk: (nbins, bny, bnx) bool: a footstep with a yaw of the bin fits in the block.
        zmin: (bny, bnx) lowest footable height of each block [m] (+inf: none).
        zmax: (bny, bnx) highest footable height [m] (-inf: none).
        seeds: (bny, bnx) bool: blocks meeting the goal disc.
        rows: Reversed edges of :func:`predecessor_table`.
        starts: Their starts per (foot, bin).
        up: Largest rise of a step [m] (tolerance included).
        down: Largest fall [m].
        mid_top: (2 bny, 2 bnx) heights no body disc of a step between blocks j and i
            clears, at index i + j (:func:`~stairkit.planner.kernels.body_field.
            midpoint_floor`; all -inf: no body test) [m].
        z_b: Height of the body cylinder's base above the footsteps' mean [m].

    Returns:
        (2, nbins, bny, bnx) int16 distances, -1 where unreached.
    """
    nb, bny, bnx = walk.shape
    dist = np.full((2, nb, bny, bnx), -1, dtype=np.int16)
    queue = np.empty(2 * nb * bny * bnx, dtype=np.int32)
    tail = seed_goal_states(walk, seeds, dist, queue)
    head = 0
    while head < tail:
        s = queue[head]
        head += 1
        ix = s % bnx
        iy = (s // bnx) % bny
        fb = s // (bnx * bny)
        d = dist[fb // nb, fb % nb, iy, ix] + 1
        f = 1 - fb // nb  # the predecessor's support foot
        for r in range(starts[fb], starts[fb + 1]):
            b = rows[r, 0]
            jy = iy - rows[r, 1]
            jx = ix - rows[r, 2]
            if jy < 0 or jy >= bny or jx < 0 or jx >= bnx:
                continue
            if not walk[b, jy, jx] or dist[f, b, jy, jx] >= 0:
                continue
            if not block_step_ok(zmin, zmax, mid_top, iy, ix, jy, jx, up, down, z_b):
                continue
            dist[f, b, jy, jx] = d
            queue[tail] = ((f * nb + b) * bny + jy) * bnx + jx
            tail += 1
    return dist


def stance_bfs_reference(walk: np.ndarray, zmin: np.ndarray, zmax: np.ndarray,
                         seeds: np.ndarray, rows: np.ndarray, starts: np.ndarray, up: float,
                         down: float, mid_top: np.ndarray, z_b: float) -> np.ndarray:
    """Python twin of :func:`stance_bfs` (a deque of (foot, bin, row, column) tuples)."""
    nb, bny, bnx = walk.shape
    dist = np.full((2, nb, bny, bnx), -1, dtype=np.int32)
    todo: deque[tuple[int, int, int, int]] = deque()
    for f in range(2):
        for b, iy, ix in zip(*np.nonzero(walk & seeds[None]), strict=True):
            dist[f, b, iy, ix] = 0
            todo.append((f, int(b), int(iy), int(ix)))
    while todo:
        f2, b2, iy, ix = todo.popleft()
        fb = f2 * nb + b2
        for b, di, dj in rows[starts[fb]:starts[fb + 1]]:
            f, jy, jx = 1 - f2, iy - int(di), ix - int(dj)
            if not (0 <= jy < bny and 0 <= jx < bnx) or dist[f, b, jy, jx] >= 0:
                continue
            if not walk[b, jy, jx]:
                continue
            if not block_step_ok_reference(zmin, zmax, mid_top, iy, ix, jy, jx, up, down, z_b):
                continue
            dist[f, b, jy, jx] = dist[f2, b2, iy, ix] + 1
            todo.append((f, int(b), jy, jx))
    return dist


@entry_kernel
def stance_hops(dist: np.ndarray, x0: float, y0: float, side: float, points: np.ndarray,
                x: float, y: float, yaw: float, foot: int) -> int:
    """Steps at least from a support footstep (x, y, yaw) of ``foot`` to the goal; -1: none."""
    bny, bnx = dist.shape[2], dist.shape[3]
    ix = int(math.floor((x - x0) / side))
    iy = int(math.floor((y - y0) / side))
    if ix < 0 or iy < 0 or ix >= bnx or iy >= bny:
        return -1
    return int(dist[foot, bin_of(points, yaw), iy, ix])


def stance_hops_reference(field: StanceField, x: float, y: float, yaw: float,
                          foot: int) -> int:
    """Python twin of :func:`stance_hops`."""
    _, _, bny, bnx = field.dist.shape
    ix, iy = math.floor((x - field.x0) / field.side), math.floor((y - field.y0) / field.side)
    if not (0 <= ix < bnx and 0 <= iy < bny):
        return -1
    b = bin_of_reference(YawBins(field.points, 2 * len(field.points)), yaw)
    return int(field.dist[foot, b, iy, ix])


def build_stance_field(heights: np.ndarray, footable: np.ndarray, origin: tuple[float, float],
                       res: float, k: int, bins: YawBins, cells: np.ndarray,
                       prim_right: np.ndarray, prim_left: np.ndarray, up: float, down: float,
                       goal_center: tuple[float, float], goal_radius: float,
                       start: tuple[float, float], body: tuple[float, float] | None = None
                       ) -> StanceField:
    """The stance field of a map, catalogue and goal (see the module docstring).

    The block grid is shifted by whole cells so that the start support lies nearest a
    block's centre: footsteps the catalogue places at multiples of the block side from it
    then stay away from block edges.

    Args:
        heights: Elevation map (ny, nx) [m].
        footable: (ny, nx) bool cells passing the disc test of R1.
        origin: Map corner (x0, y0) [m].
        res: Cell side [m].
        k: Block side in cells.
        bins: The yaw bins.
        cells: (nbins, ny, nx) bool cells passing each bin's test of R1
            (:func:`~stairkit.planner.kernels.yaw_footing.yaw_footable`).
        prim_right: Catalogue for right support (n, 3) (dx [m], dy [m], dtheta [rad]).
        prim_left: Catalogue for left support (n, 3).
        up: Largest rise of a step, dz_plus [m] (tolerance included).
        down: Largest fall, dz_minus [m].
        goal_center: Goal disc centre [m].
        goal_radius: Goal disc radius [m].
        start: Start support footstep (x, y) [m].
        body: (r_b, z_b) of the body cylinder [m]: edges whose every step fails the body
            test are left out (:mod:`~stairkit.planner.kernels.body_field`); None: no
            body test.
    """
    side = k * res
    shift = []
    for axis in range(2):
        frac = ((start[axis] - origin[axis]) / side) % 1.0  # where in its block, 0..1
        shift.append(int(round((0.5 - frac) * k)) % k)
    sx, sy = shift
    x0, y0 = origin[0] - sx * res, origin[1] - sy * res
    ny, nx = heights.shape
    pad_h = np.full((ny + sy, nx + sx), -np.inf)
    pad_h[sy:, sx:] = heights
    pad_f = np.zeros((ny + sy, nx + sx), dtype=np.bool_)
    pad_f[sy:, sx:] = footable
    pad_c = np.zeros((cells.shape[0], ny + sy, nx + sx), dtype=np.bool_)
    pad_c[:, sy:, sx:] = cells
    _, zmin, zmax = coarse_blocks(pad_h, pad_f, k)
    walk = block_walk(pad_c, k)
    seeds = goal_blocks(zmin.shape, x0, y0, side, goal_center, goal_radius)
    rows, starts = predecessor_table(bins, prim_right, prim_left, side)
    shape = (2 * zmin.shape[0], 2 * zmin.shape[1])
    if body is None:
        mid_top, z_b = np.full(shape, -np.inf), 0.0
    else:
        mid_top = midpoint_floor(heights, origin, res, x0, y0, side, shape, body[0])
        z_b = float(body[1])
    dist = stance_bfs(walk, zmin, zmax, seeds, rows, starts, up, down, mid_top, z_b)
    return StanceField(dist=dist, x0=x0, y0=y0, side=side, points=bins.points)
