"""The optimal planner over the dense lattice: fewest steps of R2-dense steps on a grid.

The catalogue lattice (:mod:`~stairkit.planner.offline.optimal`) holds no plan where plans
need steps off the catalogue (docs/results.md, planner8). This searches R2's steps exactly:
the lattice of :mod:`~stairkit.planner.offline.optimal_dense_kernel` (footsteps on a 2 cm /
0.1 rad grid, the swing in the state), by A* with a heuristic admissible for **every** step
R2 allows: the distance field (:mod:`~stairkit.planner.kernels.distance_field`) with R2's
longest step (:func:`r2_reach`) and double step of one foot (:func:`r2_double_reach`), read
by :func:`~stairkit.planner.offline.optimal_heuristic.lower_bound` (the catalogue's stance
and fine fields left neutral). Memory: ``max_states`` (about :data:`BYTES_PER_STATE` bytes).

:func:`~stairkit.planner.offline.optimal_dense_reference.dense_search_reference` is the
readable twin of the compiled loop (same order, same result).
"""

from __future__ import annotations

import math
import time
from typing import NamedTuple

import numpy as np

from stairkit.planner.kernels.adjust import adjust_offsets
from stairkit.planner.kernels.body_volume import volume_radius
from stairkit.planner.kernels.dense_field import (
    DenseField,
    build_dense_field,
    dense_field_hops_reference,
)
from stairkit.planner.kernels.dense_field_points import build_point_field, on_points
from stairkit.planner.kernels.dense_field_snap import first_step_hops
from stairkit.planner.kernels.distance_field import DistanceField, build_distance_field
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.stance_field import StanceField
from stairkit.planner.offline.budget import IterationChunks
from stairkit.planner.offline.dense_cache import SuccessorCache, allocate_cache
from stairkit.planner.offline.dense_steps import (
    DENSE_GRID,
    dense_primitives,
    grid_steps,
    r2_double_reach,
    r2_reach,
    root_steps,
)
from stairkit.planner.offline.optimal_checks import Shortcuts, build_shortcuts
from stairkit.planner.offline.optimal_dense_kernel import (
    D_CLOSEST,
    D_COUNTS,
    D_FMAX,
    D_LOST,
    NO_STARTS,
    POS_QUANTUM,
    YAW_QUANTUM,
    dense_best_first,
    dense_key,
)
from stairkit.planner.offline.optimal_dense_keys import (
    NO_POINT_BOUND,
    PointBound,
    point_bound_table,
)
from stairkit.planner.offline.optimal_heuristic import Bounds, build_bounds, lower_bound_reference
from stairkit.planner.offline.stance_arrays import (
    EXHAUSTED,
    FOUND,
    FULL,
    S_EXPANSIONS,
    S_HEAP,
    S_REJECT,
    S_STATES,
    S_STATUS,
    StanceArrays,
    new_stance_arrays,
)
from stairkit.planner.problem import PlanningProblem

__all__ = ["NEUTRAL_STANCE", "BYTES_PER_STATE", "DenseLattice", "r2_reach",
           "r2_double_reach", "dense_lattice", "dense_bound_reference", "allocate_dense",
           "run_dense", "open_bound", "root_bound", "lattice_cache", "GRID_CACHE_SLOTS"]

#: A stance field bounding nothing (0 everywhere): the catalogue's fields are not
#: admissible for R2-dense steps.
NEUTRAL_STANCE = StanceField(dist=np.zeros((2, 2, 1, 1), dtype=np.int16), x0=-1e6, y0=-1e6,
                             side=4e6, points=np.zeros(1))
#: Memory of one stored stance, its hash slots and heap entry included (about) [bytes].
BYTES_PER_STATE = 110
#: Deferred steps (``dense_cache.defer_step``, 20 bytes) held per stance of max_states.
DEFERRED_PER_STATE = 4
_CHUNK_FIRST = 16
#: Supports the landing cache holds with the grid steps.
GRID_CACHE_SLOTS = 1 << 10
_ROOT_CODE = (1 << 16) + 2  # optimal_dense_kernel's swing code of the root itself


class DenseLattice(NamedTuple):
    """What the dense search reads, built once per problem (:func:`dense_lattice`).

    Attributes:
        terrain: The map arrays (footable cells included).
        search: The search numbers; ``adjust``: the lattice's adjustment offsets.
        prim_right: (n, 3) steps from a right support (catalogue, then the R2 grid).
        prim_left: (n, 3) from a left support.
        field: The distance field with R2's reach.
        bounds: The heuristic's fields (that distance field, the other terms neutral).
        cuts: The step-test shortcuts (only ``calm`` is read), with R2's reach.
        dense: The dense stance field (foot, heading and body of R2's steps) on 4 cm blocks
            (:mod:`~stairkit.planner.kernels.dense_field`) or, ``on_points``, on the
            lattice's points (:mod:`~stairkit.planner.kernels.dense_field_points`: lattice
            poses only, so the root's bound is :func:`root_bound`).
        on_points: Which of the two ``dense`` is.
        starts_right: Empty: ``prim_right`` are the steps of every support (the catalogue
            and the R2 grid); else the **grid steps** (:func:`~stairkit.planner.offline.
            dense_steps.grid_steps`): those of a right support of yaw point a are the rows
            ``starts_right[a]:starts_right[a + 1]``, the root's the last ones.
        starts_left: The same for a left support.
        lazy: Test the body and the swing of a step when its stance is popped
            (:func:`~stairkit.planner.offline.optimal_dense_kernel.dense_best_first`).
        point_table: :func:`~stairkit.planner.offline.optimal_dense_keys.point_bound_table`
            (``on_points`` with the grid steps), else empty.
    """

    terrain: Terrain
    search: SearchParams
    prim_right: np.ndarray
    prim_left: np.ndarray
    field: DistanceField
    bounds: Bounds
    cuts: Shortcuts
    dense: DenseField
    on_points: bool = False
    starts_right: np.ndarray = NO_STARTS
    starts_left: np.ndarray = NO_STARTS
    lazy: bool = False
    point_table: PointBound = NO_POINT_BOUND


def dense_lattice(problem: PlanningProblem, grid: tuple[int, int, int] = DENSE_GRID,
                  points: bool = False, all_steps: bool = False,
                  lazy: bool = False) -> DenseLattice:
    """The step sets, fields and shortcuts of the dense lattice of a problem.

    Args:
        problem: The planning problem.
        grid: Points of the R2 grid in dx, lateral offset and turn (the stance search's).
        points: The dense stance field on the lattice's points (the optimal planner's,
            planner18) instead of 4 cm blocks (the plan refinement's, whose tube fields
            must stay cheap and whose root is off the points).
        all_steps: Every step R2 admits between lattice poses (:func:`~stairkit.planner.
            offline.dense_steps.grid_steps`, the optimal planner's since planner19) instead
            of the catalogue and the R2 grid ``grid``; no footstep adjustment (its
            landings are lattice poses within R2: steps of the set already).
        lazy: The body and the swing tested when a stance is popped.
    """
    from stairkit.planner.offline.rrtstar import adjust_options, search_inputs
    from stairkit.planner.offline.seeding import SEED_ADJUST_SHIFT

    terrain, search = search_inputs(problem)
    shift = min(adjust_options(problem)[0], SEED_ADJUST_SHIFT)
    search = search._replace(adjust=adjust_offsets(shift, 0.0, POS_QUANTUM))
    r2 = np.asarray(search.r2, dtype=np.float64)
    params = problem.params
    hl, hw = problem.half_footprint
    reach = r2_reach(r2)
    field = build_distance_field(problem.heights, problem.origin, problem.resolution,
                                 float(hw), reach, r2_double_reach(r2), params.dz_plus,
                                 params.dz_minus, problem.goal_center, problem.goal_radius)
    cuts = build_shortcuts(problem.heights, problem.resolution, float(hl), float(hw),
                           volume_radius(params.r_b, params.body_ahead,
                                         params.body_behind), reach,
                           np.zeros((0,) + problem.heights.shape, dtype=bool), np.zeros(1))
    body = (params.r_b, params.z_b, params.body_ahead, params.body_behind)
    bounds = build_bounds(field, NEUTRAL_STANCE)
    if points:
        dense = build_point_field(problem.heights, field.footable, problem.origin,
                                  problem.resolution, POS_QUANTUM, YAW_QUANTUM, r2,
                                  (float(hl), float(hw)), problem.goal_center,
                                  problem.goal_radius, body=body)
    else:
        dense = build_dense_field(problem.heights, field.footable, problem.origin,
                                  problem.resolution,
                                  int(round(field.side / problem.resolution)), YAW_QUANTUM,
                                  r2, (float(hl), float(hw)), problem.goal_center,
                                  problem.goal_radius, body=body[:2],
                                  start=(float(problem.start_support[0]),
                                         float(problem.start_support[1])))
    prim_right = dense_primitives(problem.prim_right, r2, True, grid)
    prim_left = dense_primitives(problem.prim_left, r2, False, grid)
    starts_right, starts_left = NO_STARTS, NO_STARTS
    if all_steps:
        search = search._replace(adjust=np.zeros((0, 3)))
        root = root_steps(r2, int(problem.support_foot), problem.start_support, POS_QUANTUM,
                          YAW_QUANTUM)
        prim_right, starts_right = _with_root(*grid_steps(r2, True, POS_QUANTUM, YAW_QUANTUM),
                                              root)
        prim_left, starts_left = _with_root(*grid_steps(r2, False, POS_QUANTUM, YAW_QUANTUM),
                                            root)
    table = NO_POINT_BOUND
    if points and all_steps:
        table = point_bound_table(bounds, problem, terrain,
                                  (prim_right, starts_right, prim_left, starts_left))
    return DenseLattice(terrain=terrain, search=search, prim_right=prim_right,
                        prim_left=prim_left, field=field, bounds=bounds, cuts=cuts,
                        dense=dense, on_points=points, starts_right=starts_right,
                        starts_left=starts_left, lazy=lazy, point_table=table)


def _with_root(steps: np.ndarray, starts: np.ndarray, root: np.ndarray
               ) -> tuple[np.ndarray, np.ndarray]:
    """The grid steps with the root's appended as the last rows (for either foot)."""
    return (np.ascontiguousarray(np.vstack([steps, root])),
            np.append(starts, starts[-1] + root.shape[0]).astype(np.int64))


def dense_bound_reference(lat: DenseLattice, sup: np.ndarray, foot: int,
                          swg: np.ndarray | None) -> int:
    """The dense lattice's heuristic at stance (swg, sup) (``swg`` None: the root); -1: none.

    The larger of the distance field's bounds
    (:func:`~stairkit.planner.offline.optimal_heuristic.lower_bound_reference`) and the
    dense stance field's (:func:`~stairkit.planner.kernels.dense_field.
    dense_field_hops_reference`); the twin of the kernel's ``dense_bound``.
    """
    h = lower_bound_reference(lat.field, NEUTRAL_STANCE, sup, foot, swg)
    d = 0
    if not lat.on_points or on_points(POS_QUANTUM, YAW_QUANTUM, float(sup[0]), float(sup[1]),
                                      float(sup[3])):
        d = dense_field_hops_reference(lat.dense, float(sup[0]), float(sup[1]),
                                       float(sup[3]), foot)
    if h < 0 or d < 0:
        return -1
    return max(h, d)


def root_bound(lat: DenseLattice, problem: PlanningProblem) -> int:
    """The heuristic at the start stance; -1: a proof that the lattice holds no plan.

    :func:`dense_bound_reference` at the root, and, where the dense stance field is on the
    lattice's points (which the root is not, in general), one more than the field's least
    value over the lattice poses one R2 step away (:func:`~stairkit.planner.kernels.
    dense_field_snap.first_step_hops`): a plan's first step reaches one of them. 0 when
    the start is in the goal disc.
    """
    s = lat.search
    sup = np.asarray(problem.start_support, dtype=np.float64)
    h = dense_bound_reference(lat, sup, problem.support_foot, None)
    if h < 0 or not lat.on_points or math.hypot(sup[0] - s.goal_x, sup[1] - s.goal_y) <= s.goal_r:
        return h
    first = first_step_hops(lat.dense, np.asarray(s.r2, dtype=np.float64), problem.heights,
                            problem.origin, problem.resolution, POS_QUANTUM,
                            int(problem.support_foot), sup)
    return -1 if first < 0 else max(h, first)


def allocate_dense(capacity: int, start_swing: np.ndarray, start_support: np.ndarray,
                   support_foot: int) -> StanceArrays:
    """Arrays for ``capacity`` states, the root (state 0) stored and queued (f = 0)."""
    sup = np.asarray(start_support, dtype=np.float64)
    swing = np.asarray(start_swing, dtype=np.float64)
    key = dense_key(sup[0], sup[1], sup[3], np.int64(support_foot), swing, _ROOT_CODE)
    return new_stance_arrays(capacity, swing, sup, support_foot, key, slots_per_state=2,
                             n_counts=D_COUNTS)


def run_dense(problem: PlanningProblem, budget: float | None = None,
              expansions: int | None = None, lattice: DenseLattice | None = None):
    """Search the dense lattice to the end, or until ``budget`` [s] / ``expansions`` / memory.

    Args:
        problem: The planning problem (its criterion is ignored: the cost is the steps).
        budget: Optional wall-time bound [s]; None: none.
        expansions: Optional exact expansion count (deterministic).
        lattice: :func:`dense_lattice` of this problem, if already built.

    Returns:
        An :class:`~stairkit.planner.offline.optimal.OptimalResult` (``stance``: neutral).
    """
    from stairkit.planner.offline.optimal import max_states, optimal_weight

    start = time.perf_counter()
    lat = (lattice if lattice is not None
           else dense_lattice(problem, points=True, all_steps=True, lazy=True))
    cap = max_states(problem)
    arr = allocate_dense(cap, problem.start_swing, problem.start_support,
                         problem.support_foot)
    h0 = root_bound(lat, problem)
    w_num, w_den = optimal_weight(problem)
    weight = w_num / w_den
    cache = lattice_cache(lat, cap)
    if h0 >= 0:
        arr.heap_key[0] = weight * h0
        chunks = IterationChunks(None if expansions is not None else budget, expansions,
                                 start, _CHUNK_FIRST)
        unbounded = budget is None and expansions is None
        while arr.counts[S_STATUS] not in (FOUND, EXHAUSTED, FULL):
            todo = 1 << 30 if unbounded else chunks.next_size()
            if todo <= 0:
                break
            t0 = time.perf_counter()
            ran = dense_best_first(todo, lat.terrain, lat.search, lat.prim_right,
                                   lat.prim_left, lat.bounds, lat.dense, lat.cuts, weight, arr,
                                   cache, lat.starts_right, lat.starts_left, lat.lazy,
                                   lat.point_table)
            chunks.record(ran, time.perf_counter() - t0)
    return _dense_result(problem, lat, arr, h0, cap, time.perf_counter() - start, weight, cache)


def lattice_cache(lat: DenseLattice, capacity: int) -> SuccessorCache:
    """An empty landing cache for the steps of one support of ``lat``, ``capacity`` states.

    Grid steps (about 1 000 a support): 1 024 supports held (19 MB), not 16 384.
    """
    links, deferred = (capacity, DEFERRED_PER_STATE * capacity) if lat.lazy else (1, 0)
    if lat.starts_right.shape[0] == 0:
        return allocate_cache(max(lat.prim_right.shape[0], lat.prim_left.shape[0]),
                              POS_QUANTUM, YAW_QUANTUM, capacity=links, deferred=deferred)
    widest = int(max(np.diff(lat.starts_right).max(), np.diff(lat.starts_left).max()))
    return allocate_cache(widest, POS_QUANTUM, YAW_QUANTUM, slots=GRID_CACHE_SLOTS,
                          capacity=links, deferred=deferred)


def open_bound(arr: StanceArrays) -> int:
    """Lowest f of the queue, at least the largest f popped, at most ``D_LOST``'s (-1: none)."""
    n, lost = int(arr.counts[S_HEAP]), int(arr.counts[D_LOST]) - 1
    if n == 0:
        return lost
    f = np.rint(arr.heap_key[:n] + 1e-3 * arr.g[arr.heap_state[:n]]).astype(np.int64)
    bound = max(int(f.min()), int(arr.counts[D_FMAX]))
    return bound if lost < 0 else min(bound, lost)


def _dense_result(problem: PlanningProblem, lat: DenseLattice, arr: StanceArrays, h0: int,
                  cap: int, elapsed: float, weight: float = 1.0,
                  cache: SuccessorCache | None = None):
    from stairkit.planner.offline.optimal import REQUIREMENTS, OptimalResult
    from stairkit.planner.search import TreeDrawing

    n = int(arr.counts[S_STATES])
    code = int(arr.counts[S_STATUS])
    rejects = {name: int(arr.counts[S_REJECT + i]) for i, name in enumerate(REQUIREMENTS)}
    gx, gy = problem.goal_center
    best = int(arr.counts[D_CLOSEST])
    sup = arr.sup[best].copy()
    swg = (problem.start_swing if arr.parent[best] < 0 else arr.sup[arr.parent[best]]).copy()
    drawing = TreeDrawing(support=arr.sup[:n, :3].copy(), parent=arr.parent[:n].astype(np.int64),
                          foot=arr.foot[:n].astype(np.int8))
    done = int(arr.counts[S_EXPANSIONS])
    poses, apexes, steps, reason = None, [], -1, ""
    lower = open_bound(arr) if h0 >= 0 else -1
    if weight != 1.0:  # the queue is ordered by g + w h: only the start's bound holds
        lower = h0
    where = "the dense lattice (R2-dense steps on a 2 cm / 0.1 rad grid)"
    if h0 < 0:
        status = "unreachable"
        reason = ("proof: the distance field shows the goal unreachable from the start (no "
                  "chain of footable cells within one R2 step and the R2 rise of each other)")
        if lat.on_points and lower_bound_reference(
                lat.field, NEUTRAL_STANCE, np.asarray(problem.start_support, dtype=np.float64),
                problem.support_foot, None) >= 0:
            # Only the field on the lattice's points rules the goal out: a statement about
            # the lattice's poses, not the world's (a plan between them is not ruled out).
            status = "no-plan"
            reason = (f"proof: {where} holds no plan: its stance field on the lattice's "
                      "points joins no chain of R2 steps from the start to the goal (footsteps "
                      "between the points are not ruled out: --planner rrtstar places them "
                      "anywhere)")
    elif code == FOUND:
        status = "found"
        chain = [int(arr.counts[3])]
        while arr.parent[chain[-1]] >= 0:
            chain.append(int(arr.parent[chain[-1]]))
        chain.reverse()
        poses = [problem.start_swing.copy()] + [arr.sup[v].copy() for v in chain]
        apexes = [float(arr.apex[v]) for v in chain[1:]]
        steps = len(apexes)
        # weighted: steps <= w * fewest, so the fewest are at least steps / w
        lower = steps if weight == 1.0 else max(h0, math.ceil(steps / weight - 1e-9))
    elif code == EXHAUSTED:
        status = "no-plan"
        reason = (f"proof: {where} holds no plan: all {n} stances reachable from the start "
                  f"that the distance field does not rule out were expanded")
        lower = -1
    elif code == FULL:
        status = "memory"
        n_def = int(cache.step_count[0]) if cache is not None else 0
        reason = (f"memory bound: {n} stances stored and {n_def} deferred steps (about "
                  f"{(n * BYTES_PER_STATE + 20 * n_def) / 1e6:.0f} MB, planner.max_states = "
                  f"{cap}) before the search ended; raise max_states in the world's or the "
                  f"robot's planner block; plans of {where} have at least "
                  f"{lower} steps (bound at the start: {h0})")
    else:
        status = "stopped"
        reason = (f"stopped after {done} expansions, before the search ended; plans of "
                  f"{where} have at least {lower} steps (bound at the start: {h0})")
    return OptimalResult(poses=poses, apexes=apexes, steps=steps, status=status, reason=reason,
                         expansions=done, states=n, time_s=elapsed,
                         closest_goal_distance=math.hypot(sup[0] - gx, sup[1] - gy),
                         closest=(swg, sup, int(arr.foot[best])), rejects=rejects,
                         drawing=drawing, field=lat.field, stance=NEUTRAL_STANCE,
                         lower_bound=lower, h0=h0, weight=weight)
