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
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from stairkit.planner.kernels.dense_field import DenseField, dense_field_hops
from stairkit.planner.kernels.grid_cells import height_at_point, wrap_angle
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.requirements import apply_primitive
from stairkit.planner.offline.dense_cache import (
    UNKNOWN,
    SuccessorCache,
    free_steps,
    record_free,
    store_landing,
    stored_landing,
    support_row,
)
from stairkit.planner.offline.dense_steps import footstep_fits, place_footstep, step_test
from stairkit.planner.offline.optimal_checks import Shortcuts, is_calm
from stairkit.planner.offline.optimal_heuristic import Bounds, lower_bound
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

__all__ = ["POS_QUANTUM", "YAW_QUANTUM", "D_FMAX", "D_CLOSEST", "D_DOMINATED", "D_COUNTS",
           "snap_pose",
           "dense_key", "dense_successor", "dense_bound", "dense_best_first", "REJECT_R1"]

#: Grid of the lattice's footsteps in x and y [m].
POS_QUANTUM = 0.02
#: ... and in yaw [rad].
YAW_QUANTUM = 0.1
#: Counter: the largest f popped so far (a lower bound on the lattice's plans).
D_FMAX = S_REJECT + 4
#: Counter: the stored state nearest the goal centre.
D_CLOSEST = D_FMAX + 1
#: Counter: states popped and skipped as dominated (their support expanded swing-free).
D_DOMINATED = D_CLOSEST + 1
#: Length of the counters of a dense search.
D_COUNTS = D_DOMINATED + 1
#: :func:`dense_successor`'s code of an R1 rejection (R2, body, swing: -1, -2, -3).
REJECT_R1 = -4.0
_HALF = 1 << 17  # offset of the 18-bit grid coordinates
# swing codes: calm support (0), the grid offset (1 .. 2^16), the swing is the start's
# support, the root itself
_CALM, _ROOT, _ROOT_SELF = 0, (1 << 16) + 1, (1 << 16) + 2


@njit(cache=True)
def snap_pose(heights: np.ndarray, x0: float, y0: float, res: float, x: float, y: float,
              yaw: float) -> tuple[float, float, float, float]:
    """The grid pose nearest (x, y, yaw) and the map height at it: (x, y, z, yaw)."""
    sx = round(x / POS_QUANTUM) * POS_QUANTUM
    sy = round(y / POS_QUANTUM) * POS_QUANTUM
    sa = round(wrap_angle(yaw) / YAW_QUANTUM) * YAW_QUANTUM
    return sx, sy, height_at_point(heights, x0, y0, res, sx, sy), sa


@njit(cache=True)
def dense_key(sup_x: float, sup_y: float, sup_yaw: float, foot: int | np.int64, swg: np.ndarray,
              swing_code: int) -> np.int64:
    """Packed key of a stance: 18 bits each of grid x and y, 7 of yaw, the foot, 17 of swing.

    Args:
        sup_x: Support x on the grid [m].
        sup_y: Support y [m].
        sup_yaw: Support yaw [rad].
        foot: Support foot (0 left, 1 right).
        swg: The swing footstep (x, y, z, yaw).
        swing_code: -1: the swing's grid offset; else that code (calm, root).
    """
    qx = np.int64(round(sup_x / POS_QUANTUM)) + _HALF
    qy = np.int64(round(sup_y / POS_QUANTUM)) + _HALF
    qa = np.int64(round(wrap_angle(sup_yaw) / YAW_QUANTUM)) + 64
    code = np.int64(swing_code)
    if swing_code < 0:
        di = np.int64(round((swg[0] - sup_x) / POS_QUANTUM)) + 32
        dj = np.int64(round((swg[1] - sup_y) / POS_QUANTUM)) + 32
        da = np.int64(round(wrap_angle(swg[3] - sup_yaw) / YAW_QUANTUM)) + 8
        code = (((di << 6) | dj) << 4 | da) + 1
    return ((((qx << 18) | qy) << 7 | qa) << 1 | np.int64(foot)) << 17 | code


@njit(cache=True)
def _code(cuts: Shortcuts, terrain: Terrain, x: float, y: float, root: bool) -> int:
    """The swing code of a stance of support (x, y) whose swing is its parent's support."""
    if is_calm(cuts, terrain, x, y):
        return _CALM
    return _ROOT if root else -1


@njit(cache=True)
def dense_successor(terrain: Terrain, params: SearchParams, sv: np.ndarray, foot: int,
                    prim: np.ndarray) -> tuple[bool, bool, float, float, float, float]:
    """The support footstep a dense step places from support ``sv`` (R1 only).

    Returns:
        (ok, raw, x, y, z, yaw): ok False when R1 fails on the snapped landing and on its
        snapped adjustment; raw True when the snapped landing itself holds (no adjustment).
    """
    heights, x0, y0, res = terrain.heights, terrain.x0, terrain.y0, terrain.res
    ax, ay, _, ayaw = apply_primitive(heights, x0, y0, res, sv[0], sv[1], sv[3], prim[0],
                                      prim[1], prim[2])
    cx, cy, cz, cyaw = snap_pose(heights, x0, y0, res, ax, ay, ayaw)
    if math.isfinite(cz) and footstep_fits(terrain, params, cx, cy, cz, cyaw):
        return True, True, cx, cy, cz, cyaw
    if params.adjust.shape[0] == 0 or not math.isfinite(cz):
        return False, False, cx, cy, cz, cyaw
    ok, bx, by, _, byaw = place_footstep(terrain, params, sv, foot, cx, cy, cz, cyaw)
    if not ok:
        return False, False, cx, cy, cz, cyaw
    cx, cy, cz, cyaw = snap_pose(heights, x0, y0, res, bx, by, byaw)
    ok = math.isfinite(cz) and footstep_fits(terrain, params, cx, cy, cz, cyaw)
    return ok, False, cx, cy, cz, cyaw


@njit(cache=True)
def _state_key(arr: StanceArrays, cuts: Shortcuts, terrain: Terrain, v: int) -> np.int64:
    """The key state ``v`` was stored under."""
    sv = arr.sup[v]
    p = arr.parent[v]
    if p < 0:
        return dense_key(sv[0], sv[1], sv[3], np.int64(arr.foot[v]), arr.start_swing,
                         _ROOT_SELF)
    return dense_key(sv[0], sv[1], sv[3], np.int64(arr.foot[v]), arr.sup[p],
                     _code(cuts, terrain, sv[0], sv[1], p == 0))


@njit(cache=True)
def dense_bound(bounds: Bounds, dense: DenseField, x: float, y: float, yaw: float, foot: int,
                sv: np.ndarray) -> int:
    """Steps left from the stance (support (x, y, yaw) of ``foot``, swing ``sv``); -1: none.

    The larger of the distance field's :func:`~stairkit.planner.offline.optimal_heuristic.
    lower_bound` and the dense stance field's
    :func:`~stairkit.planner.kernels.dense_field.dense_field_hops`.
    """
    h = lower_bound(bounds, x, y, yaw, foot, sv[0], sv[1], sv[3], True)
    if h < 0:
        return -1
    d = dense_field_hops(dense, x, y, yaw, foot)
    if d < 0:
        return -1
    return max(h, d)


@njit(cache=True)
def dense_best_first(n_expand: int, terrain: Terrain, params: SearchParams,
                     prim_right: np.ndarray, prim_left: np.ndarray, bounds: Bounds,
                     dense: DenseField, cuts: Shortcuts, weight: float,
                     arr: StanceArrays, cache: SuccessorCache) -> int:
    """Run at most ``n_expand`` expansions of the A* (module docstring); return how many ran.

    ``weight`` w orders the queue by g + w h (1: A*, the fewest steps; w > 1: weighted A*,
    a plan of at most w times them). ``cache`` keeps each support's landings
    (:mod:`~stairkit.planner.offline.dense_cache`: the same results, fewer R1 tests) and
    the swing-free supports: a stance whose support was already expanded with as few
    steps or fewer and no step rejected by the swing is dominated (every successor it has
    is stored with as few steps), and is neither stored nor expanded (when it was stored
    before the support's expansion, it is skipped when popped); counted in
    ``counts[D_DOMINATED]``.

    Sets ``counts[S_STATUS]``: found (``counts[S_FOUND]`` the goal state), exhausted (the
    proof), full (the memory bound: checked before a state is popped) or still running.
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
        f = arr.heap_key[0]
        v = heap_pop(arr)
        if arr.slot_state[key_slot(arr.keys, _state_key(arr, cuts, terrain, v))] != v:
            continue  # a shorter path to the same stance replaced it
        arr.counts[D_FMAX] = max(arr.counts[D_FMAX], np.int64(round(f + 1e-3 * arr.g[v])))
        sv = arr.sup[v]
        if math.hypot(sv[0] - gx, sv[1] - gy) <= gr:
            arr.counts[S_FOUND] = v
            arr.counts[S_STATUS] = FOUND
            return done
        swg = arr.start_swing if arr.parent[v] < 0 else arr.sup[arr.parent[v]]
        foot = int(arr.foot[v])
        root = arr.parent[v] < 0
        if not root:
            g_free = free_steps(cache, sv, foot)
            if 0 <= g_free <= arr.g[v]:
                arr.counts[D_DOMINATED] += 1
                continue
        done += 1
        arr.counts[S_EXPANSIONS] += 1
        nfoot = 1 - foot
        prims = prim_right if foot == 1 else prim_left
        g_new = arr.g[v] + 1
        swung_out = False
        row = -1 if root else support_row(cache, sv, foot)
        for k in range(prims.shape[0]):
            ax, ay, _, ayaw = apply_primitive(terrain.heights, terrain.x0, terrain.y0,
                                              terrain.res, sv[0], sv[1], sv[3], prims[k, 0],
                                              prims[k, 1], prims[k, 2])
            qx, qy, _, qa = snap_pose(terrain.heights, terrain.x0, terrain.y0, terrain.res,
                                      ax, ay, ayaw)
            # a stored support at the snapped landing passed R1 there: no adjustment, the
            # successor is that stance; skip it before the costly tests if no shorter
            slot = key_slot(arr.keys, dense_key(qx, qy, qa, nfoot, sv,
                                                _code(cuts, terrain, qx, qy, root)))
            if arr.keys[slot] != 0 and arr.g[arr.slot_state[slot]] <= g_new:
                continue
            if row >= 0 and cache.status[row, k] != UNKNOWN:
                ok, cx, cy, cz, cyaw = stored_landing(cache, row, k, terrain)
            else:
                ok, _, cx, cy, cz, cyaw = dense_successor(terrain, params, sv, foot, prims[k])
                if row >= 0:
                    store_landing(cache, row, k, ok, cx, cy, cyaw)
            if not ok:
                arr.counts[S_REJECT] += 1
                continue
            cand[0], cand[1], cand[2], cand[3] = cx, cy, cz, cyaw
            g_free = free_steps(cache, cand, nfoot)
            if 0 <= g_free <= g_new:
                arr.counts[D_DOMINATED] += 1
                continue  # dominated before it is stored
            h = dense_bound(bounds, dense, cx, cy, cyaw, nfoot, sv)
            if h < 0:
                continue
            slot = key_slot(arr.keys, dense_key(cx, cy, cyaw, nfoot, sv,
                                                _code(cuts, terrain, cx, cy, root)))
            if arr.keys[slot] != 0 and arr.g[arr.slot_state[slot]] <= g_new:
                continue
            apex = step_test(terrain, params, swg, sv, foot, cand)
            if apex < 0.0:
                arr.counts[S_REJECT - int(apex)] += 1
                swung_out = swung_out or apex == -3.0
                continue
            n = arr.counts[S_STATES]
            for d in range(4):
                arr.sup[n, d] = cand[d]
            arr.foot[n] = nfoot
            arr.parent[n] = v
            arr.g[n] = g_new
            arr.apex[n] = apex
            arr.keys[slot] = dense_key(cx, cy, cyaw, nfoot, sv,
                                       _code(cuts, terrain, cx, cy, root)) + 1
            arr.slot_state[slot] = n
            arr.counts[S_STATES] = n + 1
            c = arr.counts[D_CLOSEST]
            if (math.hypot(cx - gx, cy - gy)
                    < math.hypot(arr.sup[c, 0] - gx, arr.sup[c, 1] - gy)):
                arr.counts[D_CLOSEST] = n
            heap_push(arr, g_new + weight * h - 1e-3 * g_new, n)
        if not root and not swung_out:
            record_free(cache, sv, foot, int(arr.g[v]))
    return done
