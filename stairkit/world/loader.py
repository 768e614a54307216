"""Loading a world file: safe YAML, every key validated, all errors reported at once."""

from __future__ import annotations

import hashlib
import math
import os
import re
from pathlib import Path
from typing import Any

import numpy as np

from stairkit.errors import InputError
from stairkit.world.checker import MAX_ABS_VALUE, Checker, WorldValidationError
from stairkit.world.documents import read_regular_file
from stairkit.world.expect import read_expect
from stairkit.world.generators import expand_generators
from stairkit.world.patches import read_events, read_patches
from stairkit.world.schema import MapSpec, Patch, PlannerOverrides, World, paint_patches
from stairkit.world.sections import read_goal, read_map, read_planner, read_start
from stairkit.world.yamldoc import YamlProblem, compose_document, format_path

__all__ = ["DEFAULT_MAX_CELLS", "FORMAT_VERSION", "NAME_PATTERN", "MAX_NAME_LENGTH",
           "MAX_WORLD_BYTES", "BUILD_BYTES_PER_CELL", "max_cells_limit", "available_memory",
           "load_world", "parse_world"]

#: Largest map accepted unless overridden (``max_cells`` or ``STAIRKIT_MAX_CELLS``).
DEFAULT_MAX_CELLS = 100_000_000
#: The only world format version.
FORMAT_VERSION = 1
#: Pattern of a world name.
NAME_PATTERN = re.compile(r"[a-z0-9_-]+")
#: Longest world name.
MAX_NAME_LENGTH = 100
#: Largest world file [bytes].
MAX_WORLD_BYTES = 16_000_000
#: Peak memory of ``build`` per map cell [bytes]: float32 heights and clearance, float64
#: painting coordinates and distance transform temporaries (benchmarks/bench_build.py
#: measures 26 B/cell at 25 M cells; twice that is reserved).
BUILD_BYTES_PER_CELL = 64


def available_memory() -> int | None:
    """Memory the system can still give this process [bytes] (MemAvailable), or None."""
    try:
        with open("/proc/meminfo", encoding="ascii") as handle:
            for line in handle:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        return None
    return None

_REQUIRED = {"stairkit": "the format version 1", "name": "a name matching [a-z0-9_-]+",
             "map": "a mapping with resolution, extent, base",
             "patches": "a list of patches", "start": "a mapping with left, right, support",
             "goal": "a mapping with center, radius"}
_OPTIONAL = {"description": "free text", "robot": "a robot name or folder",
             "planner": "planner overrides", "events": "a list of events",
             "expect": "expectations",
             "generate": "a list of generators: stairs, stones, grid (docs/worlds.md)"}


def max_cells_limit(max_cells: int | None = None) -> int:
    """The memory guard: ``max_cells`` if given, else ``$STAIRKIT_MAX_CELLS``, else 100 M.

    Raises:
        InputError: If the environment variable is not a positive integer.
    """
    if max_cells is not None:
        return int(max_cells)
    text = os.environ.get("STAIRKIT_MAX_CELLS")
    if text is None or not text.strip():
        return DEFAULT_MAX_CELLS
    try:
        value = int(text.strip().replace("_", ""))
    except ValueError:
        value = 0
    if value <= 0:
        raise InputError(f"STAIRKIT_MAX_CELLS: expected a positive integer, got {text!r}")
    return value


def load_world(path: str | Path, max_cells: int | None = None) -> World:
    """Read and validate a world file.

    Args:
        path: The YAML world file.
        max_cells: Largest accepted map (cells); default ``$STAIRKIT_MAX_CELLS`` or 100 M.

    Returns:
        The validated :class:`World` (``source`` and ``sha256`` of the file's bytes set).

    Raises:
        WorldError: The file cannot be read or is invalid; ``.errors`` holds one line per
            error, ``FILE:LINE: key.path: what was expected``.
    """
    file = Path(path)
    raw = read_regular_file(file, MAX_WORLD_BYTES, "the world file", WorldValidationError)
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw.count(b"\n", 0, exc.start) + 1
        raise WorldValidationError(
            [f"{file}:{line}: (document): expected UTF-8 text, got byte 0x{raw[exc.start]:02x}"]
        ) from exc
    return _build(text, raw, str(file), file.resolve(), file.resolve().parent, max_cells)


def parse_world(text: str, source: str = "<string>", max_cells: int | None = None,
                base_dir: Path | None = None) -> World:
    """Validate a world given as text (as :func:`load_world` does for a file).

    Args:
        text: The YAML document.
        source: Name used in error messages.
        max_cells: Largest accepted map (cells); default ``$STAIRKIT_MAX_CELLS`` or 100 M.
        base_dir: Folder relative robot paths are resolved against.

    Returns:
        The validated :class:`World` (``source`` None, ``sha256`` of the UTF-8 text).

    Raises:
        WorldError: As :func:`load_world`.
    """
    return _build(text, text.encode("utf-8", "surrogatepass"), source, None, base_dir, max_cells)


def _build(text: str, raw: bytes, source: str, path: Path | None, base_dir: Path | None,
           max_cells: int | None) -> World:
    limit = max_cells_limit(max_cells)
    try:
        doc = compose_document(text)
    except YamlProblem as problem:
        where = format_path(problem.path)
        raise WorldValidationError([f"{source}:{problem.line}: {where}: {problem.message}"]) \
            from problem
    ck = Checker(doc, source)
    data = ck.mapping((), doc.data, _REQUIRED, _OPTIONAL)
    if data is None:
        ck.raise_if_errors()
    assert isinstance(data, dict)
    version = data.get("stairkit")
    if "stairkit" in data and (isinstance(version, bool) or version != FORMAT_VERSION):
        ck.error(("stairkit",), f"expected the format version {FORMAT_VERSION}, got {version!r}")
    name = _read_name(ck, data)
    description = data.get("description", "")
    if not isinstance(description, str):
        ck.error(("description",), f"expected text, got {description!r}")
    robot = data.get("robot", "hrp4")
    if not isinstance(robot, str) or not robot:
        ck.error(("robot",), f"expected a robot name or folder path, got {robot!r}")
    spec = read_map(ck, ("map",), data["map"], limit) if "map" in data else None
    patches = read_patches(ck, ("patches",), data["patches"]) if "patches" in data else None
    if "generate" in data:  # parametric layouts, expanded into patches painted after the list
        patches = expand_generators(ck, ("generate",), data["generate"], patches)
    start = read_start(ck, ("start",), data["start"]) if "start" in data else None
    goal = read_goal(ck, ("goal",), data["goal"]) if "goal" in data else None
    planner = read_planner(ck, ("planner",), data["planner"]) \
        if "planner" in data else PlannerOverrides()
    events = read_events(ck, ("events",), data["events"], patches) if "events" in data else ()
    expect = read_expect(ck, ("expect",), data["expect"]) if "expect" in data else None
    if spec is not None:
        _check_memory(ck, spec)
        _check_placement(ck, spec, patches, data)
    ck.raise_if_errors()
    assert spec is not None and patches is not None and start is not None
    assert goal is not None and planner is not None and events is not None and name is not None
    return World(source=path, sha256=hashlib.sha256(raw).hexdigest(), name=name,
                 description=description, map=spec, patches=patches, start=start, goal=goal,
                 robot=robot, planner=planner, events=events, expect=expect, base_dir=base_dir)


def _check_memory(ck: Checker, spec: MapSpec) -> None:
    """Refuse, before any array is allocated, a map the machine's memory cannot build."""
    need, free = spec.n_cells * BUILD_BYTES_PER_CELL, available_memory()
    if free is not None and need > free:
        ck.error(("map", "extent"), f"expected a map that fits in memory: {spec.n_cells} "
                 f"cells need about {need / 1e9:.1f} GB, {free / 1e9:.1f} GB are available "
                 "(use a coarser resolution or a smaller extent)")


def _read_name(ck: Checker, data: dict[str, Any]) -> str | None:
    if "name" not in data:
        return None
    name = data["name"]
    if isinstance(name, str) and len(name) > MAX_NAME_LENGTH:
        ck.error(("name",), f"expected a name of at most {MAX_NAME_LENGTH} characters, got "
                 f"{len(name)}")
        return None
    if not isinstance(name, str) or NAME_PATTERN.fullmatch(name) is None:
        ck.error(("name",), f"expected a name of lower-case letters, digits, '_' and '-' "
                 f"([a-z0-9_-]+), got {name!r}")
        return None
    return name


def _check_placement(ck: Checker, spec: MapSpec, patches: tuple[Patch, ...] | None,
                     data: dict[str, Any]) -> None:
    """Start feet and goal inside the extent; start feet on finite ground."""
    xmin, ymin, xmax, ymax = spec.extent
    box = f"[{xmin:g}, {xmax:g}) x [{ymin:g}, {ymax:g})"
    start = data.get("start") if isinstance(data.get("start"), dict) else {}
    assert isinstance(start, dict)
    for foot in ("left", "right"):
        pose = start.get(foot)
        if not _is_point(pose, 3):
            continue
        assert isinstance(pose, list)
        x, y = float(pose[0]), float(pose[1])
        if not spec.contains(x, y):
            ck.error(("start", foot), f"expected a foot inside the map extent {box}, got "
                     f"({x:g}, {y:g})")
        elif patches is not None:
            cx, cy = spec.cell_center(x, y)
            height = float(paint_patches(patches, spec.base, np.array(cx), np.array(cy)))
            if not math.isfinite(height):
                ck.error(("start", foot), f"expected a foot on finite ground, ({x:g}, {y:g}) "
                         "is over a hole")
    goal = data.get("goal")
    center = goal.get("center") if isinstance(goal, dict) else None
    if not _is_point(center, 2):
        return
    assert isinstance(center, list)
    if not spec.contains(float(center[0]), float(center[1])):
        ck.error(("goal", "center"), f"expected a goal inside the map extent {box}, got "
                 f"({center[0]:g}, {center[1]:g})")


def _is_point(value: Any, length: int) -> bool:
    return (isinstance(value, list) and len(value) == length and all(
        isinstance(v, (int, float)) and not isinstance(v, bool) and abs(v) <= MAX_ABS_VALUE
        for v in value))
