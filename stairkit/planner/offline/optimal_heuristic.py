"""The optimal planner's heuristic: the largest of five lower bounds on the steps left.

For a stance (swing footstep w, support footstep s of foot f) with n steps left, footstep
n lands in the goal disc, and:

* **hops** (:mod:`~stairkit.planner.kernels.distance_field`): one hop per step,
  ``n >= hops(s)``;
* **double steps**: if the last footstep is the support foot's (n even), that foot makes
  n/2 double steps: ``n >= 2 hops2(s)``; if it is the swing foot's (n odd), the swing foot
  makes (n+1)/2 double steps from w: ``n >= max(2 hops2(w) - 1, 1)``; so n is at least the
  smaller of the two (the root, whose swing foot was not placed by a primitive, uses
  ``hops`` only);
* **stance** (:mod:`~stairkit.planner.kernels.stance_field`): the catalogue's steps with
  their headings, ``n >= stance(f, yaw(s), s)``;
* **fine** (:mod:`~stairkit.planner.kernels.fine_field`): the same on 1 cm cells with a
  subdivided footing test, for the yaws within :data:`FINE_TURNS` turns of the start,
  ``n >= fine(f, yaw(s), s)`` (no bound at other yaws);
* **fine double steps** (:mod:`~stairkit.planner.kernels.fine_double`): the fine field over
  the moves of one foot, two composed primitives per move (half the cell slack): as for
  hops2, ``n >= 2 D2(f, yaw(s), s)`` if the support foot lands last, ``n >= max(2 D2(f',
  yaw(w), w) - 1, 1)`` if the swing foot does, so n is at least the smaller (no bound at
  yaws off the fine field's points, nor at the root); its conservative swing test is what
  the single-step fields cannot have (a swing joins two footsteps of one foot).

Each is admissible (never above the steps left) and changes by at most one along an edge
where the yaws stay on the fields' points (the fields' exits to coarser bounds may break
that; the search re-opens a stance whenever a shorter path reaches it, so an admissible
heuristic suffices for the optimum and for the bound proven). So is their maximum. -1 from
any of them proves the goal unreachable from the stance.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from stairkit.planner.kernels.body_volume import volume_radius
from stairkit.planner.kernels.distance_field import DistanceField, block_of, goal_blocks
from stairkit.planner.kernels.fine_double import NO_DOUBLE, build_double_field
from stairkit.planner.kernels.fine_field import (
    NO_FINE,
    FineField,
    fine_field_from_walk,
    fine_hops,
    fine_hops_reference,
)
from stairkit.planner.kernels.fine_footing import fine_walk
from stairkit.planner.kernels.fine_lattice import near_points
from stairkit.planner.kernels.requirements import HEIGHT_TOL
from stairkit.planner.kernels.stance_field import (
    StanceField,
    build_stance_field,
    stance_hops,
    stance_hops_reference,
)
from stairkit.planner.kernels.swing_relax import swing_relax
from stairkit.planner.kernels.yaw_bins import YawBins, bin_of, bin_of_reference, yaw_bins
from stairkit.planner.kernels.yaw_footing import bin_cell_offsets, yaw_footable
from stairkit.planner.offline.optimal_checks import Shortcuts, build_shortcuts
from stairkit.planner.problem import PlanningProblem

__all__ = ["Bounds", "build_bounds", "lower_bound", "lower_bound_reference",
           "problem_guides", "problem_fine", "problem_double", "problem_fine_fields",
           "FINE_CELL", "FINE_TURNS", "FINE_LEVELS"]

#: Side of the fine field's cells [m] (a whole fraction of the map's cell).
FINE_CELL = 0.01
#: Turns from the start yaw the fine field covers (17 point yaws, +-3.2 rad, for HRP-4).
FINE_TURNS = 8
#: Subdivisions of the fine field's footing test (1.25 mm squares on 1 cm cells).
FINE_LEVELS = 3


class Bounds(NamedTuple):
    """The fields the compiled heuristic reads.

    Attributes:
        hops: (bny, bnx) int32 :attr:`DistanceField.hops`.
        hops2: (bny, bnx) int32 :attr:`DistanceField.hops2`.
        x0: Corner x of the distance field's blocks [m].
        y0: Corner y [m].
        side: Their side [m].
        stance: (2, nbins, sny, snx) int16 :attr:`StanceField.dist`.
        sx0: Corner x of the stance field's blocks [m].
        sy0: Corner y [m].
        sside: Their side [m].
        points: Point yaws of the yaw bins [rad].
        fine: (2, npts, fny, fnx) int16 :attr:`FineField.dist`.
        fine_of_bin: (nbins,) int64 :attr:`FineField.of_bin`.
        fx0: Corner x of the fine cells [m].
        fy0: Corner y [m].
        fside: Their side [m].
        double: (2, npts, fny, fnx) int16 double steps of one foot (:mod:`~stairkit.
            planner.kernels.fine_double`), on the fine field's cells and points.
        double_of_bin: (nbins,) int64 its point of each stance-field bin (-1: none).
    """

    hops: np.ndarray
    hops2: np.ndarray
    x0: float
    y0: float
    side: float
    stance: np.ndarray
    sx0: float
    sy0: float
    sside: float
    points: np.ndarray
    fine: np.ndarray
    fine_of_bin: np.ndarray
    fx0: float
    fy0: float
    fside: float
    double: np.ndarray
    double_of_bin: np.ndarray


def problem_guides(problem: PlanningProblem, field: DistanceField
                   ) -> tuple[StanceField, Shortcuts]:
    """The stance field of a problem and the step-test shortcuts sharing its yaw bins."""
    params = problem.params
    hl, hw = problem.half_footprint
    turns = np.concatenate([problem.prim_right[:, 2], problem.prim_left[:, 2]])
    bins = yaw_bins(turns, float(problem.start_support[3]))
    cells = yaw_footable(problem.heights, field.footable,
                         bin_cell_offsets(bins, problem.resolution, hl, hw))
    k = int(round(field.side / problem.resolution))
    stance = build_stance_field(problem.heights, field.footable, problem.origin,
                                problem.resolution, k, bins, cells, problem.prim_right,
                                problem.prim_left, float(params.dz_plus) + HEIGHT_TOL,
                                float(params.dz_minus) + HEIGHT_TOL, problem.goal_center,
                                problem.goal_radius,
                                (float(problem.start_support[0]),
                                 float(problem.start_support[1])),
                                body=(float(params.r_b), float(params.z_b)))
    cuts = build_shortcuts(problem.heights, problem.resolution, hl, hw,
                           volume_radius(params.r_b, params.body_ahead, params.body_behind),
                           float(params.longest_step), cells, bins.points)
    return stance, cuts


def _fine_setup(problem: PlanningProblem, field: DistanceField, stance: StanceField,
                cuts: Shortcuts):
    params = problem.params
    turns = np.concatenate([problem.prim_right[:, 2], problem.prim_left[:, 2]])
    bins = YawBins(points=stance.points, n_bins=2 * len(stance.points))
    points, of_bin = near_points(turns, float(problem.start_support[3]), FINE_TURNS, bins)
    m = max(int(round(problem.resolution / FINE_CELL)), 1)
    hl, hw = problem.half_footprint
    h = np.ascontiguousarray(problem.heights, dtype=np.float64)
    walk = fine_walk(h, field.footable, cuts.flat, float(problem.origin[0]),
                     float(problem.origin[1]), problem.resolution, m, points, float(hl),
                     float(hw), FINE_LEVELS)
    up = float(params.dz_plus) + HEIGHT_TOL
    down = float(params.dz_minus) + HEIGHT_TOL
    return h, m, points, of_bin, walk, up, down


def problem_fine(problem: PlanningProblem, field: DistanceField, stance: StanceField,
                 cuts: Shortcuts) -> FineField:
    """The fine field of a problem (:mod:`~stairkit.planner.kernels.fine_field`).

    Its cells are :data:`FINE_CELL` (or the map's cell when that is finer), its yaws the
    stance field's points within :data:`FINE_TURNS` turns of the start yaw.
    """
    params = problem.params
    h, m, points, of_bin, walk, up, down = _fine_setup(problem, field, stance, cuts)
    return fine_field_from_walk(walk, h, problem.origin, problem.resolution, m, points, of_bin,
                                stance, problem.prim_right, problem.prim_left, up, down,
                                problem.goal_center, problem.goal_radius,
                                (float(params.r_b), float(params.z_b)))


def problem_double(problem: PlanningProblem, field: DistanceField, stance: StanceField,
                   cuts: Shortcuts, fine: FineField) -> FineField:
    """The double-step field of a problem (:mod:`~stairkit.planner.kernels.fine_double`).

    On the cells, point yaws and footing of its fine field ``fine`` (:func:`problem_fine`),
    with the conservative swing test of the robot's largest apex.
    """
    h, m, _, _, walk, up, down = _fine_setup(problem, field, stance, cuts)
    hz = np.repeat(np.repeat(h, m, axis=0), m, axis=1)
    seeds = goal_blocks(hz.shape, fine.x0, fine.y0, fine.side, problem.goal_center,
                        problem.goal_radius)
    sw = swing_relax(h, problem.origin, problem.resolution, fine.side,
                     (float(problem.half_footprint[0]), float(problem.half_footprint[1])),
                     float(problem.search.h_max), cuts.sweep_top,
                     int(problem.search.swing_samples))
    return build_double_field(walk, hz, seeds, fine, problem.prim_right, problem.prim_left,
                              stance.points, stance.dist, (stance.x0, stance.y0), stance.side,
                              up, down, sw)


def problem_fine_fields(problem: PlanningProblem, field: DistanceField, stance: StanceField,
                        cuts: Shortcuts) -> tuple[FineField, FineField]:
    """:func:`problem_fine` and :func:`problem_double` of a problem."""
    fine = problem_fine(problem, field, stance, cuts)
    return fine, problem_double(problem, field, stance, cuts, fine)


def build_bounds(field: DistanceField, stance: StanceField, fine: FineField = NO_FINE,
                 double: FineField = NO_DOUBLE) -> Bounds:
    """The :class:`Bounds` of a distance field, a stance field, a fine field and its double steps.

    ``double`` must share ``fine``'s cells and points (:func:`problem_fine_fields`).
    """
    return Bounds(hops=field.hops, hops2=field.hops2, x0=field.x0, y0=field.y0,
                  side=field.side, stance=stance.dist, sx0=stance.x0, sy0=stance.y0,
                  sside=stance.side, points=stance.points, fine=fine.dist,
                  fine_of_bin=fine.of_bin, fx0=fine.x0, fy0=fine.y0, fside=fine.side,
                  double=double.dist, double_of_bin=double.of_bin)


@njit(cache=True)
def _block_value(grid: np.ndarray, x0: float, y0: float, side: float, x: float,
                 y: float) -> int:
    bny, bnx = grid.shape
    ix = min(max(int(math.floor((x - x0) / side)), 0), bnx - 1)
    iy = min(max(int(math.floor((y - y0) / side)), 0), bny - 1)
    return int(grid[iy, ix])


@njit(cache=True)
def lower_bound(bounds: Bounds, sx: float, sy: float, syaw: float, foot: int, wx: float,
                wy: float, wyaw: float, placed: bool) -> int:
    """Steps left from a stance, at least (module docstring); -1: the goal is unreachable.

    Args:
        bounds: The fields.
        sx: Support footstep x [m].
        sy: Support footstep y [m].
        syaw: Support footstep yaw [rad].
        foot: Support foot (0 left, 1 right).
        wx: Swing footstep x [m].
        wy: Swing footstep y [m].
        wyaw: Swing footstep yaw [rad].
        placed: The support was placed by a primitive from the swing (not the root).
    """
    h1 = _block_value(bounds.hops, bounds.x0, bounds.y0, bounds.side, sx, sy)
    if h1 < 0:
        return -1
    h3 = stance_hops(bounds.stance, bounds.sx0, bounds.sy0, bounds.sside, bounds.points,
                     sx, sy, syaw, foot)
    if h3 < 0:
        return -1
    bs = bin_of(bounds.points, syaw)
    h4 = fine_hops(bounds.fine, bounds.fine_of_bin, bounds.fx0, bounds.fy0, bounds.fside,
                   bs, sx, sy, foot)
    if h4 < 0:
        return -1
    best = max(h1, h3, h4)
    if not placed:
        return best
    a = _block_value(bounds.hops2, bounds.x0, bounds.y0, bounds.side, sx, sy)
    b = _block_value(bounds.hops2, bounds.x0, bounds.y0, bounds.side, wx, wy)
    h2 = -1
    if a >= 0:
        h2 = 2 * a
    odd = max(2 * b - 1, 1)  # an odd count is at least 1 (hops2(w) = 0 bounds nothing)
    if b >= 0 and (h2 < 0 or odd < h2):
        h2 = odd
    if h2 < 0:
        return -1
    best = max(best, h2)
    a = fine_hops(bounds.double, bounds.double_of_bin, bounds.fx0, bounds.fy0, bounds.fside,
                  bs, sx, sy, foot)
    b = fine_hops(bounds.double, bounds.double_of_bin, bounds.fx0, bounds.fy0, bounds.fside,
                  bin_of(bounds.points, wyaw), wx, wy, 1 - foot)
    h5 = -1
    if a >= 0:
        h5 = 2 * a
    odd = max(2 * b - 1, 1)
    if b >= 0 and (h5 < 0 or odd < h5):
        h5 = odd
    if h5 < 0:
        return -1
    return max(best, h5)


def lower_bound_reference(field: DistanceField, stance: StanceField, sup: np.ndarray,
                          foot: int, swg: np.ndarray | None, fine: FineField = NO_FINE,
                          double: FineField = NO_DOUBLE) -> int:
    """Python twin of :func:`lower_bound` (``swg`` None: the root stance)."""
    bins = YawBins(stance.points, 2 * len(stance.points))
    h1 = int(field.hops[block_of(field, float(sup[0]), float(sup[1]))])
    h3 = stance_hops_reference(stance, float(sup[0]), float(sup[1]), float(sup[3]), foot)
    b = bin_of_reference(bins, float(sup[3]))
    h4 = fine_hops_reference(fine, b, float(sup[0]), float(sup[1]), foot)
    if h1 < 0 or h3 < 0 or h4 < 0:
        return -1
    if swg is None:
        return max(h1, h3, h4)

    def smaller(even: int, odd_of: int) -> list[int]:
        return ([2 * even] if even >= 0 else []) + ([max(2 * odd_of - 1, 1)]
                                                     if odd_of >= 0 else [])

    hops2 = smaller(int(field.hops2[block_of(field, float(sup[0]), float(sup[1]))]),
                    int(field.hops2[block_of(field, float(swg[0]), float(swg[1]))]))
    dbl = smaller(fine_hops_reference(double, b, float(sup[0]), float(sup[1]), foot),
                  fine_hops_reference(double, bin_of_reference(bins, float(swg[3])),
                                      float(swg[0]), float(swg[1]), 1 - foot))
    if not hops2 or not dbl:
        return -1
    return max(h1, h3, h4, min(hops2), min(dbl))
