"""Fine stance field: the stance field's relaxation on 1 cm cells, near headings, exact footing.

The stance field (:mod:`~stairkit.planner.kernels.stance_field`) lets a footstep stand
anywhere in a 4 cm block and on a cell whose *whole* square might hold a sole: on a
0.30 m tread, where a sole fits in a band a few millimetres wide, that slack lets its
shortest chains walk up facing forward, one tread a step, which the catalogue cannot.
This field keeps the same kind of relaxation with far less slack, on the headings a plan
uses most:

1. **Headings**: only the *point* yaws reached from the start yaw by at most ``depth``
   catalogue turns (:func:`near_points`; 17 for HRP-4 at depth 8: +-3.2 rad). A primitive
   whose turned yaw leaves them *exits* to the stance field: the state's distance is at
   most one plus the stance field's bound where the footstep lands
   (:func:`exit_candidates`), so the field never exceeds a true distance for those plans
   either.
2. **Positions**: a state holds every point of its cell of side ``side = res / m``
   (1 cm; the cells nest in the map's cells, so each has one height); a primitive from it
   reaches every cell meeting the cell plus its displacement turned by the point yaw.
3. **Ground** (:mod:`~stairkit.planner.kernels.fine_footing`): a cell holds a footstep of a
   point yaw when a sole of that yaw centred somewhere in the cell's closed square could
   pass R1. Decided by subdividing the square ``levels`` times: a square is out when every
   sole centred in it overlaps a cell of another height (the sole shrunk by the square's
   extent along its axes, as :mod:`~stairkit.planner.kernels.yaw_footing`), in when the sole
   at its centre passes R1, and kept when still undecided at the smallest size; so only
   squares that no R1-passing footstep reaches are dropped. Heights of the two cells of an
   edge must admit the R2 rise or fall, and the body rule of
   :mod:`~stairkit.planner.kernels.body_field` (on squares of one cell) drops edges no step
   can clear (sound for R3's body volume too, which holds the disc).

The distance is a breadth-first search from the goal cells over reversed edges, started
also from the exit candidates (each enters the queue when the search's front reaches its
value), so it is the fewest relaxed steps to the goal or to an exit: a lower bound on the
steps left of every stance whose support lies in the state (admissible) that changes by at
most one along an edge (consistent). As in the stance field, the bounds are those of exact
arithmetic (a footstep within rounding of a cell edge could count in its neighbour). Each
kernel has a readable twin (``*_reference``) used by tests.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from stairkit.planner.kernels.body_field import midpoint_floor
from stairkit.planner.kernels.distance_field import goal_blocks
from stairkit.planner.kernels.fine_footing import fine_walk
from stairkit.planner.kernels.fine_lattice import EMPTY, exit_candidates, fine_edges
from stairkit.planner.kernels.jit import entry_kernel, inner_kernel
from stairkit.planner.kernels.stance_field import StanceField

__all__ = ["FineField", "NO_FINE", "seed_front", "candidates_by_value", "fine_bfs",
           "fine_bfs_reference", "fine_hops",
           "fine_hops_reference", "build_fine_field", "fine_field_from_walk"]

#: Margin of the body rule of an edge [m] (it only drops fewer edges).
_BODY_TOL = 1e-9


class FineField(NamedTuple):
    """Lower bound on the steps to the goal per (support foot, near point yaw, fine cell).

    Attributes:
        dist: (2, npts, fny, fnx) int16 steps; -1: the goal is unreachable.
        x0: Corner x of the fine cells [m] (the map's corner).
        y0: Corner y [m].
        side: Fine cell side [m].
        points: (npts,) the near point yaws [rad], sorted.
        of_bin: (nbins,) int64: the near point of each bin of the stance field (-1: none).
    """

    dist: np.ndarray
    x0: float
    y0: float
    side: float
    points: np.ndarray
    of_bin: np.ndarray


#: A field that bounds nothing (no near point): the heuristic skips it.
NO_FINE = FineField(dist=np.zeros((2, 1, 1, 1), dtype=np.int16), x0=0.0, y0=0.0, side=1.0,
                    points=np.zeros(1), of_bin=np.full(1, -1, dtype=np.int64))


@inner_kernel
def seed_front(walk: np.ndarray, seeds: np.ndarray, state: np.ndarray, queue: np.ndarray,
               plane: int, wid: int, pad: int) -> int:
    """Mark the footable states of both feet unreached (-1), the goal's at 0 and queued.

    Args:
        walk: (npts, fny, fnx) bool footing.
        seeds: (fny, fnx) bool cells meeting the goal disc.
        state: (2 npts plane,) int16 padded states, -2 (not footable) on entry; written.
        queue: The breadth-first queue; the goal's states are written from index 0.
        plane: Padded cells of one (foot, point) plane.
        wid: Padded row length [cells].
        pad: Padding on every side [cells].

    Returns:
        The queue's tail (number of goal states).
    """
    npts, fny, fnx = walk.shape
    tail = 0
    for f in range(2):
        for j in range(npts):
            base = (f * npts + j) * plane
            for iy in range(fny):
                for ix in range(fnx):
                    if walk[j, iy, ix]:
                        k = base + (iy + pad) * wid + ix + pad
                        state[k] = -1
                        if seeds[iy, ix]:
                            state[k] = 0
                            queue[tail] = k
                            tail += 1
    return tail


@inner_kernel
def candidates_by_value(cand: np.ndarray, plane: int, wid: int,
                        pad: int) -> tuple[np.ndarray, np.ndarray]:
    """The exit candidates in increasing value (a counting sort), as padded indices.

    Args:
        cand: (2, npts, fny, fnx) int16 candidate values, EMPTY where none.
        plane: Padded cells of one (foot, point) plane.
        wid: Padded row length [cells].
        pad: Padding on every side [cells].

    Returns:
        (order, value): padded state indices and their int16 values, by value.
    """
    fny, fnx = cand.shape[2], cand.shape[3]
    flat_cand = cand.ravel()
    counts = np.zeros(EMPTY + 1, dtype=np.int64)
    for i in range(flat_cand.shape[0]):
        if flat_cand[i] < EMPTY:
            counts[flat_cand[i] + 1] += 1
    for v in range(1, EMPTY + 1):
        counts[v] += counts[v - 1]
    order = np.empty(counts[EMPTY], dtype=np.int64)
    value = np.empty(counts[EMPTY], dtype=np.int16)
    for i in range(flat_cand.shape[0]):
        if flat_cand[i] < EMPTY:
            ix = i % fnx
            iy = (i // fnx) % fny
            fj = i // (fnx * fny)
            order[counts[flat_cand[i]]] = fj * plane + (iy + pad) * wid + ix + pad
            value[counts[flat_cand[i]]] = flat_cand[i]
            counts[flat_cand[i]] += 1
    return order, value


@entry_kernel
def fine_bfs(walk: np.ndarray, hz: np.ndarray, seeds: np.ndarray, rows: np.ndarray,
             starts: np.ndarray, up: float, down: float, mid_top: np.ndarray, z_b: float,
             cand: np.ndarray) -> np.ndarray:
    """Breadth-first steps to the goal cells or an exit, over reversed edges.

    The search runs on copies padded by the longest edge, so that the inner loop reads
    one state per edge without bounds tests (-2: no footstep there, -1: not reached yet).

    Args:
        walk: (npts, fny, fnx) bool (:func:`fine_walk`).
        hz: (fny, fnx) height of each fine cell [m].
        seeds: (fny, fnx) bool cells meeting the goal disc.
        rows: Reversed edges of :func:`fine_edges`.
        starts: Their starts per (foot, point).
        up: Largest rise of a step [m] (tolerance included).
        down: Largest fall [m].
        mid_top: (2 fny, 2 fnx) heights no body disc of a step between cells j and i
            clears, at index i + j (:func:`~stairkit.planner.kernels.body_field.
            midpoint_floor`) [m].
        z_b: Height of the body cylinder's base above the footsteps' mean [m].
        cand: :func:`exit_candidates`.

    Returns:
        (2, npts, fny, fnx) int16 distances, -1 where unreached.
    """
    npts, fny, fnx = walk.shape
    pad = 1
    for r in range(rows.shape[0]):
        pad = max(pad, abs(rows[r, 1]) + 1, abs(rows[r, 2]) + 1)
    hgt = fny + 2 * pad
    wid = fnx + 2 * pad
    plane = hgt * wid
    state = np.full(2 * npts * plane, -2, dtype=np.int16)
    hzp = np.zeros(plane)
    midp = np.full(4 * plane, -np.inf)
    for iy in range(fny):
        for ix in range(fnx):
            hzp[(iy + pad) * wid + ix + pad] = hz[iy, ix]
    for iy in range(2 * fny):
        for ix in range(2 * fnx):
            midp[(iy + 2 * pad) * 2 * wid + ix + 2 * pad] = mid_top[iy, ix]
    queue = np.empty(2 * npts * fny * fnx, dtype=np.int64)
    tail = seed_front(walk, seeds, state, queue, plane, wid, pad)
    order, value = candidates_by_value(cand, plane, wid, pad)
    deltas = np.empty(rows.shape[0], dtype=np.int64)
    for r in range(rows.shape[0]):
        deltas[r] = rows[r, 1] * wid + rows[r, 2]
    head = 0
    nxt = 0
    while head < tail or nxt < order.shape[0]:
        if nxt < order.shape[0] and (head == tail or value[nxt] <= state[queue[head]]):
            k = order[nxt]
            if state[k] == -1:  # enters the front at its candidate value
                state[k] = value[nxt]
                queue[tail] = k
                tail += 1
            nxt += 1
            continue
        k = queue[head]
        head += 1
        fj = k // plane
        cell = k - fj * plane
        d = state[k] + 1
        src = (1 - fj // npts) * npts  # the predecessor's support foot, first point
        zi = hzp[cell]
        ci = cell // wid
        cx = cell - ci * wid
        for r in range(starts[fj], starts[fj + 1]):
            pcell = cell - deltas[r]
            q = (src + rows[r, 0]) * plane + pcell
            if state[q] != -1:
                continue
            zj = hzp[pcell]
            if zi - zj > up or zj - zi > down:
                continue
            pi = pcell // wid
            top = midp[(ci + pi) * 2 * wid + cx + pcell - pi * wid]
            if top >= 0.5 * (zi + zj) + z_b + _BODY_TOL:
                continue
            state[q] = d
            queue[tail] = q
            tail += 1
    dist = np.full((2, npts, fny, fnx), -1, dtype=np.int16)
    for f in range(2):
        for j in range(npts):
            base = (f * npts + j) * plane
            for iy in range(fny):
                for ix in range(fnx):
                    v = state[base + (iy + pad) * wid + ix + pad]
                    if v >= 0:
                        dist[f, j, iy, ix] = v
    return dist


def fine_bfs_reference(walk: np.ndarray, hz: np.ndarray, seeds: np.ndarray, rows: np.ndarray,
                       starts: np.ndarray, up: float, down: float, mid_top: np.ndarray,
                       z_b: float, cand: np.ndarray) -> np.ndarray:
    """Readable twin of :func:`fine_bfs`: a label-correcting search, layer by layer."""
    npts, fny, fnx = walk.shape
    best = np.where(cand < EMPTY, cand.astype(np.int64), np.iinfo(np.int64).max)
    for f in range(2):
        best[f][walk & seeds[None]] = 0
    settled = np.zeros(best.shape, dtype=bool)
    while True:
        pending = best[~settled]
        if pending.size == 0 or pending.min() == np.iinfo(np.int64).max:
            break
        d = int(pending.min())
        layer = list(zip(*np.nonzero((best == d) & ~settled), strict=True))
        for f2, j2, iy, ix in layer:
            settled[f2, j2, iy, ix] = True
        for f2, j2, iy, ix in layer:
            fj = f2 * npts + j2
            for j, di, dj in rows[starts[fj]:starts[fj + 1]]:
                f, jy, jx = 1 - f2, iy - int(di), ix - int(dj)
                if not (0 <= jy < fny and 0 <= jx < fnx) or not walk[j, jy, jx]:
                    continue
                zi, zj = hz[iy, ix], hz[jy, jx]
                if zi - zj > up or zj - zi > down:
                    continue
                if mid_top[iy + jy, ix + jx] >= 0.5 * (zi + zj) + z_b + _BODY_TOL:
                    continue
                best[f, j, jy, jx] = min(best[f, j, jy, jx], d + 1)
    return np.where(best == np.iinfo(np.int64).max, -1, best).astype(np.int16)


@inner_kernel
def fine_hops(dist: np.ndarray, of_bin: np.ndarray, x0: float, y0: float, side: float,
              b: int, x: float, y: float, foot: int) -> int:
    """Steps at least from a support footstep at (x, y) of ``foot`` in stance-field bin ``b``.

    Returns:
        The bound; 0 when the yaw is no near point (no bound); -1: the goal is unreachable.
    """
    j = of_bin[b] if b < of_bin.shape[0] else -1
    if j < 0:
        return 0
    ix = int(math.floor((x - x0) / side))
    iy = int(math.floor((y - y0) / side))
    if ix < 0 or iy < 0 or iy >= dist.shape[2] or ix >= dist.shape[3]:
        return -1
    return int(dist[foot, j, iy, ix])


def fine_hops_reference(field: FineField, b: int, x: float, y: float, foot: int) -> int:
    """Python twin of :func:`fine_hops`."""
    j = int(field.of_bin[b]) if b < len(field.of_bin) else -1
    if j < 0:
        return 0
    ix, iy = math.floor((x - field.x0) / field.side), math.floor((y - field.y0) / field.side)
    if not (0 <= iy < field.dist.shape[2] and 0 <= ix < field.dist.shape[3]):
        return -1
    return int(field.dist[foot, j, iy, ix])


def build_fine_field(heights: np.ndarray, footable: np.ndarray, flat: np.ndarray,
                     origin: tuple[float, float], res: float, m: int, points: np.ndarray,
                     of_bin: np.ndarray, stance: StanceField, prim_right: np.ndarray,
                     prim_left: np.ndarray, half_footprint: tuple[float, float], up: float,
                     down: float, goal_center: tuple[float, float], goal_radius: float,
                     body: tuple[float, float], levels: int = 3) -> FineField:
    """The fine field of a map, catalogue and goal (module docstring).

    Args:
        heights: Elevation map (ny, nx) [m].
        footable: (ny, nx) bool cells passing the disc test of R1.
        flat: (ny, nx) bool cells where R1 holds at every yaw
            (:class:`~stairkit.planner.offline.optimal_checks.Shortcuts`).
        origin: Map corner (x0, y0) [m].
        res: Cell side [m].
        m: Fine cells per map cell along each axis (2: 1 cm on a 2 cm map).
        points: Near point yaws (:func:`near_points`) [rad].
        of_bin: Their index per stance-field bin.
        stance: The stance field (for the exits).
        prim_right: Catalogue for right support (n, 3) (dx [m], dy [m], dtheta [rad]).
        prim_left: Catalogue for left support (n, 3).
        half_footprint: (half length, half width) of the enlarged sole [m].
        up: Largest rise of a step, dz_plus [m] (tolerance included).
        down: Largest fall, dz_minus [m].
        goal_center: Goal disc centre [m].
        goal_radius: Goal disc radius [m].
        body: (r_b, z_b) of the body cylinder [m].
        levels: Subdivisions of the footing test.
    """
    x0, y0 = float(origin[0]), float(origin[1])
    h = np.ascontiguousarray(heights, dtype=np.float64)
    hl, hw = float(half_footprint[0]), float(half_footprint[1])
    walk = fine_walk(h, footable, flat, x0, y0, res, m, points, hl, hw, levels)
    return fine_field_from_walk(walk, h, origin, res, m, points, of_bin, stance, prim_right,
                                prim_left, up, down, goal_center, goal_radius, body)


def fine_field_from_walk(walk: np.ndarray, heights: np.ndarray, origin: tuple[float, float],
                         res: float, m: int, points: np.ndarray, of_bin: np.ndarray,
                         stance: StanceField, prim_right: np.ndarray, prim_left: np.ndarray,
                         up: float, down: float, goal_center: tuple[float, float],
                         goal_radius: float, body: tuple[float, float]) -> FineField:
    """:func:`build_fine_field` from its footing ``walk`` (:func:`fine_walk`), already built.

    The arguments are those of :func:`build_fine_field`; ``walk`` is (npts, fny, fnx) bool.
    """
    side = res / m
    x0, y0 = float(origin[0]), float(origin[1])
    h = np.ascontiguousarray(heights, dtype=np.float64)
    hz = np.repeat(np.repeat(h, m, axis=0), m, axis=1)
    seeds = goal_blocks(hz.shape, x0, y0, side, goal_center, goal_radius)
    rows, starts, exits = fine_edges(points, prim_right, prim_left, side, stance.points)
    cand = exit_candidates(walk, exits, stance.dist, stance.x0, stance.y0, stance.side, x0,
                           y0, side)
    mid_top = midpoint_floor(heights, origin, res, x0, y0, side,
                             (2 * hz.shape[0], 2 * hz.shape[1]), float(body[0]))
    dist = fine_bfs(walk, hz, seeds, rows, starts, float(up), float(down), mid_top,
                    float(body[1]), cand)
    return FineField(dist=dist, x0=x0, y0=y0, side=side, points=points, of_bin=of_bin)
