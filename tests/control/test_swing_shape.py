"""Terrain-shaped swings: the lowest smooth height that clears what lies under the swing."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from stairkit.cli.pipeline import prepare_world
from stairkit.control.swing import descent_profile
from stairkit.control.swing_shape import (
    CLEARANCE,
    DESCENT_FORWARD,
    cover_heights,
    descent_timing,
    hermite_eval,
    hermite_slopes,
    shape_plan_swings,
)
from stairkit.planner.checker import check_plan, map_arrays
from stairkit.planner.footsteps import load_plan
from stairkit.planner.kernels.grid_cells import rect_height_range_reference

ROOT = Path(__file__).parents[2]
WORLD = ROOT / "worlds" / "hard" / "building_stairs.yaml"
PLAN = ROOT / "tests" / "sim" / "data" / "building_stairs_rrtstar.json"


def test_cover_heights_stays_above_a_staircase_and_meets_the_ends():
    s = np.linspace(0.0, 1.0, 81)
    required = np.where(s < 0.2, 0.16, np.where(s < 0.55, 0.35, 0.51))
    required[0], required[-1] = 0.16, 0.48
    required[-6:-1] = 0.49  # the last tread, nearly reached
    z = cover_heights(s, required)
    assert np.all(z >= required - 1e-12)
    assert z[0] == pytest.approx(0.16) and z[-1] == pytest.approx(0.48)
    # No overshoot of the highest need, a slow start (zero vertical velocity at lift-off),
    # a monotone rise to the top and fall to the touchdown.
    assert z.max() <= required.max() + 1e-9
    assert z[1] - z[0] < 0.2 * (z[15] - z[14])
    top = int(np.argmax(z))
    assert np.all(np.diff(z[: top + 1]) >= -1e-12) and np.all(np.diff(z[top:]) <= 1e-12)


def test_hermite_slopes_give_a_monotone_cubic():
    x = np.array([0.0, 0.2, 0.5, 1.0])
    y = np.array([0.0, 0.19, 0.35, 0.35])
    d = hermite_slopes(x, y)
    assert d[0] == d[-1] == 0.0 and d[-2] == 0.0  # flat where the data turn flat
    t = np.linspace(0.0, 1.0, 501)
    z = hermite_eval(x, y, d, t)
    assert np.all(np.diff(z) >= -1e-12) and z.max() <= 0.35 + 1e-12


@pytest.fixture(scope="module")
def shaped():
    prepared = prepare_world(WORLD)
    plan = load_plan(PLAN)
    return prepared, plan, shape_plan_swings(plan, prepared.emap, prepared.robot)


def test_two_tread_climbs_come_down_to_what_they_must_clear(shaped):
    prepared, plan, out = shaped
    poses = plan.poses()
    # Two treads up with the planner's fixed-apex bump 0.20 m over the top (footstep 7 fell).
    climbs = [j for j in range(plan.n_steps)
              if poses[j + 2][2] - poses[j][2] > 0.3 and plan.swings[j].apex >= 0.19]
    assert len(climbs) >= 4 and set(climbs) <= set(out.reshaped)
    for j in climbs:
        top = max(poses[j][2], poses[j + 2][2])
        after = float(out.plan.swings[j].points[:, 2].max())
        assert after <= top + CLEARANCE + 1e-6  # shaped: the clearance over the top tread


def test_shaped_plan_still_passes_the_checker_keeps_flat_steps_and_reshapes_descents(shaped):
    prepared, plan, out = shaped
    world = prepared.world
    report = check_plan(out.plan, prepared.emap, prepared.robot.planner, world.goal.center,
                        world.goal.radius, prepared.robot.foot_size)
    assert report.ok, report.message
    poses = plan.poses()
    downs = [j for j in range(plan.n_steps) if poses[j + 2][2] < poses[j][2] - 1e-3]
    assert len(downs) >= 6 and set(downs) <= set(out.reshaped)
    for j in range(plan.n_steps):
        if poses[j + 2][2] == poses[j][2]:
            assert j not in out.reshaped  # flat steps keep the plan's swing
            assert out.plan.swings[j] is plan.swings[j]
    for j in downs:
        points = out.plan.swings[j].points
        s = np.linspace(0.0, 1.0, len(points))
        end = poses[j + 2]
        # Forward first: the horizontal path is done at DESCENT_FORWARD of the swing, ...
        done = s >= DESCENT_FORWARD
        assert np.allclose(points[done, :2], end[:2], atol=1e-9)
        assert np.linalg.norm(points[s <= 0.5, :2][-1] - end[:2]) < 0.5 * np.linalg.norm(
            points[0, :2] - end[:2])
        # ... then down, never higher than the upper end plus the clearance.
        assert np.all(np.diff(points[done, 2]) <= 1e-12)
        assert points[:, 2].max() <= max(poses[j][2], end[2]) + CLEARANCE + 1e-6


def test_descent_timing_runs_the_plans_law_faster_and_then_stops():
    law = np.linspace(0.0, 1.0, 41) ** 2
    s = np.linspace(0.0, 1.0, 81)
    w = descent_timing(s, law, forward=0.5)
    assert w[0] == 0.0 and np.all(np.diff(w) >= 0.0)
    assert np.all(w[s >= 0.5] == 1.0)
    assert w[20] == pytest.approx(0.25)  # s = 0.25: the plan's law at 0.5


def test_floors_lie_between_the_terrain_and_the_swing(shaped):
    prepared, plan, out = shaped
    heights, x0, y0, res = map_arrays(prepared.emap)
    p = prepared.robot.planner
    half_l = 0.5 * prepared.robot.foot_size[0] + p.footprint_margin
    half_w = 0.5 * prepared.robot.foot_size[1] + p.footprint_margin
    for sw, floor in zip(out.plan.swings, out.floors, strict=True):
        assert floor.shape == (len(sw.points),)
        assert np.all(floor <= sw.points[:, 2] + 1e-12)
        yaw = plan.poses()[sw.from_index][3]
        for (x, y, _), f in list(zip(sw.points, floor, strict=True))[1:-1]:
            top = rect_height_range_reference(heights, x0, y0, res, x, y, yaw, half_l,
                                              half_w)[1]
            if np.isfinite(top) and plan.poses()[sw.to_index][3] == yaw:
                assert f >= top - 1e-9


def test_descent_hold_uses_the_floor():
    points = np.array([[0.0, 0.0, 0.16], [0.1, 0.0, 0.3], [0.2, 0.0, 0.25], [0.3, 0.0, 0.0]])
    floor = np.array([0.16, 0.2, 0.02, 0.0])
    own, low = descent_profile(points), descent_profile(points, floor)
    lagging = np.array([0.19, 0.0])  # reached two thirds, short of the last third
    assert own.hold(0.7, lagging, np.zeros(2), 0.0) > 0.2
    assert low.hold(0.7, lagging, np.zeros(2), 0.0) < 0.05


def test_footprint_tops_match_the_checkers_cells():
    from stairkit.control.swing_shape import footprint_tops

    rng = np.random.default_rng(3)
    heights = rng.uniform(0.0, 0.3, (40, 60)).round(2)
    heights[5, 7] = np.nan
    xs, ys = rng.uniform(-0.2, 1.4, 400), rng.uniform(-0.2, 0.9, 400)  # some off the grid
    yaws = rng.uniform(-np.pi, np.pi, 400)
    got = footprint_tops(heights, 0.0, 0.0, 0.02, xs, ys, yaws, 0.135, 0.075)
    want = [rect_height_range_reference(heights, 0.0, 0.0, 0.02, x, y, t, 0.135, 0.075)[1]
            for x, y, t in zip(xs, ys, yaws, strict=True)]
    np.testing.assert_array_equal(got, want)
    assert np.isinf(got).any() and (got == np.inf).any()  # off the grid and the NaN cell
