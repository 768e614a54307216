"""Double-step fine field: the fine field's relaxation over the moves of one foot.

The fine field (:mod:`~stairkit.planner.kernels.fine_field`) relaxes each step on its own: a
state holds every point of a 1 cm cell, so every step may re-centre the footstep anywhere
in its cell, and over n steps that slack adds up to n cells along each axis. This field
follows one foot instead: a *double step* of foot f is a primitive of f's support catalogue
(placing the other foot, the intermediate footstep) followed by a primitive of the other
foot's catalogue (placing f again), and its displacement is composed exactly, so the slack
is one cell per two steps:

1. **States**: (foot f, near point yaw j, fine cell C): foot f stands in C at yaw j and is
   the support (the other foot moves next). The near points and the footing (``walk``) are
   the fine field's.
2. **Edges**: (f, j, C) -> (f, j2, C + (di, dj)) for each pair (p, q) of primitives that
   turns j onto a near point j1 and then onto a near point j2, whenever the composed
   displacement turned by j moves C's closed square onto a square meeting the target cell.
   The intermediate footstep (yaw j1, displacement of p) must have a fine cell that holds a
   footstep of yaw j1 among those its square meets, within the R2 rise and fall of both the
   source and the target cells' heights. The swing of foot f from C to the target cell is
   tested conservatively (:class:`SwingRelax`): the edge is dropped only if, at some sample
   of the swing, every sole centred where that sample can lie (a square of one cell, since
   both ends lie in cells) overlaps a cell at least as high as the swing at its highest
   apex ``h_max``; so no swing that Procedure 2 accepts is dropped. The body rule is not
   tested (the field only bounds fewer plans out).
3. **Exits**: a pair whose intermediate yaw leaves the near points bounds the source's
   value by ``ceil((m + 1) / 2)``, m the stance field's bound where the intermediate
   footstep lands (its foot is the support then, and foot f moves (n + 1) / 2 times in n
   odd steps); one whose final yaw leaves them by ``1 + ceil(m / 2)``, m the stance field's
   bound where foot f lands.

The value is the fewest double steps of foot f to a cell meeting the goal disc (or to an
exit): a lower bound on the moves of foot f before it stands in the goal, for every stance
whose support is f in C. Used by :func:`~stairkit.planner.offline.optimal_heuristic.
lower_bound`: with n steps left, n >= 2 D2(support) if the support foot lands last, and
n >= 2 D2(swing) - 1 if the swing foot does. Each kernel has a readable twin
(``*_reference``) used by tests.
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.double_edges import double_edges
from stairkit.planner.kernels.fine_field import FineField, candidates_by_value, seed_front
from stairkit.planner.kernels.fine_lattice import EMPTY
from stairkit.planner.kernels.jit import entry_kernel
from stairkit.planner.kernels.swing_relax import (
    NO_SWING_TEST,
    SwingRelax,
    swing_blocked,
    swing_blocked_reference,
)

__all__ = ["NO_DOUBLE", "double_exit_candidates", "double_exit_candidates_reference",
           "double_bfs", "double_bfs_reference", "build_double_field"]

#: A field that bounds nothing (no near point): the heuristic skips it.
NO_DOUBLE = FineField(dist=np.zeros((2, 1, 1, 1), dtype=np.int16), x0=0.0, y0=0.0, side=1.0,
                      points=np.zeros(1), of_bin=np.full(1, -1, dtype=np.int64))


@entry_kernel
def double_exit_candidates(walk: np.ndarray, exits: np.ndarray, cdist: np.ndarray,
                           cx0: float, cy0: float, cside: float, x0: float, y0: float,
                           side: float) -> np.ndarray:
    """(2, npts, fny, fnx) int16: each state's bound through its exits (EMPTY: none).

    Args:
        walk: (npts, fny, fnx) bool footing of the fine field.
        exits: Exits of :func:`double_edges`.
        cdist: The stance field's distances (2, nbins, bny, bnx).
        cx0: Corner x of its blocks [m].
        cy0: Corner y [m].
        cside: Their side [m].
        x0: Corner x of the fine cells [m].
        y0: Corner y [m].
        side: Their side [m].
    """
    npts, fny, fnx = walk.shape
    out = np.full((2, npts, fny, fnx), EMPTY, dtype=np.int16)
    bny, bnx = cdist.shape[2], cdist.shape[3]
    for r in range(exits.shape[0]):
        f = int(exits[r, 0])
        j = int(exits[r, 1])
        kind = int(exits[r, 2])
        b = int(exits[r, 3])
        lands = 1 - f if kind == 0 else f  # the foot whose footstep leaves the near yaws
        for iy in range(fny):
            ylo = y0 + iy * side + exits[r, 5]
            r0 = max(int(math.floor((ylo - cy0) / cside)), 0)
            r1 = min(int(math.floor((ylo + side - cy0) / cside)), bny - 1)
            for ix in range(fnx):
                if not walk[j, iy, ix]:
                    continue
                xlo = x0 + ix * side + exits[r, 4]
                c0 = max(int(math.floor((xlo - cx0) / cside)), 0)
                c1 = min(int(math.floor((xlo + side - cx0) / cside)), bnx - 1)
                for by in range(r0, r1 + 1):
                    for bx in range(c0, c1 + 1):
                        m = int(cdist[lands, b, by, bx])
                        if m < 0:
                            continue
                        v = (m + 2) // 2 if kind == 0 else 1 + (m + 1) // 2
                        if v < out[f, j, iy, ix]:
                            out[f, j, iy, ix] = v
    return out


def double_exit_candidates_reference(walk: np.ndarray, exits: np.ndarray, cdist: np.ndarray,
                                     cx0: float, cy0: float, cside: float, x0: float,
                                     y0: float, side: float) -> np.ndarray:
    """Readable twin of :func:`double_exit_candidates`."""
    npts, fny, fnx = walk.shape
    out = np.full((2, npts, fny, fnx), EMPTY, dtype=np.int32)
    _, _, bny, bnx = cdist.shape
    for f, j, kind, b, dx, dy in exits:
        f, j, kind, b = int(f), int(j), int(kind), int(b)
        lands = 1 - f if kind == 0 else f
        for iy, ix in zip(*np.nonzero(walk[j]), strict=True):
            xlo, ylo = x0 + ix * side + dx, y0 + iy * side + dy
            for by in range(max(math.floor((ylo - cy0) / cside), 0),
                            min(math.floor((ylo + side - cy0) / cside), bny - 1) + 1):
                for bx in range(max(math.floor((xlo - cx0) / cside), 0),
                                min(math.floor((xlo + side - cx0) / cside), bnx - 1) + 1):
                    m = int(cdist[lands, b, by, bx])
                    if m >= 0:
                        v = math.ceil((m + 1) / 2) if kind == 0 else 1 + math.ceil(m / 2)
                        out[f, j, iy, ix] = min(out[f, j, iy, ix], v)
    return out.astype(np.int16)


@entry_kernel
def double_bfs(walk: np.ndarray, hz: np.ndarray, seeds: np.ndarray, rows: np.ndarray,
               starts: np.ndarray, mids: np.ndarray, mid_starts: np.ndarray, up: float,
               down: float, cand: np.ndarray, points: np.ndarray, sw: SwingRelax
               ) -> np.ndarray:
    """Breadth-first double steps to the goal cells or an exit, over reversed edges.

    Runs on copies padded by the longest offset (as
    :func:`~stairkit.planner.kernels.fine_field.fine_bfs`): -2 no footstep, -1 unreached.

    Args:
        walk: (npts, fny, fnx) bool footing of the fine field.
        hz: (fny, fnx) height of each fine cell [m].
        seeds: (fny, fnx) bool cells meeting the goal disc.
        rows: Reversed edges of :func:`double_edges`.
        starts: Their starts per (foot, point).
        mids: Intermediate footsteps of the rows (:func:`double_edges`).
        mid_starts: Their starts per row.
        up: Largest rise of a step [m] (tolerance included).
        down: Largest fall [m].
        cand: :func:`double_exit_candidates`.
        points: (npts,) the near point yaws [rad].
        sw: The swing test (:func:`swing_blocked`).

    Returns:
        (2, npts, fny, fnx) int16 double steps, -1 where unreached.
    """
    npts, fny, fnx = walk.shape
    pad = 1
    for r in range(rows.shape[0]):
        pad = max(pad, abs(rows[r, 1]) + 1, abs(rows[r, 2]) + 1)
    for r in range(mids.shape[0]):
        for c in range(1, 5):
            pad = max(pad, abs(mids[r, c]) + 1)
    wid = fnx + 2 * pad
    plane = (fny + 2 * pad) * wid
    state = np.full(2 * npts * plane, -2, dtype=np.int16)
    walkp = np.zeros(npts * plane, dtype=np.bool_)
    hzp = np.zeros(plane)
    for iy in range(fny):
        for ix in range(fnx):
            hzp[(iy + pad) * wid + ix + pad] = hz[iy, ix]
    queue = np.empty(2 * npts * fny * fnx, dtype=np.int64)
    for j in range(npts):
        for iy in range(fny):
            for ix in range(fnx):
                if walk[j, iy, ix]:
                    walkp[j * plane + (iy + pad) * wid + ix + pad] = True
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
            if state[k] == -1:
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
        src = (fj // npts) * npts  # the same foot, first point
        z2 = hzp[cell]
        bx = sw.x0 + (cell % wid - pad + 0.5) * sw.side
        by = sw.y0 + (cell // wid - pad + 0.5) * sw.side
        byaw = points[fj - src]
        for r in range(starts[fj], starts[fj + 1]):
            pcell = cell - deltas[r]
            q = (src + rows[r, 0]) * plane + pcell
            if state[q] != -1:
                continue
            z0 = hzp[pcell]
            ok = False
            for t in range(mid_starts[r], mid_starts[r + 1]):
                mid = mids[t, 0] * plane
                for mi in range(mids[t, 1], mids[t, 2] + 1):
                    for mj in range(mids[t, 3], mids[t, 4] + 1):
                        mc = pcell + mi * wid + mj
                        if not walkp[mid + mc]:
                            continue
                        z1 = hzp[mc]
                        if (z1 - z0 <= up and z0 - z1 <= down and z2 - z1 <= up
                                and z1 - z2 <= down):
                            ok = True
                            break
                    if ok:
                        break
                if ok:
                    break
            if not ok:
                continue
            ax = sw.x0 + (pcell % wid - pad + 0.5) * sw.side
            ay = sw.y0 + (pcell // wid - pad + 0.5) * sw.side
            if swing_blocked(sw, ax, ay, z0, points[rows[r, 0]], bx, by, z2, byaw):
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


def double_bfs_reference(walk: np.ndarray, hz: np.ndarray, seeds: np.ndarray, rows: np.ndarray,
                         starts: np.ndarray, mids: np.ndarray, mid_starts: np.ndarray,
                         up: float, down: float, cand: np.ndarray, points: np.ndarray,
                         sw: SwingRelax) -> np.ndarray:
    """Readable twin of :func:`double_bfs`: a label-correcting search, layer by layer."""
    npts, fny, fnx = walk.shape
    big = np.iinfo(np.int64).max
    best = np.where(cand < EMPTY, cand.astype(np.int64), big)
    best[:, ~walk] = big
    for f in range(2):
        best[f][walk & seeds[None]] = 0
    settled = np.zeros(best.shape, dtype=bool)

    def inside(iy: int, ix: int) -> bool:
        return 0 <= iy < fny and 0 <= ix < fnx

    while True:
        pending = best[~settled]
        if pending.size == 0 or pending.min() == big:
            break
        d = int(pending.min())
        layer = list(zip(*np.nonzero((best == d) & ~settled), strict=True))
        for f, j2, iy, ix in layer:
            settled[f, j2, iy, ix] = True
        for f, j2, iy, ix in layer:
            z2 = hz[iy, ix]
            for r in range(starts[f * npts + j2], starts[f * npts + j2 + 1]):
                j, di, dj = (int(v) for v in rows[r])
                jy, jx = iy - di, ix - dj
                if not inside(jy, jx) or not walk[j, jy, jx]:
                    continue
                z0 = hz[jy, jx]
                cells = [(my, mx) for j1, mi0, mi1, mj0, mj1 in mids[mid_starts[r]:
                                                                     mid_starts[r + 1]]
                         for my in range(jy + mi0, jy + mi1 + 1)
                         for mx in range(jx + mj0, jx + mj1 + 1)
                         if inside(my, mx) and walk[j1, my, mx]]
                if not any(hz[m] - z0 <= up and z0 - hz[m] <= down and z2 - hz[m] <= up
                           and hz[m] - z2 <= down for m in cells):
                    continue
                a = (sw.x0 + (jx + 0.5) * sw.side, sw.y0 + (jy + 0.5) * sw.side, z0,
                     float(points[j]))
                b = (sw.x0 + (ix + 0.5) * sw.side, sw.y0 + (iy + 0.5) * sw.side, z2,
                     float(points[j2]))
                if swing_blocked_reference(sw, a, b):
                    continue
                best[f, j, jy, jx] = min(best[f, j, jy, jx], d + 1)
    return np.where(best == big, -1, best).astype(np.int16)


def build_double_field(walk: np.ndarray, hz: np.ndarray, seeds: np.ndarray, fine: FineField,
                       prim_right: np.ndarray, prim_left: np.ndarray, stance_points: np.ndarray,
                       stance_dist: np.ndarray, stance_corner: tuple[float, float],
                       stance_side: float, up: float, down: float,
                       sw: SwingRelax = NO_SWING_TEST) -> FineField:
    """The double-step field on the fine field's cells, points and footing (module docstring).

    Args:
        walk: (npts, fny, fnx) bool footing of the fine field
            (:func:`~stairkit.planner.kernels.fine_footing.fine_walk`).
        hz: (fny, fnx) fine cell heights [m].
        seeds: (fny, fnx) bool fine cells meeting the goal disc.
        fine: The fine field (its cells, points and bins are this field's).
        prim_right: Catalogue for right support (n, 3) (dx [m], dy [m], dtheta [rad]).
        prim_left: Catalogue for left support (n, 3).
        stance_points: The stance field's point yaws [rad].
        stance_dist: The stance field's distances (2, nbins, bny, bnx).
        stance_corner: Corner (x, y) of its blocks [m].
        stance_side: Their side [m].
        up: Largest rise of a step [m] (tolerance included).
        down: Largest fall [m].
        sw: The conservative swing test (:func:`swing_relax`; default: none).
    """
    rows, starts, mids, mid_starts, exits = double_edges(fine.points, prim_right, prim_left,
                                                         fine.side, stance_points)
    cand = double_exit_candidates(walk, exits, stance_dist, float(stance_corner[0]),
                                  float(stance_corner[1]), float(stance_side), fine.x0,
                                  fine.y0, fine.side)
    dist = double_bfs(walk, hz, seeds, rows, starts, mids, mid_starts, float(up), float(down),
                      cand,
                      np.ascontiguousarray(fine.points, dtype=np.float64), sw)
    return FineField(dist=dist, x0=fine.x0, y0=fine.y0, side=fine.side, points=fine.points,
                     of_bin=fine.of_bin)
