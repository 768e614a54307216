"""Deep drop cells: the side of a pit, unseen, read as gap cells for the footstep rule."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.maps.mapping import MapSnapshot
from stairkit.planner.kernels.known_cells import Z_GAP, Z_KNOWN, footstep_height
from stairkit.planner.online.shadow import deep_drops_reference, with_deep_drops, with_drops
from tests.planner.maps import HALF_LENGTH, HALF_WIDTH, PARAMS, RES
from tests.planner.pit import REACH, corner_over_the_edge, terrace_over_a_pit, terrace_support

MAX_DROP = float(PARAMS.clearance_threshold)


def _terrace_over_a_pit() -> tuple[MapSnapshot, np.ndarray]:
    """The pit's ceilings 4 cm under the terrace at its first cell and 3 cm lower per cell
    (measured at the terrace of descend_bridge, physics, the first invocations)."""
    return terrace_over_a_pit(0.41, 0.03)


def test_a_footstep_over_a_pit_side_had_a_known_z_and_breaks_r1_on_the_true_map() -> None:
    snapshot, truth = _terrace_over_a_pit()
    args = corner_over_the_edge()
    heights = np.asarray(snapshot.heights)
    z, status = footstep_height(heights, *args)
    assert status == Z_KNOWN and z == pytest.approx(0.45)  # the paper's rule accepts it
    _, status = footstep_height(truth, *args)
    assert status != Z_KNOWN  # on the true map a corner is over the pit
    # no lower surface is known: the drop cells stay unknown and change nothing
    drops = with_drops(heights, snapshot.ceiling, 0.005, MAX_DROP, REACH, RES)
    assert footstep_height(drops, *args)[1] == Z_KNOWN


def test_the_planner_reads_the_pit_side_as_gap_cells() -> None:
    snapshot, _ = _terrace_over_a_pit()
    support = terrace_support(snapshot)
    ys = (np.arange(support.shape[0]) + 0.5) * RES
    assert np.isposinf(support[(ys > 0.6) & (ys < 0.64)]).all()
    assert footstep_height(support, *corner_over_the_edge())[1] == Z_GAP
    # a footstep wholly on the terrace keeps its known z
    z, status = footstep_height(support, 0.0, 0.0, RES, 0.5, 0.3, 0.0, HALF_LENGTH,
                                HALF_WIDTH, 0.9, 0.02, 0.45)
    assert status == Z_KNOWN and z == pytest.approx(0.45)


def test_unknown_cells_within_z_bar_of_the_edge_are_not_deep() -> None:
    snapshot, _ = _terrace_over_a_pit()
    ceiling = np.array(snapshot.ceiling)
    ceiling[np.isfinite(ceiling)] = 0.44  # rays within 1 cm over the terrace's level
    heights = np.asarray(snapshot.heights)
    out = with_deep_drops(heights, heights, ceiling, 0.02, MAX_DROP, REACH, RES)
    np.testing.assert_array_equal(np.isnan(out), np.isnan(heights))


@pytest.mark.parametrize("seed", range(10))
def test_compiled_deep_drops_match_their_twin(seed: int) -> None:
    rng = np.random.default_rng(300 + seed)
    heights = rng.choice(np.array([0.0, 0.08, 0.16, 0.45, np.nan, -np.inf], np.float32),
                         size=(24, 30), p=[0.2, 0.2, 0.2, 0.05, 0.3, 0.05])
    ceiling = np.where(rng.random(heights.shape) < 0.7,
                       rng.uniform(-0.05, 0.5, heights.shape), np.inf).astype(np.float32)
    fast = with_deep_drops(heights, heights, ceiling, 0.02, MAX_DROP, 0.12, RES)
    slow = deep_drops_reference(heights, heights, ceiling, 0.02, MAX_DROP, 0.12, RES)
    np.testing.assert_array_equal(fast, slow)
    assert (np.isnan(heights) & np.isposinf(fast)).any()
