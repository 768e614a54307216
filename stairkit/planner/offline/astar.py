"""Weighted A* footstep planner: the baseline of paper §5 (after [6]).

States are stances ``(f_swg, f_sup)``; successors apply every primitive of the catalogue
for the support foot and keep those satisfying R1-R3 (the same compiled kernels as
RRT*). The priority is ``g + w * d / s_max`` with ``d`` the planar distance from the
support footstep to the goal disc and ``s_max`` the longest step of the catalogue
(:attr:`PlannerParams.longest_step`); the paper's comparison uses ``w = 5``. Stances are
identified up to 0.1 mm and 0.1 mrad, so that primitive sequences reaching the same
stance meet. The search is deterministic.
"""

from __future__ import annotations

import heapq
import math
import time

import numpy as np
from numba import njit

from stairkit.errors import PlannerError
from stairkit.planner.kernels.costs import edge_cost
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.requirements import apply_primitive, r1_footstep_ok
from stairkit.planner.kernels.tree_edit import step_apex
from stairkit.planner.problem import PlanningProblem
from stairkit.planner.search import SearchResult, TreeDrawing, rejection_counts

__all__ = ["ASTAR_WEIGHT", "run_astar", "successors"]

#: Heuristic weight w of the paper's Table 4.
ASTAR_WEIGHT = 5.0
_KEY_SCALE = 1e4


@njit(cache=True)
def successors(terrain: Terrain, params: SearchParams, swg: np.ndarray, sup: np.ndarray,
               foot: int, prims: np.ndarray, out: np.ndarray, rejected: np.ndarray) -> int:
    """The feasible successors of stance (swg, sup), in catalogue order.

    Each row of ``out`` receives (x, y, z, yaw, apex, edge cost) of a landing footstep
    that satisfies R1-R3 (the kernels of RRT*); ``rejected`` counts the others by R1, R2,
    body cylinder and swing. Returns the number of rows written.
    """
    n = 0
    cand = np.empty(4)
    for k in range(prims.shape[0]):
        cx, cy, cz, cyaw = apply_primitive(terrain.heights, terrain.x0, terrain.y0,
                                           terrain.res, sup[0], sup[1], sup[3], prims[k, 0],
                                           prims[k, 1], prims[k, 2])
        if not r1_footstep_ok(terrain.heights, terrain.x0, terrain.y0, terrain.res, cx, cy,
                              cz, cyaw, params.half_length, params.half_width):
            rejected[0] += 1
            continue
        cand[0] = cx
        cand[1] = cy
        cand[2] = cz
        cand[3] = cyaw
        h = step_apex(terrain.strict, terrain, params, swg, sup, foot, cand)
        if h < 0.0:
            rejected[-int(h)] += 1
            continue
        out[n, :4] = cand
        out[n, 4] = h
        out[n, 5] = edge_cost(params, terrain, swg[2], cx, cy, cz)
        n += 1
    return n


def _key(swg: np.ndarray, sup: np.ndarray) -> tuple[int, ...]:
    return tuple(int(round(v * _KEY_SCALE)) for v in (*swg[[0, 1, 3]], *sup[[0, 1, 3]]))


def run_astar(problem: PlanningProblem, budget: float | None = None,
              expansions: int | None = None, weight: float = ASTAR_WEIGHT) -> SearchResult:
    """Search until the goal, an empty queue, the budget [s] or ``expansions`` run out."""
    if expansions is None and (budget is None or not budget > 0):
        raise PlannerError(f"budget: expected a positive number of seconds, got {budget!r}")
    terrain, params = problem.terrain(), problem.search
    gx, gy = problem.goal_center
    step = max(problem.params.longest_step, 1e-6)

    def distance(pose: np.ndarray) -> float:
        return math.hypot(pose[0] - gx, pose[1] - gy)

    def heuristic(pose: np.ndarray) -> float:
        return weight * max(distance(pose) - problem.goal_radius, 0.0) / step

    swg = [problem.start_swing.copy()]
    sup = [problem.start_support.copy()]
    foot = [problem.support_foot]
    parent, apex, g = [-1], [0.0], [0.0]
    best_g = {_key(swg[0], sup[0]): 0.0}
    queue = [(heuristic(sup[0]), 0, 0)]
    closest = distance(sup[0])
    done, found = 0, -1
    out = np.empty((max(len(problem.prim_right), len(problem.prim_left)), 6))
    # Compile or load the successor kernel before the clock starts.
    rejected = np.zeros(4, np.int64)
    successors(terrain, params, swg[0], sup[0], foot[0], problem.prim_left, out, rejected)
    rejected[:] = 0
    start = time.perf_counter()
    while queue:
        if expansions is not None and done >= expansions:
            break
        if expansions is None and time.perf_counter() - start >= budget:  # type: ignore[operator]
            break
        _, _, v = heapq.heappop(queue)
        if g[v] > best_g.get(_key(swg[v], sup[v]), math.inf):
            continue
        if distance(sup[v]) <= problem.goal_radius:
            found = v
            break
        done += 1
        prims = problem.prim_right if foot[v] == 1 else problem.prim_left
        count = successors(terrain, params, swg[v], sup[v], foot[v], prims, out, rejected)
        for row in out[:count]:
            cand, h = row[:4], float(row[4])
            cost = g[v] + float(row[5])
            key = _key(sup[v], cand)
            if cost >= best_g.get(key, math.inf):
                continue
            best_g[key] = cost
            swg.append(sup[v].copy())
            sup.append(cand.copy())
            foot.append(1 - foot[v])
            parent.append(v)
            apex.append(h)
            g.append(cost)
            closest = min(closest, distance(cand))
            heapq.heappush(queue, (cost + heuristic(cand), len(g) - 1, len(g) - 1))
    elapsed = time.perf_counter() - start
    support = np.array([s[:3] for s in sup])
    parents = np.array(parent)
    drawing = TreeDrawing(support=support, parent=parents, foot=np.array(foot, dtype=np.int8))
    poses, apexes, cost = None, [], math.inf
    if found >= 0:
        chain = [found]
        while parent[chain[-1]] != -1:
            chain.append(parent[chain[-1]])
        chain.reverse()
        poses = [swg[0].copy()] + [sup[v].copy() for v in chain]
        apexes, cost = [apex[v] for v in chain[1:]], g[found]
    exhausted = found < 0 and not queue
    reason = ("" if found >= 0 else "every stance reachable on the catalogue lattice was expanded"
              if exhausted else "the budget ran out before a stance reached the goal disc")
    nearest = int(np.argmin([distance(pose) for pose in sup]))
    return SearchResult(
        planner="astar", poses=poses, apexes=apexes, cost=cost, iterations=done,
        tree_size=len(g), time_s=elapsed, closest_goal_distance=closest,
        closest_stance=np.stack([swg[nearest], sup[nearest]]),
        rejections=rejection_counts(rejected), drawing=drawing, infeasible=exhausted,
        reason=reason)
