"""The field RRT*'s sampling is guided by: the distance field's hops, blocked by the body.

:func:`~stairkit.planner.kernels.distance_field.build_distance_field` relaxes R1 and R2
only, so a hop of up to s_max (0.36 m for HRP-4) may jump a wall thinner than that: seen
from the field, a walled dead end is a few steps from a goal behind its end wall. The
guide field adds the body test of the stance a hop makes. The body cylinder of the stance
(a, b) is the disc of radius ``r_b`` around the midpoint of the two footsteps, which must be
lower than their mean height plus ``z_b`` (:func:`~stairkit.planner.kernels.requirements.
body_clear`). For footsteps anywhere in blocks A and B the midpoint lies in the square of
side ``side`` around the midpoint of the two block centres, so its disc contains the disc of
radius ``r_b - side / sqrt(2) - res`` around that point, and so the square inscribed in it
(:func:`body_top`): when that square holds a cell
at or above ``(zmax_A + zmax_B) / 2 + z_b``, no footstep pair of the two blocks passes the
body test, and the hop is dropped. Every dropped hop is one no plan makes, so the field is
still a lower bound on the steps left (like the distance field it refines); walls now stop
it. With R3's body volume (B stretched along the heading, which holds the disc:
:mod:`~stairkit.planner.kernels.body_volume`) the disc test stays sound.

:func:`guide_bfs` runs the distance field's compiled search
(:func:`~stairkit.planner.kernels.distance_field.hop_search`) with the body test;
:func:`guide_bfs_reference` is its readable twin.
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np
from scipy import ndimage

from stairkit.planner.kernels.distance_field import (
    BLOCK_SIDE,
    coarse_blocks,
    footable_cells,
    hop_offsets,
    hop_search,
)

__all__ = ["body_top", "goal_blocks", "guide_bfs", "guide_bfs_reference", "guide_hops"]

_HEIGHT_TOL = 1e-6  # R2's tolerance on float32 map heights [m]


def body_top(heights: np.ndarray, res: float, radius: float) -> np.ndarray:
    """Highest cell of the square inscribed in the disc of ``radius`` [m] about each cell [m].

    The square (half side ``radius / sqrt(2)``) lies inside the disc, so a cell it finds
    is one the disc holds (separable maximum filter: linear in the map's size). Unknown
    cells count as obstacles (+inf), cells outside the map as free (-inf).
    """
    n = max(int(math.floor(radius / math.sqrt(2.0) / res)), 0)
    z = np.where(np.isnan(heights), np.inf, heights).astype(np.float64)
    return ndimage.maximum_filter(z, size=2 * n + 1, mode="constant", cval=-np.inf)


def goal_blocks(shape: tuple[int, int], origin: tuple[float, float], side: float,
                goal_center: tuple[float, float], goal_radius: float) -> np.ndarray:
    """Blocks whose square meets the goal disc ((bny, bnx) bool)."""
    bny, bnx = shape
    xs = origin[0] + side * np.arange(bnx)
    ys = origin[1] + side * np.arange(bny)
    gx, gy = goal_center
    dx = np.maximum(np.maximum(xs - gx, gx - (xs + side)), 0.0)
    dy = np.maximum(np.maximum(ys - gy, gy - (ys + side)), 0.0)
    return np.hypot(dy[:, None], dx[None, :]) <= goal_radius


def guide_bfs(walk: np.ndarray, zmin: np.ndarray, zmax: np.ndarray, seeds: np.ndarray,
              offsets: np.ndarray, up: float, down: float, top: np.ndarray, k: int,
              z_b: float) -> np.ndarray:
    """Hop counts to the ``seeds`` over walkable blocks, hops blocked by the body test.

    Block j may precede block i when i is at one of ``offsets`` from j, their height
    intervals admit a rise within ``[-down, up]``, and ``top`` (the map's body-disc maxima)
    at the cell of the midpoint of their centres is below ``(zmax_i + zmax_j) / 2 + z_b``.
    Blocks are ``k x k`` map cells. Compiled: the distance field's
    :func:`~stairkit.planner.kernels.distance_field.hop_search` (backwards, with ``top``).

    Returns:
        (bny, bnx) int32 hop counts, -1 where the seeds cannot be reached.
    """
    return hop_search(walk, zmin, zmax, seeds, offsets, float(up), float(down), True,
                      np.ascontiguousarray(top, dtype=np.float64), int(k), float(z_b))


def guide_bfs_reference(walk: np.ndarray, zmin: np.ndarray, zmax: np.ndarray,
                        seeds: np.ndarray, offsets: np.ndarray, up: float, down: float,
                        top: np.ndarray, k: int, z_b: float) -> np.ndarray:
    """Python twin of :func:`guide_bfs` (a deque and explicit tuples)."""
    bny, bnx = walk.shape
    dist = np.full((bny, bnx), -1, dtype=np.int32)
    todo: deque[tuple[int, int]] = deque()
    for iy, ix in zip(*np.nonzero(seeds & walk), strict=True):
        dist[iy, ix] = 0
        todo.append((int(iy), int(ix)))
    while todo:
        i = todo.popleft()
        for di, dj in offsets:
            j = (i[0] + int(di), i[1] + int(dj))
            if not (0 <= j[0] < bny and 0 <= j[1] < bnx) or dist[j] >= 0 or not walk[j]:
                continue
            if zmin[i] - zmax[j] > up or zmax[i] - zmin[j] < -down:
                continue
            mid = (min((i[0] + j[0] + 1) * k // 2, top.shape[0] - 1),
                   min((i[1] + j[1] + 1) * k // 2, top.shape[1] - 1))
            if top[mid] >= 0.5 * (zmax[i] + zmax[j]) + z_b:
                continue
            dist[j] = dist[i] + 1
            todo.append(j)
    return dist


def guide_hops(heights: np.ndarray, origin: tuple[float, float], res: float,
               half_width: float, step: float, up: float, down: float, z_b: float,
               r_b: float, goal_center: tuple[float, float], goal_radius: float,
               footable: np.ndarray | None = None) -> tuple[np.ndarray, float]:
    """The guide field of a map and goal, and its block side [m].

    Args:
        heights: Elevation map (ny, nx) [m].
        origin: Grid corner (x0, y0) [m].
        res: Cell side [m].
        half_width: Half width of the enlarged footprint [m].
        step: Longest planar step of the catalogue s_max [m].
        up: Largest rise between consecutive footsteps, dz_plus [m].
        down: Largest descent, dz_minus [m].
        z_b: Height of the body cylinder's base above the stance [m].
        r_b: Radius of the body cylinder [m].
        goal_center: Goal disc centre [m].
        goal_radius: Goal disc radius [m].
        footable: The map's footable cells (default: computed here,
            :func:`~stairkit.planner.kernels.distance_field.footable_cells`).

    Returns:
        ((bny, bnx) int32 hops, -1 unreachable; side of a block [m]).
    """
    k = max(int(round(BLOCK_SIDE / res)), 1)
    side = k * res
    if footable is None:
        footable = footable_cells(heights, res, half_width)
    walk, zmin, zmax = coarse_blocks(heights, footable, k)
    top = body_top(heights, res, max(r_b - side / math.sqrt(2.0) - res, 0.0))
    seeds = goal_blocks(walk.shape, origin, side, goal_center, goal_radius)
    hops = guide_bfs(walk, zmin, zmax, seeds, hop_offsets(side, step), float(up) + _HEIGHT_TOL,
                     float(down) + _HEIGHT_TOL, top, k, float(z_b))
    return hops, side
