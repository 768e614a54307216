import math

import numpy as np
import pytest

from stairkit.errors import GaitError
from stairkit.gait.timeline import Timeline, anglin
from stairkit.planner.footsteps import FootstepPlan
from tests.fixtures.gait_plans import stair_walk, straight_walk, turning_walk
from tests.fixtures.walks import plan_from_poses


def test_anglin_wraps_through_pi():
    assert math.isclose(abs(float(anglin(3.0, -3.0, 0.5))), math.pi, abs_tol=1e-12)
    assert math.isclose(float(anglin(0.2, 0.6, 0.25)), 0.3, abs_tol=2e-3)
    assert float(anglin(0.7, -0.4, 0.0)) == pytest.approx(0.7)
    assert float(anglin(0.7, -0.4, 1.0)) == pytest.approx(-0.4)


def test_phase_sequence_and_durations(robot):
    plan = straight_walk(n_steps=4)
    tl = Timeline.from_plan(plan, robot.gait)
    g = robot.gait
    t0 = g.initial_rest
    n_steps = len(plan.footsteps) - 2
    assert tl.duration == pytest.approx(t0 + g.double_support
                                        + n_steps * (g.single_support + g.double_support)
                                        + g.rest)
    kinds = [(p.kind, p.step) for p in tl.phases()]
    assert kinds[:3] == [("double", -1), ("double", -1), ("single", 0)]
    assert kinds[-1] == ("double", n_steps - 1)
    for j in range(n_steps):
        ph = tl.phase(tl.step_start(j) + 1e-6)
        assert (ph.kind, ph.step, ph.support_index, ph.swing_from, ph.swing_to) == (
            "single", j, j + 1, j, j + 2)
        assert ph.t_end - ph.t_start == pytest.approx(g.single_support)
        assert tl.phase(ph.t_end + 1e-6).kind == "double"


def _staggered_stairs() -> FootstepPlan:
    """One foot per tread: 0.30 m treads, up three 0.16 m rises, then down three."""
    poses = [(0.0, -0.125, 0.0, 0.0), (0.0, 0.125, 0.0, 0.0), (0.30, -0.125, 0.0, 0.0)]
    z = [0.16, 0.32, 0.48, 0.48, 0.32, 0.16, 0.0, 0.0]
    for i, h in enumerate(z):
        poses.append((0.30 * (i + 2), 0.125 if i % 2 == 0 else -0.125, h, 0.0))
    feet = ["right" if i % 2 == 0 else "left" for i in range(len(poses))]
    return plan_from_poses(feet, np.array(poses), apex=0.05)


@pytest.mark.parametrize("make", [stair_walk, _staggered_stairs])
def test_box_follows_footsteps_and_is_continuous(robot, make):
    plan = make()
    tl = Timeline.from_plan(plan, robot.gait)
    poses = tl.poses
    t = np.arange(0.0, tl.duration, 0.005)
    center = tl.box_center(t)
    assert np.max(np.abs(np.diff(center, axis=0))) < 0.02  # no jumps
    np.testing.assert_allclose(center[0], 0.5 * (poses[0, :3] + poses[1, :3]))
    np.testing.assert_allclose(center[-1], tl.final_point)
    g = robot.gait
    for j in range(len(poses) - 2):
        lift, touch = tl.step_start(j), tl.step_start(j) + g.single_support
        np.testing.assert_allclose(tl.box_center([lift + 0.3])[0, :2], poses[j + 1, :2])
        before, high, low = poses[j, 2], poses[j + 1, 2], poses[j + 2, 2]
        z_lift, z_touch = tl.box_center([lift + 1e-6, touch - 1e-6])[:, 2]
        # Lift-off after a step up (unless this swing climbs again), touchdown of a step
        # down: the mean of the two heights; else the support footstep's height.
        up_then_level = j > 0 and high > before and low <= high
        assert z_lift == pytest.approx(0.5 * (before + high) if up_then_level else high,
                                       abs=1e-4)
        assert z_touch == pytest.approx(0.5 * (high + low) if low < high else high, abs=1e-4)
    assert center[:, 2].max() == pytest.approx(poses[:, 2].max())


def test_box_yaw_and_swing_pose_on_a_turn(robot):
    plan = turning_walk(n_steps=6, dyaw=0.3)
    tl = Timeline.from_plan(plan, robot.gait)
    poses = tl.poses
    for j in range(len(poses) - 2):
        ts = tl.step_start(j)
        start = tl.swing_foot_pose(ts)
        end = tl.swing_foot_pose(ts + robot.gait.single_support - 1e-7)
        np.testing.assert_allclose(start[0], poses[j, :3], atol=1e-12)
        np.testing.assert_allclose(end[0], poses[j + 2, :3], atol=1e-6)
        assert start[1] == pytest.approx(poses[j, 3])
        assert end[1] == pytest.approx(poses[j + 2, 3], abs=1e-6)
        assert float(tl.box_yaw([ts + 0.1])[0]) == pytest.approx(poses[j + 1, 3])
        feet = tl.foot_poses(ts + 0.3)
        support = plan.footsteps[j + 1].foot
        np.testing.assert_allclose(feet[support][0], poses[j + 1, :3])
        assert tl.contact(ts + 0.3) == {support: True, plan.footsteps[j].foot: False}
        assert tl.swing_foot_pose(ts + 0.3)[0][2] > 0.0
    with pytest.raises(GaitError, match="double support"):
        tl.swing_foot_pose(0.1)
    assert tl.contact(0.1) == {"left": True, "right": True}


def test_mismatched_plan_rejected(robot):
    plan = straight_walk(n_steps=3)
    broken = FootstepPlan(plan.world, "", "hrp4", {}, {}, {}, plan.footsteps, plan.swings[:-1])
    with pytest.raises(GaitError, match="swings"):
        Timeline.from_plan(broken, robot.gait)
