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

import numpy as np
from numba import njit

from stairkit.planner.kernels.adjust import adjust_footstep, sole_may_fit
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.requirements import apply_primitive, r1_footstep_ok
from stairkit.planner.kernels.tree_edit import step_apex

__all__ = ["DENSE_GRID", "dense_primitives", "footstep_fits", "place_footstep",
           "dense_candidate", "step_test"]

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
