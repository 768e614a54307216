"""The cost-to-go g(v) of eq. (24) around the obstacles the robot has already seen.

Eq. (24) picks the frontier vertex minimizing c(v) + g(v), g "a lower bound on the
minimum cost to reach the goal from v" (§4.3); §4.5's choice for the steps criterion is
the straight-line distance to the goal over the longest step. A straight line passes
through walls: a frontier behind a wall the robot has already mapped (a dead-end room
beside the goal, a maze's wall) looks as close as one in open ground. Measured on
Corridor (physics, 1500 iterations, adjustment 0.06, main b985fda's planner): 66 of the
121 steps went into the dead-end room beside the goal and back.

:func:`goal_distance` is the shortest path to the goal disc over the map's cells with the
known obstacles blocked: known cells (or face bounds of walls seen from the side) more than
R2's largest rise above the lowest known cell within the enlarged footprint's half width
(walls and crates; no riser a footstep may climb), grown by that half width. A footstep's
enlarged footprint cannot overlap such a cell (R1), so a footstep's centre never lies in
the grown set and every plan's footsteps lie on a path of free cells. Unknown cells are
free (the optimistic assumption of a lower bound). With 8-connected moves (1 and sqrt 2
cells) the path length is within 8 % above the Euclidean one; it is still the distance the
footsteps must cover round the known walls, so g = w_steps * distance / longest step
remains a lower bound up to that. Cells from which the disc cannot be reached are ``inf``;
when no frontier vertex has a finite distance (the known walls enclose the robot or the
goal, e.g. a door seen closed) the straight-line g of §4.5 is used.

:func:`goal_distance` is compiled (nogil, the planner's worker thread), its twin
:func:`goal_distance_reference` is plain Python (heapq).
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numba import njit

from stairkit.planner.online.faces import trusted_faces
from stairkit.planner.online.margin import OBSTACLE_RADIUS, margin_offsets

__all__ = ["GoalField", "blocked_cells", "goal_distance", "goal_distance_reference",
           "goal_field", "goal_seeds"]

_SQRT2 = math.sqrt(2.0)


@dataclass(frozen=True)
class GoalField:
    """Distance to the goal disc round the known obstacles, on the map's grid.

    Attributes:
        distance: (ny, nx) float64 distances [m] (``inf``: not reached).
        origin: Grid corner (x, y) [m].
        resolution: Cell side [m].
    """

    distance: np.ndarray
    origin: tuple[float, float]
    resolution: float

    def at(self, poses: np.ndarray) -> np.ndarray:
        """Distance at the cells of ``poses`` (k, >= 2) [m]; ``inf`` outside the grid."""
        poses = np.asarray(poses, dtype=np.float64).reshape(-1, poses.shape[-1])
        ix = np.floor((poses[:, 0] - self.origin[0]) / self.resolution).astype(np.int64)
        iy = np.floor((poses[:, 1] - self.origin[1]) / self.resolution).astype(np.int64)
        ny, nx = self.distance.shape
        inside = (ix >= 0) & (iy >= 0) & (ix < nx) & (iy < ny)
        out = np.full(len(poses), np.inf)
        out[inside] = self.distance[iy[inside], ix[inside]]
        return out


def goal_field(heights: np.ndarray, faces: Any, origin: tuple[float, float],
               resolution: float, goal: tuple[tuple[float, float], float], rise: float,
               half_width: float) -> GoalField:
    """The :class:`GoalField` of a snapshot (:func:`blocked_cells`, :func:`goal_distance`).

    Args:
        heights: (ny, nx) known heights [m] (NaN unknown, -inf hole).
        faces: (ny, nx) face bounds [m] (NaN: none), or None.
        origin: Grid corner (x, y) [m].
        resolution: Cell side [m].
        goal: Goal disc ((x, y), radius) [m].
        rise: R2's largest rise [m].
        half_width: The enlarged footprint's half width [m].
    """
    blocked = blocked_cells(heights, faces, rise, half_width, resolution)
    seeds = goal_seeds(blocked.shape, origin, resolution, goal[0], goal[1])
    return GoalField(goal_distance(blocked, seeds, float(resolution)),
                     (float(origin[0]), float(origin[1])), float(resolution))


def blocked_cells(heights: np.ndarray, faces: Any, rise: float, half_width: float,
                  resolution: float) -> np.ndarray:
    """(ny, nx) mask: known walls and crates grown by ``half_width`` [m].

    Args:
        heights: (ny, nx) known heights [m] (NaN unknown, -inf hole).
        faces: (ny, nx) face bounds [m] (NaN: none), or None.
        rise: A cell more than this above the lowest known cell within ``half_width``
            (at least :data:`~stairkit.planner.online.margin.OBSTACLE_RADIUS`) is an
            obstacle [m] (R2's largest rise).
        half_width: Growth and neighbourhood [m] (the enlarged footprint's half width).
        resolution: Cell side [m].
    """
    heights = np.asarray(heights, dtype=np.float64)
    seen = heights if faces is None else np.fmax(heights, trusted_faces(faces, heights))
    ny, nx = seen.shape
    known = np.where(np.isfinite(heights), heights, np.inf)
    low = np.full((ny, nx), np.inf)
    for dy, dx in margin_offsets(max(half_width, OBSTACLE_RADIUS), resolution):
        low[_dst(dy, ny), _dst(dx, nx)] = np.minimum(low[_dst(dy, ny), _dst(dx, nx)],
                                                      known[_src(dy, ny), _src(dx, nx)])
    with np.errstate(invalid="ignore"):
        tall = np.isfinite(seen) & (seen > low + rise)
    grown = tall.copy()
    for dy, dx in margin_offsets(half_width, resolution):
        grown[_dst(dy, ny), _dst(dx, nx)] |= tall[_src(dy, ny), _src(dx, nx)]
    return grown


def _src(d: int, n: int) -> slice:
    """Source slice of a shift by ``d`` cells along an axis of ``n`` cells."""
    return slice(max(d, 0), n + min(d, 0))


def _dst(d: int, n: int) -> slice:
    """Destination slice of a shift by ``d`` cells along an axis of ``n`` cells."""
    return slice(max(-d, 0), n + min(-d, 0))


def goal_seeds(shape: tuple[int, int], origin: tuple[float, float], resolution: float,
               center: tuple[float, float], radius: float) -> np.ndarray:
    """(ny, nx) mask of the cells whose centre lies in the goal disc."""
    ny, nx = shape
    xs = origin[0] + (np.arange(nx) + 0.5) * resolution
    ys = origin[1] + (np.arange(ny) + 0.5) * resolution
    return np.hypot(xs[None, :] - center[0], ys[:, None] - center[1]) <= radius


@njit(cache=True, nogil=True)
def goal_distance(blocked: np.ndarray, seeds: np.ndarray, resolution: float) -> np.ndarray:
    """Shortest 8-connected path length from each cell to a seed cell [m] (Dijkstra).

    Args:
        blocked: (ny, nx) bool cells no path may enter.
        seeds: (ny, nx) bool cells at distance 0 (the goal disc; blocked ones excluded).
        resolution: Cell side [m].

    Returns:
        (ny, nx) float64 distances [m]; ``inf`` where no seed is reached.
    """
    ny, nx = blocked.shape
    dist = np.full((ny, nx), np.inf)
    heap = [(0.0, 0, 0)]
    heap.pop()
    for y in range(ny):
        for x in range(nx):
            if seeds[y, x] and not blocked[y, x]:
                dist[y, x] = 0.0
                heap.append((0.0, y, x))
    heapq.heapify(heap)
    diagonal = math.sqrt(2.0) * resolution
    while len(heap) > 0:
        d, y, x = heapq.heappop(heap)
        if d > dist[y, x]:
            continue
        for dy in range(-1, 2):
            for dx in range(-1, 2):
                if dy == 0 and dx == 0:
                    continue
                v, u = y + dy, x + dx
                if v < 0 or u < 0 or v >= ny or u >= nx or blocked[v, u]:
                    continue
                nd = d + (diagonal if dy != 0 and dx != 0 else resolution)
                if nd < dist[v, u]:
                    dist[v, u] = nd
                    heapq.heappush(heap, (nd, v, u))
    return dist


def goal_distance_reference(blocked: np.ndarray, seeds: np.ndarray,
                            resolution: float) -> np.ndarray:
    """Readable twin of :func:`goal_distance` (same arguments and result)."""
    ny, nx = blocked.shape
    dist = np.full((ny, nx), np.inf)
    heap: list[tuple[float, int, int]] = []
    for y, x in zip(*np.nonzero(seeds & ~blocked)):
        dist[y, x] = 0.0
        heap.append((0.0, int(y), int(x)))
    heapq.heapify(heap)
    while heap:
        d, y, x = heapq.heappop(heap)
        if d > dist[y, x]:
            continue
        for dy, dx in ((-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1)):
            v, u = y + dy, x + dx
            if not (0 <= v < ny and 0 <= u < nx) or blocked[v, u]:
                continue
            nd = d + resolution * (_SQRT2 if dy and dx else 1.0)
            if nd < dist[v, u]:
                dist[v, u] = nd
                heapq.heappush(heap, (nd, v, u))
    return dist
