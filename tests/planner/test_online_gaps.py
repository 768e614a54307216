"""Gap cells: unknown cells between two levels do not support a footstep's known z."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.planner.kernels.known_cells import (
    Z_GAP,
    Z_KNOWN,
    Z_UNKNOWN,
    Z_VIOLATED,
    footstep_height,
    footstep_height_reference,
)
from stairkit.planner.online.gaps import gap_cells_reference, gap_fill, gap_steps, with_gaps
from tests.planner.maps import HALF_LENGTH, HALF_WIDTH, RES, flat, with_band

REACH = 2.0 * float(np.hypot(HALF_LENGTH, HALF_WIDTH))
STEPS = gap_steps(REACH, RES)


def _tread_edge() -> tuple[np.ndarray, np.ndarray]:
    """Upper tread 0.16 m for x < 1.0 m, lower 0.08 m beyond; x in [1.0, 1.08) unseen.

    No free-space ceiling over the unseen strip (not drop cells). Returns (snapshot
    heights, true heights).
    """
    truth = with_band(flat(2.0, 1.0, 0.16), 1.0, 2.0, 0.08)
    heights = truth.copy()
    heights[:, 50:54] = np.nan
    return heights, truth


def _over_the_edge() -> tuple[float, ...]:
    """footstep_height's arguments after the map: on the upper tread, turned 0.3 rad, a
    corner 3 cm over its edge."""
    yaw = 0.3
    x = 1.03 - HALF_LENGTH * np.cos(yaw) - HALF_WIDTH * np.sin(yaw)
    return (0.0, 0.0, RES, x, 0.5, yaw, HALF_LENGTH, HALF_WIDTH, 0.9, 0.02, 0.16)


def test_a_footprint_over_an_unseen_tread_edge_has_no_known_z() -> None:
    heights, truth = _tread_edge()
    args = _over_the_edge()
    z, status = footstep_height(heights, *args)
    assert status == Z_KNOWN and z == pytest.approx(0.16)  # the paper's rule accepts it
    assert footstep_height(truth, *args)[1] == Z_VIOLATED  # on the true map: R1 broken
    marked = with_gaps(heights, 0.02, REACH, RES)
    assert np.isposinf(marked[:, 50:54]).all()  # the unseen strip lies between two levels
    # not known: a frontier child if the adjustment finds no pose off the gap (Z_GAP)
    assert footstep_height(marked, *args)[1] == Z_GAP
    assert footstep_height_reference(marked, *args)[1] == Z_GAP


def test_known_ground_beside_a_gap_and_frontier_footsteps_are_unchanged() -> None:
    heights, _ = _tread_edge()
    marked = with_gaps(heights, 0.02, REACH, RES)
    # wholly on the upper tread, wholly on the lower one: known z as before
    for x, z in ((1.0 - HALF_LENGTH - 0.01, 0.16), (1.09 + HALF_LENGTH, 0.08)):
        args = (0.0, 0.0, RES, x, 0.5, 0.0, HALF_LENGTH, HALF_WIDTH, 0.9, 0.02, z)
        assert footstep_height(marked, *args) == footstep_height(heights, *args)
        assert footstep_height(marked, *args)[1] == Z_KNOWN
    # a frontier footstep, most of it unseen: z unspecified with or without the gap
    wide = heights.copy()
    wide[:, 40:60] = np.nan
    marked = with_gaps(wide, 0.02, REACH, RES)
    args = (0.0, 0.0, RES, 1.0, 0.5, 0.0, HALF_LENGTH, HALF_WIDTH, 0.9, 0.02, 0.16)
    assert footstep_height(wide, *args)[1] == Z_UNKNOWN
    assert footstep_height(marked, *args)[1] == Z_UNKNOWN


def test_an_unseen_patch_on_one_level_still_supports() -> None:
    heights = flat(2.0, 1.0, 0.0)
    heights[24:26, 48:52] = np.nan  # 8 cells the camera missed on the floor
    marked = with_gaps(heights, 0.02, REACH, RES)
    assert not np.isposinf(marked).any()
    args = (0.0, 0.0, RES, 1.0, 0.5, 0.0, HALF_LENGTH, HALF_WIDTH, 0.9, 0.02, 0.0)
    assert footstep_height(marked, *args)[1] == Z_KNOWN
    # beside a hole (a level below every other) the same patch is a gap
    heights[24:26, 52:60] = -np.inf
    assert np.isposinf(with_gaps(heights, 0.02, REACH, RES)[24:26, 48:52]).all()


def test_gap_kernel_and_twin_agree_on_random_maps() -> None:
    rng = np.random.default_rng(3)
    for _ in range(20):
        heights = rng.choice([0.0, 0.01, 0.08, 0.16], size=(30, 40)).astype(np.float32)
        heights[rng.random(heights.shape) < 0.5] = np.nan
        heights[rng.random(heights.shape) < 0.03] = -np.inf
        steps = int(rng.integers(1, 6))
        expected = gap_cells_reference(heights, 0.02, steps)
        got = np.isposinf(gap_fill(heights, 0.02, steps))
        assert np.array_equal(got, expected)
        assert expected.any() and not expected.all()
