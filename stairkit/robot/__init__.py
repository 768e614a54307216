"""Robot folders: parameters (``robot.yaml``) and kinematic/dynamic models of the URDF."""

from stairkit.robot.params import (
    ROBOTS_DIR,
    GaitParams,
    PlannerParams,
    Robot,
    available_robots,
    load_robot,
    resolve_robot_folder,
)

__all__ = [
    "ROBOTS_DIR",
    "GaitParams",
    "PlannerParams",
    "Robot",
    "available_robots",
    "load_robot",
    "resolve_robot_folder",
]
