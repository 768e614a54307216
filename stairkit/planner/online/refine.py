"""Refinement of the branch to the subgoal (issue 10 item 3: the pace of the plans).

The retrieval (:mod:`~stairkit.planner.online.retrieval`) returns the tree's branch to v*
as RRT* grew it: each primitive drawn at random (§3.2.3), so with 1500 iterations per
invocation the branch has far more steps than the fewest (measured, online19: the walks
step the catalogue's 0.20 m forward step in 39-48 % of their steps, the optimum in 80-95 %).
Once v* is chosen, :meth:`BranchRefiner.refine` searches a shorter branch to it on the
*known* map (:func:`~stairkit.planner.online.refine_kernel.search_branch`: a bounded
best-first search over the catalogue, with the tests of a known vertex of the on-line
loop), to

* a goal v* (eq. 8): any stance whose support lies in the goal disc;
* a frontier or viewing v* (eq. 24): a stance from which v*'s support is one feasible
  step, so that v* itself, with its unknown children, is the end of the new branch.

When the search finds a branch at least one step cheaper than v*'s, it is inserted below
the root and rewired (:func:`~stairkit.planner.online.refine_kernel.insert_branch_online`):
v* is hung under it (rewire: cheaper and feasible), and so is every vertex near the new
branch that it makes cheaper. The tree therefore stays an RRT* tree; the next invocation
re-roots it as usual, and v* is still the kept subgoal. Every footstep of the new branch
has a known z and satisfies R1 on the known cells, R2, the body volume and the swing on
the strict map (unknown cells obstacles), as a known vertex of the tree does.

Budget (§4.1): with ``--iterations`` (and standing still) the search pops
:data:`REFINE_EXPANSIONS` footsteps at most, so runs stay deterministic; with a wall-time
budget, as many as fit :data:`REFINE_SHARE` of it at the seconds per footstep measured so
far, and the expansion stops that much earlier. :data:`REFINE_BRANCH` turns it on; it is
off by default (docs/online.md "Measured", online21: physics seed 0 shorter on the three
worlds measured, kinematic seed 0 longer on two of five, the mazes not measured in physics).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.tree import TreeArrays, branch_to_root, grow_tree
from stairkit.planner.online.refine_kernel import (
    MODE_GOAL,
    MODE_VERTEX,
    insert_branch_online,
    search_branch,
)
from stairkit.planner.online.retrieval import Selection, goal_vertex
from stairkit.planner.problem import PlanningProblem

__all__ = ["EPSILON", "REFINE_BRANCH", "REFINE_EXPANSIONS", "REFINE_SHARE", "BranchRefiner",
           "Refinement", "branch_guide"]

#: Whether the on-line planner refines the branch to v* (False, the default: the tree's
#: branch, as before; docs/online.md, "Measured", online21: not yet a gain on every world).
REFINE_BRANCH = False
#: Footsteps the search pops and tests at most per invocation.
REFINE_EXPANSIONS = 2000
#: Share of a wall-time budget the refinement may take.
REFINE_SHARE = 0.2
#: Weight of the estimate of the steps left in the search's priority (1: A*).
EPSILON = 1.5
_COMPILED: list[bool] = []  # non-empty once the kernels were called in this process
#: Seconds per popped footstep assumed before one is measured [s].
_FIRST_RATE = 5e-5
#: A search's time per footstep is measured when it popped this many at least; a
#: measurement counts at most ``_RATE_MAX`` [s] (a first call that compiled).
_RATE_MIN_POPPED, _RATE_MAX = 50, 1e-3


class Refinement(NamedTuple):
    """What one refinement did.

    Attributes:
        vertex: v* after it (the same vertex but for ``goal``: the cheapest goal vertex).
        before: v*'s cost before [cost units].
        after: v*'s cost after.
        popped: Footsteps popped and tested.
        inserted: Steps of the branch added to the tree (0: none).
    """

    vertex: int
    before: float
    after: float
    popped: int
    inserted: int


class BranchRefiner:
    """Refines the branch to v* of each invocation (module docstring).

    Args:
        problem: The on-line planner's problem (catalogue, goal, weights).
        search: The on-line search numbers.
    """

    def __init__(self, problem: PlanningProblem, search: SearchParams) -> None:
        self.problem = problem
        self.search = search
        prims = problem.prim_right
        #: The catalogue's longest forward offset [m] and its longest step [m].
        self.forward = max(float(np.max(prims[:, 0])), 1e-3)
        self.longest = max(float(problem.params.longest_step), 1e-3)
        self.goal = (problem.goal_center, float(problem.goal_radius))
        self.rate = _FIRST_RATE  # seconds per popped footstep (a running mean)
        self.last = Refinement(0, 0.0, 0.0, 0, 0)
        self._searched = False  # whether the last invocation searched to its v*
        #: Wall time of the last refinement, search and insertion [s].
        self.spent = 0.0

    def reserve(self, budget: float | None) -> float:
        """Time kept from a wall-time ``budget`` for the refinement [s] (0: none)."""
        if not REFINE_BRANCH or budget is None:
            return 0.0
        return min(REFINE_SHARE * budget, REFINE_EXPANSIONS * self.rate)

    def _expansions(self, budget: float | None) -> int:
        if budget is None:
            return REFINE_EXPANSIONS
        return max(0, min(REFINE_EXPANSIONS, int(self.reserve(budget) / self.rate)))

    def refine(self, tree: TreeArrays, maps: Terrain, selection: Selection,
               budget: float | None, reselect: Callable[[], Selection],
               kept: int = 0) -> Selection:
        """Search a cheaper branch to v* and put it in the tree.

        Args:
            tree: The tree after the expansion (edited in place).
            maps: The invocation's maps.
            selection: The retrieval's choice (kinds other than ``goal``, ``frontier`` and
                ``view`` are returned as they are).
            budget: The invocation's wall-time budget [s]; None (``--iterations``, or
                standing still): :data:`REFINE_EXPANSIONS`.
            reselect: The retrieval again, should the rewiring have removed v* (a
                descendant of a rewired vertex whose swing failed, footnote 8).
            kept: The previous plan's subgoal in this tree (0: none). When it is v* again
                and the previous invocation searched to it, its branch is the one that
                search left (refined, or none shorter found) and is not searched again.

        Returns:
            The selection to walk: v* (``frontier``, ``view``), the cheapest goal vertex
            (``goal``), reached by the refined branch when one was found. :attr:`last`
            tells what was done.
        """
        clock = time.perf_counter()
        self.spent = 0.0
        if REFINE_BRANCH and not _COMPILED:  # both kernels, at the planner's warm-up
            self._compile(tree, maps)
        vertex = int(selection.vertex)
        before = float(tree.cost[vertex]) if vertex > 0 else 0.0
        self.last = Refinement(vertex, before, before, 0, 0)
        expansions = self._expansions(budget)
        again, self._searched = self._searched and vertex == kept > 0, False
        if (not REFINE_BRANCH or vertex <= 0 or selection.kind not in ("goal", "frontier", "view")
                or expansions <= 0 or self.search.volume_unknown_free or again):
            return selection
        self._searched = True
        p, search = self.problem, self.search
        weight = float(search.w_steps) if search.w_steps > 0 else 1.0
        out = np.zeros((int(before / weight) + 2, 4))
        if selection.kind == "goal":
            mode, target, foot = MODE_GOAL, np.array([*p.goal_center, 0.0, 0.0]), 0
        else:
            mode, target, foot = MODE_VERTEX, tree.sup[vertex].copy(), int(tree.sup_foot[vertex])
        m, popped = search_branch(maps, search, p.prim_right, p.prim_left, tree.swg[0].copy(),
                                  tree.sup[0].copy(), int(tree.sup_foot[0]), mode, target, foot,
                                  float(p.goal_radius), before - 0.5 * weight, expansions,
                                  EPSILON, self.forward, self.longest,
                                  branch_guide(tree, vertex), out)
        self.spent = time.perf_counter() - clock
        if popped >= _RATE_MIN_POPPED:
            rate = min(self.spent / popped, _RATE_MAX)
            self.rate = 0.7 * self.rate + 0.3 * rate
        if m == 0:
            self.last = self.last._replace(popped=int(popped))
            return selection
        while tree.n + m + 1 > tree.capacity:
            grow_tree(tree)
        end = int(insert_branch_online(out, m, maps, search, tree.view()))
        best = goal_vertex(tree, self.goal) if selection.kind == "goal" else vertex
        if best < 0 or tree.alive[best] == 0:
            selection = reselect()
            best = int(selection.vertex)
        self.last = Refinement(best, before, float(tree.cost[best]), int(popped),
                               _depth(tree, end))
        self.spent = time.perf_counter() - clock
        return selection._replace(vertex=best)


    def _compile(self, tree: TreeArrays, maps: Terrain) -> None:
        """Compile (or load) the two kernels by calls that do nothing."""
        p, out = self.problem, np.zeros((1, 4))
        search_branch(maps, self.search, p.prim_right, p.prim_left, tree.swg[0].copy(),
                      tree.sup[0].copy(), int(tree.sup_foot[0]), MODE_GOAL, np.zeros(4), 0,
                      0.0, 0.0, 0, EPSILON, self.forward, self.longest,
                      branch_guide(tree, 0), out)
        insert_branch_online(out, 0, maps, self.search, tree.view())
        _COMPILED.append(True)


def branch_guide(tree: TreeArrays, vertex: int) -> np.ndarray:
    """The search's guide: the branch to ``vertex`` as its stance midpoints.

    Returns:
        (k, 3) float64: each midpoint (x, y) [m] and the length of the midpoints' path
        left from it to ``vertex`` [m].
    """
    branch = branch_to_root(tree.parent, vertex)
    points = tree.mid[branch, :2]
    hops = np.hypot(*np.diff(points, axis=0).T)
    left = np.concatenate([np.cumsum(hops[::-1])[::-1], [0.0]])
    return np.ascontiguousarray(np.column_stack([points, left]), dtype=np.float64)


def _depth(tree: TreeArrays, v: int) -> int:
    """Steps from the root to ``v``."""
    steps = 0
    while v > 0:
        v = int(tree.parent[v])
        steps += 1
    return steps
