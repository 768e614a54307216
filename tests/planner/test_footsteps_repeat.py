"""A foot that steps twice in a row (the footsteps an on-line walk executed).

After a rest in double support the on-line walk may step with the foot that has just
stepped (docs/online.md, "Timing"). ``footsteps.json`` then gives each footstep its own
foot, the swing leaves its foot's last footstep, and R2 is judged against the other
foot's last footstep: the one the robot stood on.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

from stairkit.errors import DataFileError, GaitError
from stairkit.export.plan_files import write_footsteps_json
from stairkit.gait.timeline import Timeline
from stairkit.planner import check_plan, load_plan
from stairkit.planner.footsteps import step_origins
from stairkit.planner.outcome import build_plan
from tests.planner.maps import FOOT, PARAMS, RES, flat, problem

ROOT = Path(__file__).resolve().parents[2]
HEIGHTS = flat(3.0, 2.0)
PB = problem(HEIGHTS, goal=(1.0, 1.0), radius=0.3)
EMAP = (HEIGHTS, (0.0, 0.0), RES)
W = PARAMS.ell / 2
# Start stance at x = 0.4; the left foot steps to 0.55, then again to 0.6 (the robot at
# rest between), then the right foot to 0.8: feet l r l l r.
POSES = [np.array(p) for p in ((0.4, 1.0 + W, 0.0, 0.0), (0.4, 1.0 - W, 0.0, 0.0),
                               (0.55, 1.0 + W, 0.0, 0.0), (0.6, 1.0 + W, 0.0, 0.0),
                               (0.8, 1.0 - W, 0.0, 0.0))]
FEET = [0, 1, 0, 0, 1]
META = {"world": "flat", "world_sha256": "", "robot": "hrp4",
        "planner": {"name": "online", "criterion": "steps", "budget_s": 1.0, "seed": 0}}
RESULT = {"success": True, "cost": 3.0, "iterations": 0, "tree_size": 0, "time_s": 0.0}


def walked(poses: list[np.ndarray] = POSES, feet: list[int] = FEET):
    return build_plan(PB, poses, feet[0], [0.05] * (len(poses) - 2), (0.6, 0.4), META,
                      RESULT, feet=feet)


def check(plan):
    return check_plan(plan, EMAP, PARAMS, PB.goal_center, PB.goal_radius, FOOT)


def test_step_origins_are_the_last_footsteps_of_each_foot() -> None:
    assert step_origins(["left", "right", "left", "right"]) == [(0, 1), (1, 2)]
    assert step_origins(FEET) == [(0, 1), (2, 1), (1, 3)]
    with pytest.raises(ValueError, match="initial stance"):
        step_origins([0, 0, 1])


def test_each_footstep_keeps_its_foot_and_the_swing_leaves_its_last_footstep() -> None:
    plan = walked()
    assert plan.feet() == ["left", "right", "left", "left", "right"]
    assert [(s.from_index, s.to_index) for s in plan.swings] == [(0, 2), (2, 3), (1, 4)]
    for swing in plan.swings:
        np.testing.assert_allclose(swing.points[0], POSES[swing.from_index][:3])
        np.testing.assert_allclose(swing.points[-1], POSES[swing.to_index][:3])


def test_r2_is_judged_against_the_foot_the_robot_stood_on() -> None:
    report = check(walked())
    assert report.ok, report.message
    # Footstep 3 (left, 0.2 m ahead of the right foot it stood on) is judged against
    # footstep 1; 0.30 m ahead it breaks eq. (1) there, though only 0.15 m from footstep 2.
    far = [*POSES[:3], POSES[3] + [0.1, 0, 0, 0], POSES[4]]
    report = check(walked(far))
    assert (report.ok, report.index, report.requirement) == (False, 3, "R2"), report.message
    assert "with respect to footstep 1" in report.message
    # Labelled by alternation (the walk's file before), the same footsteps are misjudged.
    alternating = build_plan(PB, POSES, 0, [0.05] * 3, (0.6, 0.4), {}, {})
    assert not check(alternating).ok


def test_the_file_round_trips_validates_and_a_wrong_from_is_refused(tmp_path: Path) -> None:
    jsonschema = pytest.importorskip("jsonschema")
    path = tmp_path / "footsteps.json"
    write_footsteps_json(path, walked())
    document = json.loads(path.read_text())
    jsonschema.validate(document, json.loads((ROOT / "docs" / "footsteps.schema.json")
                                             .read_text()))
    plan = load_plan(path)
    assert plan.feet() == walked().feet()
    assert [s.from_index for s in plan.swings] == [0, 2, 1]
    assert check(plan).ok
    # The contract's from = j where the feet do not alternate: refused, the line says why.
    document["swings"][1]["from"] = 1
    path.write_text(json.dumps(document))
    with pytest.raises(DataFileError, match=r"expected from = 2 and to = 3 \(the left foot"):
        load_plan(path)
    document["swings"][1]["from"] = 2
    document["footsteps"][1]["foot"] = "left"
    path.write_text(json.dumps(document))
    with pytest.raises(DataFileError, match="initial stance"):
        load_plan(path)


def test_a_gait_refuses_a_foot_that_steps_twice() -> None:
    with pytest.raises(GaitError, match="footstep 3 is the second step of the left foot"):
        Timeline(walked(), 0.6, 0.4, 0.5, 0.5)
    Timeline(dataclasses.replace(walked(POSES[:3], FEET[:3])), 0.6, 0.4, 0.5, 0.5)
