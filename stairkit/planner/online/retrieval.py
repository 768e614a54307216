"""Retrieval of an invocation's plan (paper §4.3): v* by eq. (8), else by eq. (24).

When the expansion stops, V_goal holds the alive vertices of known z whose support lies
in the goal disc: v* is the cheapest, eq. (8). Otherwise V_fron holds the vertices having
a child whose support z is unspecified, and v* minimizes c(v) + g(v), eq. (24), with g the
cost-to-go of §4.5: ``w_steps`` times the distance from the support to the goal disc
over the longest catalogue step (or, when the planner passes one, the steps of the map's
terrain-aware field, :mod:`~stairkit.planner.online.cost_to_go`, off by default); the
previous plan's subgoal stays v* unless another frontier vertex is :data:`KEEP_MARGIN`
steps cheaper (the plan no longer switches between subgoals of nearly equal cost).
Three vertices are left out of V_fron: the root (a plan ending there has no step and
explores nothing), the root's own stance with its feet swapped (the root's child
re-landing the swing foot where it stands: a one-step plan that moves nothing and sees
nothing new), and a vertex whose unknown children lie only on
ground viewed from close by often enough without being mapped
(:class:`~stairkit.planner.online.unobservable.FrontierViews`). Unknown children that can
never be a foothold (their cells' free-space ceilings too low for R1 and R2 after their
parent: :mod:`~stairkit.planner.online.footholds`) count as no unknown children at all.

When neither set has a vertex but such *hidden* ground remains, v* is a viewing stance
(:mod:`~stairkit.planner.online.viewing`, kind ``view``), the plan's gaze on the hidden
cells; if the root is itself one, the look from it is counted and nothing is selected.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from stairkit.planner.kernels.expand import FLAG_UNKNOWN
from stairkit.planner.kernels.guide import FieldGuide
from stairkit.planner.kernels.tree import TreeArrays
from stairkit.planner.online.cost_to_go import steps_to_go
from stairkit.planner.online.footholds import FootholdMaps
from stairkit.planner.online.unobservable import FrontierViews
from stairkit.planner.online.viewing import view_vertex, viewing_stances

__all__ = ["KEEP_MARGIN", "SAME_POSE", "Selection", "goal_vertex", "select_vertex"]


class Selection(NamedTuple):
    """The retrieval's choice.

    Attributes:
        kind: ``goal``, ``frontier``, ``view`` or ``stance``.
        vertex: v* (0: the root).
        frontier: |V_fron|.
        look_at: Gaze (x, y, z) of a ``view`` plan: the hidden cells' centroid [m].
        looked: Flat indices of the hidden cells the root itself views (to be counted
            with :meth:`~stairkit.planner.online.unobservable.FrontierViews.record_afar`).
    """

    kind: str
    vertex: int
    frontier: int
    look_at: np.ndarray | None = None
    looked: np.ndarray | None = None

#: Steps by which a frontier vertex must beat the previous plan's subgoal to replace it.
KEEP_MARGIN = 1.0

#: Position [m] and yaw [rad] within which a footstep is the one the root stands on.
SAME_POSE = (0.01, 0.05)


def _is_root_swapped(tree: TreeArrays, vertices: np.ndarray) -> np.ndarray:
    """Whether each vertex is the root's stance with the feet swapped."""
    def same(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        yaw = np.abs(np.remainder(a[:, 3] - b[3] + np.pi, 2.0 * np.pi) - np.pi)
        return (np.hypot(a[:, 0] - b[0], a[:, 1] - b[1]) <= SAME_POSE[0]) & (yaw <= SAME_POSE[1])
    return same(tree.sup[vertices], tree.swg[0]) & same(tree.swg[vertices], tree.sup[0])


def goal_vertex(tree: TreeArrays, goal: tuple[tuple[float, float], float]) -> int:
    """The cheapest goal vertex, eq. (8): alive, z known, support in the goal disc (-1: none).

    Args:
        tree: The tree.
        goal: Goal disc ((x, y), radius) [m].
    """
    n = tree.n
    (gx, gy), radius = goal
    ok = ((tree.alive[:n] != 0) & ((tree.flags[:n] & FLAG_UNKNOWN) == 0)
          & (np.hypot(tree.sup[:n, 0] - gx, tree.sup[:n, 1] - gy) <= radius))
    in_goal = np.flatnonzero(ok)
    return int(in_goal[np.argmin(tree.cost[in_goal])]) if in_goal.size else -1


def select_vertex(tree: TreeArrays, goal: tuple[tuple[float, float], float],
                  longest_step: float, weight: float, views: FrontierViews,
                  view_distance: float = 0.0, turn_step: float = 0.4,
                  field: FieldGuide | None = None, keep: int = 0,
                  keep_margin: float = KEEP_MARGIN, to_go_weight: float = 1.0,
                  footholds: FootholdMaps | None = None) -> Selection:
    """v*: ``goal`` (eq. 8), else ``frontier`` (eq. 24), else ``view``, else ``stance``.

    ``stance``: no set has a vertex; v* is then the root. Nothing is recorded (the
    expansion calls it to know when to stop).

    Args:
        tree: The tree after the expansion.
        goal: Goal disc ((x, y), radius) [m].
        longest_step: Longest step of the catalogue [m].
        weight: Cost of one step (``w_steps``).
        views: Views of unknown frontier ground.
        view_distance: ``near`` of the viewing stances [m] (their ``far``: the views'
            radius); 0: none.
        turn_step: Largest turn of one catalogue step [rad] (viewing stances).
        field: The terrain-aware cost-to-go field of the invocation's map
            (:mod:`~stairkit.planner.online.cost_to_go`): g(v) is ``weight`` times its
            level at v's support; None: the straight line to the goal disc over
            ``longest_step``.
        keep: The previous plan's subgoal as a vertex of this tree (0: none): while it
            is still a frontier vertex, v* stays it unless another frontier vertex costs
            at least ``keep_margin`` steps less by eq. (24).
        keep_margin: That margin [steps] (``online.keep_margin``; 0: none).
        to_go_weight: Factor on g(v) for the frontier and viewing stances
            (``online.to_go_weight``; 1: eq. (24) as the paper's; above 1 an inflated
            cost to go, as weighted A*: farther frontier vertices nearer the goal first).
        footholds: The invocation's maps for
            :func:`~stairkit.planner.online.footholds.possible_footholds`: unknown children
            that can never be a foothold make no frontier (and no hidden ground); None:
            every unknown child counts.
    """
    n = tree.n
    alive = tree.alive[:n] != 0
    unknown = (tree.flags[:n] & FLAG_UNKNOWN) != 0
    (gx, gy), radius = goal
    dist = np.hypot(tree.sup[:n, 0] - gx, tree.sup[:n, 1] - gy)
    best_goal = goal_vertex(tree, goal)
    if best_goal >= 0:
        return Selection("goal", best_goal, 0)
    every = np.flatnonzero(alive & unknown)
    if footholds is not None and every.size:
        every = every[footholds.possible(views.cells(tree.sup[every]),
                                         tree.sup[tree.parent[every], 2])]
    observable = views.observable(tree.sup[every])
    children = every[observable]
    frontier = np.unique(tree.parent[children])
    frontier = frontier[frontier > 0]
    frontier = frontier[~_is_root_swapped(tree, frontier)]
    straight = np.maximum(dist - radius, 0.0) / max(longest_step, 1e-6)
    to_go = weight * float(to_go_weight) * steps_to_go(field, tree.sup[:n, :2], straight)
    if frontier.size:
        total = tree.cost[frontier] + to_go[frontier]
        best = int(np.argmin(total))
        kept = np.flatnonzero(frontier == keep) if keep > 0 else np.zeros(0, np.int64)
        if kept.size and total[kept[0]] < total[best] + keep_margin * weight:
            best = int(kept[0])
        return Selection("frontier", int(frontier[best]), int(frontier.size))
    hidden = (views.hidden(tree.sup[every[~observable]]) if view_distance > 0
              else np.zeros(0, dtype=np.int64))
    if len(hidden) == 0:
        return Selection("stance", 0, 0)
    targets = views.centres(hidden)
    far = views.radius
    if viewing_stances(tree.swg[:1], tree.sup[:1], targets, view_distance, far)[0]:
        return Selection("stance", 0, 0, looked=hidden)  # looked at from here
    best = view_vertex(tree, targets, view_distance, far, to_go, weight, turn_step)
    if best == 0:
        return Selection("stance", 0, 0)
    centre = targets.mean(axis=0)
    return Selection("view", best, 0, np.array([centre[0], centre[1], float(tree.sup[best, 2])]))

