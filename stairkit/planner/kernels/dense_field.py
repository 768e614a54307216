"""Dense stance field: fewest R2 steps to the goal per (support foot, grid yaw, block).

The heuristic of the optimal planner's dense lattice
(:mod:`~stairkit.planner.offline.optimal_dense_kernel`). The distance field lets a footstep
hop R2's longest step (0.40 m) in any direction, from either foot, so it bounds a plan far
below its length: R2 puts the other foot 0.18-0.32 m to the support's side and
-0.08..0.24 m along it, so a robot walking ahead gains at most 0.24 m a step and one
walking sideways 0.07 m; and the hop over a wall ignores the body. This field keeps the
foot, the heading and the body: its states are (support foot f, yaw point a, block B),
where the yaw points are the dense lattice's yaw grid (the multiples of its yaw quantum in
[-pi, pi), the only support yaws a lattice stance other than the root has), and an edge
joins (f, a, B) to (1 - f, b, B') when **some** step R2 admits from a support of yaw a
in B lands a footstep of yaw b in B':

1. **Heading.** The turn ``b - a`` (wrapped, mirrored for a left support) lies in R2's
   yaw bounds (their tolerance included).
2. **Position.** The landing's offset lies in R2's rectangle (longitudinal and lateral
   bounds, ``ell`` to the support's side) turned by a; an edge reaches every block B'
   for which some point of B plus some offset of the rectangle lies in B'
   (:func:`~stairkit.planner.kernels.dense_field_edges.block_offsets`: the turned
   rectangle meets the square of twice the block's side around B' - B, a separating-axis
   test).
3. **Ground.** (f, a, B) exists where a cell of B passes the R1 footing test of yaw a
   (:mod:`~stairkit.planner.kernels.yaw_footing`); the footable heights of B and B' admit
   the R2 rise or fall; and the body rule of :mod:`~stairkit.planner.kernels.body_field`
   (as the catalogue's stance field): an edge is left out when no step between its two
   blocks can clear the body cylinder (sound for R3's body volume too, which holds it).
   The swing is left out.

Every step of a dense-lattice plan is an edge between the states of its two supports
(the relaxation only adds edges), so the breadth-first distance from the goal states over
the reversed edges bounds the steps left from any stance whose support lies in the state
(admissible, and consistent along the lattice's edges). A state's block is that of the map
cell holding the support's centre (the cell R1 and the footing test read), so rounding at a
block edge cannot put a footstep in a block whose footing it does not have; the squares are
widened for the rounding of the centre itself
(:mod:`~stairkit.planner.kernels.dense_field_edges`).

The search over the reversed edges is split in two (:func:`dense_bfs`): a state reached at
distance d marks the *turn states* (f, a, B') whose yaw a may turn into its yaw, and each
turn state, once, reaches the sources B = B' - offset of its offsets at d + 1; the work is
that of the offsets, not of the offsets times the turns. :func:`dense_bfs_reference` is
the readable twin (a deque over the edges themselves).
"""

from __future__ import annotations

import math
from collections import deque
from typing import NamedTuple

import numpy as np

from stairkit.planner.kernels.body_axis import (
    AxisRule,
    axis_clear,
    axis_clear_reference,
    no_axis_rule,
)
from stairkit.planner.kernels.body_field import midpoint_floor
from stairkit.planner.kernels.dense_field_edges import grid_yaws, offset_table, turn_sources
from stairkit.planner.kernels.distance_field import coarse_blocks, goal_blocks
from stairkit.planner.kernels.jit import entry_kernel
from stairkit.planner.kernels.requirements import HEIGHT_TOL
from stairkit.planner.kernels.stance_field import (
    block_step_ok,
    block_step_ok_reference,
    seed_goal_states,
)
from stairkit.planner.kernels.yaw_bins import YawBins
from stairkit.planner.kernels.yaw_footing import bin_cell_offsets, block_walk, yaw_footable

__all__ = ["DenseField", "NO_DENSE_FIELD", "body_rule", "dense_bfs", "dense_bfs_reference",
           "dense_field_hops", "dense_field_hops_reference", "build_dense_field"]


class DenseField(NamedTuple):
    """Lower bound on the dense lattice's steps to the goal per (foot, yaw point, block).

    Attributes:
        dist: (2, npts, bny, bnx) int16 steps; -1: the goal is unreachable.
        quantum: The yaw grid's step [rad] (a point's index: ``round(yaw / quantum) +
            offset``; :func:`~stairkit.planner.kernels.dense_field_edges.grid_yaws`).
        offset: Index of yaw 0.
        ox: Map corner x [m] (the map cell of a footstep: ``floor((x - ox) / res)``).
        oy: Map corner y [m].
        res: Map cell side [m].
        k: Block side in cells.
        sx: Shift of the block grid in cells along x (block: ``(cell + sx) // k``).
        sy: Shift along y.
    """

    dist: np.ndarray
    quantum: float
    offset: int
    ox: float
    oy: float
    res: float
    k: int
    sx: int
    sy: int


#: Margin of the axis rule of an edge [m] (as the midpoint rule's: it only drops fewer).
AXIS_TOL = 1e-9

#: A field bounding nothing (every lookup 0).
NO_DENSE_FIELD = DenseField(dist=np.zeros((2, 1, 1, 1), dtype=np.int16), quantum=0.0,
                            offset=0, ox=0.0, oy=0.0, res=1.0, k=1, sx=0, sy=0)


@entry_kernel
def dense_bfs(walk: np.ndarray, zmin: np.ndarray, zmax: np.ndarray, seeds: np.ndarray,
              sources: np.ndarray, rows: np.ndarray, starts: np.ndarray, up: float,
              down: float, mid_top: np.ndarray, z_b: float, axis: AxisRule) -> np.ndarray:
    """Breadth-first steps to the seed blocks over the reversed edges (module docstring).

    The edges' yaw and position rules come from
    :func:`~stairkit.planner.kernels.dense_field_edges.turn_sources` and
    :func:`~stairkit.planner.kernels.dense_field_edges.offset_table`.

    Args:
        walk: (npts, bny, bnx) bool: a footstep of the yaw point fits in the block.
        zmin: (bny, bnx) lowest footable height of each block [m] (+inf: none).
        zmax: (bny, bnx) highest footable height [m] (-inf: none).
        seeds: (bny, bnx) bool: blocks meeting the goal disc.
        sources: The turn rule's source points per (foot, landing point).
        rows: The position rule's block offsets per (foot, point).
        starts: Their starts per (foot, point).
        up: Largest rise of a step [m] (tolerance included).
        down: Largest fall [m].
        mid_top: (2 bny, 2 bnx) heights no body disc of a step between blocks j and i
            clears, at index i + j (all -inf: no body test) [m].
        z_b: Height of the body cylinder's base above the footsteps' mean [m].
        axis: The body volume's axis discs per support yaw point
            (:mod:`~stairkit.planner.kernels.body_axis`; no samples: none).

    Returns:
        (2, npts, bny, bnx) int16 distances, -1 where unreached.
    """
    npts, bny, bnx = walk.shape
    dist = np.full((2, npts, bny, bnx), -1, dtype=np.int16)
    turned = np.zeros((2, npts, bny, bnx), dtype=np.bool_)
    queue = np.empty(2 * npts * bny * bnx, dtype=np.int32)
    tail = seed_goal_states(walk, seeds, dist, queue)
    head = 0
    while head < tail:
        s = queue[head]
        head += 1
        ix = s % bnx
        iy = (s // bnx) % bny
        fb = s // (bnx * bny)
        f2 = fb // npts
        b2 = fb % npts
        d = dist[f2, b2, iy, ix] + 1
        f = 1 - f2  # the predecessor's support foot
        for m in range(sources.shape[2]):
            a = sources[f, b2, m]
            if a < 0:
                break
            if turned[f, a, iy, ix]:
                continue
            turned[f, a, iy, ix] = True
            fa = f * npts + a
            for r in range(starts[fa], starts[fa + 1]):
                jy = iy - rows[r, 0]
                jx = ix - rows[r, 1]
                if jy < 0 or jy >= bny or jx < 0 or jx >= bnx:
                    continue
                if not walk[a, jy, jx] or dist[f, a, jy, jx] >= 0:
                    continue
                if not block_step_ok(zmin, zmax, mid_top, iy, ix, jy, jx, up, down, z_b):
                    continue
                if not axis_clear(axis, a, iy + jy, ix + jx,
                                  0.5 * (zmax[iy, ix] + zmax[jy, jx]) + z_b + AXIS_TOL):
                    continue
                dist[f, a, jy, jx] = d
                queue[tail] = ((f * npts + a) * bny + jy) * bnx + jx
                tail += 1
    return dist


def dense_bfs_reference(walk: np.ndarray, zmin: np.ndarray, zmax: np.ndarray,
                        seeds: np.ndarray, sources: np.ndarray, rows: np.ndarray,
                        starts: np.ndarray, up: float, down: float, mid_top: np.ndarray,
                        z_b: float, axis: AxisRule) -> np.ndarray:
    """Python twin of :func:`dense_bfs`: a deque over the reversed edges themselves."""
    npts, bny, bnx = walk.shape
    dist = np.full((2, npts, bny, bnx), -1, dtype=np.int32)
    todo: deque[tuple[int, int, int, int]] = deque()
    for f in range(2):
        for b, iy, ix in zip(*np.nonzero(walk & seeds[None]), strict=True):
            dist[f, b, iy, ix] = 0
            todo.append((f, int(b), int(iy), int(ix)))
    while todo:
        f2, b2, iy, ix = todo.popleft()
        f = 1 - f2
        for a in sources[f, b2]:
            if a < 0:
                break
            fa = f * npts + int(a)
            for di, dj in rows[starts[fa]:starts[fa + 1]]:
                jy, jx = iy - int(di), ix - int(dj)
                if not (0 <= jy < bny and 0 <= jx < bnx) or dist[f, a, jy, jx] >= 0:
                    continue
                if not walk[a, jy, jx]:
                    continue
                if not block_step_ok_reference(zmin, zmax, mid_top, iy, ix, jy, jx, up, down,
                                               z_b):
                    continue
                if not axis_clear_reference(axis, int(a), iy + jy, ix + jx, 0.5 * (
                        zmax[iy, ix] + zmax[jy, jx]) + z_b + AXIS_TOL):
                    continue
                dist[f, a, jy, jx] = dist[f2, b2, iy, ix] + 1
                todo.append((f, int(a), jy, jx))
    return dist


@entry_kernel
def dense_field_hops(field: DenseField, x: float, y: float, yaw: float, foot: int) -> int:
    """Steps at least from a support footstep (x, y, yaw) of ``foot``; -1: the goal is unreachable.

    0 (no bound) off the yaw grid (the root's yaw may be) and for :data:`NO_DENSE_FIELD`.
    """
    if field.quantum <= 0.0:
        return 0
    i = int(round(yaw / field.quantum))
    if abs(yaw - i * field.quantum) > 1e-9:
        return 0
    a = i + field.offset
    npts, bny, bnx = field.dist.shape[1], field.dist.shape[2], field.dist.shape[3]
    if a < 0 or a >= npts:
        return 0
    cx = int(math.floor((x - field.ox) / field.res))
    cy = int(math.floor((y - field.oy) / field.res))
    if cx < 0 or cy < 0:
        return -1
    ix = (cx + field.sx) // field.k
    iy = (cy + field.sy) // field.k
    if ix >= bnx or iy >= bny:
        return -1
    return int(field.dist[foot, a, iy, ix])


def dense_field_hops_reference(field: DenseField, x: float, y: float, yaw: float,
                               foot: int) -> int:
    """Python twin of :func:`dense_field_hops`."""
    if field.quantum <= 0.0:
        return 0
    i = round(yaw / field.quantum)
    if abs(yaw - i * field.quantum) > 1e-9 or not 0 <= i + field.offset < field.dist.shape[1]:
        return 0
    cx = math.floor((x - field.ox) / field.res)
    cy = math.floor((y - field.oy) / field.res)
    ix, iy = (cx + field.sx) // field.k, (cy + field.sy) // field.k
    if cx < 0 or cy < 0 or ix >= field.dist.shape[3] or iy >= field.dist.shape[2]:
        return -1
    return int(field.dist[foot, i + field.offset, iy, ix])


def body_rule(heights: np.ndarray, origin: tuple[float, float], res: float,
              corner: tuple[float, float], side: float, blocks: tuple[int, ...],
              body: tuple[float, float] | None) -> tuple[np.ndarray, float]:
    """The body rule's arrays of :func:`dense_bfs` over ``blocks`` (ny, nx) of ``side`` [m].

    Args:
        heights: (ny, nx) map [m].
        origin: The map's corner (x, y) [m].
        res: The map's cell side [m].
        corner: The blocks' corner (x, y) [m].
        side: A block's side [m].
        blocks: The block grid's shape (ny, nx).
        body: (r_b, z_b) of the body cylinder [m], or None (no body rule).

    Returns:
        ``mid_top`` (2 ny, 2 nx) (:func:`~stairkit.planner.kernels.body_field.
        midpoint_floor`; -inf everywhere without a body) and ``z_b`` [m].
    """
    shape = (2 * blocks[0], 2 * blocks[1])
    if body is None:
        return np.full(shape, -np.inf), 0.0
    return (midpoint_floor(heights, origin, res, corner[0], corner[1], side, shape, body[0]),
            float(body[1]))


def build_dense_field(heights: np.ndarray, footable: np.ndarray, origin: tuple[float, float],
                      res: float, k: int, quantum: float, r2: np.ndarray,
                      half_footprint: tuple[float, float], goal_center: tuple[float, float],
                      goal_radius: float, body: tuple[float, float] | None = None,
                      start: tuple[float, float] | None = None) -> DenseField:
    """The dense stance field of a map, R2's bounds and a goal (module docstring).

    Args:
        heights: Elevation map (ny, nx) [m].
        footable: (ny, nx) bool cells passing the disc test of R1.
        origin: Map corner (x0, y0) [m].
        res: Cell side [m].
        k: Block side in cells.
        quantum: The dense lattice's yaw quantum [rad].
        r2: R2 bounds (dx-, dx+, dy-, dy+, dz-, dz+, dtheta-, dtheta+, ell) [m, rad].
        half_footprint: Half length and half width of the enlarged sole [m].
        goal_center: Goal disc centre [m].
        goal_radius: Goal disc radius [m] (at least the search's).
        body: (r_b, z_b) of the body cylinder [m]; None: no body rule.
        start: Start support (x, y) [m]: the block grid is shifted by whole cells so that
            it lies nearest a block's centre; None: no shift.
    """
    side = k * res
    shift = [0, 0]
    if start is not None:
        for axis in range(2):
            frac = ((start[axis] - origin[axis]) / side) % 1.0
            shift[axis] = int(round((0.5 - frac) * k)) % k
    sx, sy = shift
    x0, y0 = origin[0] - sx * res, origin[1] - sy * res
    points = grid_yaws(quantum)
    bins = YawBins(points=points, n_bins=2 * len(points))
    offsets = bin_cell_offsets(bins, res, float(half_footprint[0]), float(half_footprint[1]))
    cells = yaw_footable(heights, footable, offsets[0::2])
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
    rows, starts = offset_table(points, r2, side)
    mid_top, z_b = body_rule(heights, origin, res, (x0, y0), side, zmin.shape, body)
    dist = dense_bfs(walk, zmin, zmax, seeds, turn_sources(points, r2), rows, starts,
                     float(r2[5]) + HEIGHT_TOL, float(r2[4]) + HEIGHT_TOL, mid_top, z_b,
                     no_axis_rule(len(points)))
    offset = int(round(-float(points[0]) / quantum))
    return DenseField(dist=dist, quantum=float(quantum), offset=offset, ox=float(origin[0]),
                      oy=float(origin[1]), res=float(res), k=int(k), sx=int(sx), sy=int(sy))
