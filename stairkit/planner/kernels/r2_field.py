"""Where footsteps can get at all: a reachability field sound for every R1/R2-feasible step.

The distance field (:mod:`~stairkit.planner.kernels.distance_field`) measures steps by the
catalogue's longest one and ignores the sole's yaw, so "unreachable" there is a proof for
catalogue plans only. RRT* (its footstep adjustment, its seed search), the dense lattice
and any later planner place footsteps anywhere in the R2 box. This field is a proof for
them all: its states are map cells ("a footstep centred somewhere in the cell"), and its
hops over-approximate every step that R1 and R2 (eqs. (1)-(3)) admit.

Relaxation (each part only adds possibilities):

1. **Yaw bins.** :data:`~stairkit.planner.kernels.r2_steps.N_POINTS` equally spaced yaws
   are *point* bins, the open arcs between them *gap* bins
   (:func:`~stairkit.planner.kernels.r2_steps.uniform_bins`).
2. **Footing per bin, to a sub-cell.** Each cell is split into ``m x m`` sub-cells. A
   footstep of a bin centred in a sub-cell satisfies R1 only if every map cell meeting the
   polygon of points strictly inside *every* such sole has the height of the centre's cell
   (within R1's tolerance; :mod:`~stairkit.planner.kernels.sole_cells`). The sub-cells that
   pass are kept as their bounding box (:func:`~stairkit.planner.kernels.r2_footing.
   footing_box`); a cell where every such cell of every bin and sub-cell has its height
   is *free* (every yaw fits anywhere in it).
3. **Steps.** The foot is dropped: a step from a support of yaw ``psi`` lands at
   ``R(psi) (dx, +-dy)`` within R2's box and turns by at most ``max(dtheta_minus,
   dtheta_plus)``; a bin's arc is covered by sampled yaws with grown boxes
   (:mod:`~stairkit.planner.kernels.r2_steps`). A hop from cell a (bin b, box A) to cell
   c (bin b' within the turn of b, box C) exists when the box of differences ``C - A``
   meets one of those grown boxes (:func:`~stairkit.planner.kernels.r2_footing.hop_ok`)
   and the heights of the two cells differ by ``-dz_minus .. dz_plus``.

Body and swing are left out. The search (:func:`reach_search`) runs best-first toward
the goal from the start support's cell and stops when a cell meeting the goal disc is
reached (no proof), when the reachable set is exhausted (proof: no plan of any planner
exists) or after ``max_pops`` cells (no proof). :func:`reach_search_reference` is its
readable Python twin. The tables are built once per robot and resolution
(:func:`~stairkit.planner.kernels.r2_tables.r2_geometry`).
"""

from __future__ import annotations

import heapq
import math
from typing import NamedTuple

import numpy as np

from stairkit.planner.kernels.jit import entry_kernel, inner_kernel
from stairkit.planner.kernels.r2_footing import (
    HEIGHT_TOL,
    box_code,
    flat_at,
    footing_box,
    footing_box_reference,
    hop_ok,
    hop_ok_reference,
)
from stairkit.planner.kernels.r2_steps import step_window
from stairkit.planner.kernels.r2_tables import R2Geometry, r2_geometry
from stairkit.planner.kernels.sole_cells import polygon_cells

__all__ = ["KERNELS", "R2Reach", "goal_cells", "reach_search", "reach_search_reference",
           "build_r2_reach"]

_UNKNOWN = -1  # footing box not computed yet


class R2Reach(NamedTuple):
    """Outcome of :func:`reach_search`.

    Attributes:
        reached: (ny, nx) bool cells a footstep can be centred in after some steps.
        goal_hit: A reached cell meets the goal disc (no proof).
        complete: The search ended by itself (False: it stopped after ``max_pops``).
        pops: Cells expanded.
    """

    reached: np.ndarray
    goal_hit: bool
    complete: bool
    pops: int

    @property
    def proved(self) -> bool:
        """Whether the goal is proved unreachable for every planner."""
        return self.complete and not self.goal_hit


def goal_cells(shape: tuple[int, int], origin: tuple[float, float], res: float,
               center: tuple[float, float], radius: float) -> np.ndarray:
    """(ny, nx) bool: cells meeting the goal disc."""
    ny, nx = shape
    xs = origin[0] + res * np.arange(nx)
    ys = origin[1] + res * np.arange(ny)
    gx, gy = center
    dx = np.maximum(np.maximum(xs - gx, gx - (xs + res)), 0.0)
    dy = np.maximum(np.maximum(ys - gy, gy - (ys + res)), 0.0)
    return np.hypot(dy[:, None], dx[None, :]) <= radius + 1e-9


_FREE = 2  # cell states of the search: every bin anywhere in the cell
_SOME = 1  # some bins may fit: their boxes are computed on first use
_NONE = 0  # no footing at all


@inner_kernel
def _touch(heights: np.ndarray, geo: R2Geometry, state: np.ndarray, iy: int, ix: int
           ) -> int:
    """The cell's state (:data:`_FREE`, :data:`_SOME`, :data:`_NONE`), computed on first use."""
    st = state[iy, ix]
    if st >= 0:
        return st
    z = heights[iy, ix]
    if not math.isfinite(z):
        st = _NONE
    elif flat_at(heights, iy, ix, z, geo.hull, 0, geo.hull.shape[0]):
        st = _FREE
    elif flat_at(heights, iy, ix, z, geo.core, 0, geo.core.shape[0]):
        st = _SOME
    else:
        st = _NONE
    state[iy, ix] = st
    return st


@entry_kernel
def reach_search(heights: np.ndarray, geo: R2Geometry, goal: np.ndarray, start_iy: int,
                 start_ix: int, priority: np.ndarray, up: float, down: float,
                 max_pops: int) -> tuple[np.ndarray, bool, bool, int]:
    """Best-first reachability over cells from the start cell (module docstring).

    The start cell counts as free (a footstep of every bin anywhere in it, whatever R1
    says of the start: only a relaxation). For each target of a popped cell, the bins
    whose offsets hold it (``geo.hold``) are tried: a free target needs one whose step
    reaches the cell from the popped cell's box of that bin, another target an image bin
    of it (``geo.img``) with a footing whose box the step reaches. Footing boxes are
    computed when first needed and kept (one row of codes per cell, in a pool).

    Args:
        heights: Elevation map (ny, nx) [m].
        geo: The tables (:func:`r2_geometry`).
        goal: (ny, nx) bool cells meeting the goal disc.
        start_iy: Row of the start support's cell.
        start_ix: Its column.
        priority: (ny, nx) int64 order of expansion (smaller first; ties by cell index).
        up: Largest rise of a step [m] (tolerance included).
        down: Largest fall [m].
        max_pops: Cells expanded at most.

    Returns:
        (reached, goal_hit, complete, pops).
    """
    ny, nx = heights.shape
    nb = geo.img_start.shape[0] - 1
    m = geo.m
    full = 0 | ((m - 1) << 4) | 0 | ((m - 1) << 12)
    reached = np.zeros((ny, nx), dtype=np.bool_)
    state = np.full((ny, nx), -1, dtype=np.int8)
    state[start_iy, start_ix] = _FREE
    slot = np.full((ny, nx), -1, dtype=np.int32)
    pool = np.empty((1024, nb), dtype=np.int16)
    used = 0
    codes = np.empty(nb, dtype=np.int64)
    ncell = ny * nx
    heap = [priority[start_iy, start_ix] * ncell + start_iy * nx + start_ix]
    reached[start_iy, start_ix] = True
    pops = 0
    while len(heap) > 0:
        if pops >= max_pops:
            return reached, False, False, pops
        key = heapq.heappop(heap)
        cell = key % ncell
        iy = cell // nx
        ix = cell - iy * nx
        pops += 1
        if goal[iy, ix]:
            return reached, True, True, pops
        za = heights[iy, ix]
        free_a = _touch(heights, geo, state, iy, ix) == _FREE
        for b in range(nb):
            codes[b] = full if free_a else footing_box(heights, iy, ix, b, geo)
        for r in range(geo.all_off.shape[0]):
            jy = iy + geo.all_off[r, 0]
            jx = ix + geo.all_off[r, 1]
            if jy < 0 or jy >= ny or jx < 0 or jx >= nx or reached[jy, jx]:
                continue
            dz = heights[jy, jx] - za
            if not (-down <= dz <= up):
                continue
            st = _touch(heights, geo, state, jy, jx)
            if st == _NONE:
                continue
            if st == _SOME and slot[jy, jx] < 0:
                if used == pool.shape[0]:
                    grown = np.empty((2 * used, nb), dtype=np.int16)
                    grown[:used] = pool
                    pool = grown
                pool[used, :] = _UNKNOWN
                slot[jy, jx] = used
                used += 1
            ok = False
            for h in range(geo.hold_start[r], geo.hold_start[r + 1]):
                b = geo.hold[h]
                code_a = codes[b]
                if code_a < 0:
                    continue
                if st == _FREE:
                    ok = code_a == full or hop_ok(geo, iy, ix, code_a, jy, jx, full, b)
                else:
                    row = slot[jy, jx]
                    for q in range(geo.img_start[b], geo.img_start[b + 1]):
                        bc = geo.img[q]
                        code_c = pool[row, bc]
                        if code_c == _UNKNOWN:
                            code_c = footing_box(heights, jy, jx, bc, geo)
                            pool[row, bc] = code_c
                        if code_c >= 0 and hop_ok(geo, iy, ix, code_a, jy, jx, code_c, b):
                            ok = True
                            break
                if ok:
                    break
            if ok:
                reached[jy, jx] = True
                heapq.heappush(heap, priority[jy, jx] * ncell + jy * nx + jx)
    return reached, False, True, pops


def reach_search_reference(heights: np.ndarray, geo: R2Geometry, goal: np.ndarray,
                           start_iy: int, start_ix: int, priority: np.ndarray, up: float,
                           down: float, max_pops: int) -> tuple[np.ndarray, bool, bool, int]:
    """Python twin of :func:`reach_search` (dict caches, the per-bin offset lists)."""
    ny, nx = heights.shape
    nb = len(geo.img_start) - 1
    full = box_code(0, geo.m - 1, 0, geo.m - 1)
    holds = [set(map(tuple, geo.off[geo.off_start[b]:geo.off_start[b + 1]].tolist()))
             for b in range(nb)]
    images = [geo.img[geo.img_start[b]:geo.img_start[b + 1]].tolist() for b in range(nb)]
    boxes: dict[tuple[int, int], list[int] | None] = {(start_iy, start_ix): None}

    def footing(iy: int, ix: int) -> list[int] | None:
        """None: free; else the box code of every bin."""
        if (iy, ix) not in boxes:
            z = float(heights[iy, ix])
            free = math.isfinite(z) and all(
                0 <= iy + di < ny and 0 <= ix + dj < nx
                and abs(float(heights[iy + di, ix + dj]) - z) <= HEIGHT_TOL
                for di, dj in geo.hull.tolist())
            boxes[(iy, ix)] = None if free else [footing_box_reference(heights, iy, ix, b, geo)
                                                  for b in range(nb)]
        return boxes[(iy, ix)]

    reached = np.zeros((ny, nx), dtype=bool)
    reached[start_iy, start_ix] = True
    ncell = ny * nx
    heap = [int(priority[start_iy, start_ix]) * ncell + start_iy * nx + start_ix]
    pops = 0
    while heap:
        if pops >= max_pops:
            return reached, False, False, pops
        iy, ix = divmod(heapq.heappop(heap) % ncell, nx)
        pops += 1
        if goal[iy, ix]:
            return reached, True, True, pops
        za = float(heights[iy, ix])
        codes = footing(iy, ix) or [full] * nb
        for di, dj in geo.all_off.tolist():
            jy, jx = iy + di, ix + dj
            if not (0 <= jy < ny and 0 <= jx < nx) or reached[jy, jx]:
                continue
            if not -down <= float(heights[jy, jx]) - za <= up:
                continue
            target = footing(jy, jx)
            if target is not None and max(target) < 0:
                continue

            def step(b: int, jy: int = jy, jx: int = jx,
                     target: list[int] | None = target) -> bool:
                if target is None:
                    return codes[b] == full or hop_ok_reference(geo, (iy, ix), codes[b],
                                                                (jy, jx), full, b)
                return any(target[t] >= 0 and hop_ok_reference(geo, (iy, ix), codes[b],
                                                               (jy, jx), target[t], b)
                           for t in images[b])

            if any(codes[b] >= 0 and (di, dj) in holds[b] and step(b) for b in range(nb)):
                reached[jy, jx] = True
                heapq.heappush(heap, int(priority[jy, jx]) * ncell + jy * nx + jx)
    return reached, False, True, pops


def build_r2_reach(heights: np.ndarray, origin: tuple[float, float], res: float,
                   half_footprint: tuple[float, float], r2: np.ndarray,
                   start: tuple[float, float], goal_center: tuple[float, float],
                   goal_radius: float, max_pops: int = 400_000,
                   geometry: R2Geometry | None = None) -> R2Reach:
    """Reachability from the start support toward the goal disc (module docstring).

    Args:
        heights: Elevation map (ny, nx) [m].
        origin: Grid corner (x0, y0) [m].
        res: Cell side [m].
        half_footprint: Half length and half width of the enlarged footprint [m].
        r2: R2 bounds (dx-, dx+, dy-, dy+, dz-, dz+, dtheta-, dtheta+, ell).
        start: Start support footstep (x, y) [m].
        goal_center: Goal disc centre [m].
        goal_radius: Goal disc radius [m] (the world's: a larger disc only proves less).
        max_pops: Cells expanded at most (then no proof).
        geometry: The tables (None: :func:`r2_geometry` of these numbers).
    """
    heights = np.ascontiguousarray(heights, dtype=np.float64)
    ny, nx = heights.shape
    geo = geometry or r2_geometry(res, half_footprint[0], half_footprint[1], r2)
    goal = goal_cells((ny, nx), origin, res, goal_center, goal_radius)
    ix = min(max(int(math.floor((start[0] - origin[0]) / res)), 0), nx - 1)
    iy = min(max(int(math.floor((start[1] - origin[1]) / res)), 0), ny - 1)
    xs = origin[0] + res * (np.arange(nx) + 0.5)
    ys = origin[1] + res * (np.arange(ny) + 0.5)
    dist = np.hypot(xs[None, :] - goal_center[0], ys[:, None] - goal_center[1])
    priority = np.ascontiguousarray(np.round(dist / res).astype(np.int64))
    up, down = float(r2[5]) + HEIGHT_TOL, float(r2[4]) + HEIGHT_TOL
    reached, hit, complete, pops = reach_search(heights, geo, goal, iy, ix, priority, up,
                                                down, int(max_pops))
    return R2Reach(reached=reached, goal_hit=bool(hit), complete=bool(complete),
                   pops=int(pops))


#: The field's entry kernels (a cold cache compiles them: ``stairkit.cli.prewarm``'s
#: ``r2`` group): the search, and the two kernels of its tables.
KERNELS = (reach_search, polygon_cells, step_window)
