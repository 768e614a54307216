"""Retrieval of an invocation's plan (paper §4.3): v* by eq. (8), else by eq. (24).

When the expansion stops, V_goal holds the alive vertices of known z whose support lies
in the goal disc: v* is the cheapest, eq. (8). Otherwise V_fron holds the vertices having
a child whose support z is unspecified, and v* minimizes c(v) + g(v), eq. (24), with g the
cost-to-go of §4.5: ``w_steps`` times the distance from the support to the goal disc
over the longest catalogue step. Two vertices are left out of V_fron: the root (a plan
ending there has no step and explores nothing), and a vertex whose unknown children lie
only on ground viewed from close by often enough without being mapped
(:class:`~stairkit.planner.online.unobservable.FrontierViews`).
"""

from __future__ import annotations

import numpy as np

from stairkit.planner.kernels.expand import FLAG_UNKNOWN
from stairkit.planner.kernels.tree import TreeArrays
from stairkit.planner.online.unobservable import FrontierViews

__all__ = ["select_vertex"]


def select_vertex(tree: TreeArrays, goal: tuple[tuple[float, float], float],
                  longest_step: float, weight: float,
                  views: FrontierViews) -> tuple[str, int, int]:
    """(kind, v*, |V_fron|): ``goal`` (eq. 8), else ``frontier`` (eq. 24), else ``stance``.

    ``stance``: neither set has a vertex; v* is then the root.

    Args:
        tree: The tree after the expansion.
        goal: Goal disc ((x, y), radius) [m].
        longest_step: Longest step of the catalogue [m].
        weight: Cost of one step (``w_steps``).
        views: Views of unknown frontier ground.
    """
    n = tree.n
    alive = tree.alive[:n] != 0
    unknown = (tree.flags[:n] & FLAG_UNKNOWN) != 0
    (gx, gy), radius = goal
    dist = np.hypot(tree.sup[:n, 0] - gx, tree.sup[:n, 1] - gy)
    in_goal = np.flatnonzero(alive & ~unknown & (dist <= radius))
    if in_goal.size:
        return "goal", int(in_goal[np.argmin(tree.cost[in_goal])]), 0
    children = np.flatnonzero(alive & unknown)
    children = children[views.observable(tree.sup[children])]
    frontier = np.unique(tree.parent[children])
    frontier = frontier[frontier > 0]
    if frontier.size == 0:
        return "stance", 0, 0
    to_go = weight * np.maximum(dist[frontier] - radius, 0.0) / max(longest_step, 1e-6)
    total = tree.cost[frontier] + to_go
    return "frontier", int(frontier[np.argmin(total)]), int(frontier.size)

