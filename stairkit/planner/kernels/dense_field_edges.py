"""The edges of the dense stance field: the yaw grid, R2's turn rule and its block offsets.

:mod:`~stairkit.planner.kernels.dense_field` joins (foot f, yaw point a, block B) to
(1 - f, b, B') when some step R2 admits does: the turn ``b - a`` within R2's yaw bounds
(:func:`turn_sources`), and the landing offset in R2's rectangle (:func:`step_rectangle`)
turned by a from some point of B into B' (:func:`block_offsets`). Every bound is widened by
R2's tolerance and by :data:`EPS` (rounding), which only adds edges.
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.requirements import BOUND_TOL, LEFT

__all__ = ["EPS", "grid_yaws", "turn_sources", "step_rectangle", "block_offsets",
           "block_offsets_reference", "offset_table"]

#: Widening of the squares of the position rule and of the yaw rule [m, rad] (rounding).
EPS = 1e-9


def grid_yaws(quantum: float) -> np.ndarray:
    """The yaw grid: every ``round(wrap(yaw) / quantum) * quantum`` of a wrapped yaw [rad].

    Computed as the dense lattice's ``snap_pose`` computes them (an integer times the
    quantum), in increasing order; point ``i`` is ``(i - offset) * quantum``.
    """
    lo = int(round(-math.pi / quantum))
    hi = int(round((math.pi - 1e-12) / quantum))
    return np.array([float(i) * quantum for i in range(lo, hi + 1)], dtype=np.float64)


def _wrap(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def turn_sources(points: np.ndarray, r2: np.ndarray) -> np.ndarray:
    """Per support foot and landing yaw point, the support yaw points R2's turn admits.

    Args:
        points: The yaw points [rad] (:func:`grid_yaws`).
        r2: R2 bounds (dx-, dx+, dy-, dy+, dz-, dz+, dtheta-, dtheta+, ell).

    Returns:
        (2, npts, m) int64 source points of a support of foot f landing yaw point b
        (``[f, b]``), padded with -1.
    """
    lo = -float(r2[6]) - BOUND_TOL - EPS
    hi = float(r2[7]) + BOUND_TOL + EPS
    rows: list[list[list[int]]] = [[], []]
    for f in range(2):
        mirror = -1.0 if f == LEFT else 1.0
        for b in points:
            rows[f].append([a for a in range(len(points))
                            if lo <= mirror * _wrap(float(b) - float(points[a])) <= hi])
    m = max(len(r) for foot in rows for r in foot)
    out = np.full((2, len(points), m), -1, dtype=np.int64)
    for f in range(2):
        for b, r in enumerate(rows[f]):
            out[f, b, :len(r)] = r
    return out


def step_rectangle(r2: np.ndarray, foot: int) -> tuple[float, float, float, float]:
    """R2's landing offsets from a support of ``foot``, in its frame: (xlo, xhi, ylo, yhi) [m]."""
    tol = BOUND_TOL + EPS
    xlo, xhi = -float(r2[0]) - tol, float(r2[1]) + tol
    ylo, yhi = float(r2[8]) - float(r2[2]) - tol, float(r2[8]) + float(r2[3]) + tol
    if foot == LEFT:  # the right foot lands to the left support's right
        ylo, yhi = -yhi, -ylo
    return xlo, xhi, ylo, yhi


def block_offsets(rect: tuple[float, float, float, float], yaw: float,
                  side: float) -> np.ndarray:
    """Block offsets (di, dj) (rows, columns) a landing offset in ``rect`` turned by ``yaw`` meets.

    An offset is kept when the turned rectangle meets the square
    ``[(dj - 1) side, (dj + 1) side] x [(di - 1) side, (di + 1) side]`` (every difference of
    a point of a block and a point of the block (di, dj) away) widened by :data:`EPS`:
    a separating-axis test (the square's axes and the rectangle's), over every candidate
    offset at once (:func:`block_offsets_reference` tests them one by one).

    Returns:
        (m, 2) int64 offsets, rows di then columns dj in increasing order.
    """
    xlo, xhi, ylo, yhi = rect
    c, s = math.cos(yaw), math.sin(yaw)
    corners = np.array([[c * x - s * y, s * x + c * y] for x in (xlo, xhi) for y in (ylo, yhi)])
    n = int(math.ceil(np.abs(corners).max() / side)) + 2
    di, dj = (a.ravel() for a in np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1),
                                             indexing="ij"))
    sq_x = np.stack([(dj - 1) * side - EPS, (dj + 1) * side + EPS])  # (2, M) lo, hi
    sq_y = np.stack([(di - 1) * side - EPS, (di + 1) * side + EPS])
    meets = ((corners[:, 0].max() >= sq_x[0]) & (corners[:, 0].min() <= sq_x[1])
             & (corners[:, 1].max() >= sq_y[0]) & (corners[:, 1].min() <= sq_y[1]))
    # the square's four corners (x, y) for x in sq_x for y in sq_y, projected on the
    # rectangle's axes (c, s) and (-s, c)
    xs = sq_x[[0, 0, 1, 1]]
    ys = sq_y[[0, 1, 0, 1]]
    for (ax, ay), lo, hi in (((c, s), xlo, xhi), ((-s, c), ylo, yhi)):
        proj = xs * ax + ys * ay
        meets &= (proj.max(axis=0) >= lo) & (proj.min(axis=0) <= hi)
    return np.stack([di[meets], dj[meets]], axis=1).astype(np.int64).reshape(-1, 2)


def block_offsets_reference(rect: tuple[float, float, float, float], yaw: float,
                  side: float) -> np.ndarray:
    """:func:`block_offsets` cell by cell, as first written (the readable twin of the tests).

    An offset is kept when the turned rectangle meets the square
    ``[(dj - 1) side, (dj + 1) side] x [(di - 1) side, (di + 1) side]`` (every difference of
    a point of a block and a point of the block (di, dj) away) widened by :data:`EPS`:
    a separating-axis test (the square's axes and the rectangle's).

    Returns:
        (m, 2) int64 offsets.
    """
    xlo, xhi, ylo, yhi = rect
    c, s = math.cos(yaw), math.sin(yaw)
    corners = np.array([[c * x - s * y, s * x + c * y] for x in (xlo, xhi) for y in (ylo, yhi)])
    n = int(math.ceil(np.abs(corners).max() / side)) + 2
    out = []
    for di in range(-n, n + 1):
        for dj in range(-n, n + 1):
            sq_x = ((dj - 1) * side - EPS, (dj + 1) * side + EPS)
            sq_y = ((di - 1) * side - EPS, (di + 1) * side + EPS)
            if corners[:, 0].max() < sq_x[0] or corners[:, 0].min() > sq_x[1]:
                continue
            if corners[:, 1].max() < sq_y[0] or corners[:, 1].min() > sq_y[1]:
                continue
            square = np.array([[x, y] for x in sq_x for y in sq_y])
            apart = False
            for ax, (lo, hi) in (((c, s), (xlo, xhi)), ((-s, c), (ylo, yhi))):
                proj = square @ np.array(ax)
                if proj.max() < lo or proj.min() > hi:
                    apart = True
                    break
            if not apart:
                out.append((di, dj))
    return np.array(out, dtype=np.int64).reshape(-1, 2)


def offset_table(points: np.ndarray, r2: np.ndarray, side: float
                 ) -> tuple[np.ndarray, np.ndarray]:
    """:func:`block_offsets` of every (support foot, yaw point): (rows, starts).

    Returns:
        rows (m, 2) int64 offsets; those of (f, a) are
        ``rows[starts[f * npts + a] : starts[f * npts + a + 1]]``. The table depends on
        the robot's bounds only, so it is kept per (points, bounds, side) for the process
        (the plan refinement builds a tube's fields on every run; not to be written to).
    """
    key = (np.asarray(points, dtype=np.float64).tobytes(),
           np.asarray(r2, dtype=np.float64).tobytes(), float(side))
    held = _TABLES.get(key)
    if held is None:
        held = _TABLES[key] = _offset_table(points, r2, side)
    return held


_TABLES: dict[tuple[bytes, bytes, float], tuple[np.ndarray, np.ndarray]] = {}


def _offset_table(points: np.ndarray, r2: np.ndarray, side: float
                  ) -> tuple[np.ndarray, np.ndarray]:
    chunks = [block_offsets(step_rectangle(r2, f), float(a), side) for f in range(2)
              for a in points]
    starts = np.zeros(len(chunks) + 1, dtype=np.int64)
    starts[1:] = np.cumsum([len(c) for c in chunks])
    return np.ascontiguousarray(np.concatenate(chunks)), starts
