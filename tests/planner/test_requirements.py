"""R1, R2 and the body cylinder of R3: hand cases per bound, kernels against twins."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stairkit.planner.kernels.requirements import (
    LEFT,
    RIGHT,
    body_clear,
    body_clear_reference,
    r1_footstep_ok,
    r1_footstep_ok_reference,
    r2_stance_ok,
    r2_stance_ok_reference,
    r2_violation_reference,
)
from tests.planner.maps import BOUNDS, HALF_LENGTH, HALF_WIDTH, PARAMS, RES, flat, with_band

STEP = with_band(flat(2.0, 1.0), 1.0, 2.0, 0.1)  # a 10 cm step up at x = 1.0


def r1(heights: np.ndarray, x: float, y: float, z: float, yaw: float = 0.0) -> bool:
    args = (heights, 0.0, 0.0, RES, x, y, z, yaw, HALF_LENGTH, HALF_WIDTH)
    result = r1_footstep_ok(*args)
    assert result == r1_footstep_ok_reference(*args)
    return result


def test_r1_foot_across_a_step_edge() -> None:
    assert r1(STEP, 0.8, 0.5, 0.0)
    assert r1(STEP, 1.2, 0.5, 0.1)
    # Toe over the edge: the footprint spans both heights.
    assert not r1(STEP, 0.95, 0.5, 0.0)
    assert not r1(STEP, 1.05, 0.5, 0.1)
    # The sole ends 5 mm before the edge, but the enlarged footprint (+1 cm) crosses it.
    x_sole_clear = 1.0 - 0.5 * 0.25 - 0.005
    assert not r1(STEP, x_sole_clear, 0.5, 0.0)
    assert r1(STEP, 1.0 - HALF_LENGTH - 0.001, 0.5, 0.0)
    # Turned by 90 degrees the same centre is 0.075 m from the edge instead of 0.135 m.
    assert r1(STEP, 0.92, 0.5, 0.0, math.pi / 2)


def test_r1_rejects_holes_unknown_cells_map_border_and_wrong_height() -> None:
    heights = flat(1.0, 1.0)
    heights[25, 25] = -np.inf
    assert not r1(heights, 0.5, 0.5, 0.0)
    heights[25, 25] = np.nan
    assert not r1(heights, 0.5, 0.5, 0.0)
    assert not r1(flat(1.0, 1.0), 0.05, 0.5, 0.0)  # the footprint leaves the map
    assert not r1(flat(1.0, 1.0), 0.5, 0.5, 0.02)  # the footstep is not at the map height


def r2(prev_foot: int, prev: tuple, new: tuple) -> bool:
    result = r2_stance_ok(prev_foot, *prev, *new, BOUNDS)
    assert result == r2_stance_ok_reference(prev_foot, np.array(prev), np.array(new), BOUNDS)
    return result


@pytest.mark.parametrize(("outside", "inside", "equation"), [
    ((0.25, 0.25, 0.0, 0.0), (0.23, 0.25, 0.0, 0.0), "eq. (1) longitudinal"),  # dx+ = 0.24
    ((-0.09, 0.25, 0.0, 0.0), (-0.07, 0.25, 0.0, 0.0), "eq. (1) longitudinal"),  # dx- = 0.08
    ((0.0, 0.33, 0.0, 0.0), (0.0, 0.31, 0.0, 0.0), "eq. (1) lateral"),  # ell + dy+ = 0.32
    ((0.0, 0.17, 0.0, 0.0), (0.0, 0.19, 0.0, 0.0), "eq. (1) lateral"),  # ell - dy- = 0.18
    ((0.0, 0.25, 0.17, 0.0), (0.0, 0.25, 0.15, 0.0), "eq. (2) height"),  # dz+ = 0.16
    ((0.0, 0.25, -0.17, 0.0), (0.0, 0.25, -0.15, 0.0), "eq. (2) height"),  # dz- = 0.16
    ((0.0, 0.25, 0.0, 0.41), (0.0, 0.25, 0.0, 0.39), "eq. (3) yaw"),  # dtheta+ = 0.4
    ((0.0, 0.25, 0.0, -0.41), (0.0, 0.25, 0.0, -0.39), "eq. (3) yaw"),  # dtheta- = 0.4
])
def test_r2_each_bound(outside, inside, equation) -> None:
    yaw = 0.7
    c, s = math.cos(yaw), math.sin(yaw)
    support = (1.0, 2.0, 0.3, yaw)

    def place(dx: float, dy: float, dz: float, dtheta: float, mirror: float) -> tuple:
        """Offsets in the support sole frame, mirrored for a right foot (left support)."""
        dy, dtheta = mirror * dy, mirror * dtheta
        return (1.0 + c * dx - s * dy, 2.0 + s * dx + c * dy, 0.3 + dz, yaw + dtheta)

    for foot, mirror in ((RIGHT, 1.0), (LEFT, -1.0)):
        assert r2(foot, support, place(*inside, mirror))
        bad = place(*outside, mirror)
        assert not r2(foot, support, bad)
        why = r2_violation_reference(foot, np.array(support), np.array(bad), BOUNDS)
        assert why is not None and why.startswith(equation)
    # The other foot's mirror image is not admissible (it would cross the support foot).
    assert not r2(LEFT, support, place(*inside, 1.0))


def test_every_primitive_of_the_catalogue_satisfies_r2() -> None:
    for foot, prims in ((RIGHT, PARAMS.primitives_right_support),
                        (LEFT, PARAMS.primitives_left_support)):
        for dx, dy, dth in prims:
            assert r2(foot, (0.0, 0.0, 0.0, 0.3), (math.cos(0.3) * dx - math.sin(0.3) * dy,
                                                    math.sin(0.3) * dx + math.cos(0.3) * dy,
                                                    0.0, 0.3 + dth))


def test_body_cylinder_against_a_wall() -> None:
    wall = with_band(flat(2.0, 2.0), 1.0, 1.2, 1.2)  # a 1.2 m wall at x in [1.0, 1.2)
    z_b, r_b = PARAMS.z_b, PARAMS.r_b

    def clear(mid_x: float, heights: np.ndarray = wall) -> bool:
        a, b = (mid_x, 0.875, 0.0, 0.0), (mid_x, 1.125, 0.0, 0.0)
        result = body_clear(heights, 0.0, 0.0, RES, *a, *b, z_b, r_b, 0.0, 0.0)
        assert result == body_clear_reference(heights, 0.0, 0.0, RES, np.array(a),
                                              np.array(b), z_b, r_b, 0.0, 0.0)
        return result

    assert clear(0.70)          # 0.30 m from the wall > r_b
    assert not clear(0.80)      # 0.20 m from the wall < r_b
    low = with_band(flat(2.0, 2.0), 1.0, 1.2, 0.2)  # lower than z_m + z_b = 0.3: no obstacle
    assert clear(0.80, low)


footsteps = st.tuples(st.floats(0.0, 2.0), st.floats(0.0, 1.0), st.sampled_from([0.0, 0.1]),
                      st.floats(-math.pi, math.pi))


@settings(max_examples=300, deadline=None)
@given(a=footsteps, b=footsteps, foot=st.sampled_from([LEFT, RIGHT]))
def test_kernels_match_twins_on_random_footsteps(a, b, foot) -> None:
    r1(STEP, *b)
    r2(foot, a, b)
    assert body_clear(STEP, 0.0, 0.0, RES, *a, *b, 0.05, 0.25, 0.0, 0.0) == \
        body_clear_reference(STEP, 0.0, 0.0, RES, np.array(a), np.array(b), 0.05, 0.25, 0.0,
                             0.0)
