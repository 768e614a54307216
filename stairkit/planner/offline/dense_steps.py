"""The R2-dense step set and its per-candidate tests, shared by the stance search and the optimal.

:func:`dense_primitives` is the step set: the catalogue followed by a regular grid over
R2's admissible steps (``dx`` in [-dx_minus, dx_plus], the lateral offset in
[ell - dy_minus, ell + dy_plus], the turn in [-dtheta_minus, dtheta_plus]; every one
satisfies eqs. (1) and (3), as RRT*'s choose-parent and rewire joins do).
:func:`footstep_fits` is R1 of a footstep (with the quick rejection
:func:`~stairkit.planner.kernels.adjust.sole_may_fit` first), :func:`place_footstep` the
same with the loop's footstep adjustment when R1 fails (:func:`~stairkit.planner.kernels.
adjust.adjust_footstep`), :func:`dense_candidate` the footstep a step places from a support
and :func:`step_test` R2 and R3 of the step (the loop's ``step_apex``). The stance search
(:mod:`~stairkit.planner.offline.stance_search`) and the optimal planner's dense lattice
(:mod:`~stairkit.planner.offline.optimal_dense_kernel`) expand with these kernels, so a
footstep either search places passes the same tests.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from stairkit.planner.kernels.adjust import adjust_footstep, sole_may_fit
from stairkit.planner.kernels.dense_field_edges import EPS, grid_yaws, step_rectangle
from stairkit.planner.kernels.dense_field_points import point_offsets
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.requirements import BOUND_TOL, LEFT, apply_primitive, r1_footstep_ok
from stairkit.planner.kernels.tree_edit import step_apex

__all__ = ["DENSE_GRID", "dense_primitives", "grid_steps", "root_steps", "r2_reach",
           "r2_double_reach", "footstep_fits",
           "place_footstep", "dense_candidate", "step_test"]

#: Points of the R2 grid of :func:`dense_primitives`: dx, lateral offset, turn.
DENSE_GRID = (5, 3, 5)
_EDGE = 1e-3  # the R2 grid stays this far inside the bounds [m, rad]


def dense_primitives(catalogue: np.ndarray, r2: np.ndarray, right: bool,
                     grid: tuple[int, int, int] = DENSE_GRID) -> np.ndarray:
    """The catalogue followed by a regular grid over R2's admissible steps.

    Args:
        catalogue: (n, 3) the support foot's primitives (dx, dy, dtheta).
        r2: R2 bounds (dx-, dx+, dy-, dy+, dz-, dz+, dtheta-, dtheta+, ell).
        right: True for a right support (the swing foot lands to its left, dy > 0).
        grid: Points in dx, in the lateral offset and in the turn.

    Returns:
        (n + nx ny nt, 3): the grid keeps :data:`_EDGE` inside every bound; for a left
        support the lateral offset and the turn are mirrored, as for the catalogue.
    """
    nx, ny, nt = grid
    xs = np.linspace(-r2[0] + _EDGE, r2[1] - _EDGE, nx)
    ys = np.linspace(r2[8] - r2[2] + _EDGE, r2[8] + r2[3] - _EDGE, ny)
    ts = np.linspace(-r2[6] + _EDGE, r2[7] - _EDGE, nt)
    rows = np.array([(x, y, t) for x in xs for y in ys for t in ts]).reshape(-1, 3)
    if not right:
        rows = rows * np.array([1.0, -1.0, -1.0])
    return np.ascontiguousarray(np.vstack([np.asarray(catalogue, float).reshape(-1, 3), rows]))


def _turns(r2: np.ndarray, foot: int, yaw: float, quantum: float) -> list[float]:
    """The turns [rad] from ``yaw`` to the yaw points R2's turn bounds admit after ``foot``."""
    lo, hi = -float(r2[6]) - BOUND_TOL - EPS, float(r2[7]) + BOUND_TOL + EPS
    mirror = -1.0 if foot == LEFT else 1.0
    turns = [_wrap(float(b) - yaw) for b in grid_yaws(quantum)]
    return [t for t in turns if lo <= mirror * t <= hi]


def _local(x: np.ndarray, y: np.ndarray, yaw: float, turns: list[float]) -> np.ndarray:
    """Steps (dx, dy, dtheta) from a support of ``yaw`` to world offsets (x, y) [m].

    Each offset with every turn of ``turns`` [rad], in that order.
    """
    c, s = math.cos(yaw), math.sin(yaw)
    lx, ly = c * x + s * y, -s * x + c * y
    rows = [(a, b, t) for a, b in zip(lx, ly, strict=True) for t in turns]
    return np.array(rows, dtype=np.float64).reshape(-1, 3)


def grid_steps(r2: np.ndarray, right: bool, q: float, quantum: float
               ) -> tuple[np.ndarray, np.ndarray]:
    """Every step R2 admits between two poses of the lattice, per support yaw point.

    A support on the lattice (x, y multiples of ``q``, yaw point a of
    :func:`~stairkit.planner.kernels.dense_field_edges.grid_yaws`) reaches every lattice
    pose whose offset lies in R2's rectangle turned by a (:func:`~stairkit.planner.
    kernels.dense_field_points.point_offsets`, R2's tolerance and ``EPS`` included: the
    exact R2 test follows) at every yaw point whose turn from a lies in R2's bounds (the
    dense stance field's edges, :mod:`~stairkit.planner.kernels.dense_field_points`).
    Each is written as the step (dx, dy, dtheta) in the support's frame that
    :func:`~stairkit.planner.kernels.requirements.apply_primitive` turns back into that
    pose (the landing's snap is then exact), so the lattice's loop runs over them as over
    the catalogue.

    Returns:
        (steps, starts): (m, 3) the steps of yaw point a are ``steps[starts[a]:starts[a +
        1]]``.
    """
    foot = 1 if right else LEFT
    rect = step_rectangle(r2, foot)
    chunks = []
    for a in grid_yaws(quantum):
        offsets = point_offsets(rect, float(a), q)
        chunks.append(_local(offsets[:, 1] * q, offsets[:, 0] * q, float(a),
                             _turns(r2, foot, float(a), quantum)))
    starts = np.zeros(len(chunks) + 1, dtype=np.int64)
    starts[1:] = np.cumsum([len(c) for c in chunks])
    return np.ascontiguousarray(np.vstack(chunks)), starts


def root_steps(r2: np.ndarray, foot: int, sup: np.ndarray, q: float, quantum: float
               ) -> np.ndarray:
    """The steps from the root ``sup`` (off the lattice) to every lattice pose R2 admits.

    As :func:`grid_steps` for one support: the lattice poses whose offset from ``sup``
    lies in R2's rectangle (its tolerance and ``EPS`` included) turned by ``sup``'s yaw,
    at every yaw point whose turn from ``sup``'s yaw lies in R2's bounds.
    """
    x, y, yaw = float(sup[0]), float(sup[1]), float(sup[3])
    xlo, xhi, ylo, yhi = step_rectangle(r2, foot)
    n = int(math.ceil((max(abs(xlo), abs(xhi)) + max(abs(ylo), abs(yhi))) / q)) + 2
    di, dj = (a.ravel() for a in np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1),
                                             indexing="ij"))
    c, s = math.cos(yaw), math.sin(yaw)
    wx, wy = (round(x / q) + dj) * q - x, (round(y / q) + di) * q - y  # world offsets
    lx, ly = c * wx + s * wy, -s * wx + c * wy
    keep = (lx >= xlo - EPS) & (lx <= xhi + EPS) & (ly >= ylo - EPS) & (ly <= yhi + EPS)
    return _local(wx[keep], wy[keep], yaw, _turns(r2, foot, yaw, quantum))


def _wrap(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def r2_reach(r2: np.ndarray) -> float:
    """Longest planar displacement of one step R2 admits (its tolerance included) [m]."""
    return math.hypot(max(r2[0], r2[1]) + BOUND_TOL, r2[8] + r2[3] + BOUND_TOL)


def r2_double_reach(r2: np.ndarray, samples: int = 2001) -> float:
    """Longest planar displacement of one foot over two steps R2 admits, at least [m].

    The other foot lands at (a, -l) in this foot's frame and this foot at (b, m) in the
    other's, turned by t: the displacement (a, -l) + R(t) (b, m) is convex in (a, l, b, m)
    for a fixed t, so its largest norm is at a corner of their box; over t, the samples'
    largest plus the most any turn between two samples can add (|(b, m)| times half their
    spacing).
    """
    tol = BOUND_TOL
    xs = (-r2[0] - tol, r2[1] + tol)
    ls = (r2[8] - r2[2] - tol, r2[8] + r2[3] + tol)
    turn = max(r2[6], r2[7]) + tol
    ts = np.linspace(-turn, turn, samples)
    c, s = np.cos(ts), np.sin(ts)
    best = 0.0
    for a in xs:
        for lat in ls:
            for b in xs:
                for m in ls:
                    dx = a + c * b - s * m
                    dy = -lat + s * b + c * m
                    best = max(best, float(np.max(np.hypot(dx, dy))))
    half = turn / (samples - 1)
    return best + r2_reach(r2) * half


@njit(cache=True)
def footstep_fits(terrain: Terrain, params: SearchParams, x: float, y: float, z: float,
                  yaw: float) -> bool:
    """R1 of the footstep (x, y, z, yaw) [m, rad], the quick rejection first."""
    heights, x0, y0, res = terrain.heights, terrain.x0, terrain.y0, terrain.res
    return bool(sole_may_fit(terrain.footable, heights, x0, y0, res, x, y, z, yaw,
                             params.half_length, params.half_width)
                and r1_footstep_ok(heights, x0, y0, res, x, y, z, yaw, params.half_length,
                                   params.half_width))


@njit(cache=True)
def place_footstep(terrain: Terrain, params: SearchParams, sup: np.ndarray, foot: int,
                   cx: float, cy: float, cz: float, cyaw: float
                   ) -> tuple[bool, float, float, float, float]:
    """The footstep (cx, cy, cz, cyaw) if R1 holds, else its adjustment within R2 after ``sup``.

    Returns:
        (ok, x, y, z, yaw): ok False when neither the footstep nor an adjustment of it
        (none without the ``adjust`` offsets) satisfies R1.
    """
    ok = footstep_fits(terrain, params, cx, cy, cz, cyaw)
    if not ok and params.adjust.shape[0] > 0:
        ok, cx, cy, cz, cyaw = adjust_footstep(terrain.heights, terrain.footable, terrain.x0,
                                               terrain.y0, terrain.res, params.adjust,
                                               params.half_length, params.half_width,
                                               params.r2, foot, sup, cx, cy, cyaw)
    return ok, cx, cy, cz, cyaw


@njit(cache=True)
def dense_candidate(terrain: Terrain, params: SearchParams, sup: np.ndarray, foot: int,
                    prim: np.ndarray) -> tuple[bool, float, float, float, float]:
    """The footstep primitive ``prim`` places from ``sup``, adjusted when R1 fails it."""
    cx, cy, cz, cyaw = apply_primitive(terrain.heights, terrain.x0, terrain.y0, terrain.res,
                                       sup[0], sup[1], sup[3], prim[0], prim[1], prim[2])
    return place_footstep(terrain, params, sup, foot, cx, cy, cz, cyaw)


@njit(cache=True)
def step_test(terrain: Terrain, params: SearchParams, swg: np.ndarray, sup: np.ndarray,
              foot: int, cand: np.ndarray) -> float:
    """R2 and R3 of the step to ``cand`` (the loop's ``step_apex``): its apex, or < 0."""
    return step_apex(terrain.strict, terrain, params, swg, sup, foot, cand)
