"""Swing helpers: profiles, progress, and the descent hold of a lagging foot."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.control.reference import SUPPORT_DOUBLE, SUPPORT_LEFT, SUPPORT_RIGHT
from stairkit.control.swing import (
    DESCENT_SLACK,
    bump,
    bump_array,
    descent_hold,
    descent_profile,
    smoothstep,
    smoothstep_array,
    swing_progress,
    toe_off_pitch,
    toe_offset,
)
from stairkit.planner.kernels.swing import swing_points


def test_profiles():
    assert smoothstep(0.0) == 0.0 and smoothstep(1.0) == 1.0 and smoothstep(0.5) == 0.5
    assert smoothstep(-1.0) == 0.0 and smoothstep(2.0) == 1.0
    assert bump(0.0) == bump(1.0) == 0.0 and bump(0.5) == pytest.approx(1.0)


def test_swing_progress_counts_each_single_support():
    support = np.array([SUPPORT_DOUBLE] * 3 + [SUPPORT_LEFT] * 4 + [SUPPORT_DOUBLE] * 2
                       + [SUPPORT_RIGHT] * 2)
    np.testing.assert_allclose(swing_progress(support),
                               [0, 0, 0, 0.25, 0.5, 0.75, 1.0, 0, 0, 0.5, 1.0])


def test_descent_hold_keeps_a_lagging_foot_up_over_a_step_down():
    a, b = np.array([0.0, 0.0, 0.16, 0.0]), np.array([0.35, 0.0, 0.08, 0.0])
    points = swing_points(a, b, 0.04)[0]
    # Before the apex: no hold.
    assert descent_hold(points, 0.3, np.array([0.05, 0.0]), np.zeros(2)) == -np.inf
    # Late in the swing, a foot still at a third of the way is held at the planned
    # height of where it is horizontally (less the slack).
    hold = descent_hold(points, 0.8, np.array([0.12, 0.0]), np.zeros(2), slack=0.0)
    after = points[np.argmax(points[:, 2]):]
    assert hold == pytest.approx(np.interp(0.12, after[:, 0], after[:, 2]))
    assert hold > points[int(0.8 * (len(points) - 1)), 2]
    slack = descent_hold(points, 0.8, np.array([0.12, 0.0]), np.zeros(2))
    assert slack == pytest.approx(np.interp(0.12 + DESCENT_SLACK, after[:, 0], after[:, 2]))
    # A foot on time is held at its reference's height, not above it.
    k = int(0.9 * (len(points) - 1))
    on_time = descent_hold(points, 0.9, points[k, :2], np.zeros(2), slack=0.0)
    assert on_time == pytest.approx(points[k, 2], abs=1e-9)
    # Near the end, where the descent is almost vertical, a lag within the slack is not
    # held up (it was: 1 cm of lag held the target 12 cm up just before touchdown).
    end = np.array([0.35 - 0.8 * DESCENT_SLACK, 0.0])
    assert descent_hold(points, 0.97, end, np.zeros(2)) == -np.inf
    assert descent_hold(points, 0.97, end, np.zeros(2), slack=0.0) > b[2]
    # A foot past the end of the swing is not held.
    assert descent_hold(points, 0.95, b[:2] + [0.01, 0.0], np.zeros(2)) == -np.inf
    # In-place steps have nothing to hold.
    assert descent_hold(np.tile(points[:1], (5, 1)), 0.9, points[0, :2], np.zeros(2)) == -np.inf


def test_array_profiles_match_the_scalar_ones():
    s = np.linspace(-0.2, 1.2, 57)
    np.testing.assert_array_equal(smoothstep_array(s), [smoothstep(float(x)) for x in s])
    np.testing.assert_array_equal(bump_array(s), [bump(float(x)) for x in s])


def test_descent_profile_of_an_in_place_step_never_holds():
    points = np.tile([[0.1, 0.2, 0.0]], (9, 1))
    points[:, 2] = np.sin(np.linspace(0.0, np.pi, 9)) * 0.05
    profile = descent_profile(points)
    assert profile.span is None
    assert profile.hold(0.9, np.array([0.1, 0.2]), np.zeros(2)) == -np.inf


def _stairs_down(reach: float, drop: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Left foot stepped down ``drop`` and ``reach`` ahead; then the right foot swings."""
    support = np.array([SUPPORT_DOUBLE] * 4 + [SUPPORT_LEFT] * 5 + [SUPPORT_DOUBLE] * 2)
    left = np.tile([reach, 0.125, 0.0, 0.0], (len(support), 1))
    right = np.tile([0.0, -0.125, drop, 0.0], (len(support), 1))
    right[4:, :3] = [reach + 0.3, -0.125, -drop]  # the swing goes on down (not checked)
    return support, left, right


def test_toe_off_lifts_the_trailing_heel_after_a_long_step_down_only():
    support, left, right = _stairs_down(0.30, 0.16)
    toe = toe_off_pitch(support, left, right, 0.5, 0.10, 0.26)
    assert np.all(toe[:, 0] == 0.0)  # the leading (left) sole stays flat
    # The right heel rises over the double support, to the full pitch at lift-off ...
    assert np.all(np.diff(toe[:4, 1]) > 0) and toe[3, 1] == pytest.approx(0.5)
    # ... and the sole is flat again early in its swing, and after it.
    assert toe[4, 1] > 0.0 and np.all(toe[6:, 1] == 0.0)
    # Short steps (hrp4's catalogue, 0.20 m) and small drops keep both soles flat.
    for reach, drop in ((0.20, 0.16), (0.30, 0.08), (0.30, -0.16)):
        assert not toe_off_pitch(support, *_stairs_down(reach, drop)[1:], 0.5, 0.10,
                                 0.26).any()


def test_toe_offset_keeps_the_toe_edge_in_place():
    yaw, pitch, half = 0.4, 0.5, 0.125
    shift = toe_offset(yaw, pitch, half)
    c, s = np.cos(yaw), np.sin(yaw)
    toe_flat = half * np.array([c, s, 0.0])
    # The toe edge of the pitched sole: centre + R_z(yaw) R_y(pitch) (half, 0, 0).
    toe = shift + half * np.array([c * np.cos(pitch), s * np.cos(pitch), -np.sin(pitch)])
    np.testing.assert_allclose(toe, toe_flat, atol=1e-15)
