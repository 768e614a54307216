"""Readers of the world sections other than patches: map, start, goal, planner.

The ``expect`` reader lives in :mod:`stairkit.world.expect`.
"""

from __future__ import annotations

import math
from typing import Any

from stairkit.world.checker import Checker
from stairkit.world.keytable import read_criterion, read_table
from stairkit.world.planner_keys import PAPER_PRESET, preset_clashes, world_override_keys
from stairkit.world.schema import GoalSpec, MapSpec, PlannerOverrides, StartSpec
from stairkit.world.yamldoc import KeyPath

__all__ = ["DEFAULT_RESOLUTION", "GRID_TOLERANCE", "read_map", "read_start", "read_goal",
           "read_planner", "read_criterion"]

#: Default cell size [m].
DEFAULT_RESOLUTION = 0.02
#: Relative tolerance on "each extent span is a whole number of cells".
GRID_TOLERANCE = 1e-9
_POSE = "[x, y, yaw]"


def read_map(ck: Checker, path: KeyPath, value: Any, max_cells: int) -> MapSpec | None:
    """Validate ``map``: resolution, extent (whole cells), base, and the memory guard."""
    data = ck.mapping(path, value, {"extent": "[xmin, ymin, xmax, ymax]"},
                      {"resolution": "a positive number", "base": "a number or 'hole'"})
    if data is None:
        return None
    resolution = ck.number(path + ("resolution",), data.get("resolution", DEFAULT_RESOLUTION),
                           positive=True)
    base = ck.number(path + ("base",), data.get("base", "hole"), allow_hole=True)
    extent = None
    if "extent" in data:
        extent = ck.numbers(path + ("extent",), data["extent"], 4, "[xmin, ymin, xmax, ymax]")
    if extent is None or resolution is None or base is None:
        return None
    xmin, ymin, xmax, ymax = extent
    if xmax <= xmin or ymax <= ymin:
        ck.error(path + ("extent",), f"expected xmax > xmin and ymax > ymin, got {list(extent)}")
        return None
    counts = []
    for axis, span in (("x", xmax - xmin), ("y", ymax - ymin)):
        cells = span / resolution
        if not math.isfinite(cells) or cells > 1e15:
            ck.error(path + ("extent",), f"expected at most {max_cells} cells, the {axis} span "
                     f"{span:g} m is {cells:.3g} cells of {resolution:g} m")
            return None
        count = round(cells)
        if count < 1 or abs(cells - count) > GRID_TOLERANCE * max(1.0, cells):
            ck.error(path + ("extent",), f"expected the {axis} span ({span:g} m) to be a whole "
                     f"number of cells of {resolution:g} m, got {cells:.6g} cells")
            return None
        counts.append(count)
    if counts[0] * counts[1] > max_cells:
        ck.error(path + ("extent",), f"expected at most {max_cells} cells, the map has "
                 f"{counts[0]} x {counts[1]} = {counts[0] * counts[1]} cells (raise the limit "
                 "with STAIRKIT_MAX_CELLS, or use a coarser resolution or a smaller extent)")
        return None
    return MapSpec(resolution=resolution, extent=(xmin, ymin, xmax, ymax), base=base)


def read_start(ck: Checker, path: KeyPath, value: Any) -> StartSpec | None:
    """Validate ``start``: both sole poses and the support foot."""
    data = ck.mapping(path, value, {"left": _POSE, "right": _POSE, "support": "left or right"}, {})
    if data is None:
        return None
    left = ck.numbers(path + ("left",), data["left"], 3, _POSE) if "left" in data else None
    right = ck.numbers(path + ("right",), data["right"], 3, _POSE) if "right" in data else None
    support = None
    if "support" in data:
        support = ck.choice(path + ("support",), data["support"], ("left", "right"))
    if left is None or right is None or support is None:
        return None
    return StartSpec(left=(left[0], left[1], left[2]), right=(right[0], right[1], right[2]),
                     support="left" if support == "left" else "right")


def read_goal(ck: Checker, path: KeyPath, value: Any) -> GoalSpec | None:
    """Validate ``goal``: centre and radius (default 0.5)."""
    data = ck.mapping(path, value, {"center": "[x, y]"}, {"radius": "a positive number"})
    if data is None:
        return None
    center = ck.field(data, path, "center", ck.numbers, 2, "[x, y]")
    radius = ck.number(path + ("radius",), data.get("radius", 0.5), positive=True)
    if center is None or radius is None:
        return None
    return GoalSpec(center=(center[0], center[1]), radius=radius)


def read_planner(ck: Checker, path: KeyPath, value: Any) -> PlannerOverrides | None:
    """Validate ``planner``: the overridable rows of the planner key table.

    ``criterion``, ``budget`` and ``seed`` become fields of :class:`PlannerOverrides`; the
    other keys (``iterations`` and robot parameters, named as in robot.yaml) go to
    ``extra``, validated against :data:`~stairkit.world.planner_keys.PLANNER_KEYS`.
    """
    for key in preset_clashes(value):
        ck.error(path + (key,), f"conflicts with 'preset: paper', which sets {key} to "
                 f"{PAPER_PRESET[key]!r} (remove one of the two)")
    values = read_table(ck, path, value, (), world_override_keys())
    if values is None:
        return None
    criterion = values.pop("criterion", None)
    budget = values.pop("budget", None)
    seed = values.pop("seed", None)
    return PlannerOverrides(criterion=criterion, budget=budget, seed=seed, extra=values)
