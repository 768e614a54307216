"""Weighted best-first search over stances with R2-dense steps: RRT*'s seed off the lattice.

The optimal planner's lattice (:mod:`~stairkit.planner.offline.optimal_kernel`) places each
footstep by a catalogue primitive exactly; on 0.30 m treads at a yaw, a 0.30 m tread climbed
sideways or stairs turning on a landing, the enlarged sole fits a tread only in a window of
2-3 cm, which the catalogue's 8-10 cm spacing misses: the lattice holds no plan there in
300 000 expansions (docs/results.md, "Hard worlds"). This search expands a stance by the
catalogue **and** a regular grid of displacements over R2's admissible set
(:func:`dense_primitives`: ``dx`` in [-dx_minus, dx_plus], the lateral offset in
[ell - dy_minus, ell + dy_plus], the turn in [-dtheta_minus, dtheta_plus]; every one
satisfies eqs. (1) and (3), as RRT*'s choose-parent and rewire joins do), and a candidate
that fails R1 slides onto one patch (:func:`~stairkit.planner.kernels.adjust.
adjust_footstep`, the loop's footstep adjustment). Each successor passes R1, R2, the body
cylinder and the swing by RRT*'s own kernels, so a plan found passes ``stairkit check``.

States are stances keyed by the support footstep (foot, x and y to :data:`POS_QUANTUM`,
yaw to :data:`YAW_QUANTUM`): the first, cheapest stance of a key is kept (hybrid-A*
style; what the swing foot's position changes is left out of the key). The queue order is
g + w h with h the optimal planner's heuristic fields (the distance field's hops, and the
stance field's heading-aware bound where it gives one: off the lattice it may not, and
then the hops plus :data:`OFF_FIELD_PENALTY`); ties pop the deeper state first. Nothing
random is drawn: a search is deterministic, and resumable (every bit of its state lives in
:class:`~stairkit.planner.offline.stance_arrays.StanceArrays`, which grow when full), so
the driver cuts it into chunks of expansions under a budget.

:func:`stance_search` is compiled; :func:`stance_search_reference` is its twin (Python
heap, the same tests and order).
"""

from __future__ import annotations

import heapq
import math

import numpy as np
from numba import njit

from stairkit.planner.kernels.dense_field import DenseField
from stairkit.planner.kernels.grid_cells import wrap_angle
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.requirements import apply_primitive
from stairkit.planner.kernels.stance_field import stance_hops
from stairkit.planner.offline.dense_steps import (
    DENSE_GRID,
    dense_candidate,
    dense_primitives,
    step_test,
)
from stairkit.planner.offline.optimal_heuristic import Bounds
from stairkit.planner.offline.stance_arrays import (
    EXHAUSTED,
    FOUND,
    FULL,
    POS_QUANTUM,
    RUNNING,
    S_EXPANSIONS,
    S_FOUND,
    S_HEAP,
    S_REJECT,
    S_STATES,
    S_STATUS,
    YAW_QUANTUM,
    StanceArrays,
    allocate_stances,
    grow_stances,
    heap_pop,
    heap_push,
    key_slot,
    search_chain,
    stance_key,
)

__all__ = ["POS_QUANTUM", "YAW_QUANTUM", "OFF_FIELD_PENALTY", "DENSE_GRID", "S_STATES",
           "S_HEAP", "S_EXPANSIONS", "S_FOUND", "S_STATUS", "S_REJECT", "RUNNING", "FOUND",
           "EXHAUSTED", "FULL", "StanceArrays", "allocate_stances", "grow_stances",
           "dense_primitives", "dense_steps", "stance_key", "stance_search", "requeue",
           "stance_search_reference", "search_chain"]

#: Added to the hops where the stance field gives no bound (an off-lattice heading).
OFF_FIELD_PENALTY = 4


@njit(cache=True)
def dense_steps(dense: DenseField, x: float, y: float, yaw: float, foot: int) -> int:
    """The dense stance field's bound around a support of any pose; 0: none.

    The field on the dense lattice's points (:func:`~stairkit.planner.kernels.
    dense_field_points.build_point_field`: 2 cm, 0.1 rad; read at lattice poses only) is read
    at the 8 lattice poses around the support (the two points on either side of it in x, in
    y and in yaw), and the smallest bound of those that reach the goal kept: a stance off
    the points lies between them, and on 0.30 m treads its nearest point may have no footing
    where the stance has. 0 (no bound, no pruning) where none reaches the goal, or off the
    field.
    """
    q = dense.quantum
    if q <= 0.0:
        return 0
    npts, bny, bnx = dense.dist.shape[1], dense.dist.shape[2], dense.dist.shape[3]
    ix = int(math.floor((x - dense.ox) / dense.res - 0.5))  # the point at or below x
    iy = int(math.floor((y - dense.oy) / dense.res - 0.5))
    ia = int(math.floor(wrap_angle(yaw) / q)) + dense.offset
    best = -1
    for jy in (iy, iy + 1):
        for jx in (ix, ix + 1):
            if jx < 0 or jy < 0 or jx >= bnx or jy >= bny:
                continue
            for ja in (ia, ia + 1):
                d = int(dense.dist[foot, ja % npts, jy, jx])
                if d >= 0 and (best < 0 or d < best):
                    best = d
    return max(best, 0)


@njit(cache=True)
def _steps_left(bounds: Bounds, dense: DenseField, x: float, y: float, yaw: float,
                foot: int) -> int:
    """Hops, or the stance field's or the dense field's bound where larger; -1: unreachable."""
    hops = bounds.hops
    bny, bnx = hops.shape
    ix = min(max(int(math.floor((x - bounds.x0) / bounds.side)), 0), bnx - 1)
    iy = min(max(int(math.floor((y - bounds.y0) / bounds.side)), 0), bny - 1)
    h1 = int(hops[iy, ix])
    if h1 < 0:
        return -1
    h3 = stance_hops(bounds.stance, bounds.sx0, bounds.sy0, bounds.sside, bounds.points, x, y,
                     yaw, foot)
    h2 = dense_steps(dense, x, y, yaw, foot)
    if h3 < 0:
        return max(h1 + OFF_FIELD_PENALTY, h2)
    return max(h1, h3, h2)


@njit(cache=True)
def _known(arr: StanceArrays, terrain: Terrain, sup: np.ndarray, foot: int, prim: np.ndarray,
           g_new: int) -> bool:
    """True when the primitive's unadjusted landing is a state reached in ``g_new`` or fewer.

    The candidate is then skipped before R1 and the adjustment (the costly tests): a
    shortcut of the seed's search, which adjusts by at most a cell or two.
    """
    x, y, _, yaw = apply_primitive(terrain.heights, terrain.x0, terrain.y0, terrain.res,
                                   sup[0], sup[1], sup[3], prim[0], prim[1], prim[2])
    slot = key_slot(arr.keys, stance_key(x, y, yaw, 1 - foot))
    return bool(arr.keys[slot] != 0 and arr.g[arr.slot_state[slot]] <= g_new)


@njit(cache=True)
def stance_search(n_expand: int, terrain: Terrain, params: SearchParams,
                  prim_right: np.ndarray, prim_left: np.ndarray, bounds: Bounds,
                  dense: DenseField, weight: float, arr: StanceArrays) -> int:
    """Run at most ``n_expand`` expansions; return how many ran.

    Sets ``counts[S_STATUS]``: found (``counts[S_FOUND]`` the goal state), exhausted (no
    state left), full (fewer free states than one expansion may add: checked before the
    next state is popped, so :func:`grow_stances` and another call resume the search
    exactly), or still running.
    """
    gx, gy, gr = params.goal_x, params.goal_y, params.goal_r
    cap = arr.sup.shape[0]
    widest = max(prim_right.shape[0], prim_left.shape[0])
    cand = np.empty(4)
    done = 0
    while done < n_expand:
        if arr.counts[S_HEAP] == 0:
            arr.counts[S_STATUS] = EXHAUSTED
            return done
        if arr.counts[S_STATES] + widest > cap:
            arr.counts[S_STATUS] = FULL
            return done
        v = heap_pop(arr)
        sv = arr.sup[v]
        # the foot as int64, as the other calls pass it (int() keeps numba's int8): one
        # compiled signature of stance_key
        key = stance_key(sv[0], sv[1], sv[3], np.int64(arr.foot[v]))
        if arr.slot_state[key_slot(arr.keys, key)] != v:
            continue  # a cheaper state of the same key replaced it
        if math.hypot(sv[0] - gx, sv[1] - gy) <= gr:
            arr.counts[S_FOUND] = v
            arr.counts[S_STATUS] = FOUND
            return done
        done += 1
        arr.counts[S_EXPANSIONS] += 1
        swg = arr.start_swing if arr.parent[v] < 0 else arr.sup[arr.parent[v]]
        foot = int(arr.foot[v])
        prims = prim_right if foot == 1 else prim_left
        g_new = arr.g[v] + 1
        for k in range(prims.shape[0]):
            if _known(arr, terrain, sv, foot, prims[k], g_new):
                continue
            ok, cx, cy, cz, cyaw = dense_candidate(terrain, params, sv, foot, prims[k])
            if not ok:
                arr.counts[S_REJECT] += 1
                continue
            h = _steps_left(bounds, dense, cx, cy, cyaw, 1 - foot)
            if h < 0:
                continue
            key = stance_key(cx, cy, cyaw, 1 - foot)
            slot = key_slot(arr.keys, key)
            if arr.keys[slot] != 0 and arr.g[arr.slot_state[slot]] <= g_new:
                continue
            cand[0], cand[1], cand[2], cand[3] = cx, cy, cz, cyaw
            apex = step_test(terrain, params, swg, sv, foot, cand)
            if apex < 0.0:
                arr.counts[S_REJECT - int(apex)] += 1
                continue
            n = arr.counts[S_STATES]
            for d in range(4):
                arr.sup[n, d] = cand[d]
            arr.foot[n] = 1 - foot
            arr.parent[n] = v
            arr.g[n] = g_new
            arr.apex[n] = apex
            arr.keys[slot] = key + 1
            arr.slot_state[slot] = n
            arr.counts[S_STATES] = n + 1
            heap_push(arr, g_new + weight * h - 1e-3 * g_new, n)
    return done


@njit(cache=True)
def requeue(bounds: Bounds, dense: DenseField, weight: float, arr: StanceArrays) -> None:
    """Re-key every queued state by g + w h with h read through ``dense``.

    The search goes on with a new bound (rrt23, measured and off by default:
    :data:`~stairkit.planner.offline.seed_dense.SEED_DENSE_REQUEUE`) without losing what it
    expanded: the closed states and the key table stay, only the open states' order
    changes. Their hops are the ones they were queued with, so none becomes unreachable.
    The queue is pushed again entry by entry (its pop order, by priority and then state, is
    a total order, so it does not depend on the heap's layout).
    """
    n = arr.counts[S_HEAP]
    keys = np.empty(n)
    states = arr.heap_state[:n].astype(np.int64)  # int64, as the search pushes them
    for i in range(n):
        v = states[i]
        g = arr.g[v]
        sv = arr.sup[v]
        foot = int(np.int64(arr.foot[v]))  # int64, as the search passes it: one signature
        h = max(_steps_left(bounds, dense, sv[0], sv[1], sv[3], foot), 0)
        keys[i] = g + weight * h - 1e-3 * g
    arr.counts[S_HEAP] = 0
    for i in range(n):
        heap_push(arr, keys[i], states[i])


def stance_search_reference(n_expand: int, terrain: Terrain, params: SearchParams,
                            prim_right: np.ndarray, prim_left: np.ndarray, bounds: Bounds,
                            dense: DenseField, weight: float, start_swing: np.ndarray,
                            start_support: np.ndarray, support_foot: int,
                            switch: tuple[int, DenseField] | None = None
                            ) -> tuple[list[np.ndarray] | None, int]:
    """Twin of :func:`stance_search` from the root: (footsteps of the plan or None, expansions).

    A dictionary of keys and :mod:`heapq` of (priority, state) replace the hash table and
    the compiled heap; the per-candidate tests are the same compiled requirement kernels.
    ``switch`` (expansions, field): after that many expansions without a plan the bound
    reads that dense field and the queue is re-keyed by it (twin of :func:`requeue`).
    """
    sups = [np.asarray(start_support, dtype=np.float64).copy()]
    feet, parents, gs = [int(support_foot)], [-1], [0]
    best = {int(stance_key(sups[0][0], sups[0][1], sups[0][3], feet[0])): 0}
    queue: list[tuple[float, int]] = [(0.0, 0)]
    done = 0
    while queue and done < n_expand:
        if switch is not None and done == switch[0]:
            dense, switch = switch[1], None
            queue = [(gs[s] + weight * max(int(_steps_left(bounds, dense, sups[s][0],
                                                           sups[s][1], sups[s][3], feet[s])),
                                           0) - 1e-3 * gs[s], s) for _, s in queue]
            heapq.heapify(queue)
        _, v = heapq.heappop(queue)
        sv = sups[v]
        if best[int(stance_key(sv[0], sv[1], sv[3], feet[v]))] != v:
            continue
        if math.hypot(sv[0] - params.goal_x, sv[1] - params.goal_y) <= params.goal_r:
            chain = [v]
            while parents[chain[-1]] >= 0:
                chain.append(parents[chain[-1]])
            poses = [np.asarray(start_swing, float).copy()] + [sups[s] for s in reversed(chain)]
            return poses, done
        done += 1
        swg = np.asarray(start_swing, float) if parents[v] < 0 else sups[parents[v]]
        foot = feet[v]
        for prim in (prim_right if foot == 1 else prim_left):
            x, y, _, yaw = apply_primitive(terrain.heights, terrain.x0, terrain.y0,
                                           terrain.res, sv[0], sv[1], sv[3], prim[0], prim[1],
                                           prim[2])
            raw = int(stance_key(x, y, yaw, 1 - foot))
            if raw in best and gs[best[raw]] <= gs[v] + 1:
                continue
            ok, cx, cy, cz, cyaw = dense_candidate(terrain, params, sv, foot, prim)
            if not ok:
                continue
            h = int(_steps_left(bounds, dense, cx, cy, cyaw, 1 - foot))
            key = int(stance_key(cx, cy, cyaw, 1 - foot))
            g_new = gs[v] + 1
            if h < 0 or (key in best and gs[best[key]] <= g_new):
                continue
            cand = np.array([cx, cy, cz, cyaw])
            if step_test(terrain, params, swg, sv, foot, cand) < 0.0:
                continue
            sups.append(cand)
            feet.append(1 - foot)
            parents.append(v)
            gs.append(g_new)
            best[key] = len(sups) - 1
            heapq.heappush(queue, (g_new + weight * h - 1e-3 * g_new, len(sups) - 1))
    return None, done


