"""Planner presets: ``default`` (the robot file's refinements) and ``paper`` (§3.2 exactly).

A preset is chosen by ``--preset``, else the world's ``planner: {preset: ...}``, else the
robot file's ``planner.preset``, else ``default``. ``paper`` sets the keys of
:data:`~stairkit.world.planner_keys.PAPER_PRESET` (no goal bias, uniform sampling over the map
extent, no retirement, R3's body the paper's cylinder B) over whatever the robot file and the
world say, so that the reproduction tables run the paper's planner whatever the robot
file's refinements are. ``default`` changes nothing. The preset's name is recorded in
``params.extra["preset"]`` and written to the ``planner`` object of footsteps.json.
"""

from __future__ import annotations

from dataclasses import fields, replace
from typing import Any

from stairkit.errors import PlannerError
from stairkit.robot.params import PlannerParams, build_primitives
from stairkit.world.planner_keys import PAPER_PRESET, PLANNER_PRESETS

__all__ = ["PRESETS", "apply_preset", "apply_catalogue", "preset_name"]

#: Preset names accepted by ``--preset`` and the ``preset`` key.
PRESETS = PLANNER_PRESETS


def preset_name(params: PlannerParams, override: str | None = None) -> str:
    """The preset in force: ``override`` (``--preset``), else ``params.extra["preset"]``.

    Raises:
        PlannerError: On a name not in :data:`PRESETS`.
    """
    name = override if override is not None else params.extra.get("preset", "default")
    if name not in PRESETS:
        raise PlannerError(f"preset {name!r}: expected one of {', '.join(PRESETS)}")
    return str(name)


def apply_preset(params: PlannerParams, override: str | None = None) -> PlannerParams:
    """Parameters with the preset in force applied (see the module docstring)."""
    name = preset_name(params, override)
    extra: dict[str, Any] = {**params.extra, "preset": name}
    if name == "paper":  # keys that are PlannerParams fields set them, the others go to extra
        names = {f.name for f in fields(PlannerParams)}
        extra.update({k: v for k, v in PAPER_PRESET.items() if k not in names})
        given: dict[str, Any] = {k: v for k, v in PAPER_PRESET.items() if k in names}
        return replace(params, extra=extra, **given)
    return replace(params, extra=extra)


def apply_catalogue(params: PlannerParams, catalogue: dict[str, list[float]] | None
                    ) -> PlannerParams:
    """Parameters with the catalogue replaced by ``{x, y, theta}`` (a world's override)."""
    if not catalogue:
        return params
    right = build_primitives(list(catalogue["x"]), list(catalogue["y"]),
                             list(catalogue["theta"]))
    return replace(params, primitives_right_support=right,
                   primitives_left_support=right * [1.0, -1.0, -1.0])
