"""Reading and validating patches (and the patch events) of a world document."""

from __future__ import annotations

import math
from typing import Any

from stairkit.world.checker import Checker
from stairkit.world.events import AddEvent, Event, MoveEvent, RemoveEvent, Trigger
from stairkit.world.geometry import (
    CircleShape,
    PolygonShape,
    RectShape,
    Shape,
    StairsShape,
    polygon_defect,
)
from stairkit.world.schema import Patch
from stairkit.world.yamldoc import KeyPath

__all__ = ["SHAPE_KEYS", "MAX_POLYGON_VERTICES", "MAX_STAIR_STEPS", "MAX_PATCHES", "MAX_EVENTS",
           "read_patch",
           "read_patches", "read_events"]

SHAPE_KEYS = ("rect", "polygon", "circle", "stairs")
MAX_POLYGON_VERTICES = 1000
MAX_STAIR_STEPS = 10000
#: Most patches in a world.
MAX_PATCHES = 10_000
#: Most events in a world.
MAX_EVENTS = 1000
_XY = "[x, y]"


def _rect(ck: Checker, path: KeyPath, value: Any) -> RectShape | None:
    optional = {"min": _XY, "max": _XY, "center": _XY, "size": "[sx, sy]", "yaw": "radians"}
    data = ck.mapping(path, value, {}, optional)
    if data is None:
        return None
    corner_form = "min" in data or "max" in data
    center_form = "center" in data or "size" in data or "yaw" in data
    if corner_form and center_form:
        ck.error(path, "expected either min and max, or center, size and optional yaw, not both")
        return None
    if corner_form:
        for key in ("min", "max"):
            if key not in data:
                ck.error(path + (key,), f"missing (expected {_XY}, with min and max)",
                         ck.doc.line(path))
        lo = ck.xy(path + ("min",), data["min"]) if "min" in data else None
        hi = ck.xy(path + ("max",), data["max"]) if "max" in data else None
        if lo is None or hi is None:
            return None
        if hi[0] <= lo[0] or hi[1] <= lo[1]:
            ck.error(path + ("max",), f"expected max greater than min on both axes, got min "
                     f"{list(lo)} and max {list(hi)}")
            return None
        middle = (0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]))
        return RectShape(middle, (hi[0] - lo[0], hi[1] - lo[1]), 0.0)
    if not center_form:
        ck.error(path, "expected min and max, or center and size (and optional yaw)")
        return None
    for key in ("center", "size"):
        if key not in data:
            ck.error(path + (key,), "missing (expected center and size)", ck.doc.line(path))
    center = ck.xy(path + ("center",), data["center"]) if "center" in data else None
    size = ck.xy(path + ("size",), data["size"], "[sx, sy]") if "size" in data else None
    yaw = ck.number(path + ("yaw",), data.get("yaw", 0.0))
    if size is not None and min(size) <= 0:
        ck.error(path + ("size",), f"expected positive sizes, got {list(size)}")
        return None
    if center is None or size is None or yaw is None:
        return None
    return RectShape(center, size, yaw)


def _polygon(ck: Checker, path: KeyPath, value: Any) -> PolygonShape | None:
    items = ck.sequence(path, value, "[x, y] vertices")
    if items is None:
        return None
    if len(items) > MAX_POLYGON_VERTICES:
        ck.error(path, f"expected at most {MAX_POLYGON_VERTICES} vertices, got {len(items)}")
        return None
    vertices = [ck.numbers(path + (i,), v, 2, "a vertex [x, y]") for i, v in enumerate(items)]
    if any(v is None for v in vertices):
        return None
    points = [(v[0], v[1]) for v in vertices if v is not None]
    if len(points) > 3 and points[0] == points[-1]:
        points.pop()  # an explicitly closed ring
    defect = polygon_defect(tuple(points))
    if defect is not None:
        ck.error(path, f"expected {defect}")
        return None
    return PolygonShape(tuple(points))


def _circle(ck: Checker, path: KeyPath, value: Any) -> CircleShape | None:
    data = ck.mapping(path, value, {"center": _XY, "radius": "a positive number"}, {})
    if data is None:
        return None
    center = ck.xy(path + ("center",), data["center"]) if "center" in data else None
    radius = ck.field(data, path, "radius", ck.number, positive=True)
    if center is None or radius is None:
        return None
    return CircleShape(center, radius)


def _stairs(ck: Checker, path: KeyPath, value: Any) -> StairsShape | None:
    required = {"start": _XY, "yaw": "radians", "width": "a positive number",
                "tread": "a positive number", "rise": "a number", "steps": "a positive integer",
                "from": "a number"}
    data = ck.mapping(path, value, required, {})
    if data is None:
        return None
    values = {key: _stairs_value(ck, path, data, key) for key in required if key in data}
    if len(values) < len(required) or any(v is None for v in values.values()):
        return None
    start = values["start"]
    return StairsShape(start=(start[0], start[1]), yaw=values["yaw"], width=values["width"],
                       tread=values["tread"], rise=values["rise"], steps=values["steps"],
                       from_height=values["from"])


def _stairs_value(ck: Checker, path: KeyPath, data: dict[str, Any], key: str) -> Any:
    """One validated stairs value (a tuple for start, int for steps, float otherwise)."""
    where = path + (key,)
    if key == "start":
        return ck.xy(where, data[key])
    if key == "steps":
        steps = ck.integer(where, data[key], 1)
        if steps is not None and steps > MAX_STAIR_STEPS:
            ck.error(where, f"expected at most {MAX_STAIR_STEPS} steps, got {steps}")
            return None
        return steps
    return ck.number(where, data[key], positive=key in ("width", "tread"))


_SHAPE_READERS = {"rect": _rect, "polygon": _polygon, "circle": _circle, "stairs": _stairs}


def read_patch(ck: Checker, path: KeyPath, value: Any) -> Patch | None:
    """Validate one patch mapping; None (errors recorded) if it is invalid."""
    optional = {"name": "a name", "height": "a number or 'hole'"}
    optional.update({key: "a shape" for key in SHAPE_KEYS})
    data = ck.mapping(path, value, {}, optional)
    if data is None:
        return None
    errors_before = ck.count
    shapes = [key for key in SHAPE_KEYS if key in data]
    if not shapes:
        ck.error(path, f"expected exactly one shape key: {', '.join(SHAPE_KEYS)}")
    for extra in shapes[1:]:
        ck.error(path + (extra,), f"expected exactly one shape per patch, got {shapes[0]} "
                 f"and {extra}")
    name = ck.string(path + ("name",), data["name"], "a non-empty name") if "name" in data else None
    height: float | None = None
    if shapes and shapes[0] == "stairs":
        if "height" in data:
            ck.error(path + ("height",), "expected no height on a stairs patch (tread k has "
                     "height from + k*rise)")
    elif "height" not in data:
        ck.error(path + ("height",), "missing (expected a number or 'hole')", ck.doc.line(path))
    else:
        height = ck.number(path + ("height",), data["height"], allow_hole=True)
    shape: Shape | None = None
    if shapes:
        shape = _SHAPE_READERS[shapes[0]](ck, path + (shapes[0],), data[shapes[0]])
    if shape is None or ck.count > errors_before:
        return None
    return Patch(name=name, height=height, shape=shape, line=ck.doc.line(path))


def read_patches(ck: Checker, path: KeyPath, value: Any) -> tuple[Patch, ...] | None:
    """Validate the patch list (each patch, unique names); None if any patch is invalid."""
    items = ck.sequence(path, value, "patch mappings", MAX_PATCHES)
    if items is None:
        return None
    patches = [read_patch(ck, path + (i,), item) for i, item in enumerate(items)]
    first_line: dict[str, int] = {}
    for i, item in enumerate(items):
        name = item.get("name") if isinstance(item, dict) else None
        if not isinstance(name, str):
            continue
        if name in first_line:
            ck.error(path + (i, "name"), f"expected a unique patch name, {name!r} is already "
                     f"used on line {first_line[name]}")
        else:
            first_line[name] = ck.doc.line(path + (i, "name"))
    if any(p is None for p in patches):
        return None
    return tuple(p for p in patches if p is not None)


_WHEN = "a mapping with one of steps, near (with radius), after"


def _read_trigger(ck: Checker, path: KeyPath, value: Any) -> Trigger | None:
    """A progress event's ``when``: ``{steps: N}``, ``{near: [x, y], radius: r}`` or ``after``."""
    optional = {"steps": "footsteps landed (an integer >= 1)", "near": "[x, y] of the robot",
                "radius": "a distance [m] > 0 (with near)",
                "after": "seconds after the event before it (>= 0)"}
    data = ck.mapping(path, value, {}, optional)
    if data is None:
        return None
    kinds = [key for key in ("steps", "near", "after") if key in data]
    if len(kinds) != 1:
        ck.error(path, f"expected exactly one of steps, near, after, got {kinds or 'none'}",
                 ck.doc.line(path))
        return None
    if ("radius" in data) != (kinds[0] == "near"):
        ck.error(path + ("radius",), "expected 'radius' with 'near' (and only there)",
                 ck.doc.line(path))
        return None
    if kinds[0] == "steps":
        steps = ck.integer(path + ("steps",), data["steps"], 1)
        return None if steps is None else Trigger(steps=steps)
    if kinds[0] == "near":
        near = ck.xy(path + ("near",), data["near"])
        radius = ck.number(path + ("radius",), data["radius"], positive=True)
        return None if near is None or radius is None else Trigger(near=near, radius=radius)
    after = ck.number(path + ("after",), data["after"], non_negative=True)
    return None if after is None else Trigger(after=after)


def read_events(ck: Checker, path: KeyPath, value: Any,
                patches: tuple[Patch, ...] | None) -> tuple[Event, ...] | None:
    """Validate the events (sorted stably by time) against the patch names at each time.

    A progress event (``when`` instead of ``at``) has ``at = inf``: it sorts after every
    timed event, in file order, and the patch names are checked in that order.
    """
    items = ck.sequence(path, value, "event mappings", MAX_EVENTS)
    if items is None:
        return None
    indexed: list[tuple[int, Event]] = []
    for i, item in enumerate(items):
        where = path + (i,)
        optional = {"at": "a time [s] >= 0", "when": _WHEN, "move": "a patch name",
                    "by": "[dx, dy]", "add": "a patch", "remove": "a patch name"}
        data = ck.mapping(where, item, {}, optional)
        if data is None:
            continue
        at: float | None = None
        when: Trigger | None = None
        if ("at" in data) == ("when" in data):
            ck.error(where, "expected exactly one of at (a time [s]) or when "
                     f"({_WHEN}), got {'both' if 'at' in data else 'neither'}",
                     ck.doc.line(where))
        elif "at" in data:
            at = ck.number(where + ("at",), data["at"], non_negative=True)
        else:
            when = _read_trigger(ck, where + ("when",), data["when"])
            at = math.inf if when is not None else None
        actions = [key for key in ("move", "add", "remove") if key in data]
        if len(actions) != 1:
            ck.error(where, f"expected exactly one of move, add, remove, got {actions or 'none'}")
            continue
        action = actions[0]
        if "by" in data and action != "move":
            ck.error(where + ("by",), "expected 'by' only with 'move'")
        line = ck.doc.line(where)
        event: Event | None = None
        if action == "add":
            patch = read_patch(ck, where + ("add",), data["add"])
            if patch is not None and at is not None:
                event = AddEvent(at, patch, line, when)
        else:
            target = ck.string(where + (action,), data[action], "the name of a patch")
            if action == "move":
                if "by" not in data:
                    ck.error(where + ("by",), "missing (expected [dx, dy])", line)
                by = ck.field(data, where, "by", ck.numbers, 2, "[dx, dy]")
                if target is not None and by is not None and at is not None:
                    event = MoveEvent(at, target, (by[0], by[1]), line, when)
            elif target is not None and at is not None:
                event = RemoveEvent(at, target, line, when)
        if event is not None:
            indexed.append((i, event))
    indexed.sort(key=lambda pair: pair[1].at)
    if patches is not None:
        _check_event_names(ck, path, indexed, patches)
    return tuple(event for _, event in indexed)


def _moment(event: Event) -> str:
    """'at t=1.5 s' of a timed event, 'when it fires' of a progress event."""
    return f"at t={event.at:g} s" if event.when is None else "when it fires"


def _check_event_names(ck: Checker, path: KeyPath, indexed: list[tuple[int, Event]],
                       patches: tuple[Patch, ...]) -> None:
    """Replay the events in time order: each named patch must exist when it is used."""
    names = {p.name for p in patches if p.name is not None}
    for index, event in indexed:
        where = path + (index,)
        if isinstance(event, AddEvent):
            name = event.patch.name
            if name is not None and name in names:
                ck.error(where + ("add", "name"), f"expected a new patch name {_moment(event)}"
                         f", {name!r} already exists")
            elif name is not None:
                names.add(name)
            continue
        key = "move" if isinstance(event, MoveEvent) else "remove"
        if event.patch not in names:
            known = ", ".join(sorted(names)) or "none"
            ck.error(where + (key,), f"expected the name of a patch that exists "
                     f"{_moment(event)}, got {event.patch!r} (existing: {known})")
        elif isinstance(event, RemoveEvent):
            names.discard(event.patch)
