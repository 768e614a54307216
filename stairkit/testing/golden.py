"""Golden files: ``<world stem>.golden.json`` next to the world (contract 1.1).

A golden file holds the plan of the first seed of ``expect.plan`` under ``iterations``
(footsteps, swings and cost, compared bit for bit: JSON keeps every float exactly) and the
summary of the walk of ``expect.simulate`` (per-step landing errors, CoM/ZMP tracking,
duration, goal and fall, compared within ``expect.golden`` tolerances).
``stairkit test --update-golden`` writes it; later runs compare and name the first
differing footstep.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from stairkit.errors import InputError
from stairkit.export import atomic_write_text
from stairkit.testing.metrics import WalkMetrics

__all__ = ["GOLDEN_FORMAT", "PlanDifference", "golden_path", "plan_record", "walk_record",
           "load_golden", "write_golden", "compare_plans", "compare_walks"]

GOLDEN_FORMAT = "stairkit.golden/1"
_STEP_KEYS = ("foot", "x", "y", "z", "yaw", "t")


@dataclass(frozen=True)
class PlanDifference:
    """Where a plan departs from its golden plan.

    Attributes:
        footstep: Index of the first differing footstep (the landing of the first
            differing swing when the footsteps agree; -1 when only the cost differs).
        message: One line naming it, golden against now.
    """

    footstep: int
    message: str


def golden_path(world_path: Path | str) -> Path:
    """``<world stem>.golden.json`` in the world's folder."""
    path = Path(world_path)
    return path.with_name(f"{path.stem}.golden.json")


def plan_record(plan: Any, seed: int, iterations: int) -> dict[str, Any]:
    """The golden part of a :class:`~stairkit.planner.FootstepPlan`."""
    doc = plan.to_dict()
    return {"seed": seed, "iterations": iterations, "planner": doc["planner"],
            "cost": doc["result"].get("cost"), "footsteps": doc["footsteps"],
            "swings": doc["swings"]}


def walk_record(metrics: WalkMetrics) -> dict[str, Any]:
    """The golden walk summary of :class:`WalkMetrics`."""
    m = metrics.to_dict()
    keys = ("mode", "online", "reaches_goal", "falls", "steps", "duration_s", "landing_errors",
            "com_error_max", "zmp_error_max", "zmp_error_rms")
    return {k: m[k] for k in keys}


def load_golden(path: Path) -> dict[str, Any] | None:
    """Read a golden file (None when there is none).

    Raises:
        InputError: If it is not a golden file (exit 2).
    """
    if not path.is_file():
        return None
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise InputError(f"{path}: cannot read the golden file ({exc}); regenerate it with "
                         "`stairkit test --update-golden`") from exc
    if not isinstance(doc, dict) or doc.get("format") != GOLDEN_FORMAT:
        raise InputError(f"{path}: format: expected {GOLDEN_FORMAT!r}, got "
                         f"{doc.get('format') if isinstance(doc, dict) else doc!r}")
    return doc


def write_golden(path: Path, world: Any, plan: dict[str, Any] | None,
                 walk: dict[str, Any] | None) -> None:
    """Write the golden file atomically."""
    doc = {"format": GOLDEN_FORMAT, "world": world.name, "world_sha256": world.sha256,
           "plan": plan, "walk": walk}
    atomic_write_text(path, json.dumps(doc, indent=1, allow_nan=False) + "\n")


def _pose_text(step: dict[str, Any]) -> str:
    return (f"{step['foot']} ({step['x']:.4f}, {step['y']:.4f}, {step['z']:.4f}, "
            f"yaw {step['yaw']:.4f})")


def compare_plans(golden: dict[str, Any], now: dict[str, Any]) -> PlanDifference | None:
    """The first difference of ``now`` from ``golden`` (None: identical bit for bit)."""
    old, new = golden["footsteps"], now["footsteps"]
    for i in range(max(len(old), len(new))):
        if i >= len(old):
            return PlanDifference(i, f"footstep {i} is new: {_pose_text(new[i])} (the golden "
                                  f"plan has {len(old)} footsteps, now {len(new)})")
        if i >= len(new):
            return PlanDifference(i, f"footstep {i} is missing: golden {_pose_text(old[i])} "
                                  f"(the golden plan has {len(old)} footsteps, now {len(new)})")
        if any(old[i].get(k) != new[i].get(k) for k in _STEP_KEYS):
            return PlanDifference(i, f"footstep {i} differs: golden {_pose_text(old[i])}, now "
                                  f"{_pose_text(new[i])}")
    for j, (a, b) in enumerate(zip(golden["swings"], now["swings"])):
        if a != b:
            return PlanDifference(j + 2, f"footstep {j + 2}: its swing {j} differs (apex golden "
                                  f"{a['apex']:.4f} m, now {b['apex']:.4f} m)")
    if golden.get("cost") != now.get("cost"):
        return PlanDifference(-1, f"same footsteps, cost golden {golden.get('cost')}, now "
                              f"{now.get('cost')}")
    return None


def compare_walks(golden: dict[str, Any], now: dict[str, Any], tolerance: Any) -> list[str]:
    """Differences of a walk summary beyond ``tolerance`` (a GoldenTolerance), first first."""
    found = []
    for key in ("mode", "online", "reaches_goal", "falls", "steps"):
        if golden.get(key) != now.get(key):
            found.append(f"{key}: golden {golden.get(key)}, now {now.get(key)}")
    old, new = golden.get("landing_errors") or [], now.get("landing_errors") or []
    for k, (a, b) in enumerate(zip(old, new)):
        if (a is None) != (b is None) or (a is not None and abs(a - b) > tolerance.landing_error):
            found.append(f"footstep {k + 2}: landing error golden {_num(a)} m, now {_num(b)} m "
                         f"(tolerance {tolerance.landing_error:g} m)")
            break
    for key in ("com_error_max", "zmp_error_max", "zmp_error_rms"):
        a, b = golden.get(key), now.get(key)
        if _apart(a, b, tolerance.tracking):
            found.append(f"{key}: golden {_num(a)} m, now {_num(b)} m "
                         f"(tolerance {tolerance.tracking:g} m)")
    a, b = golden.get("duration_s"), now.get("duration_s")
    if _apart(a, b, tolerance.duration):
        found.append(f"duration: golden {_num(a)} s, now {_num(b)} s "
                     f"(tolerance {tolerance.duration:g} s)")
    return found


def _apart(a: Any, b: Any, tol: float) -> bool:
    if a is None or b is None:
        return (a is None) != (b is None)
    return not math.isclose(a, b, rel_tol=0.0, abs_tol=tol)


def _num(value: Any) -> str:
    return "n/a" if value is None else f"{value:.4f}"
