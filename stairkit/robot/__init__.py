"""Robot folders: parameters (``robot.yaml``) and kinematic/dynamic models of the URDF."""

from stairkit.robot.control_params import ControlParams
from stairkit.robot.loader import ROBOTS_DIR, available_robots, load_robot, resolve_robot_folder
from stairkit.robot.online_params import CameraParams, MappingParams, OnlineParams, OnlineSection
from stairkit.robot.params import GaitParams, PlannerParams, Robot

__all__ = [
    "ROBOTS_DIR",
    "CameraParams",
    "ControlParams",
    "GaitParams",
    "MappingParams",
    "OnlineParams",
    "OnlineSection",
    "PlannerParams",
    "Robot",
    "available_robots",
    "load_robot",
    "resolve_robot_folder",
]
