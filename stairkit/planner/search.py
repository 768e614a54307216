"""What every footstep search returns, before its branch becomes a plan: :class:`SearchResult`.

RRT* (:func:`~stairkit.planner.offline.rrtstar.run_rrtstar`), weighted A*
(:func:`~stairkit.planner.offline.astar.run_astar`) and any further off-line planner return
one :class:`SearchResult`, so that :func:`~stairkit.planner.api.solve_problem` turns each
into a :class:`~stairkit.planner.outcome.PlanOutcome` the same way. Besides the plan it
carries what explains a failure: the stance that came closest to the goal, the
requirement that rejected the expansions (:data:`REJECTIONS`), and, for a planner able to
prove it, that no plan exists within its search space and why.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from stairkit.planner.kernels.tree import TreeArrays, branch_to_root

__all__ = ["REJECTIONS", "SearchResult", "TreeDrawing", "rejection_counts", "tree_branch",
           "tree_drawing"]

#: Names of the rejection counts: R1 of the candidate footstep, R2 of the step, the body
#: cylinder and the swing of R3.
REJECTIONS = ("R1", "R2", "body", "swing")


@dataclass(frozen=True)
class TreeDrawing:
    """Tree edges for drawing: support-foot positions of the vertices and their parents.

    Attributes:
        support: (n, 3) support footstep positions [m].
        parent: (n,) index of each vertex's parent in these arrays (-1: the root).
        foot: (n,) foot of each support (0 left, 1 right).
    """

    support: np.ndarray
    parent: np.ndarray
    foot: np.ndarray

    @property
    def parent_support(self) -> np.ndarray:
        """(n, 3) position of each vertex's parent support (the root: its own)."""
        index = np.where(self.parent >= 0, self.parent, np.arange(len(self.parent)))
        return self.support[index] if len(self.support) else self.support


@dataclass(frozen=True)
class SearchResult:
    """Outcome of one footstep search.

    Attributes:
        planner: Planner name (``rrtstar``, ``astar``, ...).
        poses: Footsteps (x, y, z, yaw) of the plan in order, the initial swing and support
            first; None when the goal was not reached.
        apexes: Apex of swing j, from ``poses[j]`` to ``poses[j + 2]`` [m].
        cost: Cost of the plan (``inf`` without one).
        iterations: Iterations (RRT*) or expansions (best-first searches) run.
        tree_size: Vertices in the tree or states generated.
        time_s: Wall time of the search, compilation excluded [s].
        closest_goal_distance: Smallest planar distance of a support footstep to the goal
            centre [m].
        closest_stance: (2, 4) swing and support footsteps of the stance whose support
            came closest to the goal centre.
        rejections: Candidates rejected per requirement (keys :data:`REJECTIONS`).
        drawing: Edges of the search tree, for drawing.
        tree: The raw RRT* tree (None for other planners), for inspection and tests.
        infeasible: True when the search proved that no plan exists within its search
            space (it did not merely run out of budget).
        reason: Why there is no plan, in words (empty when there is one).
        stats: Further numbers of the planner (states stored, bounds hit, ...).
    """

    planner: str
    poses: list[np.ndarray] | None
    apexes: list[float]
    cost: float
    iterations: int
    tree_size: int
    time_s: float
    closest_goal_distance: float
    closest_stance: np.ndarray
    rejections: Mapping[str, int]
    drawing: TreeDrawing
    tree: TreeArrays | None = field(default=None, repr=False)
    infeasible: bool = False
    reason: str = ""
    stats: Mapping[str, float] = field(default_factory=dict)

    @property
    def success(self) -> bool:
        """Whether the search reached the goal."""
        return self.poses is not None

    @property
    def n_steps(self) -> int:
        """Steps of the plan (0 without one)."""
        return len(self.apexes) if self.poses is not None else 0


def rejection_counts(counts: np.ndarray) -> dict[str, int]:
    """:data:`REJECTIONS` from the counters [4:8] of a tree (or any 4 counters)."""
    values = counts[4:8] if len(counts) >= 8 else counts
    return {name: int(v) for name, v in zip(REJECTIONS, values, strict=True)}


def tree_drawing(tree: TreeArrays) -> TreeDrawing:
    """Edges of the alive vertices of a tree."""
    n = tree.n
    alive = np.flatnonzero(tree.alive[:n])
    position = np.full(n, -1, dtype=np.int64)
    position[alive] = np.arange(alive.size)
    parent = tree.parent[alive]
    parent_index = np.where(parent >= 0, position[np.maximum(parent, 0)], -1)
    return TreeDrawing(support=tree.sup[alive, :3].copy(), parent=parent_index,
                       foot=tree.sup_foot[alive].astype(np.int8))


def tree_branch(tree: TreeArrays, best: int) -> tuple[list[np.ndarray], list[float], float]:
    """Footsteps, apexes and cost of the branch from the root to vertex ``best``."""
    branch = branch_to_root(tree.parent, best)
    poses = [tree.swg[0].copy()] + [tree.sup[v].copy() for v in branch]
    return poses, [float(tree.apex[v]) for v in branch[1:]], float(tree.cost[best])
