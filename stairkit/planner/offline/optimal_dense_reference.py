"""Readable twin of the dense lattice's A* (:mod:`~stairkit.planner.offline.optimal_dense_kernel`).

A dictionary of stance keys (tuples: grid x, grid y, grid yaw, foot, swing code) and
:mod:`heapq` replace the hash table and the compiled heap; the heuristic is
:func:`~stairkit.planner.offline.optimal_dense.dense_bound_reference`; the edges are
:func:`dense_edges`, the lattice's definition, which the tests' exhaustive search walks
too. Same order as the compiled loop, so the same expansions and the same plan, the
swing-free supports included (a dictionary of support keys, recording at most
``free_capacity`` supports as the compiled table does), the grid steps (:func:`step_rows`)
and the lazy edges (a stance stored with its body and swing untested enters the
dictionary of keys when popped and tested) with their partial expansions and the
deferral of a dominated stance before its step is tested, or of its step, not stored
as a stance, when generated (planner21).
"""

from __future__ import annotations

import heapq
import math

import numpy as np

from stairkit.planner.kernels.requirements import apply_primitive, r2_stance_ok_reference
from stairkit.planner.offline.dense_cache import FREE_SLOTS
from stairkit.planner.offline.dense_steps import step_test
from stairkit.planner.offline.optimal_checks import is_calm
from stairkit.planner.offline.optimal_dense import DenseLattice, dense_bound_reference, root_bound
from stairkit.planner.offline.optimal_dense_kernel import (
    POS_QUANTUM,
    YAW_QUANTUM,
    dense_successor,
    snap_pose,
)
from stairkit.planner.problem import PlanningProblem

__all__ = ["stance_key_reference", "step_rows", "dense_edges", "dense_search_reference"]


def stance_key_reference(lat: DenseLattice, sup: np.ndarray, foot: int, swg: np.ndarray,
                         root: bool) -> tuple:
    """The stance's key: (grid x, grid y, grid yaw, foot, swing code).

    The swing code is ``"calm"`` where the support is calm, ``"root"`` when the swing is
    the start's support (``root``), else the swing's grid offset from the support.
    """
    ix, iy = round(sup[0] / POS_QUANTUM), round(sup[1] / POS_QUANTUM)
    ia = round(_wrap(sup[3]) / YAW_QUANTUM)
    if is_calm(lat.cuts, lat.terrain, float(sup[0]), float(sup[1])):
        code: object = "calm"
    elif root:
        code = "root"
    else:
        code = (round((swg[0] - sup[0]) / POS_QUANTUM), round((swg[1] - sup[1]) / POS_QUANTUM),
                round(_wrap(swg[3] - sup[3]) / YAW_QUANTUM))
    return (ix, iy, ia, int(foot), code)


def _support(sup: np.ndarray, foot: int) -> tuple[int, int, int, int]:
    """The grid key of a support footstep of ``foot``."""
    return (round(sup[0] / POS_QUANTUM), round(sup[1] / POS_QUANTUM),
            round(_wrap(sup[3]) / YAW_QUANTUM), int(foot))


def _wrap(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def _defer(rec: dict[tuple, list], sk: tuple, g: int, v: int | tuple) -> bool:
    """Defer ``v`` on support ``sk`` if another stance expanded it in <= ``g`` steps.

    ``v``: a stance, or a deferred step (parent, support, key) not stored as a stance.
    """
    r = rec.get(sk)
    if r is None or r[2] is None or r[1] == v or r[0] > g:
        return False
    r[2].append(v)
    return True


def step_rows(lat: DenseLattice, sup: np.ndarray, foot: int, root: bool) -> np.ndarray:
    """The steps of support ``sup`` of ``foot`` (``root``: the start's): (m, 3).

    Every row of the primitives, or with the grid steps the rows of ``sup``'s yaw point
    (the root's: the last rows).
    """
    prims = lat.prim_right if foot == 1 else lat.prim_left
    starts = lat.starts_right if foot == 1 else lat.starts_left
    if starts.shape[0] == 0:
        return prims
    if root:
        return prims[starts[-2]:starts[-1]]
    a = round(_wrap(float(sup[3])) / YAW_QUANTUM) + (starts.shape[0] - 2) // 2
    return prims[starts[a]:starts[a + 1]]


def dense_edges(lat: DenseLattice, swg: np.ndarray, sup: np.ndarray, foot: int,
                root: bool = False) -> list[tuple[np.ndarray, float, int]]:
    """Every edge of stance (swg, sup): (new support footstep, apex, index of the step).

    The step's landing snapped to the grid, adjusted (and snapped) if R1 fails there, then
    R2, the body cylinder and the swing: the lattice's definition (module docstring of
    :mod:`~stairkit.planner.offline.optimal_dense_kernel`). ``root``: the start's stance
    (its own grid steps).
    """
    out = []
    for k, prim in enumerate(step_rows(lat, sup, foot, root)):
        ok, _, cx, cy, cz, cyaw = dense_successor(lat.terrain, lat.search, sup, foot, prim)
        if not ok:
            continue
        cand = np.array([cx, cy, cz, cyaw])
        apex = float(step_test(lat.terrain, lat.search, swg, sup, foot, cand))
        if apex >= 0.0:
            out.append((cand, apex, k))
    return out


def dense_search_reference(problem: PlanningProblem, lat: DenseLattice,
                           n_expand: int = 1 << 40, weight: float = 1.0,
                           free_capacity: int = FREE_SLOTS // 2) -> tuple[int, int, int]:
    """The A* from the start: (steps of the plan or -1, expansions, largest key popped).

    ``weight`` w: the queue order g + w h, as the compiled loop's. ``free_capacity``: most
    swing-free supports recorded (0: no dominance pruning).
    """
    t, s = lat.terrain, lat.search
    sups = [np.asarray(problem.start_support, dtype=np.float64).copy()]
    feet, parents, gs, pending = [int(problem.support_foot)], [-1], [0], [False]
    keys: list[tuple] = [("start",)]
    best = {keys[0]: 0}
    h0 = root_bound(lat, problem)
    if h0 < 0:
        return -1, 0, -1
    queue: list[tuple[float, int]] = [(weight * h0, 0)]
    done, fmax = 0, 0
    free: dict[tuple, int] = {}  # swing-free support -> fewest steps it was expanded at
    rec: dict[tuple, list] = {}  # lazy: support -> [steps, expanded stance, deferred or None]
    gx, gy, gr = s.goal_x, s.goal_y, s.goal_r
    partial = lat.lazy and weight == 1.0
    while queue and done < n_expand:
        f, v = heapq.heappop(queue)
        w = best.get(keys[v], v)
        if w != v and (not lat.lazy or gs[w] <= gs[v]):
            continue
        fmax = max(fmax, round(f + 1e-3 * gs[v]))
        if pending[v]:
            if _defer(rec, _support(sups[v], feet[v]), gs[v], v):
                continue  # dominated: deferred before its own step is tested
            p = parents[v]
            grand = np.asarray(problem.start_swing, float) if parents[p] < 0 else sups[parents[p]]
            apex = step_test(t, s, grand, sups[p], feet[p], sups[v])
            if apex < 0.0:
                if apex == -3.0:  # wake the stances deferred on the parent's support
                    rk = _support(sups[p], feet[p])
                    if rk in rec:
                        for u in reversed(rec[rk][2] or []):
                            if isinstance(u, tuple):  # a deferred step: made a stance now
                                q, cand, key = u
                                sups.append(cand)
                                feet.append(1 - feet[q])
                                parents.append(q)
                                gs.append(gs[q] + 1)
                                keys.append(key)
                                pending.append(True)
                                u = len(sups) - 1
                            su = sups[u]
                            swu = (np.asarray(problem.start_swing, float) if parents[u] < 0
                                   else sups[parents[u]])
                            h = dense_bound_reference(lat, su, feet[u], swu)
                            heapq.heappush(queue, (gs[u] + h - 1e-3 * gs[u], u))
                        rec[rk][2] = None  # unsafe
                continue
            pending[v] = False
            best[keys[v]] = v
        sv = sups[v]
        if math.hypot(sv[0] - gx, sv[1] - gy) <= gr:
            return gs[v], done, fmax
        root = parents[v] < 0
        sk = _support(sv, feet[v])
        if not root and lat.lazy:
            if sk not in rec:
                if len(rec) < free_capacity:
                    rec[sk] = [gs[v], v, []]
            elif _defer(rec, sk, gs[v], v):
                continue  # deferred until a swing from that support fails
            elif gs[v] < rec[sk][0]:
                rec[sk][0], rec[sk][1] = gs[v], v
        elif not root and sk in free and free[sk] <= gs[v]:
            continue  # dominated: that support's every successor is stored as short
        swg = np.asarray(problem.start_swing, float) if root else sups[parents[v]]
        f_pop = round(f + 1e-3 * gs[v])
        first = done == 0 if root else f_pop <= gs[v] + dense_bound_reference(lat, sv, feet[v],
                                                                              swg)
        f_next = None
        done += 1
        foot, g_new = feet[v], gs[v] + 1
        swung_out = False
        for prim in step_rows(lat, sv, foot, root):
            ax, ay, _, ayaw = apply_primitive(t.heights, t.x0, t.y0, t.res, sv[0], sv[1],
                                              sv[3], prim[0], prim[1], prim[2])
            raw = np.array(snap_pose(t.heights, t.x0, t.y0, t.res, ax, ay, ayaw))
            key = stance_key_reference(lat, raw, 1 - foot, sv, root)
            if key in best and gs[best[key]] <= g_new:
                continue
            ok, _, cx, cy, cz, cyaw = dense_successor(t, s, sv, foot, prim)
            if not ok:
                continue
            cand = np.array([cx, cy, cz, cyaw])
            ck = (round(cx / POS_QUANTUM), round(cy / POS_QUANTUM),
                  round(_wrap(cyaw) / YAW_QUANTUM), 1 - foot)
            if not lat.lazy and ck in free and free[ck] <= g_new:
                continue  # dominated before it is stored
            h = dense_bound_reference(lat, cand, 1 - foot, sv)
            if h < 0:
                continue
            if partial and (g_new + h > f_pop or (not first and g_new + h < f_pop)):
                if g_new + h > f_pop:
                    f_next = g_new + h if f_next is None else min(f_next, g_new + h)
                continue  # stored by another partial expansion of v
            key = stance_key_reference(lat, cand, 1 - foot, sv, root)
            if key in best and gs[best[key]] <= g_new:
                continue
            if lat.lazy:
                if not r2_stance_ok_reference(foot, np.asarray(sv), np.asarray(cand), s.r2):
                    continue
                if _defer(rec, ck, g_new, (v, cand, key)):
                    continue  # dominated already: a deferred step, no stance stored
            else:
                apex = step_test(t, s, swg, sv, foot, cand)
                if apex < 0.0:
                    swung_out = swung_out or apex == -3.0
                    continue
                best[key] = len(sups)
            sups.append(cand)
            feet.append(1 - foot)
            parents.append(v)
            gs.append(g_new)
            keys.append(key)
            pending.append(lat.lazy)
            heapq.heappush(queue, (g_new + weight * h - 1e-3 * g_new, len(sups) - 1))
        if not root and not swung_out and not lat.lazy:
            if sk in free:
                free[sk] = min(free[sk], gs[v])
            elif len(free) < free_capacity:
                free[sk] = gs[v]
        if partial and f_next is not None:
            heapq.heappush(queue, (f_next - 1e-3 * gs[v], v))
    return -1, done, fmax
