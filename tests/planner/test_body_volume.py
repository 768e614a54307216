"""R3's body volume: the kernel against its twin, the cylinder inside it, a wall it meets."""

from __future__ import annotations

import dataclasses
import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stairkit.errors import RobotError
from stairkit.planner import Footstep, FootstepPlan, Swing, check_plan
from stairkit.planner.api import world_params
from stairkit.planner.kernels.body_volume import (
    stance_heading,
    stance_heading_reference,
    volume_max_height,
    volume_max_height_reference,
    volume_radius,
)
from stairkit.planner.kernels.grid_cells import disc_max_height
from stairkit.planner.kernels.requirements import body_clear, body_clear_reference
from stairkit.planner.kernels.swing import swing_points
from stairkit.planner.offline.presets import apply_preset
from stairkit.robot import load_robot
from tests.planner.maps import FOOT, PARAMS, RES, flat, with_band

HRP4 = Path(__file__).resolve().parents[2] / "robots" / "hrp4"

WALL = with_band(flat(2.0, 2.0), 1.0, 1.2, 1.2)  # a 1.2 m wall at x in [1.0, 1.2)
CYLINDER = dataclasses.replace(PARAMS, body_ahead=0.0, body_behind=0.0)
VOLUME = dataclasses.replace(PARAMS, body_ahead=0.09, body_behind=0.04)


def _random_map(seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    heights = rng.choice(np.array([0.0, 0.1, 0.35, 1.0], dtype=np.float32), size=(30, 40),
                         p=[0.7, 0.1, 0.1, 0.1])
    heights[rng.random(heights.shape) < 0.01] = np.nan
    return heights


@settings(max_examples=300, deadline=None)
@given(seed=st.integers(0, 7), x=st.floats(-0.3, 1.1), y=st.floats(-0.3, 0.9),
       heading=st.floats(-math.pi, math.pi), radius=st.floats(0.0, 0.3),
       ahead=st.sampled_from([0.0, 0.01, 0.09, 0.2]), behind=st.sampled_from([0.0, 0.03, 0.1]))
def test_kernel_matches_its_twin_and_holds_the_disc(seed, x, y, heading, radius, ahead,
                                                    behind) -> None:
    heights = _random_map(seed)
    args = (heights, 0.0, 0.0, RES, x, y, heading, radius, ahead, behind)
    top = volume_max_height(*args)
    assert top == volume_max_height_reference(*args)
    disc = disc_max_height(heights, 0.0, 0.0, RES, x, y, radius)
    assert top >= disc  # V holds B: a relaxation testing only B's disc stays sound
    if ahead == behind == 0.0:
        assert top == disc  # the paper's cylinder exactly
    # V lies in the disc of volume_radius (the optimal planner's body_top bound).
    assert top <= disc_max_height(heights, 0.0, 0.0, RES, x, y,
                                  volume_radius(radius, ahead, behind))


footsteps = st.tuples(st.floats(0.0, 0.8), st.floats(0.0, 0.6), st.sampled_from([0.0, 0.1]),
                      st.floats(-math.pi, math.pi))


@settings(max_examples=200, deadline=None)
@given(seed=st.integers(0, 7), a=footsteps, b=footsteps,
       ahead=st.sampled_from([0.0, 0.09]), behind=st.sampled_from([0.0, 0.05]))
def test_body_clear_matches_its_twin(seed, a, b, ahead, behind) -> None:
    heights = _random_map(seed)
    assert stance_heading(a[3], b[3]) == pytest.approx(stance_heading_reference(a[3], b[3]),
                                                       abs=1e-12)
    got = body_clear(heights, 0.0, 0.0, RES, *a, *b, 0.3, 0.25, ahead, behind)
    assert got == body_clear_reference(heights, 0.0, 0.0, RES, np.array(a), np.array(b), 0.3,
                                       0.25, ahead, behind)


def test_heading_is_the_mean_sole_yaw() -> None:
    assert stance_heading(0.2, 0.6) == pytest.approx(0.4)
    # across the +-pi cut: the short way round
    assert stance_heading(math.pi - 0.1, -math.pi + 0.3) == pytest.approx(-math.pi + 0.1)


def _clear(params, heading: float, mid_x: float = 0.70) -> bool:
    c, s = math.cos(heading), math.sin(heading)
    # two soles side by side, 0.25 m apart across the heading, midpoint (mid_x, 1.0)
    a = np.array([mid_x - 0.125 * s, 1.0 + 0.125 * c, 0.0, heading])
    b = np.array([mid_x + 0.125 * s, 1.0 - 0.125 * c, 0.0, heading])
    got = body_clear(WALL, 0.0, 0.0, RES, *a, *b, params.z_b, params.r_b, params.body_ahead,
                     params.body_behind)
    assert got == body_clear_reference(WALL, 0.0, 0.0, RES, a, b, params.z_b, params.r_b,
                                       params.body_ahead, params.body_behind)
    return got


def test_cylinder_accepts_and_volume_rejects_facing_a_wall() -> None:
    # Midpoint 0.30 m from the wall: beyond r_b = 0.25 m, within r_b + 0.09 m.
    assert _clear(CYLINDER, 0.0)
    assert not _clear(VOLUME, 0.0)  # facing the wall: the thighs' side reaches it
    assert _clear(VOLUME, math.pi / 2)  # walking along the wall: as wide as B
    # Back to the wall: the volume reaches r_b + 0.04 m behind, 0.29 m < 0.30 m ...
    assert _clear(VOLUME, math.pi)
    assert _clear(CYLINDER, math.pi, 0.72) and not _clear(VOLUME, math.pi, 0.72)  # ... > 0.28


def _stance_plan() -> FootstepPlan:
    steps = (Footstep("left", 0.6, 1.125, 0.0, 0.0), Footstep("right", 0.6, 0.875, 0.0, 0.0),
             Footstep("left", 0.7, 1.125, 0.0, 0.0))
    points, _ = swing_points(steps[0].pose, steps[2].pose, PARAMS.h_min)
    return FootstepPlan("w", "", "hrp4", {}, {}, {}, steps, (Swing(0, 2, PARAMS.h_min, points),))


def test_checker_names_the_volume() -> None:
    # The last stance's midpoint (0.65, 1.0) is 0.35 m from the wall at x = 1.0, heading +x.
    plan = _stance_plan()
    emap = (WALL, (0.0, 0.0), RES)
    goal = (0.7, 1.0)
    ok = check_plan(plan, emap, CYLINDER, goal, 0.3, FOOT)
    assert ok.ok, ok.message
    long = dataclasses.replace(PARAMS, body_ahead=0.12, body_behind=0.0)
    report = check_plan(plan, emap, long, goal, 0.3, FOOT)
    assert (report.ok, report.index, report.requirement) == (False, 2, "R3")
    assert "body volume" in report.message and "0.120 m ahead" in report.message
    turned = dataclasses.replace(long, body_ahead=0.0, body_behind=0.12)  # behind: clear
    assert check_plan(plan, emap, turned, goal, 0.3, FOOT).ok


def test_explain_names_the_body_it_tested() -> None:
    from stairkit.planner.offline.explain import stance_reason
    from stairkit.planner.problem import build_problem

    # Right support at x 0.5 facing the wall at x = 1.0: every catalogue step's stance
    # midpoint is at x >= 0.46, its disc (r_b) clear of the wall, a volume reaching 0.55 m
    # ahead not, nor a cylinder of radius 0.6 m.
    def reason(params, heights) -> str:
        problem = build_problem(heights, (0.0, 0.0), RES, None, (0.5, 1.125, 0.0, 0.0),
                                (0.5, 0.875, 0.0, 0.0), "right", (1.8, 1.0), 0.3, params,
                                FOOT)
        return stance_reason(problem, problem.start_swing, problem.start_support, 1)

    far = dataclasses.replace(PARAMS, body_ahead=0.3, body_behind=0.0)
    assert "fail the body volume (it meets" in reason(far, WALL)
    assert "body" not in reason(CYLINDER, WALL).split("fail")[1]
    wide = dataclasses.replace(CYLINDER, r_b=0.6)
    assert "fail the body cylinder (it meets" in reason(wide, WALL)


def test_keys_validated_and_the_paper_preset_keeps_the_cylinder(tmp_path: Path) -> None:
    text = (HRP4 / "robot.yaml").read_text(encoding="utf-8")
    assert "body_ahead" in text and "body_behind" in text  # the robot file states them
    folder = tmp_path / "robot"
    shutil.copytree(HRP4, folder)
    bad = re.sub(r"body_ahead: [0-9.]+", "body_ahead: -0.1", text)
    (folder / "robot.yaml").write_text(bad, encoding="utf-8")
    with pytest.raises(RobotError) as info:
        load_robot(folder)
    assert any("planner.body_ahead" in e for e in info.value.errors), info.value.errors
    params = world_params(PARAMS, {"body_ahead": 0.1, "body_behind": 0.02})
    assert (params.body_ahead, params.body_behind) == (0.1, 0.02)
    paper = apply_preset(params, "paper")
    assert (paper.body_ahead, paper.body_behind) == (0.0, 0.0)
    assert apply_preset(params, "default").body_ahead == 0.1
