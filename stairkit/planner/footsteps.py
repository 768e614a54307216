"""Footstep plans: the data model of ``footsteps.json`` (contract §3).

``footsteps[0]`` is the initial swing foot and ``footsteps[1]`` the initial support foot;
step ``j`` moves the foot from ``footsteps[j]`` to ``footsteps[j + 2]`` along ``swings[j]``.
``swings[j].points`` are the swing foot's sole-centre positions sampled at equally spaced
times over the single support phase of step ``j``, both end points included.

Feet alternate in every plan a planner writes. The footsteps an on-line walk executed may
have the same foot step twice in a row (the robot came to rest in double support, then
stepped with the foot that had just stepped: docs/online.md, "Timing"). Every swing leaves
its foot's last footstep and the robot stands on the other foot's last one
(:func:`step_origins`): ``swings[j].from_index`` is ``j`` where feet alternate (the
contract's ``from = j``), ``j + 1`` for the second step of a foot in a row and ``j - 1``
for the other foot's step after it.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from stairkit.errors import DataFileError
from stairkit.world.checker import Checker
from stairkit.world.documents import read_document
from stairkit.world.keytable import (
    ANY,
    CHOICE,
    COORDINATE_MAX,
    INTEGER,
    NUMBER,
    Key,
    read_table,
)
from stairkit.world.yamldoc import Doc, KeyPath

__all__ = ["FORMAT", "MAX_FOOTSTEPS", "MAX_SWING_POINTS", "MAX_PLAN_BYTES", "Footstep",
           "Swing", "FootstepPlan", "load_plan", "step_origins"]

FORMAT = "stairkit.footsteps/1"
#: Most footsteps in a plan (a plan of 1,000 footsteps is 1,000 s of walk).
MAX_FOOTSTEPS = 1000
#: Most sampled points of one swing.
MAX_SWING_POINTS = 1000
#: Largest footsteps.json accepted [bytes].
MAX_PLAN_BYTES = 64_000_000


def step_origins(feet: Sequence[str] | Sequence[int]) -> list[tuple[int, int]]:
    """``(left, support)`` of every step: the footsteps its swing foot leaves and stands on.

    Step ``j`` lands footstep ``j + 2``; its swing foot leaves that foot's last footstep
    before it and the robot stands on the other foot's last footstep: ``(j, j + 1)`` when
    feet alternate, ``(j + 1, j)`` when footstep ``j + 2`` is the second of the same foot
    in a row. ``feet[0]`` and ``feet[1]`` (the initial stance) must differ.

    Args:
        feet: The foot of every footstep (``left``/``right`` or 0/1).

    Raises:
        ValueError: If the first two footsteps are of the same foot.
    """
    if len(feet) >= 2 and feet[0] == feet[1]:
        raise ValueError("footsteps 0 and 1 (the initial stance) are of the same foot")
    last = {feet[0]: 0, feet[1]: 1} if len(feet) >= 2 else {}
    origins = []
    for k in range(2, len(feet)):
        other = next(i for f, i in last.items() if f != feet[k])
        origins.append((last[feet[k]], other))
        last[feet[k]] = k
    return origins


@dataclass(frozen=True)
class Footstep:
    """One footstep: sole-centre pose in the world frame.

    Attributes:
        foot: ``left`` or ``right``.
        x: Sole centre x [m].
        y: Sole centre y [m].
        z: Map height under the sole [m].
        yaw: Sole yaw [rad].
        t: Start time of the step that lifts this foot from here [s].
    """

    foot: str
    x: float
    y: float
    z: float
    yaw: float
    t: float = 0.0

    @property
    def pose(self) -> np.ndarray:
        """(x, y, z, yaw) as a float64 array."""
        return np.array([self.x, self.y, self.z, self.yaw], dtype=np.float64)


@dataclass(frozen=True)
class Swing:
    """Swing foot trajectory of one step.

    Attributes:
        from_index: Index of the footstep the foot leaves: its foot's last before
            ``to_index`` (``to_index - 2`` where feet alternate; :func:`step_origins`).
        to_index: Index of the footstep it lands on.
        apex: Apex height h of the deformable trajectory above the higher end [m].
        points: (K, 3) sole-centre positions, equally spaced in time [m].
    """

    from_index: int
    to_index: int
    apex: float
    points: np.ndarray


@dataclass(frozen=True)
class FootstepPlan:
    """A whole plan as stored in ``footsteps.json``."""

    world: str
    world_sha256: str
    robot: str
    planner: dict[str, Any]
    result: dict[str, Any]
    timing: dict[str, float]
    footsteps: tuple[Footstep, ...]
    swings: tuple[Swing, ...]
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def n_steps(self) -> int:
        """Number of steps (swings)."""
        return len(self.swings)

    def poses(self) -> np.ndarray:
        """(n, 4) array of (x, y, z, yaw) of every footstep."""
        return np.array([f.pose for f in self.footsteps], dtype=np.float64).reshape(-1, 4)

    def feet(self) -> list[str]:
        """Foot name of every footstep."""
        return [f.foot for f in self.footsteps]

    def to_dict(self) -> dict[str, Any]:
        """The JSON document of contract §3 (plus any extra keys)."""
        doc: dict[str, Any] = {
            "format": FORMAT,
            "world": self.world,
            "world_sha256": self.world_sha256,
            "robot": self.robot,
            "planner": dict(self.planner),
            "result": dict(self.result),
            "timing": dict(self.timing),
            "footsteps": [
                {"foot": f.foot, "x": f.x, "y": f.y, "z": f.z, "yaw": f.yaw, "t": f.t}
                for f in self.footsteps
            ],
            "swings": [
                {
                    "from": s.from_index,
                    "to": s.to_index,
                    "apex": s.apex,
                    "points": np.asarray(s.points, dtype=float).tolist(),
                }
                for s in self.swings
            ],
        }
        doc.update(self.extra)
        return doc

    def to_json(self) -> str:
        """Serialize to JSON text (floats written with full precision)."""
        return json.dumps(self.to_dict(), indent=1, allow_nan=False)

    @classmethod
    def from_dict(cls, doc: Any, source: str = "<plan>") -> FootstepPlan:
        """Validate a plan document given as plain data (no line numbers).

        Raises:
            DataFileError: With every error, ``SOURCE:1: key.path: expected ...``.
        """
        return _read_plan(Checker(Doc(data=doc), source, error_class=DataFileError), doc)


def load_plan(path: Path | str) -> FootstepPlan:
    """Read ``footsteps.json`` strictly (docs/formats.md, "footsteps.json").

    The file must be a regular file of at most :data:`MAX_PLAN_BYTES` bytes, UTF-8 JSON
    (no NaN, integers within int64, nesting at most 32 deep), with the schema of contract
    §3: at most :data:`MAX_FOOTSTEPS` footsteps, finite coordinates within ±1e4 m, one swing
    per step with 2 to :data:`MAX_SWING_POINTS` points; swing ``j`` goes from its foot's
    last footstep to ``j + 2`` (``from = j`` where feet alternate; a foot steps twice in a
    row only in the footsteps of an on-line walk: :func:`step_origins`).

    Raises:
        DataFileError: With every error, ``FILE:LINE: key.path: expected ...`` (exit 2).
    """
    ck, data, _ = read_document(path, DataFileError, "a footstep plan",
                                max_bytes=MAX_PLAN_BYTES, kind="json")
    return _read_plan(ck, data)


_COORD = dict(low=-COORDINATE_MAX, high=COORDINATE_MAX)
FOOTSTEP_KEYS = (
    Key("foot", CHOICE, "left or right", choices=("left", "right")),
    Key("x", NUMBER, "the sole centre x [m]", **_COORD),  # type: ignore[arg-type]
    Key("y", NUMBER, "the sole centre y [m]", **_COORD),  # type: ignore[arg-type]
    Key("z", NUMBER, "the map height [m]", **_COORD),  # type: ignore[arg-type]
    Key("yaw", NUMBER, "the sole yaw [rad]", **_COORD),  # type: ignore[arg-type]
    Key("t", NUMBER, "the lift time [s]", default=0.0, low=0.0, high=1e7),
)
SWING_KEYS = (
    Key("from", INTEGER, "the footstep left", low=0, high=MAX_FOOTSTEPS),
    Key("to", INTEGER, "the footstep reached", low=0, high=MAX_FOOTSTEPS),
    Key("apex", NUMBER, "the apex height [m]", default=0.0, low=0.0, high=10.0),
    Key("points", ANY, "a list of [x, y, z]"),  # read by _points (one array)
)


def _points(ck: Checker, path: KeyPath, value: Any) -> np.ndarray | None:
    if not isinstance(value, list) or not 2 <= len(value) <= MAX_SWING_POINTS:
        ck.error(path, f"expected a list of 2 to {MAX_SWING_POINTS} points [x, y, z], got "
                 f"{_show(value)}")
        return None
    for i, point in enumerate(value):
        if not (isinstance(point, list) and len(point) == 3 and all(
                isinstance(c, (int, float)) and not isinstance(c, bool) for c in point)):
            ck.error(path + (i,), f"expected a point [x, y, z] of 3 numbers, got "
                     f"{_show(point)}")
            return None
    points = np.asarray(value, dtype=np.float64)
    bad = ~(np.isfinite(points) & (np.abs(points) <= COORDINATE_MAX))
    if bad.any():
        i, k = (int(v) for v in np.argwhere(bad)[0])
        ck.error(path + (i, k), f"expected a finite coordinate within ±{COORDINATE_MAX:g} m, "
                 f"got {value[i][k]!r}")
        return None
    return points


def _show(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _scalars(ck: Checker, path: KeyPath, value: Any, numbers_only: bool) -> dict[str, Any]:
    """A flat object of plain values (``planner``, ``result``: numbers finite)."""
    if not isinstance(value, dict):
        ck.error(path, f"expected an object, got {_show(value)}")
        return {}
    out: dict[str, Any] = {}
    for key, item in value.items():
        number = isinstance(item, (int, float)) and not isinstance(item, bool)
        if numbers_only and not number:
            ck.error(path + (key,), f"expected a number, got {_show(item)}")
        elif number and not (math.isfinite(item) and abs(item) <= 1e15):
            ck.error(path + (key,), f"expected a finite number, got {_show(item)}")
        elif isinstance(item, str) and len(item) > 1000:
            ck.error(path + (key,), "expected a text of at most 1000 characters")
        elif not (number or item is None or isinstance(item, (str, bool))):
            ck.error(path + (key,), f"expected a plain value, got {_show(item)}")
        else:
            out[key] = float(item) if numbers_only else item
    return out


def _text(ck: Checker, data: dict[str, Any], key: str, default: str) -> str:
    value = data.get(key, default)
    if not isinstance(value, str) or len(value) > 200:
        ck.error((key,), f"expected a text of at most 200 characters, got {_show(value)}")
        return default
    return value


def _read_plan(ck: Checker, data: Any) -> FootstepPlan:
    if not isinstance(data, dict):
        ck.error((), f"expected a JSON object (a footstep plan), got {_show(data)}")
        ck.raise_if_errors()
    if data.get("format") != FORMAT:
        ck.error(("format",), f"expected {FORMAT!r}, got {_show(data.get('format'))}")
    for key in ("footsteps", "swings"):
        if key not in data:
            ck.error((key,), "missing (expected a list)", 1)
    steps = _footsteps(ck, data.get("footsteps", []))
    swings = _swings(ck, data.get("swings", []), steps)
    plan = FootstepPlan(
        world=_text(ck, data, "world", ""), world_sha256=_text(ck, data, "world_sha256", ""),
        robot=_text(ck, data, "robot", "hrp4"),
        planner=_scalars(ck, ("planner",), data.get("planner", {}), False),
        result=_scalars(ck, ("result",), data.get("result", {}), False),
        timing=_scalars(ck, ("timing",), data.get("timing", {}), True),
        footsteps=tuple(steps or ()), swings=tuple(swings or ()),
        extra={k: v for k, v in data.items() if k not in _KNOWN},
    )
    ck.raise_if_errors()
    return plan


_KNOWN = {"format", "world", "world_sha256", "robot", "planner", "result", "timing",
          "footsteps", "swings"}


def _footsteps(ck: Checker, value: Any) -> list[Footstep] | None:
    if not isinstance(value, list) or not 2 <= len(value) <= MAX_FOOTSTEPS:
        ck.error(("footsteps",), f"expected a list of 2 (the initial stance) to "
                 f"{MAX_FOOTSTEPS} footsteps, got {_show(value)[:40]}")
        return None
    steps: list[Footstep] = []
    for i, item in enumerate(value):
        row = read_table(ck, ("footsteps", i), item, FOOTSTEP_KEYS)
        if row is None:
            return None
        if i == 1 and row["foot"] == steps[0].foot:
            ck.error(("footsteps", i, "foot"), "expected the other foot than footstep 0 "
                     f"(the initial stance), both are {row['foot']!r}")
            return None
        steps.append(Footstep(row["foot"], row["x"], row["y"], row["z"], row["yaw"], row["t"]))
    return steps


def _swings(ck: Checker, value: Any, steps: list[Footstep] | None) -> list[Swing] | None:
    if not isinstance(value, list) or len(value) > MAX_FOOTSTEPS:
        ck.error(("swings",), f"expected a list of at most {MAX_FOOTSTEPS} swings, got "
                 f"{_show(value)[:40]}")
        return None
    n_steps = None if steps is None else len(steps)
    if n_steps is not None and len(value) != n_steps - 2:
        ck.error(("swings",), f"expected {n_steps - 2} swings for {n_steps} footsteps, got "
                 f"{len(value)}")
        return None
    origins = step_origins([f.foot for f in steps]) if steps is not None else None
    swings: list[Swing] = []
    for j, item in enumerate(value):
        path: KeyPath = ("swings", j)
        row = read_table(ck, path, item, SWING_KEYS)
        if row is None:
            return None
        left = j if origins is None else origins[j][0]
        if row["from"] != left or row["to"] != j + 2:
            again = "" if left == j or steps is None else (
                f" (the {steps[j + 2].foot} foot's last footstep before {j + 2})")
            ck.error(path, f"expected from = {left} and to = {j + 2}{again}, got "
                     f"{row['from']} and {row['to']}")
            return None
        points = _points(ck, path + ("points",), row["points"])
        if points is None:
            return None
        swings.append(Swing(row["from"], row["to"], row["apex"], points))
    return swings
