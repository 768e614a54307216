"""World files (contract §1): safe YAML loading, validation, and the frozen world model.

Example:
    >>> from stairkit.world import load_world  # doctest: +SKIP
    >>> world = load_world("worlds/maze.yaml")  # doctest: +SKIP
    >>> world.map.nx, world.start.support  # doctest: +SKIP
"""

from stairkit.world.checker import HOLE_WORD, WorldValidationError
from stairkit.world.criterion import CRITERIA, format_criterion, parse_criterion
from stairkit.world.events import (
    AddEvent,
    Event,
    MoveEvent,
    RemoveEvent,
    Trigger,
    apply_events,
)
from stairkit.world.expectations import Expect, GoldenTolerance, PlanExpect, SimulateExpect
from stairkit.world.geometry import (
    BOUNDARY_TOLERANCE,
    CircleShape,
    PolygonShape,
    RectShape,
    Shape,
    StairsShape,
)
from stairkit.world.loader import (
    DEFAULT_MAX_CELLS,
    FORMAT_VERSION,
    load_world,
    max_cells_limit,
    parse_world,
)
from stairkit.world.planner_keys import PLANNER_KEYS, WORLD_PLANNER_KEYS
from stairkit.world.schema import (
    HOLE,
    GoalSpec,
    MapSpec,
    Patch,
    PlannerOverrides,
    Pose2D,
    StartSpec,
    World,
    paint_patches,
)
from stairkit.world.sections import DEFAULT_RESOLUTION

__all__ = [
    "BOUNDARY_TOLERANCE",
    "CRITERIA",
    "DEFAULT_MAX_CELLS",
    "DEFAULT_RESOLUTION",
    "FORMAT_VERSION",
    "HOLE",
    "HOLE_WORD",
    "PLANNER_KEYS",
    "WORLD_PLANNER_KEYS",
    "AddEvent",
    "CircleShape",
    "Event",
    "Expect",
    "GoldenTolerance",
    "GoalSpec",
    "MapSpec",
    "MoveEvent",
    "Patch",
    "PlanExpect",
    "PlannerOverrides",
    "PolygonShape",
    "Pose2D",
    "RectShape",
    "RemoveEvent",
    "Shape",
    "SimulateExpect",
    "StairsShape",
    "StartSpec",
    "Trigger",
    "World",
    "WorldValidationError",
    "apply_events",
    "format_criterion",
    "load_world",
    "max_cells_limit",
    "paint_patches",
    "parse_criterion",
    "parse_world",
]
