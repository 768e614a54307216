"""Swing helpers: profiles, progress, and the descent hold of a lagging foot."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.control.reference import SUPPORT_DOUBLE, SUPPORT_LEFT, SUPPORT_RIGHT
from stairkit.control.swing import (
    bump,
    bump_array,
    descent_hold,
    descent_profile,
    smoothstep,
    smoothstep_array,
    swing_progress,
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
    # height of where it is horizontally.
    hold = descent_hold(points, 0.8, np.array([0.12, 0.0]), np.zeros(2))
    after = points[np.argmax(points[:, 2]):]
    assert hold == pytest.approx(np.interp(0.12, after[:, 0], after[:, 2]))
    assert hold > points[int(0.8 * (len(points) - 1)), 2]
    # A foot on time is held at its reference's height, not above it.
    k = int(0.9 * (len(points) - 1))
    on_time = descent_hold(points, 0.9, points[k, :2], np.zeros(2))
    assert on_time == pytest.approx(points[k, 2], abs=1e-9)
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
