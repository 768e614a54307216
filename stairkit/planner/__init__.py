"""Footstep planning (paper §3.2): plans, requirements R1-R3, RRT*, weighted A*, checker."""

from stairkit.planner.api import PLANNERS, plan_footsteps, plan_world, solve_problem
from stairkit.planner.checker import CheckReport, check_plan
from stairkit.planner.footsteps import FORMAT, Footstep, FootstepPlan, Swing, load_plan
from stairkit.planner.outcome import PlanOutcome, TreeDrawing
from stairkit.planner.problem import PlanningProblem, build_problem, criterion_weights

__all__ = [
    "FORMAT",
    "PLANNERS",
    "CheckReport",
    "Footstep",
    "FootstepPlan",
    "PlanOutcome",
    "PlanningProblem",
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
