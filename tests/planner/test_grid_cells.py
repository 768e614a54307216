"""Cell queries: compiled kernels against their numpy twins, and hand-checked cases."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from stairkit.planner.kernels.grid_cells import (
    disc_max_height,
    disc_max_height_reference,
    rect_all_at,
    rect_height_range,
    rect_height_range_reference,
)

RES = 0.02


def random_map(seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    heights = rng.choice([0.0, 0.08, 0.16, 0.5], size=(30, 40)).astype(np.float32)
    heights[rng.random(heights.shape) < 0.05] = -np.inf
    heights[rng.random(heights.shape) < 0.01] = np.nan
    return heights


poses = st.tuples(st.floats(-0.2, 1.0), st.floats(-0.2, 0.8), st.floats(-math.pi, math.pi))


@settings(max_examples=200, deadline=None)
@given(seed=st.integers(0, 50), pose=poses, half=st.tuples(st.floats(0.01, 0.2),
                                                           st.floats(0.01, 0.1)))
def test_rect_kernel_matches_twin(seed, pose, half) -> None:
    heights = random_map(seed)
    args = (heights, -0.1, 0.05, RES, *pose, *half)
    assert rect_height_range(*args) == rect_height_range_reference(*args)


@settings(max_examples=300, deadline=None)
@given(seed=st.integers(0, 50), pose=poses, half=st.tuples(st.floats(0.01, 0.2),
                                                           st.floats(0.01, 0.1)),
       level=st.sampled_from([0.0, 0.08, 0.16, 0.5]), flat_map=st.booleans())
def test_rect_all_at_is_the_range_test(seed, pose, half, level, flat_map) -> None:
    # R1's early-exit scan answers what the full range does (corners first, then cells)
    heights = random_map(seed)
    if flat_map:  # mostly one level, so that many rectangles pass
        heights = np.where(np.random.default_rng(seed).random(heights.shape) < 0.97,
                           np.float32(level), heights).astype(np.float32)
    args = (heights, -0.1, 0.05, RES, *pose, *half)
    low, high = rect_height_range_reference(*args)
    expected = abs(low - level) <= 1e-6 and abs(high - level) <= 1e-6
    assert rect_all_at(*args, level, 1e-6) == expected


@settings(max_examples=200, deadline=None)
@given(seed=st.integers(0, 50), pose=poses, radius=st.floats(0.01, 0.4))
def test_disc_kernel_matches_twin(seed, pose, radius) -> None:
    heights = random_map(seed)
    args = (heights, -0.1, 0.05, RES, pose[0], pose[1], radius)
    assert disc_max_height(*args) == disc_max_height_reference(*args)


def test_rect_counts_only_cells_it_overlaps() -> None:
    heights = np.zeros((10, 10), dtype=np.float32)
    heights[:, 5:] = 1.0  # x >= 0.10
    # A 0.08 x 0.04 rectangle ending exactly on the cell boundary x = 0.10 touches but does
    # not overlap the higher cells.
    assert rect_height_range(heights, 0.0, 0.0, RES, 0.06, 0.1, 0.0, 0.04, 0.02) == (0.0, 0.0)
    # One millimetre further it overlaps them.
    assert rect_height_range(heights, 0.0, 0.0, RES, 0.061, 0.1, 0.0, 0.04, 0.02) == (0.0, 1.0)
    # Rotated by 90 degrees the same rectangle is 0.04 long in x and stays clear.
    assert rect_height_range(heights, 0.0, 0.0, RES, 0.061, 0.1, math.pi / 2, 0.04,
                             0.02) == (0.0, 0.0)


def test_outside_cells_are_holes_and_nan_is_unknown() -> None:
    heights = np.zeros((10, 10), dtype=np.float32)
    low, high = rect_height_range(heights, 0.0, 0.0, RES, 0.01, 0.1, 0.0, 0.04, 0.02)
    assert low == -np.inf and high == 0.0
    heights[5, 5] = np.nan
    assert rect_height_range(heights, 0.0, 0.0, RES, 0.11, 0.11, 0.0, 0.04, 0.02) == (-np.inf,
                                                                                     np.inf)
    assert disc_max_height(heights, 0.0, 0.0, RES, 0.11, 0.11, 0.05) == np.inf
