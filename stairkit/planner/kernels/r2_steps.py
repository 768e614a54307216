"""Where one R2 step can go from a cell: the step tables of the R2 reachability field.

R2 (eqs. (1)-(3)) places a footstep at ``(dx, +-dy)`` in the support's frame, ``dx`` in
``[-dx_minus, dx_plus]``, ``|dy|`` in ``[ell - dy_minus, ell + dy_plus]`` (the foot dropped:
both mirrorings), turned by at most ``max(dtheta_minus, dtheta_plus)``. For a support yaw in
a bin (:func:`uniform_bins`), the box is turned by :data:`ARC_SAMPLES` yaws of the bin's arc
and grown by the farthest a point of it moves between two samples (:func:`step_boxes`), so
that it covers every yaw of the arc; :func:`step_window` lists the cell offsets those boxes
reach from anywhere in a cell, :func:`turn_images` the bins the new footstep's yaw can be in.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from stairkit.planner.kernels.jit import inner_kernel
from stairkit.planner.kernels.yaw_bins import YawBins, bin_arc

__all__ = ["N_POINTS", "ARC_SAMPLES", "uniform_bins", "step_boxes", "sat", "sat_many",
           "step_window", "cell_offsets", "turn_images"]

#: Point yaws of the bins (as many gaps between them) [count].
N_POINTS = 64
#: Yaws sampled on a gap bin's arc (its ends included) [count].
ARC_SAMPLES = 9
_TOL = 1e-9  # R2's bound tolerance (BOUND_TOL)


def uniform_bins(n_points: int = N_POINTS) -> YawBins:
    """``n_points`` equally spaced point yaws in [-pi, pi) and the gaps between them."""
    points = -math.pi + 2.0 * math.pi * np.arange(n_points) / n_points
    return YawBins(points=points.astype(np.float64), n_bins=2 * n_points)


def step_boxes(bins: YawBins, r2: np.ndarray, samples: int = ARC_SAMPLES
               ) -> tuple[np.ndarray, np.ndarray]:
    """Sampled yaws of each bin and the step box (part 3 of the module docstring).

    Args:
        bins: The yaw bins.
        r2: R2 bounds (dx-, dx+, dy-, dy+, dz-, dz+, dtheta-, dtheta+, ell).
        samples: Yaws per gap bin (ends included; a point bin has one).

    Returns:
        (obb, box): (nbins, samples, 4) cos, sin, margin [m], in-use flag; (4,) forward
        centre, lateral centre, forward and lateral half extents [m].
    """
    dxm, dxp, dym, dyp, ell = float(r2[0]), float(r2[1]), float(r2[2]), float(r2[3]), float(r2[8])
    box = np.array([0.5 * (dxp - dxm), ell + 0.5 * (dyp - dym), 0.5 * (dxp + dxm) + _TOL,
                    0.5 * (dyp + dym) + _TOL])
    reach = math.hypot(max(dxm, dxp) + _TOL, ell + dyp + _TOL)
    obb = np.zeros((bins.n_bins, samples, 4))
    for b in range(bins.n_bins):
        start, length = bin_arc(bins, b)
        if length == 0.0:
            obb[b, 0] = (math.cos(start), math.sin(start), 1e-9, 1.0)
            continue
        yaws = start + length * np.linspace(0.0, 1.0, samples)
        half = 0.5 * length / (samples - 1)
        margin = 2.0 * reach * math.sin(0.5 * half) + 1e-9  # chord of the half spacing
        obb[b, :, 0], obb[b, :, 1] = np.cos(yaws), np.sin(yaws)
        obb[b, :, 2], obb[b, :, 3] = margin, 1.0
    return obb, box


def _sat(ax0: float, ax1: float, ay0: float, ay1: float, cx: float, cy: float, c: float,
         s: float, hx: float, hy: float) -> bool:
    """Whether an axis-aligned box meets a turned one (separating axes, closed sets).

    The first box is [ax0, ax1] x [ay0, ay1] [m]; the second has centre (cx, cy), axes
    (c, s) and (-s, c) and half extents (hx, hy) [m].
    """
    ahx, ahy = 0.5 * (ax1 - ax0), 0.5 * (ay1 - ay0)
    dx, dy = cx - 0.5 * (ax0 + ax1), cy - 0.5 * (ay0 + ay1)
    ac, as_ = abs(c), abs(s)
    if abs(dx) > ahx + hx * ac + hy * as_ + _TOL:
        return False
    if abs(dy) > ahy + hx * as_ + hy * ac + _TOL:
        return False
    if abs(dx * c + dy * s) > hx + ahx * ac + ahy * as_ + _TOL:
        return False
    return abs(-dx * s + dy * c) <= hy + ahx * as_ + ahy * ac + _TOL


sat = inner_kernel(_sat)


def sat_many(ax0: Any, ax1: Any, ay0: Any, ay1: Any, cx: Any, cy: Any, c: Any, s: Any,
             hx: Any, hy: Any) -> np.ndarray:
    """:func:`_sat` of numpy arrays (broadcast), the same arithmetic in the same order."""
    ahx, ahy = 0.5 * (ax1 - ax0), 0.5 * (ay1 - ay0)
    dx, dy = cx - 0.5 * (ax0 + ax1), cy - 0.5 * (ay0 + ay1)
    ac, as_ = np.abs(c), np.abs(s)
    ok = np.abs(dx) <= ahx + hx * ac + hy * as_ + _TOL
    ok = ok & (np.abs(dy) <= ahy + hx * as_ + hy * ac + _TOL)
    ok = ok & (np.abs(dx * c + dy * s) <= hx + ahx * ac + ahy * as_ + _TOL)
    ok = ok & (np.abs(-dx * s + dy * c) <= hy + ahx * as_ + ahy * ac + _TOL)
    return np.asarray(ok)


def step_window(obb: np.ndarray, box: np.ndarray, res: float, n: int) -> np.ndarray:
    """(nbins, 2n+1, 2n+1) bool: offset (di, dj) = (i - n, j - n) is one of the bin's.

    Cell c is an offset of bin b when the box of differences of two whole cells,
    ``[dj res - res, dj res + res] x [di res - res, di res + res]``, meets one of the
    bin's grown step boxes (either lateral side). Numpy, every offset at once.
    """
    nb = obb.shape[0]
    out = np.zeros((nb, 2 * n + 1, 2 * n + 1), dtype=np.bool_)
    y = ((np.arange(2 * n + 1) - n) * res)[:, None]
    x = ((np.arange(2 * n + 1) - n) * res)[None, :]
    for b in range(nb):
        for k in range(obb.shape[1]):
            if obb[b, k, 3] == 0.0:
                break
            c, s = float(obb[b, k, 0]), float(obb[b, k, 1])
            hx, hy = box[2] + obb[b, k, 2], box[3] + obb[b, k, 2]
            for sign in (1.0, -1.0):
                ly = sign * box[1]
                out[b] |= sat_many(x - res, x + res, y - res, y + res, c * box[0] - s * ly,
                                   s * box[0] + c * ly, c, s, hx, hy)
    return out


def cell_offsets(obb: np.ndarray, box: np.ndarray, res: float
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Cell offsets (di, dj) a step of each bin can make from anywhere in a cell.

    Returns:
        (off, starts, union, hold, hold_start): (D, 2) int64 rows bin by bin
        (:func:`step_window`), their starts per bin, the union of all bins' rows (E, 2),
        the bins holding each row of the union, row by row, and their starts.
    """
    reach = math.hypot(abs(box[0]) + box[2], box[1] + box[3]) + float(obb[:, :, 2].max())
    n = int(math.ceil(reach / res)) + 2
    window = step_window(obb, box, res, n).reshape(obb.shape[0], -1)
    di, dj = np.divmod(np.arange(window.shape[1]), 2 * n + 1)
    di, dj = di - n, dj - n
    rows = [np.stack([di[w], dj[w]], axis=1) for w in window]
    starts = np.zeros(len(rows) + 1, dtype=np.int64)
    starts[1:] = np.cumsum([len(r) for r in rows])
    used = window.any(axis=0)
    union = np.stack([di[used], dj[used]], axis=1).astype(np.int64)
    row, hold = np.nonzero(window[:, used].T)  # row-major: bins of row 0, then row 1, ...
    hold_start = np.searchsorted(row, np.arange(int(used.sum()) + 1)).astype(np.int64)
    return (np.concatenate(rows).astype(np.int64), starts, union, hold.astype(np.int64),
            hold_start)


def turn_images(bins: YawBins, turn: float) -> tuple[np.ndarray, np.ndarray]:
    """Bins a footstep placed from a support of each bin can have (turns up to ``turn``).

    Bin b' is an image of b when its arc meets b's arc widened by ``turn`` [rad] on both
    sides (closed, with a tolerance: only more images).

    Returns:
        (img, starts): target bins, bin by bin, and their starts.
    """
    two_pi = 2.0 * math.pi
    arcs = [bin_arc(bins, b) for b in range(bins.n_bins)]
    rows = []
    for start, length in arcs:
        a = start - turn - 1e-7
        span = length + 2.0 * turn + 2e-7
        out = [j for j, (s, ln) in enumerate(arcs)
               if (s - a) % two_pi <= span or (a - s) % two_pi <= ln]
        rows.append(out)
    starts = np.zeros(len(rows) + 1, dtype=np.int64)
    starts[1:] = np.cumsum([len(r) for r in rows])
    return np.array([j for r in rows for j in r], dtype=np.int64), starts
