"""Planner outcomes: the retrieved branch turned into a :class:`FootstepPlan` (eq. (8)).

Footstep ``k`` of a plan is lifted at ``t = T_first + k * (T_ss + T_ds)``, where
``T_first`` is the gait's initial rest plus one double support (docs/gait.md); swing ``j``
is sampled at :data:`~stairkit.planner.kernels.swing.SWING_SAMPLES` equally spaced times of
its single support phase, both ends included, with the apex the planner found for that
edge.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from stairkit.planner.footsteps import Footstep, FootstepPlan, Swing, step_origins
from stairkit.planner.kernels.swing import SWING_SAMPLES, swing_points
from stairkit.planner.kernels.tree import TreeArrays
from stairkit.planner.problem import FOOT_NAMES, PlanningProblem
from stairkit.planner.search import SearchResult, TreeDrawing

__all__ = ["TreeDrawing", "PlanOutcome", "build_plan"]


@dataclass(frozen=True)
class PlanOutcome:
    """What a planner run produced.

    Attributes:
        success: Whether a plan reaches the goal.
        plan: The plan (None without success).
        cost: Cost of the plan (``inf`` without success).
        iterations: Iterations (RRT*) or expansions (A*) run.
        tree_size: Vertices in the tree (RRT*) or states generated (A*).
        closest_goal_distance: Smallest planar distance of a support footstep to the goal
            centre [m].
        time_s: Wall time of the search, compilation excluded [s].
        compile_s: Time spent compiling or loading kernels in this call [s].
        tree: Edges for drawing.
        planner: Planner name (``rrtstar`` or ``astar``).
        criterion: Canonical criterion text.
        seed: Random seed of the run.
        search_tree: The raw tree arrays (RRT* only), for inspection and tests.
        search: The search result itself (closest stance, rejections, proof of
            infeasibility).
        reason: Why there is no plan (a distance-field proof, the optimal planner's proof
            or bound, and the closest stance explained); empty otherwise.
    """

    success: bool
    plan: FootstepPlan | None
    cost: float
    iterations: int
    tree_size: int
    closest_goal_distance: float
    time_s: float
    compile_s: float
    tree: TreeDrawing
    planner: str = "rrtstar"
    criterion: str = "steps"
    seed: int = 0
    search_tree: TreeArrays | None = field(default=None, repr=False)
    search: SearchResult | None = field(default=None, repr=False)
    reason: str = ""

    @property
    def n_steps(self) -> int:
        """Number of steps of the plan (0 without one)."""
        return self.plan.n_steps if self.plan is not None else 0

    def summary(self) -> str:
        """One line: success, cost, steps, iterations, tree size, time."""
        head = (f"{'success' if self.success else 'no plan'}: cost {self.cost:.3f}, "
                f"{self.n_steps} steps, " if self.success else "no plan: ")
        tail = (f"{self.iterations} iterations, tree size {self.tree_size}, "
                f"time {self.time_s:.3f} s")
        if not self.success:
            tail += f", closest distance to the goal centre {self.closest_goal_distance:.3f} m"
            if self.reason:
                tail += f"; {self.reason}"
        return head + tail


def build_plan(problem: PlanningProblem, poses: list[np.ndarray], first_foot: int,
               apexes: list[float], timing: tuple[float, ...], meta: dict[str, Any],
               result: dict[str, Any], feet: Sequence[int] | None = None) -> FootstepPlan:
    """Assemble a footstep plan.

    Args:
        problem: The problem that was solved.
        poses: Footsteps (x, y, z, yaw) in order, the initial swing and support first.
        first_foot: Foot of ``poses[0]`` (0 left, 1 right); feet alternate.
        apexes: Apex of swing j (from the footstep its foot leaves to ``poses[j + 2]``).
        timing: (T_ss, T_ds, T_first) [s]: single and double support durations and the
            time the first swing foot lifts (the gait's initial rest plus one double
            support; 0 if omitted). Footstep ``k`` is lifted at ``T_first + k (T_ss + T_ds)``.
        meta: ``world``, ``world_sha256``, ``robot`` and ``planner`` entries.
        result: The ``result`` block (success, cost, iterations, ...).
        feet: The foot of every footstep instead, where a foot may step twice in a row
            (the footsteps an on-line walk executed); swing j leaves its foot's last
            footstep (:func:`~stairkit.planner.footsteps.step_origins`).
    """
    t_ss, t_ds = float(timing[0]), float(timing[1])
    t_first = float(timing[2]) if len(timing) > 2 else 0.0
    if feet is None:
        feet = [(first_foot + k) % 2 for k in range(len(poses))]
    steps = tuple(
        Footstep(FOOT_NAMES[feet[k]], float(p[0]), float(p[1]), float(p[2]),
                 float(p[3]), t_first + k * (t_ss + t_ds))
        for k, p in enumerate(poses)
    )
    origins = step_origins(feet)
    swings = []
    for j, h in enumerate(apexes):
        left = origins[j][0]
        points, _ = swing_points(poses[left], poses[j + 2], h, SWING_SAMPLES)
        swings.append(Swing(left, j + 2, float(h), points))
    return FootstepPlan(
        world=str(meta.get("world", "")), world_sha256=str(meta.get("world_sha256", "")),
        robot=str(meta.get("robot", "")), planner=dict(meta.get("planner", {})),
        result=dict(result),
        timing={"single_support_s": t_ss, "double_support_s": t_ds, "first_lift_s": t_first},
        footsteps=steps, swings=tuple(swings),
        extra={"goal": {"center": list(problem.goal_center),
                        "radius": problem.goal_radius + problem.goal_margin}},
    )
