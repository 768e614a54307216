"""Footstep planning (paper §3.2): plans, requirements R1-R3, RRT*, weighted A*, checker.

Layout (docs/architecture.md): ``kernels/`` (compiled kernels), ``offline/`` (RRT*, A*),
``online/`` (the sensor-based planner of §4.3); plans, problem, search result, outcome,
checker and API at the top.
"""

from stairkit.planner.api import PLANNERS, PlanOptions, plan_footsteps, plan_world, solve_problem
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
