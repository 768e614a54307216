"""The body-aware relaxation of the stance field: twins, and that it never cuts a real step."""

from __future__ import annotations

import numpy as np

from stairkit.planner.kernels.body_field import (
    inner_max,
    inner_max_reference,
    midpoint_floor,
    midpoint_floor_reference,
)
from stairkit.planner.kernels.grid_cells import disc_max_height


def test_inner_maximum_matches_its_twin() -> None:
    rng = np.random.default_rng(5)
    values = np.round(rng.random((30, 37)) * 3) * 0.1
    values[rng.random(values.shape) < 0.05] = -np.inf
    for radius in (0.0, 0.02, 0.09, 0.23):
        assert np.array_equal(inner_max(values, 0.02, radius),
                              inner_max_reference(values, 0.02, radius))


def test_midpoint_floor_matches_its_twin_and_bounds_every_body_disc_of_its_square() -> None:
    rng = np.random.default_rng(6)
    res, side, r_b = 0.02, 0.04, 0.12
    heights = np.round(rng.random((26, 31)) * 4) * 0.1
    heights[rng.random(heights.shape) < 0.03] = np.nan
    origin, x0, y0 = (0.3, -0.2), 0.3 - 0.02, -0.2 - 0.02
    shape = (2 * 14, 2 * 17)
    low = midpoint_floor(heights, origin, res, x0, y0, side, shape, r_b)
    assert np.array_equal(low, midpoint_floor_reference(heights, origin, res, x0, y0, side,
                                                        shape, r_b))
    assert np.isfinite(low).sum() > 100  # the test would pass on an all -inf floor
    for _ in range(3000):
        qy, qx = int(rng.integers(shape[0])), int(rng.integers(shape[1]))
        mx = x0 + 0.5 * side * qx + side * rng.random()
        my = y0 + 0.5 * side * qy + side * rng.random()
        top = disc_max_height(heights, origin[0], origin[1], res, mx, my, r_b)
        assert top >= low[qy, qx]  # +inf where an unknown cell is overlapped
