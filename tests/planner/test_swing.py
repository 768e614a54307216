"""Swing engine of R3 (i): apex search, collision with the foot's extent, kernel vs twin."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from stairkit.planner.kernels.grid_cells import rect_height_range_reference
from stairkit.planner.kernels.swing import (
    NO_SWING,
    SWING_SAMPLES,
    swing_min_apex,
    swing_min_apex_reference,
    swing_points,
)
from tests.planner.maps import HALF_LENGTH, HALF_WIDTH, PARAMS, RES, flat, with_band


def apex(heights: np.ndarray, a: tuple, b: tuple) -> float:
    kernel = swing_min_apex(heights, 0.0, 0.0, RES, *a, *b, HALF_LENGTH, HALF_WIDTH,
                            PARAMS.h_min, PARAMS.h_max, PARAMS.dh, SWING_SAMPLES)
    twin = swing_min_apex_reference(heights, 0.0, 0.0, RES, np.array(a), np.array(b),
                                    HALF_LENGTH, HALF_WIDTH, PARAMS.h_min, PARAMS.h_max,
                                    PARAMS.dh)
    assert kernel == twin
    return kernel


def test_flat_ground_takes_the_lowest_apex() -> None:
    assert apex(flat(), (0.5, 1.0, 0.0, 0.0), (0.9, 1.0, 0.0, 0.3)) == PARAMS.h_min


def test_swing_over_a_low_wall_raises_the_apex_and_clears_it() -> None:
    # A 2 cm wide, 6 cm high wall between the two footsteps (sole ends 1 cm clear of it).
    wall = with_band(flat(), 0.70, 0.72, 0.06)
    a, b = (0.55, 1.0, 0.0, 0.0), (0.87, 1.0, 0.0, 0.0)
    h = apex(wall, a, b)
    assert PARAMS.h_min < h <= PARAMS.h_max
    points, yaws = swing_points(np.array(a), np.array(b), h)
    for (x, y, z), yaw in zip(points[1:-1], yaws[1:-1]):
        _, top = rect_height_range_reference(wall, 0.0, 0.0, RES, x, y, yaw, HALF_LENGTH,
                                             HALF_WIDTH)
        assert top < z
    # One apex increment lower collides somewhere.
    lower, _ = swing_points(np.array(a), np.array(b), h - PARAMS.dh)
    tops = [rect_height_range_reference(wall, 0.0, 0.0, RES, x, y, 0.0, HALF_LENGTH,
                                        HALF_WIDTH)[1] for x, y, _ in lower[1:-1]]
    assert any(top >= z for top, (_, _, z) in zip(tops, lower[1:-1]))


def test_swing_over_a_wall_too_high_fails() -> None:
    wall = with_band(flat(), 0.70, 0.72, 0.40)  # above max(z) + h_max
    assert apex(wall, (0.55, 1.0, 0.0, 0.0), (0.87, 1.0, 0.0, 0.0)) == NO_SWING


def test_the_foot_extent_is_checked_not_only_its_centre() -> None:
    # A wall beside the path: the sole centre passes 0.05 m from it, its side does not.
    wall = with_band(flat(), 0.6, 0.8, 0.5, y_from=1.04, y_to=1.2)
    a, b = (0.45, 1.0, 0.0, 0.0), (0.95, 1.0, 0.0, 0.0)
    assert apex(wall, a, b) == NO_SWING
    assert apex(with_band(flat(), 0.6, 0.8, 0.5, y_from=1.1, y_to=1.2), a, b) == PARAMS.h_min


def test_stepping_up_and_down_a_stair() -> None:
    step = with_band(flat(), 0.8, 3.0, 0.16)
    up = apex(step, (0.6, 1.0, 0.0, 0.0), (0.95, 1.0, 0.16, 0.0))
    down = apex(step, (0.95, 1.0, 0.16, 0.0), (0.6, 1.0, 0.0, 0.0))
    assert up != NO_SWING and down != NO_SWING


def test_swing_points_shape_ends_and_apex() -> None:
    a, b = np.array([0.0, 0.0, 0.0, 0.0]), np.array([0.4, 0.1, 0.12, 0.4])
    points, yaws = swing_points(a, b, 0.05)
    assert points.shape == (SWING_SAMPLES, 3)
    np.testing.assert_allclose(points[0], a[:3], atol=1e-15)
    np.testing.assert_allclose(points[-1], b[:3], atol=1e-15)
    assert yaws[0] == 0.0 and math.isclose(yaws[-1], 0.4)
    mid = points[(SWING_SAMPLES - 1) // 2]
    assert math.isclose(mid[2], 0.12 + 0.05)


footsteps = st.tuples(st.floats(0.3, 1.5), st.floats(0.5, 1.5), st.sampled_from([0.0, 0.08]),
                      st.floats(-math.pi, math.pi))


@settings(max_examples=150, deadline=None)
@given(a=footsteps, b=footsteps, seed=st.integers(0, 20))
def test_kernel_matches_twin_on_random_swings(a, b, seed) -> None:
    rng = np.random.default_rng(seed)
    heights = flat()
    for _ in range(4):
        x0, y0 = rng.uniform(0.3, 1.5), rng.uniform(0.5, 1.5)
        heights = with_band(heights, x0, x0 + 0.04, rng.choice([0.08, 0.2, 0.3]), y0, y0 + 0.3)
    apex(heights, a, b)
