"""Sunk cells: unseen cells more than z-bar under every known height in reach (gap cells)."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.maps.mapping import MapSnapshot
from stairkit.planner.kernels.known_cells import Z_GAP, Z_KNOWN, footstep_height
from stairkit.planner.online.shadow import deep_drops_reference, with_deep_drops
from stairkit.planner.online.sunk import sunk_cells, sunk_cells_reference
from tests.planner.maps import HALF_LENGTH, HALF_WIDTH, PARAMS, RES, flat
from tests.planner.pit import (
    REACH,
    Z_BAR,
    corner_over_the_edge,
    terrace_over_a_pit,
    terrace_support,
)

MAX_DROP = float(PARAMS.clearance_threshold)


def _steep_pit() -> tuple[MapSnapshot, np.ndarray]:
    """The rays over the pit fell steeply: the first cell's ceiling 0.25 m, 5 cm lower per
    cell, all more than R2's Delta_z (0.16 m) under the terrace (no drop cells)."""
    return terrace_over_a_pit(0.25, 0.05)


def test_a_steep_pit_side_is_no_drop_but_sunk_and_a_footstep_over_it_has_no_known_z() -> None:
    snapshot, truth = _steep_pit()
    args = corner_over_the_edge()
    heights = np.asarray(snapshot.heights)
    assert footstep_height(heights, *args)[1] == Z_KNOWN  # the paper's rule accepts it
    assert footstep_height(truth, *args)[1] != Z_KNOWN  # on the true map: over the pit
    sunk = sunk_cells(heights, snapshot.ceiling, Z_BAR, REACH, RES)
    ys = (np.arange(heights.shape[0]) + 0.5) * RES
    assert sunk[(ys > 0.6) & (ys < 0.6 + REACH)].all()
    # no known height within reach: stays unknown; known cells are never sunk
    assert not sunk[ys > 0.6 + REACH + 2 * RES].any() and not sunk[ys < 0.6].any()
    support = terrace_support(snapshot)
    assert np.isposinf(support[(ys > 0.6) & (ys < 0.64)]).all()
    assert footstep_height(support, *args)[1] == Z_GAP
    # a footstep wholly on the terrace keeps its known z
    z, status = footstep_height(support, 0.0, 0.0, RES, 0.5, 0.3, 0.0, HALF_LENGTH,
                                HALF_WIDTH, 0.9, Z_BAR, 0.45)
    assert status == Z_KNOWN and z == pytest.approx(0.45)


def test_the_floor_beside_a_wall_top_is_not_sunk() -> None:
    """Unseen floor between known floor and a known 1.2 m wall top, under free rays 5 cm
    over the floor: lower than the wall, not lower than the floor within reach."""
    heights = flat(1.2, 1.0, 0.0)
    xs = (np.arange(heights.shape[1]) + 0.5) * RES
    heights[:, (xs >= 0.6) & (xs < 0.7)] = 1.2
    gap = (xs >= 0.5) & (xs < 0.6)
    heights[:, gap] = np.nan
    ceiling = np.full(heights.shape, np.inf, dtype=np.float32)
    ceiling[:, gap] = 0.05
    assert not sunk_cells(heights, ceiling, Z_BAR, REACH, RES).any()
    # With no floor known within reach the same cells are sunk (any footstep of known z
    # covering them stands on the wall's top).
    heights[:, (xs < 0.5) | (xs >= 0.7)] = np.nan
    assert sunk_cells(heights, ceiling, Z_BAR, REACH, RES)[:, gap].all()


@pytest.mark.parametrize("seed", range(6))
def test_sunk_cells_and_deep_drops_match_their_twins(seed: int) -> None:
    rng = np.random.default_rng(900 + seed)
    heights = rng.choice(np.array([0.0, 0.08, 0.16, 0.45, np.nan, -np.inf], np.float32),
                         size=(24, 30), p=[0.1, 0.1, 0.1, 0.1, 0.55, 0.05])
    ceiling = np.where(rng.random(heights.shape) < 0.7,
                       rng.uniform(-0.3, 0.5, heights.shape), np.inf).astype(np.float32)
    fast = sunk_cells(heights, ceiling, Z_BAR, 0.12, RES)
    np.testing.assert_array_equal(fast, sunk_cells_reference(heights, ceiling, Z_BAR, 0.12, RES))
    assert fast.any() and not fast[np.isnan(heights)].all()
    np.testing.assert_array_equal(
        with_deep_drops(heights, heights, ceiling, Z_BAR, MAX_DROP, 0.12, RES),
        deep_drops_reference(heights, heights, ceiling, Z_BAR, MAX_DROP, 0.12, RES))
