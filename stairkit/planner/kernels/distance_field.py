"""Terrain-aware distance to the goal: fewest catalogue steps over a relaxed footstep graph.

The field answers "how many steps at least?" from any point of the map, for a heuristic
(the optimal planner's A*), for guided sampling (RRT*) and for a proof that a goal cannot
be reached (``stairkit plan`` exits 3 at once, naming why).

Relaxation, in three parts, each of which only adds possibilities, so that the step count
of the field is a lower bound of the number of steps of every plan (admissible, and
consistent: neighbouring footsteps differ by at most one in the field):

1. **Footable cells.** R1 asks every cell overlapping the enlarged sole to have the
   footstep's height. The sole contains the disc of its half width ``w`` around its
   centre, and a cell whose offset from the centre's cell is ``(di, dj)`` cells overlaps
   that disc wherever the centre lies in its cell when ``res * hypot(di, dj) < w``. So a
   footstep can only be centred in a cell whose height is finite and equal to that of every
   such cell (:func:`footable_cells`).
2. **Coarse cells.** Footable cells are grouped into square blocks of ``k x k`` cells (about
   6 cm); a block is walkable when one of its cells is footable, and keeps the lowest and
   highest height of those cells.
3. **Hops.** Two consecutive footsteps of a plan (the support and the footstep placed from
   it) are at most ``s_max`` apart, the longest planar displacement of the catalogue, and
   their heights differ by ``-dz_minus .. dz_plus`` (R2, eq. (2)). Block A may precede
   block B when the gap between the two squares is at most ``s_max`` and their height
   intervals admit such a difference.

The field is a breadth-first search over blocks from the blocks meeting the goal disc
(backwards along hops); -1 marks a block from which the goal cannot be reached. A second
field, ``hops2``, counts *double steps*: the same foot moves at most ``s2`` (the longest
composition of two catalogue primitives, :func:`double_step`) and ``2 dz`` between two of
its footsteps, which bounds plans from the swing foot's side too (see
:mod:`stairkit.planner.offline.optimal`).
:func:`reach_from` runs the same search forwards from the start, for the explanation of an
unreachable goal. Each kernel has a readable numpy twin (``*_reference``) used by tests.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from stairkit.planner.kernels.jit import entry_kernel

__all__ = [
    "DistanceField",
    "build_distance_field",
    "footable_cells",
    "footable_cells_reference",
    "footable_kernel",
    "disc_offsets",
    "NO_TOP",
    "hop_search",
    "coarse_blocks",
    "hop_offsets",
    "hop_bfs",
    "hop_bfs_reference",
    "reach_from",
    "block_of",
    "double_step",
    "goal_blocks",
]

#: Target side of a coarse block [m] (a whole number of map cells, at least one).
BLOCK_SIDE = 0.04
_HEIGHT_TOL = 1e-6  # the R2 height bound's tolerance (float32 map heights)


class DistanceField(NamedTuple):
    """Fewest steps to the goal per coarse block (docs/planner.md, "Distance field").

    Attributes:
        hops: (bny, bnx) int32: lower bound on the steps from a support footstep centred in
            the block to a support footstep in the goal disc; -1: the goal is unreachable.
        hops2: (bny, bnx) int32: lower bound on the moves of one foot from the block to
            the goal disc, each move being two steps (a double step); -1: unreachable.
        walk: (bny, bnx) bool: the block holds a footable cell.
        zmin: (bny, bnx) float64: lowest height of its footable cells [m] (+inf if none).
        zmax: (bny, bnx) float64: highest height of its footable cells [m] (-inf if none).
        x0: Grid corner x [m] (the map's).
        y0: Grid corner y [m].
        side: Side of a block [m].
        step: Longest planar step of the catalogue, s_max [m].
        step2: Longest planar double step of one foot, s2 [m].
        footable: (ny, nx) bool: the footable map cells.
    """

    hops: np.ndarray
    hops2: np.ndarray
    walk: np.ndarray
    zmin: np.ndarray
    zmax: np.ndarray
    x0: float
    y0: float
    side: float
    step: float
    step2: float
    footable: np.ndarray


def disc_offsets(res: float, radius: float) -> np.ndarray:
    """Cell offsets (di, dj) with ``res * hypot(di, dj) < radius`` (rows of int64)."""
    n = int(math.ceil(radius / res)) + 1
    di, dj = np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1), indexing="ij")
    keep = res * np.hypot(di, dj) < radius
    return np.stack([di[keep], dj[keep]], axis=1).astype(np.int64)


@entry_kernel
def footable_kernel(heights: np.ndarray, offsets: np.ndarray, tol: float) -> np.ndarray:
    """Cells whose height is finite and within ``tol`` of every cell at ``offsets`` from them.

    The one compiled scan behind :func:`footable_cells` (``tol`` 0: equal heights, since
    ``abs(a - b) <= 0`` only when ``a == b``; a NaN or infinite neighbour never passes) and
    :func:`~stairkit.planner.kernels.adjust.footable_within_tolerance` (R1's tolerance).

    Args:
        heights: Elevation map (ny, nx) [m] (-inf hole, NaN unknown).
        offsets: (m, 2) int64 cell offsets (di, dj) (:func:`disc_offsets`).
        tol: Largest height difference to a neighbour [m] (>= 0).

    Returns:
        (ny, nx) bool.
    """
    ny, nx = heights.shape
    out = np.zeros((ny, nx), dtype=np.bool_)
    for iy in range(ny):
        for ix in range(nx):
            z = heights[iy, ix]
            if not math.isfinite(z):
                continue
            ok = True
            for k in range(offsets.shape[0]):
                jy = iy + offsets[k, 0]
                jx = ix + offsets[k, 1]
                if (jy < 0 or jy >= ny or jx < 0 or jx >= nx
                        or not abs(heights[jy, jx] - z) <= tol):
                    ok = False
                    break
            out[iy, ix] = ok
    return out


def footable_cells(heights: np.ndarray, res: float, half_width: float) -> np.ndarray:
    """Cells a footstep satisfying R1 can be centred in (necessary condition, part 1).

    Args:
        heights: Elevation map (ny, nx) [m] (-inf hole, NaN unknown).
        res: Cell side [m].
        half_width: Half width of the enlarged footprint [m].

    Returns:
        (ny, nx) bool.
    """
    return footable_kernel(np.ascontiguousarray(heights), disc_offsets(res, half_width), 0.0)


def footable_cells_reference(heights: np.ndarray, res: float, half_width: float) -> np.ndarray:
    """Numpy twin of :func:`footable_cells` (shifted copies of the map)."""
    ny, nx = heights.shape
    ok = np.isfinite(heights)
    for di, dj in disc_offsets(res, half_width):
        shifted = np.full((ny, nx), np.nan)
        ys, xs = slice(max(di, 0), ny + min(di, 0)), slice(max(dj, 0), nx + min(dj, 0))
        yd, xd = slice(max(-di, 0), ny + min(-di, 0)), slice(max(-dj, 0), nx + min(-dj, 0))
        shifted[yd, xd] = heights[ys, xs]
        ok &= shifted == heights
    return ok


def coarse_blocks(heights: np.ndarray, footable: np.ndarray, k: int
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Group cells into ``k x k`` blocks: walkable flag, lowest and highest footable height."""
    ny, nx = heights.shape
    bny, bnx = -(-ny // k), -(-nx // k)
    pad = np.full((bny * k, bnx * k), np.nan)
    pad[:ny, :nx] = np.where(footable, heights, np.nan)
    blocks = pad.reshape(bny, k, bnx, k).transpose(0, 2, 1, 3).reshape(bny, bnx, k * k)
    walk = np.asarray(np.isfinite(blocks).any(axis=2))
    zmin = np.where(walk, np.nanmin(np.where(np.isfinite(blocks), blocks, np.inf), axis=2),
                    np.inf)
    zmax = np.where(walk, np.nanmax(np.where(np.isfinite(blocks), blocks, -np.inf), axis=2),
                    -np.inf)
    return walk, zmin.astype(np.float64), zmax.astype(np.float64)


def hop_offsets(side: float, step: float) -> np.ndarray:
    """Block offsets (di, dj) whose squares lie within ``step`` of each other (int64 rows)."""
    n = int(math.ceil(step / side)) + 1
    di, dj = np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1), indexing="ij")
    gap = side * np.hypot(np.maximum(np.abs(di) - 1, 0), np.maximum(np.abs(dj) - 1, 0))
    keep = (gap <= step) & ((di != 0) | (dj != 0))
    return np.stack([di[keep], dj[keep]], axis=1).astype(np.int64)


#: No body test in :func:`hop_search` (a (0, 0) float64 array of body-disc maxima).
NO_TOP = np.zeros((0, 0), dtype=np.float64)


@entry_kernel
def hop_search(walk: np.ndarray, zmin: np.ndarray, zmax: np.ndarray, seeds: np.ndarray,
               offsets: np.ndarray, up: float, down: float, backwards: bool, top: np.ndarray,
               k: int, z_b: float) -> np.ndarray:
    """Breadth-first hop counts over walkable blocks from the ``seeds`` (bool mask).

    The one compiled search behind :func:`hop_bfs` (the distance field) and
    :func:`~stairkit.planner.kernels.guide_field.guide_bfs` (the guide field, which adds
    the body test). A hop from block A to block B exists when B is at one of ``offsets``
    from A and some heights of the two intervals satisfy ``-down <= z_B - z_A <= up``;
    with a non-empty ``top`` (the map's body-disc maxima), also when ``top`` at the cell
    of the midpoint of the two block centres (blocks of ``k x k`` cells) is below
    ``(zmax_A + zmax_B) / 2 + z_b``. ``backwards`` follows hops in reverse (distance *to*
    the seeds).

    Returns:
        (bny, bnx) int32 hop counts, -1 where unreached.
    """
    bny, bnx = walk.shape
    ny, nx = top.shape
    body = ny > 0 and nx > 0
    dist = np.full((bny, bnx), -1, dtype=np.int32)
    queue = np.empty(bny * bnx, dtype=np.int64)
    head = 0
    tail = 0
    for iy in range(bny):
        for ix in range(bnx):
            if seeds[iy, ix] and walk[iy, ix]:
                dist[iy, ix] = 0
                queue[tail] = iy * bnx + ix
                tail += 1
    while head < tail:
        cell = queue[head]
        head += 1
        iy = cell // bnx
        ix = cell - iy * bnx
        for n in range(offsets.shape[0]):
            jy = iy + offsets[n, 0]
            jx = ix + offsets[n, 1]
            if jy < 0 or jy >= bny or jx < 0 or jx >= bnx:
                continue
            if dist[jy, jx] >= 0 or not walk[jy, jx]:
                continue
            if backwards:  # j precedes i: z_i - z_j within [-down, up]
                ok = zmin[iy, ix] - zmax[jy, jx] <= up and zmax[iy, ix] - zmin[jy, jx] >= -down
            else:  # j follows i
                ok = zmin[jy, jx] - zmax[iy, ix] <= up and zmax[jy, jx] - zmin[iy, ix] >= -down
            if not ok:
                continue
            if body:  # cell of the midpoint of the two block centres
                my = min(int(((iy + jy + 1) * k) // 2), ny - 1)
                mx = min(int(((ix + jx + 1) * k) // 2), nx - 1)
                if top[my, mx] >= 0.5 * (zmax[iy, ix] + zmax[jy, jx]) + z_b:
                    continue
            dist[jy, jx] = dist[iy, ix] + 1
            queue[tail] = jy * bnx + jx
            tail += 1
    return dist


def hop_bfs(walk: np.ndarray, zmin: np.ndarray, zmax: np.ndarray, seeds: np.ndarray,
            offsets: np.ndarray, up: float, down: float, backwards: bool) -> np.ndarray:
    """Breadth-first hop counts over walkable blocks from the ``seeds`` (bool mask).

    A hop from block A to block B exists when B is at one of ``offsets`` from A and some
    heights of the two intervals satisfy ``-down <= z_B - z_A <= up``. ``backwards``
    follows hops in reverse (distance *to* the seeds). Compiled: :func:`hop_search`
    without the body test.

    Returns:
        (bny, bnx) int32 hop counts, -1 where unreached.
    """
    return hop_search(walk, zmin, zmax, seeds, offsets, float(up), float(down),
                      bool(backwards), NO_TOP, 1, 0.0)


def hop_bfs_reference(walk: np.ndarray, zmin: np.ndarray, zmax: np.ndarray,
                      seeds: np.ndarray, offsets: np.ndarray, up: float, down: float,
                      backwards: bool) -> np.ndarray:
    """Python twin of :func:`hop_bfs` (a deque and explicit tuples)."""
    from collections import deque

    bny, bnx = walk.shape
    dist = np.full((bny, bnx), -1, dtype=np.int32)
    todo: deque[tuple[int, int]] = deque()
    for iy, ix in zip(*np.nonzero(seeds & walk)):
        dist[iy, ix] = 0
        todo.append((int(iy), int(ix)))
    while todo:
        iy, ix = todo.popleft()
        for di, dj in offsets:
            jy, jx = iy + int(di), ix + int(dj)
            if not (0 <= jy < bny and 0 <= jx < bnx) or dist[jy, jx] >= 0 or not walk[jy, jx]:
                continue
            a, b = ((jy, jx), (iy, ix)) if backwards else ((iy, ix), (jy, jx))
            if zmin[b] - zmax[a] <= up and zmax[b] - zmin[a] >= -down:
                dist[jy, jx] = dist[iy, ix] + 1
                todo.append((jy, jx))
    return dist


def goal_blocks(shape: tuple[int, int], x0: float, y0: float, side: float,
                 goal_center: tuple[float, float], goal_radius: float) -> np.ndarray:
    """(bny, bnx) bool: blocks (side ``side`` [m], grid corner (x0, y0)) meeting the goal disc."""
    bny, bnx = shape
    xs = x0 + side * np.arange(bnx)
    ys = y0 + side * np.arange(bny)
    gx, gy = goal_center
    dx = np.maximum(np.maximum(xs - gx, gx - (xs + side)), 0.0)
    dy = np.maximum(np.maximum(ys - gy, gy - (ys + side)), 0.0)
    return np.hypot(dy[:, None], dx[None, :]) <= goal_radius


def double_step(prim_right: np.ndarray, prim_left: np.ndarray) -> float:
    """Longest planar displacement of one foot over two steps [m].

    The other foot is placed by a primitive p of this foot's subset, then this foot by a
    primitive q of the other's, in the frame turned by p's yaw change.
    """
    best = 0.0
    for first, second in ((prim_right, prim_left), (prim_left, prim_right)):
        for dx, dy, dth in first:
            c, s = math.cos(dth), math.sin(dth)
            mx = dx + c * second[:, 0] - s * second[:, 1]
            my = dy + s * second[:, 0] + c * second[:, 1]
            best = max(best, float(np.max(np.hypot(mx, my))))
    return best


def build_distance_field(heights: np.ndarray, origin: tuple[float, float], res: float,
                         half_width: float, step: float, step2: float, up: float,
                         down: float,
                         goal_center: tuple[float, float], goal_radius: float
                         ) -> DistanceField:
    """The field of a map and goal (see the module docstring).

    Args:
        heights: Elevation map (ny, nx) [m].
        origin: Grid corner (x0, y0) [m].
        res: Cell side [m].
        half_width: Half width of the enlarged footprint [m].
        step: Longest planar step of the catalogue s_max [m].
        step2: Longest planar double step s2 [m] (:func:`double_step`).
        up: Largest rise between consecutive footsteps, dz_plus [m].
        down: Largest descent, dz_minus [m].
        goal_center: Goal disc centre [m].
        goal_radius: Goal disc radius [m].
    """
    k = max(int(round(BLOCK_SIDE / res)), 1)
    side = k * res
    footable = footable_cells(heights, res, half_width)
    walk, zmin, zmax = coarse_blocks(heights, footable, k)
    seeds = goal_blocks(walk.shape, origin[0], origin[1], side, goal_center, goal_radius)
    up, down = float(up) + _HEIGHT_TOL, float(down) + _HEIGHT_TOL
    hops = hop_bfs(walk, zmin, zmax, seeds, hop_offsets(side, step), up, down, True)
    hops2 = hop_bfs(walk, zmin, zmax, seeds, hop_offsets(side, step2), 2.0 * up, 2.0 * down,
                    True)
    return DistanceField(hops=hops, hops2=hops2, walk=walk, zmin=zmin, zmax=zmax,
                         x0=float(origin[0]), y0=float(origin[1]), side=side,
                         step=float(step), step2=float(step2), footable=footable)


def block_of(field: DistanceField, x: float, y: float) -> tuple[int, int]:
    """Block (iy, ix) holding point (x, y), clamped into the grid."""
    bny, bnx = field.hops.shape
    ix = min(max(int(math.floor((x - field.x0) / field.side)), 0), bnx - 1)
    iy = min(max(int(math.floor((y - field.y0) / field.side)), 0), bny - 1)
    return iy, ix


def reach_from(field: DistanceField, x: float, y: float, up: float, down: float) -> np.ndarray:
    """Hop counts forwards from the block holding (x, y): where footsteps can get at all."""
    seeds = np.zeros(field.walk.shape, dtype=np.bool_)
    seeds[block_of(field, x, y)] = True
    return hop_bfs(field.walk, field.zmin, field.zmax, seeds, hop_offsets(field.side, field.step),
                   float(up) + _HEIGHT_TOL, float(down) + _HEIGHT_TOL, False)
