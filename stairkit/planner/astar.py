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
from dataclasses import dataclass

import numpy as np

from stairkit.errors import PlannerError
from stairkit.planner.costs import edge_cost
from stairkit.planner.outcome import TreeDrawing
from stairkit.planner.problem import P_HALF_LENGTH, P_HALF_WIDTH, PlanningProblem
from stairkit.planner.requirements import apply_primitive, r1_footstep_ok
from stairkit.planner.tree_edit import step_apex

__all__ = ["ASTAR_WEIGHT", "AStarResult", "run_astar"]

#: Heuristic weight w of the paper's Table 4.
ASTAR_WEIGHT = 5.0
_KEY_SCALE = 1e4


@dataclass(frozen=True)
class AStarResult:
    """Outcome of :func:`run_astar` (poses None when the goal was not reached)."""

    poses: list[np.ndarray] | None
    apexes: list[float]
    cost: float
    expansions: int
    generated: int
    time_s: float
    closest_goal_distance: float
    drawing: TreeDrawing
    closest_stance: tuple[np.ndarray, np.ndarray, int] | None = None


def _key(swg: np.ndarray, sup: np.ndarray) -> tuple[int, ...]:
    return tuple(int(round(v * _KEY_SCALE)) for v in (*swg[[0, 1, 3]], *sup[[0, 1, 3]]))


def run_astar(problem: PlanningProblem, budget: float | None = None,
              expansions: int | None = None, weight: float = ASTAR_WEIGHT) -> AStarResult:
    """Search until the goal, an empty queue, the budget [s] or ``expansions`` run out."""
    if expansions is None and (budget is None or not budget > 0):
        raise PlannerError(f"budget: expected a positive number of seconds, got {budget!r}")
    h_arr, (x0, y0), res = problem.heights, problem.origin, problem.resolution
    P, clear = problem.vector, problem.clearance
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
    closest_v = 0
    done, found = 0, -1
    start = time.perf_counter()
    cand = np.empty(4)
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
        for dx, dy, dth in prims:
            cand[:] = apply_primitive(h_arr, x0, y0, res, sup[v][0], sup[v][1], sup[v][3],
                                      dx, dy, dth)
            if not r1_footstep_ok(h_arr, x0, y0, res, cand[0], cand[1], cand[2], cand[3],
                                  P[P_HALF_LENGTH], P[P_HALF_WIDTH]):
                continue
            h = step_apex(h_arr, x0, y0, res, P, swg[v], sup[v], foot[v], cand)
            if h < 0.0:
                continue
            cost = g[v] + edge_cost(P, clear, x0, y0, res, swg[v][2], cand[0], cand[1], cand[2])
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
            if distance(cand) < closest:
                closest, closest_v = distance(cand), len(g) - 1
            heapq.heappush(queue, (cost + heuristic(cand), len(g) - 1, len(g) - 1))
    elapsed = time.perf_counter() - start
    support = np.array([s[:3] for s in sup])
    parents = np.array(parent)
    drawing = TreeDrawing(support=support, parent=parents, foot=np.array(foot, dtype=np.int8))
    if found < 0:
        stance = (swg[closest_v].copy(), sup[closest_v].copy(), foot[closest_v])
        return AStarResult(None, [], math.inf, done, len(g), elapsed, closest, drawing, stance)
    chain = [found]
    while parent[chain[-1]] != -1:
        chain.append(parent[chain[-1]])
    chain.reverse()
    poses = [swg[0].copy()] + [sup[v].copy() for v in chain]
    return AStarResult(poses, [apex[v] for v in chain[1:]], g[found], done, len(g), elapsed,
                       closest, drawing)
