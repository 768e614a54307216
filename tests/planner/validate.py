"""Validation every produced plan goes through: JSON Schema, round trip, reference checker."""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path
from typing import Any

import jsonschema

from stairkit.planner import FootstepPlan, check_plan
from stairkit.robot import PlannerParams

SCHEMA_PATH = Path(__file__).resolve().parents[2] / "docs" / "footsteps.schema.json"


@lru_cache(maxsize=1)
def schema() -> dict[str, Any]:
    doc = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(doc)
    return doc


def assert_valid_plan(plan: FootstepPlan, emap: Any, params: PlannerParams,
                      goal_center: tuple[float, float], goal_radius: float,
                      foot_size: tuple[float, float]) -> None:
    """The plan's JSON matches the schema, survives a round trip and passes the checker."""
    doc = json.loads(plan.to_json())
    jsonschema.validate(doc, schema())
    again = FootstepPlan.from_dict(doc)
    assert again.to_dict() == doc
    report = check_plan(again, emap, params, goal_center, goal_radius, foot_size)
    assert report.ok, report.message
