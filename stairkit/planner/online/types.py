"""Parameters, stances and plans of the sensor-based planner (paper §4.3, §4.5)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from stairkit.errors import PlannerError

__all__ = ["OnlineParams", "Stance", "OnlinePlan", "PLAN_KINDS"]

#: What a plan leads to: the goal, the map frontier, the valid part of the previous
#: plan (fallback of §4.5), or nothing beyond the stance.
PLAN_KINDS = ("goal", "frontier", "fallback", "stance")


@dataclass(frozen=True)
class OnlineParams:
    """Numbers of the sensor-based planner (``online`` block of ``robot.yaml``).

    Attributes:
        known_ratio: n-bar, known-cell ratio above which a footstep's z is known.
        height_tolerance: z-bar, largest deviation of a known height from z for R1 [m].
        max_depth: kappa-bar, depth bound of the updating traversal.
        k_gamma: k_gamma of eq. (4) used inside zeta, eq. (23) [m/rad].
        swing_tolerance: Known heights are lowered by this for the swing and body tests [m].
        fallback_repeats: Fallbacks in a row after which the robot stops at its subgoal.
        standstill_budget: Longest search while standing still [s].
    """

    known_ratio: float = 0.9
    height_tolerance: float = 0.02
    max_depth: int = 5
    k_gamma: float = 1.0
    swing_tolerance: float = 0.005
    fallback_repeats: int = 2
    standstill_budget: float = 30.0

    @classmethod
    def from_section(cls, section: dict[str, Any]) -> OnlineParams:
        """Read the ``online`` block (other keys ignored); missing keys take the defaults.

        Raises:
            PlannerError: On a value out of range (key and expectation named).
        """
        values: dict[str, Any] = {}
        for name, kind in (("known_ratio", float), ("height_tolerance", float),
                           ("max_depth", int), ("k_gamma", float), ("swing_tolerance", float),
                           ("fallback_repeats", int), ("standstill_budget", float)):
            if name in section:
                try:
                    values[name] = kind(section[name])
                except (TypeError, ValueError) as exc:
                    raise PlannerError(f"online.{name}: expected a number, got "
                                       f"{section[name]!r}") from exc
        params = cls(**values)
        if not 0.0 <= params.known_ratio < 1.0:
            raise PlannerError(f"online.known_ratio: expected a value in [0, 1), got "
                               f"{params.known_ratio}")
        for name in ("height_tolerance", "swing_tolerance", "k_gamma"):
            if not getattr(params, name) >= 0.0:
                raise PlannerError(f"online.{name}: expected a non-negative number")
        if params.max_depth < 1 or params.fallback_repeats < 1:
            raise PlannerError("online.max_depth and online.fallback_repeats: expected >= 1")
        if not params.standstill_budget > 0.0:
            raise PlannerError("online.standstill_budget: expected a positive number [s]")
        return params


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

    @property
    def n_steps(self) -> int:
        """Steps of the plan."""
        return len(self.poses) - 2

    @property
    def subgoal(self) -> np.ndarray:
        """The last footstep f^{j+n|j} (x, y, z, yaw)."""
        return self.poses[-1].copy()
