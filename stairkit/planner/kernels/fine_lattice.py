"""Fine stance field's lattice: the headings it keeps, its relaxed edges, its exits.

Items 1 and 2 of :mod:`~stairkit.planner.kernels.fine_field`. :func:`near_points` picks the
point yaws reached from the start yaw by at most ``depth`` catalogue turns;
:func:`fine_edges` turns each primitive into the fine-cell offsets it can reach from a
cell at each point yaw (a state holds every point of its cell, so a primitive reaches
every cell meeting the cell plus its turned displacement), and lists the primitives whose
turned yaw leaves the near headings; :func:`exit_candidates` gives, for those, one plus
the stance field's bound where the footstep lands. Each kernel has a readable twin
(``*_reference``) used by tests.
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.jit import entry_kernel
from stairkit.planner.kernels.yaw_bins import TOL, YawBins, bin_of, bin_of_reference

__all__ = ["EMPTY", "near_points", "fine_edges", "exit_candidates", "exit_candidates_reference"]

#: No candidate / unreached in the int16 arrays of :func:`exit_candidates`.
EMPTY = 32767


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def near_points(turns: np.ndarray, ref: float, depth: int, bins: YawBins
                ) -> tuple[np.ndarray, np.ndarray]:
    """Point yaws within ``depth`` turns of ``ref``, and each stance-field bin's near point.

    Args:
        turns: The catalogue's yaw changes [rad].
        ref: The start yaw [rad].
        depth: Most turns.
        bins: The stance field's bins (its points hold these yaws).

    Returns:
        (points, of_bin): sorted (npts,) yaws taken from ``bins.points``, and (nbins,) int64.
    """
    distinct = sorted({round(float(t), 12) for t in turns})
    found = [_wrap(ref)]
    frontier = list(found)
    for _ in range(depth):
        nxt = []
        for y in frontier:
            for t in distinct:
                z = _wrap(y + t)
                if all(abs(_wrap(z - p)) > TOL for p in found):
                    found.append(z)
                    nxt.append(z)
        frontier = nxt
    chosen = sorted(b for b in {bin_of_reference(bins, y) for y in found} if b % 2 == 0)
    points = np.array([bins.points[b // 2] for b in chosen], dtype=np.float64)
    of_bin = np.full(bins.n_bins, -1, dtype=np.int64)
    for j, b in enumerate(chosen):
        of_bin[b] = j
    return points, of_bin


def fine_edges(points: np.ndarray, prim_right: np.ndarray, prim_left: np.ndarray, side: float,
               coarse_points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Reversed edges by target (foot, point), and the exits.

    A state (f, j, C) precedes (1 - f, j', C + (di, dj)) when a primitive of foot f's
    support catalogue turns point j onto point j' and its displacement, turned by point j,
    moves the cell's closed square onto a square meeting cell C + (di, dj).

    Returns:
        (rows, starts, exits): rows (m, 3) int64 (source point, di, dj), the rows of target
        (f', j') being ``rows[starts[f' npts + j'] : starts[f' npts + j' + 1]]``; exits
        (e, 5) float64 (foot, point, stance-field bin of the turned yaw, dx, dy [m]).
    """
    n = points.shape[0]
    found, exits = [], []
    for foot, prims in ((1, prim_right), (0, prim_left)):
        for j in range(n):
            c, s = math.cos(points[j]), math.sin(points[j])
            for dx, dy, dth in prims:
                vx, vy = c * dx - s * dy, s * dx + c * dy
                turned = float(points[j]) + float(dth)
                to = [k for k in range(n) if abs(_wrap(turned - points[k])) <= TOL]
                if not to:
                    exits.append((foot, j, int(bin_of(coarse_points, turned)), vx, vy))
                    continue
                for di in range(math.floor(vy / side), math.ceil((side + vy) / side)):
                    for dj in range(math.floor(vx / side), math.ceil((side + vx) / side)):
                        found.append(((1 - foot) * n + to[0], j, di, dj))
    table = (np.unique(np.array(found, dtype=np.int64), axis=0) if found
             else np.zeros((0, 4), dtype=np.int64))
    starts = np.searchsorted(table[:, 0], np.arange(2 * n + 1)).astype(np.int64)
    out = np.array(exits, dtype=np.float64).reshape(-1, 5)
    return np.ascontiguousarray(table[:, 1:]), starts, out


@entry_kernel
def exit_candidates(walk: np.ndarray, exits: np.ndarray, cdist: np.ndarray, cx0: float,
                    cy0: float, cside: float, x0: float, y0: float, side: float) -> np.ndarray:
    """(2, npts, fny, fnx) int16: one plus the stance field's bound after an exit (EMPTY: none).

    Args:
        walk: :func:`fine_walk`.
        exits: Exits of :func:`fine_edges`.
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
        b = int(exits[r, 2])
        for iy in range(fny):
            ylo = y0 + iy * side + exits[r, 4]
            r0 = max(int(math.floor((ylo - cy0) / cside)), 0)
            r1 = min(int(math.floor((ylo + side - cy0) / cside)), bny - 1)
            for ix in range(fnx):
                if not walk[j, iy, ix]:
                    continue
                xlo = x0 + ix * side + exits[r, 3]
                c0 = max(int(math.floor((xlo - cx0) / cside)), 0)
                c1 = min(int(math.floor((xlo + side - cx0) / cside)), bnx - 1)
                for by in range(r0, r1 + 1):
                    for bx in range(c0, c1 + 1):
                        v = cdist[1 - f, b, by, bx]
                        if v >= 0 and v + 1 < out[f, j, iy, ix]:
                            out[f, j, iy, ix] = v + 1
    return out


def exit_candidates_reference(walk: np.ndarray, exits: np.ndarray, cdist: np.ndarray,
                              cx0: float, cy0: float, cside: float, x0: float, y0: float,
                              side: float) -> np.ndarray:
    """Readable twin of :func:`exit_candidates`."""
    npts, fny, fnx = walk.shape
    out = np.full((2, npts, fny, fnx), EMPTY, dtype=np.int32)
    _, _, bny, bnx = cdist.shape
    for f, j, b, dx, dy in exits:
        f, j, b = int(f), int(j), int(b)
        for iy, ix in zip(*np.nonzero(walk[j]), strict=True):
            xlo, ylo = x0 + ix * side + dx, y0 + iy * side + dy
            for by in range(max(math.floor((ylo - cy0) / cside), 0),
                            min(math.floor((ylo + side - cy0) / cside), bny - 1) + 1):
                for bx in range(max(math.floor((xlo - cx0) / cside), 0),
                                min(math.floor((xlo + side - cx0) / cside), bnx - 1) + 1):
                    v = int(cdist[1 - f, b, by, bx])
                    if v >= 0:
                        out[f, j, iy, ix] = min(out[f, j, iy, ix], v + 1)
    return out.astype(np.int16)
