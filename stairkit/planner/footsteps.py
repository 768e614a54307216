"""Footstep plans: the data model of ``footsteps.json`` (contract §3).

``footsteps[0]`` is the initial swing foot and ``footsteps[1]`` the initial support foot;
step ``j`` moves the foot from ``footsteps[j]`` to ``footsteps[j + 2]`` along ``swings[j]``.
``swings[j].points`` are the swing foot's sole-centre positions sampled at equally spaced
times over the single support phase of step ``j``, both end points included.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from stairkit.errors import InputError

__all__ = ["FORMAT", "Footstep", "Swing", "FootstepPlan", "load_plan"]

FORMAT = "stairkit.footsteps/1"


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
        from_index: Index of the footstep the foot leaves.
        to_index: Index of the footstep it lands on (``from_index + 2``).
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
        """Parse and validate a plan document.

        Raises:
            InputError: On a wrong format, missing key or value of the wrong type.
        """

        def fail(key: str, what: str) -> InputError:
            return InputError(f"{source}: {key}: {what}")

        if not isinstance(doc, dict):
            raise fail("(top level)", "expected a JSON object")
        if doc.get("format") != FORMAT:
            raise fail("format", f"expected {FORMAT!r}, got {doc.get('format')!r}")
        for key in ("footsteps", "swings"):
            if not isinstance(doc.get(key), list):
                raise fail(key, "expected a list")
        steps: list[Footstep] = []
        for i, item in enumerate(doc["footsteps"]):
            if not isinstance(item, dict) or item.get("foot") not in ("left", "right"):
                raise fail(f"footsteps[{i}].foot", "expected 'left' or 'right'")
            vals = {}
            for k in ("x", "y", "z", "yaw"):
                v = item.get(k)
                if isinstance(v, bool) or not isinstance(v, (int, float)):
                    raise fail(f"footsteps[{i}].{k}", f"expected a number, got {v!r}")
                if k != "z" and not math.isfinite(v):
                    raise fail(f"footsteps[{i}].{k}", "expected a finite number")
                vals[k] = float(v)
            t = float(item.get("t", 0.0))
            steps.append(Footstep(item["foot"], vals["x"], vals["y"], vals["z"], vals["yaw"], t))
        if len(steps) < 2:
            raise fail("footsteps", "expected at least the two footsteps of the initial stance")
        swings: list[Swing] = []
        for j, item in enumerate(doc["swings"]):
            if not isinstance(item, dict):
                raise fail(f"swings[{j}]", "expected an object")
            pts = np.asarray(item.get("points", []), dtype=np.float64)
            if pts.ndim != 2 or pts.shape[1] != 3 or pts.shape[0] < 2:
                raise fail(f"swings[{j}].points", "expected a list of at least two [x, y, z]")
            frm, to = item.get("from"), item.get("to")
            if frm != j or to != j + 2:
                raise fail(f"swings[{j}]", f"expected from={j}, to={j + 2}, got {frm}, {to}")
            swings.append(Swing(int(frm), int(to), float(item.get("apex", 0.0)), pts))
        if len(swings) != len(steps) - 2:
            raise fail("swings", f"expected {len(steps) - 2} swings for {len(steps)} footsteps")
        known = {"format", "world", "world_sha256", "robot", "planner", "result", "timing",
                 "footsteps", "swings"}
        timing = doc.get("timing") or {}
        return cls(
            world=str(doc.get("world", "")),
            world_sha256=str(doc.get("world_sha256", "")),
            robot=str(doc.get("robot", "hrp4")),
            planner=dict(doc.get("planner") or {}),
            result=dict(doc.get("result") or {}),
            timing={k: float(v) for k, v in timing.items()},
            footsteps=tuple(steps),
            swings=tuple(swings),
            extra={k: v for k, v in doc.items() if k not in known},
        )


def load_plan(path: Path | str) -> FootstepPlan:
    """Read ``footsteps.json``.

    Raises:
        InputError: If the file is missing, not JSON, or not a valid plan.
    """
    path = Path(path)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise InputError(f"{path}: cannot read plan: {exc.strerror}") from exc
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}:{exc.lineno}: not valid JSON: {exc.msg}") from exc
    return FootstepPlan.from_dict(doc, str(path))
