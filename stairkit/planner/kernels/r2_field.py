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

from stairkit.planner.kernels.r2_batch import bin_masks, footing_codes, tested_hops
from stairkit.planner.kernels.r2_footing import (
    HEIGHT_TOL,
    box_code,
    footing_box_reference,
    hop_ok_reference,
)
from stairkit.planner.kernels.r2_tables import R2Geometry, r2_geometry

__all__ = ["KERNELS", "R2Reach", "build_r2_reach", "goal_cells", "reach_search",
           "reach_search_reference"]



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


def _distinct_rows(rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The distinct rows of a (n, W) uint8 array and each row's index among them.

    ``np.unique(axis=0)`` sorts rows as structured items (0.3 s for the maze's cells);
    sorting the rows' 64-bit words with ``np.lexsort`` takes milliseconds.
    """
    n, width = rows.shape
    words = -(-width // 8)
    wide = np.zeros((n, 8 * words), dtype=np.uint8)
    wide[:, :width] = rows
    keys = wide.view(np.uint64)
    order = np.lexsort(keys.T[::-1])
    ordered = keys[order]
    first = np.ones(n, dtype=np.bool_)
    first[1:] = (ordered[1:] != ordered[:-1]).any(axis=1)
    inverse = np.empty(n, dtype=np.int64)
    inverse[order] = np.cumsum(first) - 1
    return rows[order[first]], inverse


def reach_search(heights: np.ndarray, geo: R2Geometry, goal: np.ndarray, start_iy: int,
                 start_ix: int, priority: np.ndarray, up: float, down: float,
                 max_pops: int) -> tuple[np.ndarray, bool, bool, int]:
    """Best-first reachability over cells from the start cell (module docstring), numpy.

    The hops are those of :func:`reach_search_reference`; the cells are expanded in
    batches of the best ``priority`` (one at a time while the batch brings cells nearer
    the goal, twice as many each time it does not), every batch's hops at once:

    * every cell gets a *signature*, the bits of the rows of ``geo.hull`` whose cell has
      its height: free cells have them all, cells without ``geo.core`` no footing; the
      footing boxes of the others are computed once per distinct signature
      (:func:`footing_codes`), when first needed;
    * a hop between two free cells is any offset of ``geo.all_off``; otherwise the bins
      decide: with 128-bit masks of the bins holding the offset, the source's bins of a
      full (and of any) box, and the bins whose images have a full (any) box in the
      target, a hop is certain when full boxes meet, impossible when no boxes do, and
      tested box by box (:func:`hop_ok_many`) in between.

    When the search ends by itself the reached cells are those of the twin (the least set
    closed under the hops, whatever the order); a search that meets the goal (or
    ``max_pops``) stops at a batch, not at a cell.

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
    masks = bin_masks(geo)
    ny, nx = heights.shape
    pad = int(max(np.abs(geo.all_off).max(), np.abs(geo.hull).max())) + 1
    big_y, big_x = ny + 2 * pad, nx + 2 * pad
    inside = (slice(pad, pad + ny), slice(pad, pad + nx))
    padded = np.full((big_y, big_x), np.nan)  # outside the map: no height, no footing
    padded[inside] = heights
    same = np.empty((masks.n_hull, ny, nx), dtype=np.bool_)
    with np.errstate(invalid="ignore"):  # inf - inf: not the same height
        for k, (di, dj) in enumerate(geo.hull.tolist()):
            shifted = padded[pad + di:pad + di + ny, pad + dj:pad + dj + nx]
            np.less_equal(np.abs(shifted - heights), HEIGHT_TOL, out=same[k])
    packed = np.packbits(same, axis=0)  # (W, ny, nx)
    finite = np.isfinite(heights)
    free = finite & (packed == masks.every[:, None, None]).all(axis=0)
    core = masks.core[:, None, None]
    some = finite & ~free & ((packed & core) == core).all(axis=0)
    state = np.zeros((big_y, big_x), dtype=np.int8)
    state[inside] = np.where(free, _FREE, np.where(some, _SOME, _NONE))
    start = (start_iy + pad) * big_x + start_ix + pad
    state_flat = state.ravel()
    state_flat[start] = _FREE
    # the SOME cells by distinct signature; one more row for the free cells
    sig_id = np.zeros(big_y * big_x, dtype=np.int64)
    some_cells = np.flatnonzero(some.ravel())
    sigs = packed.reshape(packed.shape[0], -1).T[some_cells]
    uniq, inverse = _distinct_rows(sigs)
    iy, ix = np.divmod(some_cells, nx)
    sig_id[(iy + pad) * big_x + ix + pad] = inverse
    n_sig = uniq.shape[0]
    sig_id[state_flat == _FREE] = n_sig
    nb = geo.img_start.shape[0] - 1
    codes = np.zeros((n_sig + 1, nb), dtype=np.int64)
    codes[n_sig] = box_code(0, geo.m - 1, 0, geo.m - 1)
    bits = np.zeros((n_sig + 1, 4, 2), dtype=np.uint64)  # full, any; images full, any
    bits[n_sig] = np.uint64(0xFFFFFFFFFFFFFFFF)
    known = np.zeros(n_sig + 1, dtype=np.bool_)
    known[n_sig] = True
    img_starts = geo.img_start[:-1]

    def learn(ids: np.ndarray) -> None:
        """Compute the codes and bin masks of the signatures ``ids`` not known yet."""
        need = np.unique(ids[~known[ids]])
        if need.size == 0:
            return
        got = footing_codes(geo, uniq[need])
        codes[need] = got
        full_b, any_b = got == codes[n_sig], got >= 0
        for k, rows in enumerate((full_b, any_b,
                                  np.logical_or.reduceat(full_b[:, geo.img], img_starts, axis=1),
                                  np.logical_or.reduceat(any_b[:, geo.img], img_starts, axis=1))):
            wide = np.zeros((rows.shape[0], 128), dtype=np.bool_)
            wide[:, :nb] = rows
            bits[need, k] = np.ascontiguousarray(np.packbits(wide, axis=1)).view(np.uint64)
        known[need] = True

    heights_flat = padded.ravel()
    goal_flat = np.zeros((big_y, big_x), dtype=np.bool_)
    goal_flat[inside] = goal
    goal_flat = goal_flat.ravel()
    prio = np.zeros((big_y, big_x), dtype=np.int64)
    prio[inside] = priority
    prio = prio.ravel()
    steps = (geo.all_off[:, 0] * big_x + geo.all_off[:, 1]).astype(np.int32)
    reached = np.zeros(big_y * big_x, dtype=np.bool_)
    reached[start] = True
    live = (state_flat != _NONE) & ~reached  # a cell a hop may still reach
    hit = np.zeros(big_y * big_x, dtype=np.bool_)
    frontier = np.array([start], dtype=np.int32)
    pops, batch, best = 0, 1, None

    def result(goal_hit: bool, complete: bool) -> tuple[np.ndarray, bool, bool, int]:
        return reached.reshape(big_y, big_x)[inside].copy(), goal_hit, complete, pops

    if goal_flat[start]:
        return result(True, True)
    while frontier.size:
        if pops >= max_pops:
            return result(False, False)
        k = min(batch, max_pops - pops, frontier.size)
        if k < frontier.size:
            order = np.argpartition(prio[frontier] * (big_y * big_x) + frontier, k - 1)
            take, frontier = frontier[order[:k]], frontier[order[k:]]
        else:
            take, frontier = frontier, frontier[:0]
        pops += take.size
        nearest = int(prio[take].min())
        batch = 1 if best is None or nearest < best else min(2 * batch, 1024)
        best = nearest if best is None else min(best, nearest)
        targets = take[:, None] + steps[None, :]
        pair, row = np.nonzero(live[targets])
        tgt, src = targets[pair, row], take[pair]
        dz = heights_flat[tgt] - heights_flat[src]
        keep = (dz >= -down) & (dz <= up)
        tgt, src, row = tgt[keep], src[keep], row[keep]
        both_free = (state_flat[src] == _FREE) & (state_flat[tgt] == _FREE)
        hit[tgt[both_free]] = True  # every offset of all_off joins two free cells
        rest = ~both_free
        rest[rest] = ~hit[tgt[rest]]
        if rest.any():
            tgt2, src2, row2 = tgt[rest], src[rest], row[rest]
            id_a, id_c = sig_id[src2], sig_id[tgt2]
            learn(np.concatenate([id_a, id_c]))
            hold = masks.hold[row2]
            sure = ((hold & bits[id_a, 0] & bits[id_c, 2]) != 0).any(axis=1)
            hit[tgt2[sure]] = True
            maybe = ~sure & ((hold & bits[id_a, 1] & bits[id_c, 3]) != 0).any(axis=1)
            maybe[maybe] = ~hit[tgt2[maybe]]
            if maybe.any():
                hit[tested_hops(geo, codes, tgt2[maybe], row2[maybe], id_a[maybe],
                                 id_c[maybe])] = True
        new = np.unique(tgt[hit[tgt]])
        hit[new] = False
        reached[new] = True
        live[new] = False
        if goal_flat[new].any():
            return result(True, True)
        frontier = np.concatenate([frontier, new])
    return result(False, True)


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


#: The field's numba kernels: none (the search and its tables are numpy; the tables are
#: kept in the kernel cache's data folder, :mod:`~stairkit.planner.kernels.r2_tables`).
KERNELS: tuple[object, ...] = ()
