"""Parameters, stances and plans of the sensor-based planner (paper §4.3, §4.5)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stairkit.robot.online_params import OnlineParams

__all__ = ["OnlineParams", "Stance", "OnlinePlan", "PLAN_KINDS"]

#: What a plan leads to: the goal, the map frontier, a stance from which hidden ground
#: is seen (planner.online.viewing), the valid part of the previous plan (fallback of
#: §4.5), or nothing beyond the stance.
PLAN_KINDS = ("goal", "frontier", "view", "fallback", "stance")


@dataclass(frozen=True)
class Stance:
    """A double-support stance: vertex v = (f_swg, f_sup).

    Attributes:
        swing: Footstep (x, y, z, yaw) the next step lifts.
        support: Footstep (x, y, z, yaw) of the support foot.
        support_foot: Foot of ``support`` (0 left, 1 right).
    """

    swing: np.ndarray
    support: np.ndarray
    support_foot: int


@dataclass(frozen=True)
class OnlinePlan:
    """Result of one invocation: the branch from the root to v*.

    Attributes:
        poses: (n, 4) footsteps, the root's swing and support first [m, rad].
        first_foot: Foot of ``poses[0]`` (0 left, 1 right); feet alternate.
        apexes: (n - 2,) swing apex of each step [m].
        kind: One of :data:`PLAN_KINDS`.
        cost: c(v*) (0 for a bare stance).
        time_s: Wall time of the invocation [s].
        iterations: Expansion iterations run.
        tree_size: Vertices in the tree after the invocation.
        reused: Vertices kept from the previous tree (after updating).
        removed: Vertices removed while updating.
        frontier: Number of frontier vertices V_fron.
        kept: Steps of the previous plan, from this invocation's root on, that are still
            valid on this invocation's map (the surviving prefix after Updating).
        look_at: Where the camera looks while the plan is walked (world (x, y, z) [m]);
            None: at the subgoal (§4.4).
    """

    poses: np.ndarray
    first_foot: int
    apexes: np.ndarray
    kind: str
    cost: float
    time_s: float
    iterations: int
    tree_size: int
    reused: int
    removed: int
    frontier: int
    kept: int = 0
    look_at: np.ndarray | None = None

    @property
    def n_steps(self) -> int:
        """Steps of the plan."""
        return len(self.poses) - 2

    @property
    def subgoal(self) -> np.ndarray:
        """The last footstep f^{j+n|j} (x, y, z, yaw)."""
        return self.poses[-1].copy()
