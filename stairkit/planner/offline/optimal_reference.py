"""Readable Python twin of the optimal planner's compiled search (used by the tests).

:func:`search_reference` runs the best-first search of
:mod:`~stairkit.planner.offline.optimal_kernel` in plain Python: the same lattice keys,
the same bucket order, the numpy twins of R1-R3 and of the heuristic. It is meant for
small worlds, where tests compare it with :func:`~stairkit.planner.offline.optimal.
run_optimal` and with an exhaustive search.
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.distance_field import DistanceField
from stairkit.planner.kernels.fine_double import NO_DOUBLE
from stairkit.planner.kernels.fine_field import NO_FINE, FineField
from stairkit.planner.kernels.requirements import (
    apply_primitive,
    body_clear_reference,
    r1_footstep_ok_reference,
    r2_stance_ok_reference,
)
from stairkit.planner.kernels.stance_field import StanceField
from stairkit.planner.kernels.swing import swing_min_apex_reference
from stairkit.planner.offline.optimal_checks import Shortcuts
from stairkit.planner.offline.optimal_heuristic import lower_bound_reference, problem_fine_fields
from stairkit.planner.offline.optimal_kernel import (
    CALM_PRIM,
    COARSE_EXPANSIONS,
    DOUBLE_EXPANSIONS,
    ROOT_PRIM,
    state_key,
)
from stairkit.planner.problem import PlanningProblem

__all__ = ["search_reference", "step_ok_reference"]


def search_reference(problem: PlanningProblem, field: DistanceField, stance: StanceField,
                     cuts: Shortcuts, max_expansions: int = 10**6,
                     fine: FineField | None = None, coarse: int = COARSE_EXPANSIONS,
                     double: FineField | None = None, double_at: int = DOUBLE_EXPANSIONS
                     ) -> tuple[int, int]:
    """Python twin of the compiled search: (steps of the plan or -1, expansions).

    Same lattice keys, same bucket order (last pushed first within one f), the numpy twins
    of R1-R3, the same switches to the fine field after ``coarse`` expansions and to its
    double steps after ``double_at`` (the open states re-keyed in increasing order, as
    :func:`~stairkit.planner.offline.optimal_kernel.requeue`); meant for small worlds.
    ``fine`` None: the fine field of the problem and its double steps, as
    :func:`run_optimal` builds them; else ``fine`` and ``double`` (None: no double steps).
    """
    if fine is None:
        final, final_double = problem_fine_fields(problem, field, stance, cuts)
    else:
        final, final_double = fine, (NO_DOUBLE if double is None else double)
    fine = final if coarse <= 0 else NO_FINE
    double = final_double if coarse <= 0 and double_at <= 0 else NO_DOUBLE
    (x0, y0), res = problem.origin, problem.resolution
    hl, hw = problem.half_footprint
    bounds = problem.r2_bounds
    gx, gy = problem.goal_center
    sup = [problem.start_support.copy()]
    foot, parent, prim, g = [problem.support_foot], [-1], [ROOT_PRIM], [0]
    s0 = sup[0]
    best_state = {int(state_key(s0[0], s0[1], s0[3], foot[0], ROOT_PRIM)): 0}
    buckets: dict[int, list[int]] = {}
    h0 = lower_bound_reference(field, stance, s0, foot[0], None, fine, double)
    if h0 < 0:
        return -1, 0
    buckets.setdefault(h0, []).append(0)
    expansions = 0
    while buckets and expansions < max_expansions:
        switch = fine is NO_FINE and expansions >= coarse
        more = (fine is not NO_FINE and double is NO_DOUBLE and final_double is not NO_DOUBLE
                and expansions >= double_at)
        if switch or more:
            fine = final
            double = final_double if more or expansions >= double_at else NO_DOUBLE
            if lower_bound_reference(field, stance, s0, foot[0], None, fine, double) < 0:
                return -1, expansions
            buckets = _requeue(buckets, sup, foot, parent, prim, g, best_state, field, stance,
                               fine, problem.start_swing, double)
            continue
        f = min(buckets)
        v = buckets[f].pop()
        if not buckets[f]:
            del buckets[f]
        sv = sup[v]
        if best_state[int(state_key(sv[0], sv[1], sv[3], foot[v], prim[v]))] != v:
            continue
        if math.hypot(sv[0] - gx, sv[1] - gy) <= problem.goal_radius:
            return g[v], expansions
        expansions += 1
        swg = problem.start_swing if parent[v] < 0 else sup[parent[v]]
        prims = problem.prim_right if foot[v] == 1 else problem.prim_left
        for p, (dx, dy, dth) in enumerate(prims):
            cand = np.array(apply_primitive(problem.heights, x0, y0, res, sv[0], sv[1], sv[3],
                                            dx, dy, dth))
            h = lower_bound_reference(field, stance, cand, 1 - foot[v], sv, fine, double)
            if h < 0:
                continue
            code = CALM_PRIM if _calm_reference(problem, cuts, cand) else p
            key = int(state_key(cand[0], cand[1], cand[3], 1 - foot[v], code))
            if key in best_state and g[best_state[key]] <= g[v] + 1:
                continue
            if not r1_footstep_ok_reference(problem.heights, x0, y0, res, cand[0], cand[1],
                                            cand[2], cand[3], hl, hw):
                continue
            if not step_ok_reference(problem, swg, sv, foot[v], cand, bounds):
                continue
            sup.append(cand)
            foot.append(1 - foot[v])
            parent.append(v)
            prim.append(code)
            g.append(g[v] + 1)
            best_state[key] = len(sup) - 1
            buckets.setdefault(g[-1] + h, []).append(len(sup) - 1)
    return -1, expansions


def _requeue(buckets: dict[int, list[int]], sup: list[np.ndarray], foot: list[int],
             parent: list[int], prim: list[int], g: list[int], best_state: dict[int, int],
             field: DistanceField, stance: StanceField, fine: FineField,
             start_swing: np.ndarray, double: FineField = NO_DOUBLE) -> dict[int, list[int]]:
    """Twin of :func:`~stairkit.planner.offline.optimal_kernel.requeue` (w = 1)."""
    out: dict[int, list[int]] = {}
    for v in sorted(v for bucket in buckets.values() for v in bucket):
        sv = sup[v]
        if best_state[int(state_key(sv[0], sv[1], sv[3], foot[v], prim[v]))] != v:
            continue
        swg = None if parent[v] < 0 else sup[parent[v]]
        h = lower_bound_reference(field, stance, sv, foot[v], swg, fine, double)
        if h >= 0:
            out.setdefault(g[v] + h, []).append(v)
    return out


def _calm_reference(problem: PlanningProblem, cuts: Shortcuts, pose: np.ndarray) -> bool:
    """Twin of :func:`~stairkit.planner.offline.optimal_checks.is_calm`."""
    (x0, y0), res = problem.origin, problem.resolution
    ix, iy = math.floor((pose[0] - x0) / res), math.floor((pose[1] - y0) / res)
    ny, nx = cuts.calm.shape
    return bool(0 <= ix < nx and 0 <= iy < ny and cuts.calm[iy, ix])


def step_ok_reference(problem: PlanningProblem, swg: np.ndarray, sup: np.ndarray, foot: int,
             cand: np.ndarray, bounds: np.ndarray) -> bool:
    """R2, the body cylinder and the swing of one step, with the numpy twins."""
    (x0, y0), res = problem.origin, problem.resolution
    params = problem.params
    hl, hw = problem.half_footprint
    if not r2_stance_ok_reference(foot, sup, cand, bounds):
        return False
    if not body_clear_reference(problem.heights, x0, y0, res, sup, cand, params.z_b,
                                params.r_b, params.body_ahead, params.body_behind):
        return False
    apex = swing_min_apex_reference(problem.heights, x0, y0, res, swg, cand, hl, hw,
                                    params.h_min, params.h_max, params.dh)
    return apex >= 0.0
