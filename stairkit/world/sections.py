"""Readers of the world sections other than patches: map, start, goal, planner, expect."""

from __future__ import annotations

import math
from typing import Any

from stairkit.errors import InputError
from stairkit.world.checker import Checker
from stairkit.world.criterion import parse_criterion
from stairkit.world.keytable import read_table
from stairkit.world.planner_keys import world_override_keys
from stairkit.world.schema import (
    Expect,
    GoalSpec,
    MapSpec,
    OnlineExpect,
    PlanExpect,
    PlannerOverrides,
    SimulateExpect,
    StartSpec,
)
from stairkit.world.yamldoc import KeyPath

__all__ = ["DEFAULT_RESOLUTION", "GRID_TOLERANCE", "read_map", "read_start", "read_goal",
           "read_planner", "read_expect", "read_criterion"]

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


def read_criterion(ck: Checker, path: KeyPath, value: Any) -> str | None:
    """A criterion text that :func:`parse_criterion` accepts."""
    if not isinstance(value, str):
        ck.error(path, f"expected a criterion (steps, height, clearance or a weighted sum "
                 f"such as 'steps+0.5*clearance'), got {value!r}")
        return None
    try:
        parse_criterion(value)
    except InputError as exc:
        ck.error(path, str(exc))
        return None
    return value


def read_planner(ck: Checker, path: KeyPath, value: Any) -> PlannerOverrides | None:
    """Validate ``planner``: the overridable rows of the planner key table.

    ``criterion``, ``budget`` and ``seed`` become fields of :class:`PlannerOverrides`; the
    other keys (``iterations`` and robot parameters, named as in robot.yaml) go to
    ``extra``, validated against :data:`~stairkit.world.planner_keys.PLANNER_KEYS`.
    """
    values = read_table(ck, path, value, (), world_override_keys())
    if values is None:
        return None
    criterion = values.pop("criterion", None)
    budget = values.pop("budget", None)
    seed = values.pop("seed", None)
    return PlannerOverrides(criterion=criterion, budget=budget, seed=seed, extra=values)


def _plan_expect(ck: Checker, path: KeyPath, value: Any) -> PlanExpect | None:
    optional = {"criterion": "a criterion", "budget": "seconds", "seeds": "a list of seeds",
                "success_rate": "a fraction in [0, 1]", "max_cost": "a number"}
    data = ck.mapping(path, value, {}, optional)
    if data is None:
        return None
    errors_before = ck.count
    criterion = read_criterion(ck, path + ("criterion",), data["criterion"]) \
        if "criterion" in data else None
    budget = ck.number(path + ("budget",), data["budget"], positive=True) \
        if "budget" in data else None
    seeds: tuple[int, ...] | None = None
    if "seeds" in data:
        raw = data["seeds"]
        if not isinstance(raw, list) or not raw or not all(
                isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in raw):
            ck.error(path + ("seeds",), f"expected a non-empty list of integers >= 0, got {raw!r}")
        else:
            seeds = tuple(raw)
    rate = ck.number(path + ("success_rate",), data["success_rate"], non_negative=True,
                     at_most=1.0) if "success_rate" in data else None
    max_cost = ck.number(path + ("max_cost",), data["max_cost"], non_negative=True) \
        if "max_cost" in data else None
    if ck.count > errors_before:
        return None
    return PlanExpect(criterion=criterion, budget=budget, seeds=seeds, success_rate=rate,
                      max_cost=max_cost)


def _simulate_expect(ck: Checker, path: KeyPath, value: Any) -> SimulateExpect | None:
    data = ck.mapping(path, value, {}, {"reaches_goal": "true or false",
                                        "falls": "true or false"})
    if data is None:
        return None
    errors_before = ck.count
    reaches = ck.boolean(path + ("reaches_goal",), data["reaches_goal"]) \
        if "reaches_goal" in data else None
    falls = ck.boolean(path + ("falls",), data["falls"]) if "falls" in data else None
    if ck.count > errors_before:
        return None
    return SimulateExpect(reaches_goal=reaches, falls=falls)


def _online_expect(ck: Checker, path: KeyPath, value: Any) -> OnlineExpect | None:
    data = ck.mapping(path, value, {}, {"reaches_goal": "true or false",
                                        "falls": "true or false",
                                        "max_steps": "an integer >= 1",
                                        "stall": "true or false"})
    if data is None:
        return None
    errors_before = ck.count
    flags = {key: ck.boolean(path + (key,), data[key]) if key in data else None
             for key in ("reaches_goal", "falls", "stall")}
    max_steps = None
    if "max_steps" in data:
        raw = data["max_steps"]
        if isinstance(raw, bool) or not isinstance(raw, int) or raw < 1:
            ck.error(path + ("max_steps",), f"expected an integer >= 1, got {raw!r}")
        else:
            max_steps = raw
    if ck.count > errors_before:
        return None
    return OnlineExpect(max_steps=max_steps, **flags)


def read_expect(ck: Checker, path: KeyPath, value: Any) -> Expect | None:
    """Validate ``expect``: optional ``plan``, ``simulate`` and ``online`` blocks."""
    data = ck.mapping(path, value, {}, {"plan": "a mapping", "simulate": "a mapping",
                                        "online": "a mapping"})
    if data is None:
        return None
    plan = _plan_expect(ck, path + ("plan",), data["plan"]) if "plan" in data else None
    simulate = _simulate_expect(ck, path + ("simulate",), data["simulate"]) \
        if "simulate" in data else None
    online = _online_expect(ck, path + ("online",), data["online"]) \
        if "online" in data else None
    return Expect(plan=plan, simulate=simulate, online=online)
