"""Drop cells: unseen cells behind a step down read at their free-space ceiling."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.planner.kernels.known_cells import Z_KNOWN, footstep_height
from stairkit.planner.online.shadow import drop_cells, drop_cells_reference, with_drops
from tests.planner.maps import HALF_LENGTH, HALF_WIDTH, PARAMS, RES, flat, with_band

REACH = 2.0 * float(np.hypot(HALF_LENGTH, HALF_WIDTH))
MAX_DROP = float(PARAMS.clearance_threshold)


def _step_down() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Upper tread 0.16 m for x < 1.0 m, lower 0.08 m beyond; shadow x in [1.0, 1.1) unseen.

    Returns (snapshot heights, ceilings, true heights). The shadow's ceilings are those of
    rays grazing the edge from a camera 1.4 m up, 1.0 m before the edge.
    """
    truth = with_band(flat(2.0, 1.0, 0.16), 1.0, 2.0, 0.08)
    heights = truth.copy()
    ceiling = np.full(truth.shape, np.inf, dtype=np.float32)
    xs = (np.arange(truth.shape[1]) + 0.5) * RES
    shadow = (xs >= 1.0) & (xs < 1.1)
    heights[:, shadow] = np.nan
    ceiling[:, shadow] = (0.16 - (xs[shadow] - 1.0) * (1.4 - 0.16) / 1.0).clip(0.08)
    return heights, ceiling, truth


def test_shadow_cells_behind_a_step_down_are_drops() -> None:
    heights, ceiling, _ = _step_down()
    drops = drop_cells(heights, ceiling, 0.02, MAX_DROP, REACH, RES)
    xs = (np.arange(heights.shape[1]) + 0.5) * RES
    # every shadow cell but the first (its ceiling 0.1476 m is within z-bar of the edge)
    assert drops[:, (xs > 1.02) & (xs < 1.1)].all()
    assert not drops[:, xs < 1.02].any() and not drops[:, xs > 1.1].any()


def test_footstep_over_the_edge_fails_r1_with_drops_and_passed_without() -> None:
    heights, ceiling, truth = _step_down()
    # on the upper tread, turned 0.6 rad, a corner 4 cm over the edge into the shadow
    yaw = 0.6
    x = 1.04 - HALF_LENGTH * np.cos(yaw) - HALF_WIDTH * np.sin(yaw)
    args = (0.0, 0.0, RES, x, 0.5, yaw, HALF_LENGTH, HALF_WIDTH, 0.9, 0.02, 0.16)
    z, status = footstep_height(heights, *args)
    assert status == Z_KNOWN and z == pytest.approx(0.16)  # the paper's rule accepts it
    _, status = footstep_height(truth, *args)
    assert status != Z_KNOWN  # on the true map it straddles the edge
    _, status = footstep_height(with_drops(heights, ceiling, 0.02, MAX_DROP, REACH, RES),
                                *args)
    assert status != Z_KNOWN


def test_walls_and_blind_ground_are_not_drops() -> None:
    heights = with_band(flat(2.0, 1.0, 0.0), 1.0, 1.2, 1.2)  # a 1.2 m wall
    ceiling = np.full(heights.shape, np.inf, dtype=np.float32)
    heights[:, 60:70] = np.nan  # unseen behind the wall, under rays 1.0 m up
    ceiling[:, 60:70] = 1.0
    heights[:, 10:20] = np.nan  # unseen floor near the feet under rays 0.9 m up
    ceiling[:, 10:20] = 0.9
    assert not drop_cells(heights, ceiling, 0.02, MAX_DROP, REACH, RES).any()
    assert not drop_cells(heights, None, 0.02, MAX_DROP, REACH, RES).any()


@pytest.mark.parametrize("seed", range(20))
def test_drop_cells_match_their_twin(seed: int) -> None:
    rng = np.random.default_rng(seed)
    heights = rng.choice(np.array([0.0, 0.08, 0.16, 0.6, np.nan, -np.inf], np.float32),
                         size=(24, 30), p=[0.2, 0.2, 0.2, 0.05, 0.3, 0.05])
    heights = np.where(rng.random(heights.shape) < 0.3, np.nan, heights).astype(np.float32)
    ceiling = np.where(rng.random(heights.shape) < 0.7,
                       rng.uniform(-0.05, 0.4, heights.shape), np.inf).astype(np.float32)
    fast = drop_cells(heights, ceiling, 0.02, MAX_DROP, 0.12, RES)
    slow = drop_cells_reference(heights, ceiling, 0.02, MAX_DROP, 0.12, RES)
    np.testing.assert_array_equal(fast, slow)
    assert fast.any()


def test_drop_cells_read_at_the_lower_surface_let_a_footstep_cover_them() -> None:
    heights, ceiling, truth = _step_down()
    read = with_drops(heights, ceiling, 0.02, MAX_DROP, REACH, RES)
    drops = drop_cells(heights, ceiling, 0.02, MAX_DROP, REACH, RES)
    assert np.allclose(read[drops], 0.08)  # the lower tread seen beyond the shadow
    # on the lower tread, its heel over the last 8 cm of the shadow (drop cells)
    x = 1.02 + HALF_LENGTH
    args = (0.0, 0.0, RES, x, 0.5, 0.0, HALF_LENGTH, HALF_WIDTH, 0.9, 0.02, 0.08)
    assert footstep_height(truth, *args)[1] == Z_KNOWN
    assert footstep_height(heights, *args)[1] != Z_KNOWN  # too much unknown without drops
    z, status = footstep_height(read, *args)
    assert status == Z_KNOWN and z == pytest.approx(0.08)
    # at the ceiling instead, the covered drop cells (up to 0.12 m) would break R1
    at_ceiling = np.where(drops, ceiling, heights).astype(np.float32)
    assert footstep_height(at_ceiling, *args)[1] != Z_KNOWN


@pytest.mark.parametrize("seed", range(20))
def test_compiled_shadow_fill_matches_its_numpy_twin(seed: int) -> None:
    from stairkit.planner.online.shadow import with_drops_reference

    rng = np.random.default_rng(100 + seed)
    heights = rng.choice(np.array([0.0, 0.08, 0.16, 0.6, np.nan, -np.inf], np.float32),
                         size=(24, 30), p=[0.2, 0.2, 0.2, 0.05, 0.3, 0.05])
    ceiling = np.where(rng.random(heights.shape) < 0.7,
                       rng.uniform(-0.05, 0.4, heights.shape), np.inf).astype(np.float32)
    fast = with_drops(heights, ceiling, 0.02, MAX_DROP, 0.12, RES)
    slow = with_drops_reference(heights, ceiling, 0.02, MAX_DROP, 0.12, RES)
    np.testing.assert_array_equal(fast, slow)
    assert (np.isnan(heights) & ~np.isnan(fast)).any()  # some drops filled
