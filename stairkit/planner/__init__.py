"""Footstep planning (paper §3.2): plans, requirements R1-R3, RRT*, weighted A*, checker.

Layout (docs/architecture.md): ``kernels/`` (compiled kernels), ``offline/`` (RRT*, A*),
``online/`` (the sensor-based planner of §4.3); plans, problem, search result, outcome,
checker and API at the top.

The names below are loaded on first use, so that importing one module of the package (the
R2 reachability field of ``stairkit plan``'s early exit, a kernel in a test) does not load
every planner and the maps' distance transform.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from stairkit.planner.api import (
        PLANNERS,
        PlanOptions,
        plan_footsteps,
        plan_world,
        solve_problem,
    )
    from stairkit.planner.checker import CheckReport, check_plan
    from stairkit.planner.footsteps import FORMAT, Footstep, FootstepPlan, Swing, load_plan
    from stairkit.planner.outcome import PlanOutcome
    from stairkit.planner.problem import PlanningProblem, build_problem, criterion_weights
    from stairkit.planner.search import SearchResult, TreeDrawing

__all__ = [
    "FORMAT",
    "PLANNERS",
    "CheckReport",
    "Footstep",
    "FootstepPlan",
    "PlanOptions",
    "PlanOutcome",
    "PlanningProblem",
    "SearchResult",
    "Swing",
    "TreeDrawing",
    "build_problem",
    "check_plan",
    "criterion_weights",
    "load_plan",
    "plan_footsteps",
    "plan_world",
    "solve_problem",
]

_WHERE = {
    "PLANNERS": "api", "PlanOptions": "api", "plan_footsteps": "api", "plan_world": "api",
    "solve_problem": "api", "CheckReport": "checker", "check_plan": "checker",
    "FORMAT": "footsteps", "Footstep": "footsteps", "FootstepPlan": "footsteps",
    "Swing": "footsteps", "load_plan": "footsteps", "PlanOutcome": "outcome",
    "PlanningProblem": "problem", "build_problem": "problem",
    "criterion_weights": "problem", "SearchResult": "search", "TreeDrawing": "search",
}


def __getattr__(name: str) -> Any:
    """The public names of :data:`__all__`, each imported from its module on first use."""
    if name not in _WHERE:
        raise AttributeError(f"module 'stairkit.planner' has no attribute {name!r}")
    return getattr(importlib.import_module(f"stairkit.planner.{_WHERE[name]}"), name)
