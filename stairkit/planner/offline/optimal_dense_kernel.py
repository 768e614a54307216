"""Compiled A* over the dense lattice: the optimal planner's search off the catalogue.

**The lattice** (docs/planner.md, "Dense lattice"). A state is a stance: the support
footstep on the grid of :data:`POS_QUANTUM` in x and y and :data:`YAW_QUANTUM` in yaw
(its z the map's height at its centre), its foot, and the swing footstep, kept as its
offset from the support in grid units (the root's swing is the start's), except where the
support is *calm* (:func:`~stairkit.planner.offline.optimal_checks.is_calm`: every swing
from it is free at ``h_min`` whatever foot pose it starts from): there the swing is left
out, the stances of that support having the same futures. The edges of a state are the
steps of :func:`~stairkit.planner.offline.dense_steps.dense_primitives` (the catalogue and
the R2 grid): the landing pose, snapped to the grid; when R1 fails there, the loop's
footstep adjustment from it (:func:`~stairkit.planner.offline.dense_steps.place_footstep`),
snapped again and tested by R1 again; then R2, the body cylinder and the swing
(:func:`~stairkit.planner.offline.dense_steps.step_test`) between grid poses, so a plan of
the lattice passes ``stairkit check``. Each edge is a function of the state alone:
:func:`dense_successor` is it, shared with the exhaustive search of the tests.

**The search** is A*: f = g + h with h the larger of the optimal planner's
:func:`~stairkit.planner.offline.optimal_heuristic.lower_bound` on fields built for R2's
steps (:mod:`~stairkit.planner.offline.optimal_dense`) and the dense stance field
(:mod:`~stairkit.planner.kernels.dense_field`: foot, heading and body of R2's steps), each
admissible for every step of the lattice; a stance reached again by a shorter path is
stored again (the older copy is skipped when popped); ties pop the deeper state first. The
first state popped in the goal disc ends a plan with the fewest steps of the lattice; an
empty queue proves the lattice holds none. States live in a
:class:`~stairkit.planner.offline.stance_arrays.StanceArrays` with :data:`D_COUNTS` counters
(the stance search's heap and hash table), bounded: the search stops as full when fewer
slots are left than one expansion may add.

**Grid steps** (planner19, the optimal planner's): the steps of a support are every
lattice pose R2 admits from it (:func:`~stairkit.planner.offline.dense_steps.grid_steps`,
about 1 000), not the catalogue and the 5 x 3 x 5 R2 grid, so the lattice's fewest steps
are those of every checker-valid plan whose footsteps after the root lie on the grid.

**Lazy edges** (``lazy``, planner19). R1, R2 and the bound of a step are tested when it is
generated, the body and the swing only when its stance is popped: a stance that fails
then is dropped, and its key, which only tested stances hold, stays free for another
parent. Exact: f = g + h of a stored stance is still a lower bound on every plan through
its step, pending stances do not block others of the same key, and a key is held only by
a tested stance. Three companions keep the queue small: **partial expansion** (with
weight 1) stores only the children whose f is the popped f (at the first expansion, at
most it) and queues the parent again at its children's next f; the lazy table of
supports **defers** a stance whose support another stance expanded with as few steps
(:func:`~stairkit.planner.offline.dense_cache.defer_stance`), and a swing failing from
that support queues the deferred ones again
(:func:`~stairkit.planner.offline.dense_cache.wake_support`); and the largest f popped
remains a lower bound (the deferred stances' steps are in the queue while they wait).
**Deferred first** (planner21): a stance is deferred as soon as its support is known
expanded with as few steps: when popped *before* its own body and swing are tested (a
woken stance is tested when popped again), and when its step is generated, where it is
not even stored: the step is kept as a deferred step (its parent and its landing's grid
indices, :func:`~stairkit.planner.offline.dense_cache.defer_step`, 20 bytes), made a
stance if its support is woken. On the plateaus of the stairs worlds most stances were
such duplicates of an expanded support by another swing (724 000 of the 725 000 stored
at depth 5 of stairs_sideways): each cost a heap push, a pop and a swing test, and the
memory of a stance.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from stairkit.planner.kernels.dense_field import DenseField
from stairkit.planner.kernels.grid_cells import wrap_angle
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.requirements import apply_primitive, r2_stance_ok
from stairkit.planner.offline.dense_cache import (
    H_UNKNOWN,
    UNKNOWN,
    SuccessorCache,
    defer_dominated,
    defer_stance,
    defer_step,
    free_steps,
    record_free,
    store_landing,
    stored_landing,
    support_row,
)
from stairkit.planner.offline.dense_steps import step_test
from stairkit.planner.offline.dense_wake import PENDING, wake_deferred
from stairkit.planner.offline.optimal_checks import Shortcuts
from stairkit.planner.offline.optimal_dense_keys import (
    NO_POINT_BOUND,
    OFF_POINTS,
    POS_QUANTUM,
    REJECT_R1,
    YAW_QUANTUM,
    PointBound,
    dense_bound,
    dense_key,
    dense_successor,
    grid_bound,
    snap_pose,
    state_key,
    swing_code,
    swing_odd,
)
from stairkit.planner.offline.optimal_heuristic import Bounds
from stairkit.planner.offline.stance_arrays import (
    EXHAUSTED,
    FOUND,
    FULL,
    S_EXPANSIONS,
    S_FOUND,
    S_HEAP,
    S_REJECT,
    S_STATES,
    S_STATUS,
    StanceArrays,
    heap_pop,
    heap_push,
    key_slot,
)

__all__ = ["POS_QUANTUM", "YAW_QUANTUM", "D_FMAX", "D_CLOSEST", "D_DOMINATED", "D_LOST",
           "D_COUNTS",
           "NO_STARTS", "PENDING", "snap_pose",
           "dense_key", "dense_successor", "dense_bound", "dense_best_first", "REJECT_R1"]

#: Counter: the largest f popped so far (a lower bound on the lattice's plans).
D_FMAX = S_REJECT + 4
#: Counter: the stored state nearest the goal centre.
D_CLOSEST = D_FMAX + 1
#: Counter: states popped and skipped as dominated (their support expanded swing-free).
D_DOMINATED = D_CLOSEST + 1
#: Counter: one more than the least f of the deferred steps a wake could not store (0: none).
D_LOST = D_DOMINATED + 1
#: Length of the counters of a dense search.
D_COUNTS = D_LOST + 1
#: No per-yaw step table: every step of the arrays from every support (the primitives).
NO_STARTS = np.zeros(0, dtype=np.int64)


def dense_best_first(n_expand: int, terrain: Terrain, params: SearchParams,
                     prim_right: np.ndarray, prim_left: np.ndarray, bounds: Bounds,
                     dense: DenseField, cuts: Shortcuts, weight: float,
                     arr: StanceArrays, cache: SuccessorCache,
                     starts_right: np.ndarray = NO_STARTS, starts_left: np.ndarray = NO_STARTS,
                     lazy: bool = False, table: PointBound = NO_POINT_BOUND) -> int:
    """Run at most ``n_expand`` expansions of the A* (module docstring); return how many ran.

    ``weight`` w orders the queue by g + w h (1: A*, the fewest steps; w > 1: weighted A*,
    a plan of at most w times them). ``cache`` keeps each support's landings
    (:mod:`~stairkit.planner.offline.dense_cache`: the same results, fewer R1 tests) and
    the swing-free supports: a stance whose support was already expanded with as few
    steps or fewer and no step rejected by the swing is dominated (every successor it has
    is stored with as few steps), and is neither stored nor expanded (when it was stored
    before the support's expansion, it is skipped when popped); counted in
    ``counts[D_DOMINATED]``.

    ``starts_right`` / ``starts_left`` (the grid steps, :func:`~stairkit.planner.offline.
    dense_steps.grid_steps`): the steps of a support of yaw point a are the rows
    ``starts[a]:starts[a + 1]``, the root's the last rows (``starts[-2]:starts[-1]``);
    empty (:data:`NO_STARTS`): every row from every support. ``lazy``: the body and the
    swing of a step are tested when its stance is popped, not when it is stored (module
    docstring, "Lazy edges"). ``table``: the distance field's terms at the lattice's points
    and the grid steps' landings (:func:`~stairkit.planner.offline.optimal_dense_keys.
    point_bound_table`), read in place of the block lookups where a step's bound is
    computed before R1 (the same values).

    Sets ``counts[S_STATUS]``: found (``counts[S_FOUND]`` the goal state), exhausted (the
    proof), full (the memory bound: checked before a state is popped) or still running.
    """
    return _best_first(n_expand, terrain, params, prim_right, prim_left, starts_right,
                       starts_left, bounds, dense, cuts, weight, arr, cache, lazy, table)


@njit(cache=True)
def _rows(starts: np.ndarray, n: int, sv: np.ndarray, root: bool) -> tuple[int, int]:
    """The step rows of a support ``sv`` (:func:`dense_best_first`'s ``starts``)."""
    if starts.shape[0] == 0:
        return 0, n
    if root:
        return int(starts[-2]), int(starts[-1])
    a = int(round(wrap_angle(sv[3]) / YAW_QUANTUM)) + (starts.shape[0] - 2) // 2
    return int(starts[a]), int(starts[a + 1])


@njit(cache=True)
def _verify(arr: StanceArrays, terrain: Terrain, params: SearchParams, v: int) -> float:
    """The body and swing of the step that stored ``v`` (its apex, or < 0: rejected)."""
    p = arr.parent[v]
    swg = arr.start_swing if arr.parent[p] < 0 else arr.sup[arr.parent[p]]
    return step_test(terrain, params, swg, arr.sup[p], int(arr.foot[p]), arr.sup[v])


@njit(cache=True)
def _snapped_bound(terrain: Terrain, bounds: Bounds, dense: DenseField, sv: np.ndarray,
                   nfoot: int, prim: np.ndarray) -> int:
    """The bound of the stance step ``prim`` stores from support ``sv``, landing snapped.

    :func:`dense_bound` at the step's snapped landing (the landing itself where the
    lattice has no footstep adjustment), the swing the support: whether R1 holds there
    or not (a step failing R1 stores nothing, whatever its bound). Where the table of
    :func:`~stairkit.planner.offline.optimal_dense_keys.grid_bound` applies, that is
    read instead (the same value).
    """
    ax, ay, _, ayaw = apply_primitive(terrain.heights, terrain.x0, terrain.y0, terrain.res,
                                      sv[0], sv[1], sv[3], prim[0], prim[1], prim[2])
    qx, qy, _, qa = snap_pose(terrain.heights, terrain.x0, terrain.y0, terrain.res, ax, ay,
                              ayaw)
    return dense_bound(bounds, dense, qx, qy, qa, nfoot, sv)


@njit(cache=True)
def _closer(arr: StanceArrays, params: SearchParams, n: int) -> None:
    """Make ``n`` the closest stance to the goal centre if it is closer."""
    gx, gy = params.goal_x, params.goal_y
    c = arr.counts[D_CLOSEST]
    if (math.hypot(arr.sup[n, 0] - gx, arr.sup[n, 1] - gy)
            < math.hypot(arr.sup[c, 0] - gx, arr.sup[c, 1] - gy)):
        arr.counts[D_CLOSEST] = n


@njit(cache=True)
def _best_first(n_expand: int, terrain: Terrain, params: SearchParams,
                prim_right: np.ndarray, prim_left: np.ndarray, starts_right: np.ndarray,
                starts_left: np.ndarray, bounds: Bounds, dense: DenseField, cuts: Shortcuts,
                weight: float, arr: StanceArrays, cache: SuccessorCache, lazy: bool,
                table: PointBound) -> int:
    """:func:`dense_best_first`'s loop."""
    gx, gy, gr = params.goal_x, params.goal_y, params.goal_r
    cap = arr.sup.shape[0]
    widest = max(prim_right.shape[0], prim_left.shape[0])
    if starts_right.shape[0] > 0:
        widest = int(max(np.max(np.diff(starts_right)), np.max(np.diff(starts_left))))
    cand = np.empty(4)
    partial = lazy and weight == 1.0
    done = 0
    while done < n_expand:
        if arr.counts[S_HEAP] == 0:
            arr.counts[S_STATUS] = EXHAUSTED
            return done
        if arr.counts[S_STATES] + widest > cap:
            arr.counts[S_STATUS] = FULL
            return done
        f = arr.heap_key[0]
        v = heap_pop(arr)
        vslot = key_slot(arr.keys, state_key(arr, cuts, terrain, v))
        w = arr.slot_state[vslot]
        if arr.keys[vslot] != 0 and w != v and (not lazy or arr.g[w] <= arr.g[v]):
            continue  # a shorter path to the same stance replaced it (lazy: as short)
        arr.counts[D_FMAX] = max(arr.counts[D_FMAX], np.int64(round(f + 1e-3 * arr.g[v])))
        if arr.apex[v] == PENDING:
            # dominated: deferred before its own step is tested (planner21)
            if defer_dominated(cache, arr.sup[v], int(arr.foot[v]), int(arr.g[v]), v):
                arr.counts[D_DOMINATED] += 1
                continue
            apex = _verify(arr, terrain, params, v)
            if apex < 0.0:
                arr.counts[S_REJECT - int(apex)] += 1
                if apex == -3.0:  # the stances deferred on the parent's support may hold
                    if not wake_deferred(arr, cache, terrain, bounds, dense, arr.parent[v],
                                         D_LOST):
                        arr.counts[S_STATUS] = FULL
                        return done
                continue  # its key stays free for another parent
            arr.apex[v] = apex
            arr.keys[vslot] = state_key(arr, cuts, terrain, v) + 1
            arr.slot_state[vslot] = v
            _closer(arr, params, v)
        sv = arr.sup[v]
        if math.hypot(sv[0] - gx, sv[1] - gy) <= gr:
            arr.counts[S_FOUND] = v
            arr.counts[S_STATUS] = FOUND
            return done
        swg = arr.start_swing if arr.parent[v] < 0 else arr.sup[arr.parent[v]]
        foot = int(arr.foot[v])
        root = arr.parent[v] < 0
        if not root and lazy:
            if defer_stance(cache, sv, foot, int(arr.g[v]), v):
                arr.counts[D_DOMINATED] += 1
                continue
        elif not root:
            g_free = free_steps(cache, sv, foot)
            if 0 <= g_free <= arr.g[v]:
                arr.counts[D_DOMINATED] += 1
                continue
        # partial expansion: the children of f at most the popped f (first) or equal to it
        f_pop = np.int64(round(f + 1e-3 * arr.g[v]))
        if root:
            first = arr.counts[S_EXPANSIONS] == 0
        else:
            first = f_pop <= arr.g[v] + dense_bound(bounds, dense, sv[0], sv[1], sv[3], foot,
                                                    swg)
        f_next = np.int64(1 << 40)
        done += 1
        arr.counts[S_EXPANSIONS] += 1
        nfoot = 1 - foot
        prims = prim_right if foot == 1 else prim_left
        lo, hi = _rows(starts_right if foot == 1 else starts_left, prims.shape[0], sv, root)
        g_new = arr.g[v] + 1
        swung_out = False
        row = -1 if root else support_row(cache, sv, foot)
        # the bound first (planner20): where a step's landing is its snapped pose (no
        # adjustment), its child's h is known before R1 and kept per support, and a child
        # the partial expansion would not store, nor lower f_next with, is skipped untested
        early = partial and row >= 0 and params.adjust.shape[0] == 0
        land = table.land_right if foot == 1 else table.land_left
        by_grid = early and land.shape[0] == prims.shape[0]
        odd = swing_odd(bounds, sv)
        gx0 = int(round(sv[0] / POS_QUANTUM))
        gy0 = int(round(sv[1] / POS_QUANTUM))
        for k in range(lo, hi):
            hk = H_UNKNOWN
            if early:
                hk = cache.hval[row, k - lo]
                if hk == H_UNKNOWN:
                    hk = OFF_POINTS
                    if by_grid:
                        hk = grid_bound(table, dense, gx0 + land[k, 0], gy0 + land[k, 1],
                                        land[k, 2], nfoot, odd)
                    if hk == OFF_POINTS:
                        hk = _snapped_bound(terrain, bounds, dense, sv, nfoot, prims[k])
                    cache.hval[row, k - lo] = hk
                if hk < 0:
                    continue
                if g_new + hk > f_pop:
                    if g_new + hk >= f_next:
                        continue
                elif not first and g_new + hk < f_pop:
                    continue
            ax, ay, _, ayaw = apply_primitive(terrain.heights, terrain.x0, terrain.y0,
                                              terrain.res, sv[0], sv[1], sv[3], prims[k, 0],
                                              prims[k, 1], prims[k, 2])
            qx, qy, _, qa = snap_pose(terrain.heights, terrain.x0, terrain.y0, terrain.res,
                                      ax, ay, ayaw)
            # a stored support at the snapped landing passed R1 there: no adjustment, the
            # successor is that stance; skip it before the costly tests if no shorter
            slot = key_slot(arr.keys, dense_key(qx, qy, qa, nfoot, sv,
                                                swing_code(cuts, terrain, qx, qy, root)))
            if arr.keys[slot] != 0 and arr.g[arr.slot_state[slot]] <= g_new:
                continue
            if row >= 0 and cache.status[row, k - lo] != UNKNOWN:
                ok, cx, cy, cz, cyaw = stored_landing(cache, row, k - lo, terrain)
            else:
                ok, _, cx, cy, cz, cyaw = dense_successor(terrain, params, sv, foot, prims[k])
                if row >= 0:
                    store_landing(cache, row, k - lo, ok, cx, cy, cyaw)
            if not ok:
                arr.counts[S_REJECT] += 1
                continue
            cand[0], cand[1], cand[2], cand[3] = cx, cy, cz, cyaw
            g_free = -1 if lazy else free_steps(cache, cand, nfoot)
            if 0 <= g_free <= g_new:
                arr.counts[D_DOMINATED] += 1
                continue  # dominated before it is stored
            h = hk if early else dense_bound(bounds, dense, cx, cy, cyaw, nfoot, sv)
            if h < 0:
                continue
            if partial and (g_new + h > f_pop or (not first and g_new + h < f_pop)):
                if g_new + h > f_pop:
                    f_next = min(f_next, np.int64(g_new + h))
                continue  # stored by another partial expansion of v
            key = dense_key(cx, cy, cyaw, nfoot, sv, swing_code(cuts, terrain, cx, cy, root))
            slot = key_slot(arr.keys, key)
            if arr.keys[slot] != 0 and arr.g[arr.slot_state[slot]] <= g_new:
                continue
            if lazy:
                if not r2_stance_ok(foot, sv[0], sv[1], sv[2], sv[3], cx, cy, cz, cyaw,
                                    params.r2):
                    arr.counts[S_REJECT + 1] += 1
                    continue
                apex = PENDING
            else:
                apex = step_test(terrain, params, swg, sv, foot, cand)
                if apex < 0.0:
                    arr.counts[S_REJECT - int(apex)] += 1
                    swung_out = swung_out or apex == -3.0
                    continue
            if lazy and defer_step(cache, cand, nfoot, int(g_new), v):
                arr.counts[D_DOMINATED] += 1
                continue  # dominated already: kept as a deferred step (planner21)
            n = arr.counts[S_STATES]
            for d in range(4):
                arr.sup[n, d] = cand[d]
            arr.foot[n] = nfoot
            arr.parent[n] = v
            arr.g[n] = g_new
            arr.apex[n] = apex
            arr.counts[S_STATES] = n + 1
            if not lazy:
                arr.keys[slot] = key + 1
                arr.slot_state[slot] = n
                _closer(arr, params, n)
            elif defer_dominated(cache, cand, nfoot, int(g_new), n):
                arr.counts[D_DOMINATED] += 1
                continue  # the deferred steps' table full: deferred as a stance
            heap_push(arr, g_new + weight * h - 1e-3 * g_new, n)
        if not root and not swung_out and not lazy:
            record_free(cache, sv, foot, int(arr.g[v]))
        if partial and f_next < (1 << 40):
            heap_push(arr, f_next - 1e-3 * arr.g[v], v)
    return done
