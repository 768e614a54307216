"""Double-step edges: two composed catalogue primitives of one foot, by fine-cell offset.

The edge table of the double-step field (:mod:`~stairkit.planner.kernels.fine_double`):
for each target (foot, near point yaw), the source point yaws and fine-cell offsets that a
primitive of the foot's support catalogue followed by one of the other foot's reaches,
the cells where the intermediate footstep may lie, and the exits (pairs whose
intermediate or final yaw leaves the near points). Built once per problem in Python.
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.yaw_bins import TOL, bin_of

__all__ = ["double_edges"]


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def _near(points: np.ndarray, yaw: float) -> int:
    for k in range(points.shape[0]):
        if abs(_wrap(yaw - float(points[k]))) <= TOL:
            return k
    return -1


def _span(v: float, side: float) -> tuple[int, int]:
    """First and last cell offsets that the closed square of a cell meets when moved by v."""
    return math.floor(v / side), math.ceil((side + v) / side) - 1


def double_edges(points: np.ndarray, prim_right: np.ndarray, prim_left: np.ndarray,
                 side: float, coarse_points: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Reversed double-step edges by target (foot, point), their intermediates, and the exits.

    Returns:
        (rows, starts, mids, mid_starts, exits): rows (g, 3) int64 (source point j, di, dj),
        the rows of target (f, j2) being ``rows[starts[f npts + j2] : starts[f npts + j2 +
        1]]``; the intermediate footsteps of row r ``mids[mid_starts[r] : mid_starts[r +
        1]]``, (k, 5) int64 (point j1, mi0, mi1, mj0, mj1: the cells of the source cell plus
        [mi0, mi1] x [mj0, mj1]; one of them must hold the footstep); exits (e, 6) float64
        (foot f, source point j, kind (0: the intermediate yaw leaves, 1: the final one),
        stance-field bin of that yaw, dx, dy [m] of that footstep from the source).
    """
    n = points.shape[0]
    found: dict[tuple[int, int, int, int], set[tuple[int, int, int, int, int]]] = {}
    exits = []
    for foot, first, second in ((1, prim_right, prim_left), (0, prim_left, prim_right)):
        for j in range(n):
            c, s = math.cos(points[j]), math.sin(points[j])
            for dx, dy, dth in first:
                vx, vy = c * dx - s * dy, s * dx + c * dy
                yaw1 = float(points[j]) + float(dth)
                j1 = _near(points, yaw1)
                if j1 < 0:
                    exits.append((foot, j, 0, int(bin_of(coarse_points, yaw1)), vx, vy))
                    continue
                mid = (j1, *_span(vy, side), *_span(vx, side))
                c1, s1 = math.cos(points[j1]), math.sin(points[j1])
                for ex, ey, eth in second:
                    wx, wy = vx + c1 * ex - s1 * ey, vy + s1 * ex + c1 * ey
                    yaw2 = float(points[j1]) + float(eth)
                    j2 = _near(points, yaw2)
                    if j2 < 0:
                        exits.append((foot, j, 1, int(bin_of(coarse_points, yaw2)), wx, wy))
                        continue
                    i0, i1 = _span(wy, side)
                    k0, k1 = _span(wx, side)
                    for di in range(i0, i1 + 1):
                        for dj in range(k0, k1 + 1):
                            found.setdefault((foot * n + j2, j, di, dj), set()).add(mid)
    keys = sorted(found)
    rows = np.array([k[1:] for k in keys], dtype=np.int64).reshape(-1, 3)
    target = np.array([k[0] for k in keys], dtype=np.int64)
    starts = np.searchsorted(target, np.arange(2 * n + 1)).astype(np.int64)
    groups = [sorted(found[k]) for k in keys]
    mid_starts = np.concatenate([[0], np.cumsum([len(g) for g in groups])]).astype(np.int64)
    mids = np.array([m for g in groups for m in g], dtype=np.int64).reshape(-1, 5)
    out = np.array(exits, dtype=np.float64).reshape(-1, 6)
    return rows, starts, mids, mid_starts, out
