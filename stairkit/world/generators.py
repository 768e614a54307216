"""The ``generate:`` section of a world: parametric layouts expanded into ordinary patches.

Each item of ``generate`` is a mapping with exactly one generator key:

``stairs``
    Flights of stairs joined by landings: ``flights`` (steps per flight), ``tread``,
    ``rise``, ``width``, ``from``, ``start`` and ``yaw`` of the first flight, ``landing``
    depth, and the turn at each landing: ``turn`` [rad] with ``|turn| <= pi/2`` (0 straight,
    ``pi/2`` an L turning left, negative turning right) or ``layout: straight | L | U``
    (U: the next flight runs back beside the previous one, ``gap`` apart).
``stones``
    A field of stepping stones in the rectangle ``min``..``max``: ``size`` of a stone,
    ``gap`` between stones (one number or ``[gx, gy]``), rows shifted by half a pitch when
    ``stagger``, ``height`` with a uniform ``jitter`` drawn with ``seed`` (heights rounded
    to the millimetre), over ``ground`` (``hole`` by default, a height, or ``none`` to keep
    what lies below).
``grid``
    Copies of one ordinary ``patch`` on a ``count: [nx, ny]`` grid, ``spacing: [dx, dy]``
    apart, the first one moved by ``at: [x, y]``.

The generated patches are painted after the ``patches`` list, in generator order, and are
named ``<name>-<part>`` (``name`` defaults to the generator key and its index). Errors
name the generator's keys: ``FILE:LINE: generate[1].stairs.turn: expected ...``.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from stairkit.world.checker import Checker
from stairkit.world.geometry import PolygonShape, RectShape, StairsShape
from stairkit.world.patches import MAX_STAIR_STEPS, read_patch
from stairkit.world.schema import Patch
from stairkit.world.yamldoc import KeyPath

__all__ = ["GENERATORS", "MAX_GENERATED_PATCHES", "expand_generators", "stairs_flights",
           "stone_field", "patch_grid"]

#: Generator keys, each with what it makes.
GENERATORS = {
    "stairs": "flights of stairs with landings",
    "stones": "a field of stepping stones",
    "grid": "copies of a patch on a grid",
}
#: Most patches all generators of one world may make together.
MAX_GENERATED_PATCHES = 20_000
_LAYOUTS = {"straight": 0.0, "L": 0.5 * math.pi, "U": math.pi}
_XY = "[x, y]"


# -- the layouts, from validated numbers ---------------------------------------------------
def _convex_hull(points: list[tuple[float, float]]) -> tuple[tuple[float, float], ...]:
    """Counter-clockwise convex hull (monotone chain), collinear points dropped."""
    pts = sorted(set((round(x, 12), round(y, 12)) for x, y in points))
    if len(pts) < 3:
        return tuple(pts)

    def cross(o: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list[tuple[float, float]] = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 1e-12:
            lower.pop()
        lower.append(p)
    upper: list[tuple[float, float]] = []
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 1e-12:
            upper.pop()
        upper.append(p)
    return tuple(lower[:-1] + upper[:-1])


def stairs_flights(name: str, start: tuple[float, float], yaw: float, width: float,
                   tread: float, rise: float, flights: list[int], from_height: float,
                   landing: float, turn: float, gap: float = 0.0,
                   line: int = 0) -> list[Patch]:
    """Flights of stairs joined by landings, as patches (flight, landing, flight, ...).

    Args:
        name: Prefix of the patch names (``name-flight1``, ``name-landing1``, ...).
        start: Middle of the leading edge of the first tread (x, y) [m].
        yaw: Direction of travel of the first flight [rad].
        width: Width of the flights [m].
        tread: Tread depth [m].
        rise: Height change per tread [m] (negative: descending).
        flights: Number of treads of each flight.
        from_height: Height before the first tread [m].
        landing: Depth of each landing along the arriving flight [m].
        turn: Change of direction at each landing [rad]: ``|turn| <= pi/2`` turns about
            the landing, ``+-pi`` (U) runs back beside the arriving flight.
        gap: Space between the two flights of a U turn [m].
        line: Line of the generator in the world file.
    """
    patches = []
    height = from_height
    heading = yaw
    x, y = start
    for k, steps in enumerate(flights, start=1):
        shape = StairsShape((x, y), heading, width, tread, rise, steps, height)
        patches.append(Patch(f"{name}-flight{k}", None, shape, line))
        height = shape.tread_height(steps)
        if k == len(flights):
            break
        c, s = math.cos(heading), math.sin(heading)
        ex, ey = x + shape.length * c, y + shape.length * s  # middle of the top edge
        if abs(abs(turn) - math.pi) < 1e-9:
            side = 1.0 if turn > 0 else -1.0
            offset = side * (width + gap)
            centre = (ex + 0.5 * landing * c - 0.5 * offset * s,
                      ey + 0.5 * landing * s + 0.5 * offset * c)
            rect = RectShape(centre, (landing, 2 * width + gap), heading)
            patches.append(Patch(f"{name}-landing{k}", height, rect, line))
            x, y = ex - offset * s, ey + offset * c
            heading += math.pi
            continue
        centre = (ex + 0.5 * landing * c, ey + 0.5 * landing * s)
        arriving = RectShape(centre, (landing, width), heading)
        leaving = RectShape(centre, (landing, width), heading + turn)
        hull = _convex_hull([tuple(p) for p in np.vstack([arriving.corners(),
                                                          leaving.corners()])])
        patches.append(Patch(f"{name}-landing{k}", height, PolygonShape(hull), line))
        heading += turn
        x = centre[0] + 0.5 * landing * math.cos(heading)
        y = centre[1] + 0.5 * landing * math.sin(heading)
    return patches


def stone_field(name: str, lo: tuple[float, float], hi: tuple[float, float],
                size: tuple[float, float], gap: tuple[float, float], height: float,
                jitter: float, seed: int, ground: float | None, stagger: bool = False,
                line: int = 0) -> list[Patch]:
    """A field of rectangular stepping stones, centred in the rectangle ``lo``..``hi``.

    Args:
        name: Prefix of the patch names (``name-ground``, ``name-<ix>-<iy>``).
        lo: Corner (xmin, ymin) of the field [m].
        hi: Corner (xmax, ymax) [m].
        size: Stone size (sx, sy) [m].
        gap: Space between neighbouring stones along x and y [m].
        height: Mean stone height [m].
        jitter: Half-width of the uniform height noise [m].
        seed: Seed of the noise (the same seed gives the same field).
        ground: Height under the stones (``-inf``: hole), or None for no ground patch.
        stagger: Shift every other row by half a pitch along x (one stone fewer there).
        line: Line of the generator in the world file.
    """
    patches = []
    if ground is not None:
        patches.append(Patch(f"{name}-ground", ground, RectShape(
            (0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])), (hi[0] - lo[0], hi[1] - lo[1]),
            0.0), line))
    pitch = (size[0] + gap[0], size[1] + gap[1])
    counts = [max(0, int(math.floor((hi[a] - lo[a] + gap[a]) / pitch[a] + 1e-9)))
              for a in (0, 1)]
    used = [counts[a] * size[a] + max(counts[a] - 1, 0) * gap[a] for a in (0, 1)]
    first = [lo[a] + 0.5 * (hi[a] - lo[a] - used[a]) + 0.5 * size[a] for a in (0, 1)]
    rng = np.random.default_rng(seed)
    noise = rng.uniform(-jitter, jitter, size=(counts[1], counts[0])) if jitter > 0 else \
        np.zeros((counts[1], counts[0]))
    for iy in range(counts[1]):
        shift = 0.5 * pitch[0] if stagger and iy % 2 == 1 else 0.0
        for ix in range(counts[0] - (1 if shift else 0)):
            centre = (first[0] + shift + ix * pitch[0], first[1] + iy * pitch[1])
            z = round(height + float(noise[iy, ix]), 3)
            patches.append(Patch(f"{name}-{ix}-{iy}", z, RectShape(centre, size, 0.0), line))
    return patches


def patch_grid(name: str, patch: Patch, at: tuple[float, float], count: tuple[int, int],
               spacing: tuple[float, float], line: int = 0) -> list[Patch]:
    """Copies of ``patch`` moved by ``at + (i * dx, j * dy)``, named ``name-<i>-<j>``."""
    return [
        Patch(f"{name}-{i}-{j}", patch.height,
              patch.shape.translated(at[0] + i * spacing[0], at[1] + j * spacing[1]), line)
        for j in range(count[1]) for i in range(count[0])
    ]


# -- reading the section ------------------------------------------------------------------
def _common(ck: Checker, path: KeyPath, data: dict[str, Any], default: str) -> str | None:
    if "name" not in data:
        return default
    return ck.string(path + ("name",), data["name"], "a name prefix")


def _read_stairs(ck: Checker, path: KeyPath, value: Any, default: str,
                 line: int) -> list[Patch] | None:
    required = {"start": _XY, "yaw": "radians", "width": "a positive number",
                "tread": "a positive number", "rise": "a number",
                "flights": "a list of step counts"}
    optional = {"name": "a name prefix", "from": "a number (default 0)",
                "landing": "a positive number (default: the width)",
                "turn": "radians, |turn| <= pi/2, or +-pi", "layout": "straight, L or U",
                "gap": "a non-negative number (U only, default 0)"}
    data = ck.mapping(path, value, required, optional)
    if data is None:
        return None
    before = ck.count
    name = _common(ck, path, data, default)
    start = ck.field(data, path, "start", ck.xy)
    yaw = ck.field(data, path, "yaw", ck.number)
    width = ck.field(data, path, "width", ck.number, positive=True)
    tread = ck.field(data, path, "tread", ck.number, positive=True)
    rise = ck.field(data, path, "rise", ck.number)
    base = ck.number(path + ("from",), data.get("from", 0.0))
    gap = ck.number(path + ("gap",), data.get("gap", 0.0), non_negative=True)
    flights: list[int] = []
    items = ck.field(data, path, "flights", ck.sequence, "step counts")
    if items is not None and not items:
        ck.error(path + ("flights",), "expected at least one flight")
    for i, item in enumerate(items or []):
        steps = ck.integer(path + ("flights", i), item, 1)
        if steps is not None and steps > MAX_STAIR_STEPS:
            ck.error(path + ("flights", i), f"expected at most {MAX_STAIR_STEPS} steps")
        elif steps is not None:
            flights.append(steps)
    turn = 0.0
    if "turn" in data and "layout" in data:
        ck.error(path + ("layout",), "expected either turn or layout, not both")
    elif "layout" in data:
        word = ck.choice(path + ("layout",), data["layout"], tuple(_LAYOUTS))
        turn = _LAYOUTS.get(word or "straight", 0.0)
    elif "turn" in data:
        value_turn = ck.number(path + ("turn",), data["turn"])
        if value_turn is not None and abs(value_turn) > 0.5 * math.pi + 1e-9 and \
                abs(abs(value_turn) - math.pi) > 1e-6:
            ck.error(path + ("turn",), f"expected |turn| <= pi/2 (straight to L) or +-pi (U), "
                     f"got {value_turn:g}")
        elif value_turn is not None:
            turn = math.copysign(math.pi, value_turn) if abs(abs(value_turn) - math.pi) <= 1e-6 \
                else value_turn
    landing = ck.number(path + ("landing",), data.get("landing", width or 1.0), positive=True)
    if ck.count > before or None in (name, start, yaw, width, tread, rise, base, gap, landing):
        return None
    assert name is not None and start is not None and yaw is not None and width is not None
    assert tread is not None and rise is not None and base is not None and landing is not None
    assert gap is not None
    if abs(turn) <= 0.5 * math.pi + 1e-9 and turn != 0.0 and landing < width - 1e-9:
        ck.error(path + ("landing",), f"expected a landing at least as deep as the flights are "
                 f"wide ({width:g} m) to turn on, got {landing:g}")
        return None
    return stairs_flights(name, start, yaw, width, tread, rise, flights, base, landing, turn,
                          gap, line)


def _size(ck: Checker, path: KeyPath, value: Any,
          allow_zero: bool = False) -> tuple[float, float] | None:
    """One number for both axes, or a pair; positive (or non-negative with ``allow_zero``)."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        side = ck.number(path, value, positive=not allow_zero, non_negative=allow_zero)
        return None if side is None else (side, side)
    pair = ck.xy(path, value, "[x, y] sizes")
    if pair is not None and (min(pair) < 0 or (min(pair) == 0 and not allow_zero)):
        kind = "non-negative" if allow_zero else "positive"
        ck.error(path, f"expected {kind} sizes, got {list(pair)}")
        return None
    return pair


def _read_stones(ck: Checker, path: KeyPath, value: Any, default: str,
                 line: int) -> list[Patch] | None:
    required = {"min": _XY, "max": _XY, "size": "a side or [sx, sy]",
                "gap": "a non-negative number or [gx, gy]", "height": "a number"}
    optional = {"name": "a name prefix", "jitter": "a non-negative number (default 0)",
                "stagger": "true or false (default false)",
                "seed": "a non-negative integer (default 0)",
                "ground": "a number, 'hole' (default) or 'none'"}
    data = ck.mapping(path, value, required, optional)
    if data is None:
        return None
    before = ck.count
    name = _common(ck, path, data, default)
    lo = ck.field(data, path, "min", ck.xy)
    hi = ck.field(data, path, "max", ck.xy)
    size = _size(ck, path + ("size",), data["size"]) if "size" in data else None
    gap = _size(ck, path + ("gap",), data["gap"], allow_zero=True) if "gap" in data else None
    stagger = ck.boolean(path + ("stagger",), data.get("stagger", False))
    height = ck.field(data, path, "height", ck.number)
    jitter = ck.number(path + ("jitter",), data.get("jitter", 0.0), non_negative=True)
    seed = ck.integer(path + ("seed",), data.get("seed", 0), 0)
    ground: float | None = -math.inf
    if data.get("ground") == "none":
        ground = None
    elif "ground" in data:
        ground = ck.number(path + ("ground",), data["ground"], allow_hole=True)
    if lo is not None and hi is not None and (hi[0] <= lo[0] or hi[1] <= lo[1]):
        ck.error(path + ("max",), f"expected max greater than min on both axes, got min "
                 f"{list(lo)} and max {list(hi)}")
    if ck.count > before or None in (name, lo, hi, size, gap, height, jitter, seed, stagger):
        return None
    assert name is not None and lo is not None and hi is not None and size is not None
    assert gap is not None and height is not None and jitter is not None and seed is not None
    assert stagger is not None
    if size[0] > hi[0] - lo[0] or size[1] > hi[1] - lo[1]:
        ck.error(path + ("size",), f"expected stones smaller than the field "
                 f"({hi[0] - lo[0]:g} x {hi[1] - lo[1]:g} m), got {list(size)}")
        return None
    return stone_field(name, lo, hi, size, gap, height, jitter, seed, ground, stagger, line)


def _read_grid(ck: Checker, path: KeyPath, value: Any, default: str,
               line: int) -> list[Patch] | None:
    required = {"patch": "an ordinary patch (height and a shape)",
                "count": "[nx, ny] positive integers", "spacing": "[dx, dy]"}
    optional = {"name": "a name prefix (default: the patch's name)", "at": "[x, y] offset"}
    data = ck.mapping(path, value, required, optional)
    if data is None:
        return None
    before = ck.count
    patch = read_patch(ck, path + ("patch",), data["patch"]) if "patch" in data else None
    fallback = patch.name if patch is not None and patch.name else default
    name = _common(ck, path, data, fallback)
    count: tuple[int, int] | None = None
    if "count" in data:
        items = data["count"]
        if not isinstance(items, list) or len(items) != 2:
            ck.error(path + ("count",), f"expected [nx, ny] (2 positive integers), got {items!r}")
        else:
            nx = ck.integer(path + ("count", 0), items[0], 1)
            ny = ck.integer(path + ("count", 1), items[1], 1)
            count = None if nx is None or ny is None else (nx, ny)
    spacing = ck.field(data, path, "spacing", ck.xy, "[dx, dy]")
    at = ck.xy(path + ("at",), data.get("at", [0.0, 0.0]))
    if ck.count > before or None in (patch, name, count, spacing, at):
        return None
    assert patch is not None and name is not None and count is not None
    assert spacing is not None and at is not None
    if count[0] * count[1] > MAX_GENERATED_PATCHES:
        ck.error(path + ("count",), f"expected at most {MAX_GENERATED_PATCHES} copies, got "
                 f"{count[0]} x {count[1]}")
        return None
    return patch_grid(name, patch, at, count, spacing, line)


_READERS = {"stairs": _read_stairs, "stones": _read_stones, "grid": _read_grid}


def expand_generators(ck: Checker, path: KeyPath, value: Any,
                      patches: tuple[Patch, ...] | None) -> tuple[Patch, ...] | None:
    """Validate the ``generate`` list and append the patches it makes to ``patches``.

    Args:
        ck: The document's checker (errors are recorded there).
        path: Key path of the section (``("generate",)``).
        value: The section's value.
        patches: The ``patches`` list already read (None if it was invalid).

    Returns:
        ``patches`` followed by every generated patch, or None if anything is invalid.
    """
    items = ck.sequence(path, value, "generator mappings (stairs, stones or grid)")
    if items is None:
        return None
    names = {p.name: p.line for p in patches or () if p.name is not None}
    made: list[Patch] = []
    ok = True
    for i, item in enumerate(items):
        where = path + (i,)
        data = ck.mapping(where, item, {}, {key: what for key, what in GENERATORS.items()})
        if data is None:
            ok = False
            continue
        kinds = [key for key in GENERATORS if key in data]
        if len(kinds) != 1:
            ck.error(where, f"expected exactly one generator ({', '.join(GENERATORS)}), got "
                     f"{', '.join(kinds) or 'none'}")
            ok = False
            continue
        kind = kinds[0]
        line = ck.doc.line(where + (kind,))
        out = _READERS[kind](ck, where + (kind,), data[kind], f"{kind}{i}", line)
        if out is None:
            ok = False
            continue
        if len(made) + len(out) > MAX_GENERATED_PATCHES:
            ck.error(where, f"expected at most {MAX_GENERATED_PATCHES} generated patches in all")
            return None
        clash = next((p.name for p in out if p.name in names), None)
        if clash is not None:
            key = where + (kind, "name") if isinstance(data[kind], dict) and \
                "name" in data[kind] else where + (kind,)
            ck.error(key, f"expected generated patch names that are new, {clash!r} is already "
                     f"used on line {names[clash]}")
            ok = False
            continue
        names.update({p.name: line for p in out if p.name is not None})
        made.extend(out)
    if not ok or patches is None:
        return None
    return tuple(patches) + tuple(made)
