"""Informed sampling once a goal plan exists (Informed RRT*, on the on-line tree).

When the tree already holds a goal vertex of ``n`` steps, a plan of fewer steps can only
use supports within the *informed set* (Gammell et al., Informed RRT*, 2014), here in
steps: consecutive supports of a plan are the two feet, at most the catalogue's longest
step ``L`` apart, so every support f of a plan of at most ``n`` steps from the root's
support r to the goal disc (centre g, radius rho) satisfies

    |f - r| + max(|f - g| - rho, 0) <= n L.

p_rand drawn over the map outside that set only grows branches that cannot shorten the
plan; :func:`informed_cells` gives the flat indices of the map cells inside it, and
:func:`goal_phase_terrain` the invocation's maps drawing p_rand from them (``Terrain.cells``,
as the ``walkable`` sampling does) while the tree holds a goal vertex (eq. (8)). Nothing
else changes: the same RRT* loop, goal bias, R1-R3 and retrieval; before a goal plan
exists the draw is the paper's. Measured (docs/online.md, "Measured", online19): 6 steps
fewer over the five on-line worlds in physics at seed 0, none longer.
"""

from __future__ import annotations

import numpy as np

from stairkit.planner.kernels.params import Terrain
from stairkit.planner.kernels.tree import TreeArrays
from stairkit.planner.online.retrieval import goal_vertex
from stairkit.planner.problem import PlanningProblem

__all__ = ["INFORMED_SAMPLING", "goal_phase_terrain", "informed_cells", "informed_mask"]

#: Whether the on-line planner draws p_rand over the informed set while a goal plan exists.
INFORMED_SAMPLING = True


def informed_mask(origin: tuple[float, float], shape: tuple[int, int], resolution: float,
                  root: tuple[float, float], goal: tuple[tuple[float, float], float],
                  reach: float) -> np.ndarray:
    """(ny, nx) bool: the cells whose centre lies in the informed set.

    Args:
        origin: Map grid corner (xmin, ymin) [m].
        shape: Map shape (ny, nx).
        resolution: Cell side [m].
        root: The root's support footstep (x, y) [m].
        goal: Goal disc ((x, y), radius) [m].
        reach: ``n L``, the longest distance the supports of a plan that would be shorter
            than the current one can cover [m].
    """
    ny, nx = int(shape[0]), int(shape[1])
    xs = origin[0] + (np.arange(nx) + 0.5) * resolution
    ys = origin[1] + (np.arange(ny) + 0.5) * resolution
    (gx, gy), radius = goal
    from_root = np.hypot(xs[None, :] - root[0], ys[:, None] - root[1])
    to_goal = np.maximum(np.hypot(xs[None, :] - gx, ys[:, None] - gy) - radius, 0.0)
    return np.asarray(from_root + to_goal <= reach)


def informed_cells(origin: tuple[float, float], shape: tuple[int, int], resolution: float,
                   root: tuple[float, float], goal: tuple[tuple[float, float], float],
                   reach: float, allowed: np.ndarray | None = None) -> np.ndarray:
    """Flat indices (int64) of the cells of :func:`informed_mask`, within ``allowed``.

    Args:
        origin: Map grid corner (xmin, ymin) [m].
        shape: Map shape (ny, nx).
        resolution: Cell side [m].
        root: The root's support footstep (x, y) [m].
        goal: Goal disc ((x, y), radius) [m].
        reach: As :func:`informed_mask` [m].
        allowed: Flat indices the draw is already limited to (``walkable``); None or
            empty: every cell.
    """
    mask = informed_mask(origin, shape, resolution, root, goal, reach).reshape(-1)
    if allowed is not None and len(allowed):
        keep = np.zeros_like(mask)
        keep[allowed] = True
        mask &= keep
    return np.flatnonzero(mask).astype(np.int64)


def goal_phase_terrain(maps: Terrain, tree: TreeArrays, problem: PlanningProblem,
                       shape: tuple[int, int]) -> Terrain:
    """``maps`` drawing p_rand over the informed set while the tree holds a goal plan.

    Args:
        maps: The invocation's maps (their ``cells``: the draw without this rule).
        tree: The tree after the update (its cheapest goal vertex, eq. (8), is the plan).
        problem: The on-line planner's problem (grid, goal, longest step, weights).
        shape: Map shape (ny, nx).

    Returns:
        ``maps`` with ``cells`` the informed set of a plan of at most n - 1 steps (n: the
        goal plan's), within the previous draw; ``maps`` itself without a goal plan, or
        when no cell is left.
    """
    best = goal_vertex(tree, (problem.goal_center, problem.goal_radius))
    if best < 0:
        return maps
    weight = float(problem.weights[0]) if problem.weights[0] > 0 else 1.0
    steps = float(tree.cost[best]) / weight
    reach = max(steps - 1.0, 1.0) * float(problem.params.longest_step)
    cells = informed_cells(problem.origin, shape, problem.resolution,
                           (float(tree.sup[0, 0]), float(tree.sup[0, 1])),
                           (problem.goal_center, problem.goal_radius), reach, maps.cells)
    return maps._replace(cells=cells) if cells.size else maps
