"""Which map cells every sole of a yaw arc meets, for a centre anywhere in a cell or sub-cell.

R1 asks every cell overlapping the enlarged sole (half length ``l``, half width ``w``) to
have the footstep's height. A sole of yaw within ``delta`` of ``psi`` whose centre lies
within ``e`` of a point contains the convex polygon :func:`sole_polygon` (in the frame
turned by ``psi`` at that point: ``|t| + |u| sin(delta) < l - e``, ``|t| sin(delta) + |u| <
w - e``); every map cell meeting that polygon (:func:`polygon_cells`, exactly, by
separating axes) is overlapped by each such sole. :func:`sub_cell_offsets` lists those
cells per yaw bin for a centre anywhere in a cell and, beyond them, for a centre in each
sub-cell: the footing tables of the R2 reachability field
(:mod:`~stairkit.planner.kernels.r2_field`).
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.yaw_bins import YawBins, bin_arc

__all__ = ["sole_polygon", "polygon_cells", "sub_cell_offsets", "farthest_first"]


def sole_polygon(half_length: float, half_width: float, e: float, delta: float
                 ) -> np.ndarray:
    """Points strictly inside every sole of yaw within ``delta`` of 0 centred within ``e``.

    The convex polygon ``|t| + |u| sin(delta) < l - e``, ``|t| sin(delta) + |u| < w - e``
    (sole frame, the middle yaw's), by clipping a square with those eight half-planes.

    Returns:
        (k, 2) vertices (t, u) in order [m]; empty when nothing is inside.
    """
    sd = math.sin(min(delta, 0.5 * math.pi))
    lim = half_length + half_width
    poly = [(-lim, -lim), (lim, -lim), (lim, lim), (-lim, lim)]
    planes = [(a, b, half_length - e) for a in (1.0, -1.0) for b in (sd, -sd)]
    planes += [(a, b, half_width - e) for a in (sd, -sd) for b in (1.0, -1.0)]
    for a, b, c in planes:  # keep a t + b u <= c
        out: list[tuple[float, float]] = []
        for k, p in enumerate(poly):
            q = poly[(k + 1) % len(poly)]
            fp, fq = a * p[0] + b * p[1] - c, a * q[0] + b * q[1] - c
            if fp <= 0.0:
                out.append(p)
            if (fp < 0.0) != (fq < 0.0) and fp != fq:
                r = fp / (fp - fq)
                out.append((p[0] + r * (q[0] - p[0]), p[1] + r * (q[1] - p[1])))
        poly = out
        if not poly:
            return np.zeros((0, 2))
    return np.array(poly, dtype=np.float64)


def polygon_cells(poly: np.ndarray, cx: float, cy: float, res: float) -> np.ndarray:
    """The cells (di, dj) whose open square meets the open polygon, row by row (numpy).

    The polygon (k, 2) [m] is placed at (cx, cy) from the corner of cell (0, 0); a cell
    within 1e-9 m of only touching it is left out (fewer cells: a weaker, sound test).
    Separating axes: the two of the squares, then each edge normal of the polygon.

    Returns:
        (n, 2) int64 rows (di, dj), in increasing di, then dj.
    """
    k = poly.shape[0]
    if k == 0:
        return np.zeros((0, 2), dtype=np.int64)
    xs = poly[:, 0] + cx
    ys = poly[:, 1] + cy
    tol = 1e-9
    i = np.arange(math.floor(ys.min() / res), math.floor(ys.max() / res) + 1)[:, None]
    j = np.arange(math.floor(xs.min() / res), math.floor(xs.max() / res) + 1)[None, :]
    x0, x1, y0, y1 = j * res, (j + 1) * res, i * res, (i + 1) * res
    meets = ~((xs.max() <= x0 + tol) | (xs.min() >= x1 - tol))
    meets = meets & ~((ys.max() <= y0 + tol) | (ys.min() >= y1 - tol))
    for v in range(k):
        w = (v + 1) % k
        nx_, ny_ = ys[w] - ys[v], xs[v] - xs[w]  # an edge normal
        d = nx_ * xs + ny_ * ys
        lo, hi = float(d.min()), float(d.max())
        corners = [nx_ * qx + ny_ * qy for qx, qy in ((x0, y0), (x1, y0), (x0, y1), (x1, y1))]
        clo = np.minimum(np.minimum(corners[0], corners[1]), np.minimum(corners[2], corners[3]))
        chi = np.maximum(np.maximum(corners[0], corners[1]), np.maximum(corners[2], corners[3]))
        scale = math.hypot(nx_, ny_)
        meets = meets & ~((hi <= clo + tol * scale) | (chi <= lo + tol * scale))
    di, dj = np.nonzero(meets)
    return np.stack([i[di, 0], j[0, dj]], axis=1).astype(np.int64)


def sub_cell_offsets(bins: YawBins, res: float, m: int, half_length: float,
                     half_width: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Map-cell offsets whose height R1 asks of every sole of a bin centred in a cell or sub-cell.

    For a bin of middle yaw ``psi`` and half arc ``delta``, the cells meeting
    :func:`sole_polygon` (``e``: the half diagonal of the cell, or of the sub-cell),
    turned by ``psi`` and placed at the centre of the cell or sub-cell
    (:func:`polygon_cells`).

    Args:
        bins: The yaw bins.
        res: Cell side [m].
        m: Sub-cells per cell side.
        half_length: Half length of the enlarged footprint [m].
        half_width: Half width of the enlarged footprint [m].

    Returns:
        (cell_off, cell_start, sub_off, sub_start): rows (di, dj) int64 from the centre's
        cell. Those of bin b for a centre anywhere in the cell are
        ``cell_off[cell_start[b]:cell_start[b + 1]]`` (farthest first); those a centre in
        sub-cell (si, sj) adds are ``sub_off[sub_start[q]:sub_start[q + 1]]``,
        ``q = (b * m + si) * m + sj``.
    """
    sub = res / m
    cell_rows, sub_rows = [], []
    for b in range(bins.n_bins):
        start, length = bin_arc(bins, b)
        c, s = math.cos(start + 0.5 * length), math.sin(start + 0.5 * length)
        turn = np.array([[c, -s], [s, c]])
        whole_poly = sole_polygon(half_length, half_width, res / math.sqrt(2.0) + 1e-9,
                                  0.5 * length) @ turn.T
        part_poly = sole_polygon(half_length, half_width, sub / math.sqrt(2.0) + 1e-9,
                                 0.5 * length) @ turn.T
        whole = farthest_first(polygon_cells(whole_poly, 0.5 * res, 0.5 * res, res))
        cell_rows.append(whole)
        seen = set(map(tuple, whole.tolist()))
        for si in range(m):
            for sj in range(m):
                cells = polygon_cells(part_poly, (sj + 0.5) * sub, (si + 0.5) * sub, res)
                extra = [r for r in cells.tolist() if tuple(r) not in seen]
                sub_rows.append(farthest_first(np.array(extra, dtype=np.int64).reshape(-1, 2)))
    out = []
    for rows in (cell_rows, sub_rows):
        starts = np.zeros(len(rows) + 1, dtype=np.int64)
        starts[1:] = np.cumsum([len(r) for r in rows])
        out += [np.concatenate(rows).astype(np.int64).reshape(-1, 2), starts]
    return out[0], out[1], out[2], out[3]


def farthest_first(rows: np.ndarray) -> np.ndarray:
    """Rows (di, dj) farthest from (0, 0) first: a sole over an edge fails on its first rows."""
    return rows[np.argsort(-(rows[:, 0] ** 2 + rows[:, 1] ** 2), kind="stable")]
