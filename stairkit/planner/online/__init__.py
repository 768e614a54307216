"""Sensor-based footstep planner of paper §4.3 on a map that the robot builds as it walks."""

from stairkit.planner.online.planner import OnlinePlanner
from stairkit.planner.online.types import PLAN_KINDS, OnlineParams, OnlinePlan, Stance

__all__ = ["PLAN_KINDS", "OnlineParams", "OnlinePlan", "OnlinePlanner", "Stance"]
