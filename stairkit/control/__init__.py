"""Kinematic controller of the walk (paper Fig. 2): CoM and sole references to joint commands.

``WalkReference`` (the gait sampled per control tick: CoM, ZMP, soles, support) ->
``KinematicController`` (one weighted damped least-squares step per tick on the Pinocchio
model, with the measured-state feedback of docs/simulation.md) -> joint position commands.
``swing`` holds the swing-foot trajectory laws and ``swing_shape`` the terrain-shaped swing
heights applied before a walk.
"""

from stairkit.control.controller import KinematicController
from stairkit.control.options import ControllerOptions
from stairkit.control.reference import (
    SUPPORT_DOUBLE,
    SUPPORT_LEFT,
    SUPPORT_RIGHT,
    WalkReference,
    hold_reference,
    reference_from_gait,
    reference_from_timeline,
)
from stairkit.control.swing_shape import ShapedPlan, shape_plan_swings

__all__ = [
    "SUPPORT_DOUBLE",
    "SUPPORT_LEFT",
    "SUPPORT_RIGHT",
    "ControllerOptions",
    "KinematicController",
    "ShapedPlan",
    "WalkReference",
    "hold_reference",
    "reference_from_gait",
    "reference_from_timeline",
    "shape_plan_swings",
]
