"""The swing test's map reads drop cells where the footstep rule reads them."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.planner.kernels.known_cells import Z_KNOWN, footstep_height
from stairkit.planner.kernels.swing import NO_SWING, SWING_SAMPLES, swing_min_apex
from stairkit.planner.online.shadow import with_drops
from stairkit.planner.online.swing_maps import swing_maps
from tests.planner.maps import HALF_LENGTH, HALF_WIDTH, PARAMS, RES
from tests.planner.test_online_shadow import MAX_DROP, REACH, _step_down

TOL = 0.005  # the on-line swing_tolerance


def _swing(strict: np.ndarray, a: tuple[float, ...], b: tuple[float, ...]) -> float:
    return float(swing_min_apex(strict, 0.0, 0.0, RES, *a, *b, HALF_LENGTH, HALF_WIDTH,
                                float(PARAMS.h_min), float(PARAMS.h_max), float(PARAMS.dh),
                                SWING_SAMPLES))


@pytest.mark.parametrize("drops", [True, False])
def test_a_footstep_on_drop_cells_can_lift_off(drops: bool) -> None:
    heights, ceiling, truth = _step_down()
    footsteps = with_drops(heights, ceiling, 0.02, MAX_DROP, REACH, RES)
    # On the lower tread (0.08 m), its heel 3 cm into the shadow behind the edge (x 1.0).
    x = 1.03 + HALF_LENGTH
    z, status = footstep_height(footsteps, 0.0, 0.0, RES, x, 0.5, 0.0, HALF_LENGTH,
                                HALF_WIDTH, 0.9, 0.02, 0.08)
    assert status == Z_KNOWN and z == pytest.approx(0.08, abs=1e-6)
    strict, _ = swing_maps(heights, None, ceiling, TOL, 0.0, RES, footsteps if drops else None)
    # Its next step, 0.2 m on along the lower tread, and the step that brought it there.
    forward = _swing(strict, (x, 0.5, 0.08, 0.0), (x + 0.2, 0.5, 0.08, 0.0))
    on_truth = _swing((truth - TOL).astype(np.float32), (x, 0.5, 0.08, 0.0),
                      (x + 0.2, 0.5, 0.08, 0.0))
    assert on_truth == pytest.approx(float(PARAMS.h_min))
    if drops:
        assert forward == pytest.approx(float(PARAMS.h_min))
    else:
        # the shadow read at its ceiling (up to 0.15 m) under its own heel: no swing
        assert forward == NO_SWING


def test_drop_cells_elsewhere_stay_as_they_were() -> None:
    heights, ceiling, _ = _step_down()
    footsteps = with_drops(heights, ceiling, 0.02, MAX_DROP, REACH, RES)
    with_fill, optimistic = swing_maps(heights, None, ceiling, TOL, 0.0, RES, footsteps)
    without, optimistic0 = swing_maps(heights, None, ceiling, TOL, 0.0, RES, None)
    known = ~np.isnan(heights)
    np.testing.assert_array_equal(with_fill[known], without[known])
    np.testing.assert_array_equal(optimistic, optimistic0)
    drop = np.isnan(heights) & np.isfinite(footsteps)
    assert drop.any()
    np.testing.assert_allclose(with_fill[drop], footsteps[drop] - TOL, atol=1e-6)
    # still below their ceiling: never higher than a ray that passed over them
    assert (with_fill[drop] <= ceiling[drop]).all()


def test_a_riser_top_edge_is_not_lowered_and_swings_clear_it_on_the_true_map() -> None:
    """A step down onto the tread just past an edge (x 1.0 m, 0.24 -> 0.16 m): with the
    edge cells lowered by the tolerance the lowest apex the test accepts passes the
    edge below its true height; with them kept (edge_rise z-bar) it clears the truth."""
    truth = np.full((50, 150), 0.16, dtype=np.float32)
    truth[:, :50] = 0.24
    mapped = (truth + np.random.default_rng(0).normal(0.0, 0.0005, truth.shape)
              ).astype(np.float32)
    lowered, _ = swing_maps(mapped, None, None, TOL, 0.0, RES)
    kept, _ = swing_maps(mapped, None, None, TOL, 0.0, RES, edge_rise=0.02)
    assert kept[0, 49] == mapped[0, 49] and kept[0, 40] == pytest.approx(mapped[0, 40] - TOL)
    start = (0.80, 0.5, 0.24, 0.0)
    grazed = []
    for heel in (0.002, 0.004, 0.006, 0.008):
        land = (1.0 + HALF_LENGTH + heel, 0.5, 0.16, 0.0)
        exact = _swing(truth, start, land)
        assert _swing(kept, start, land) >= exact
        grazed.append(_swing(lowered, start, land) < exact)
    assert any(grazed)


def test_an_edge_above_an_unseen_shadow_is_not_lowered_and_swings_clear_it() -> None:
    """The landing's last cells (x < 1.0 m, 0.24 m) above the unseen first cells of the
    tread beyond (0.16 m; ceilings of rays grazing the edge 2.5 and 4 cm under it): an
    edge although no known cell is lower within one cell. Lowered by the tolerance, the
    lowest apex the test accepts passed the edge 5 mm low on the true map (stairs_small,
    physics, seed 1, footsteps 52 and 53: swing samples at 0.235 m over the 0.24 m
    landing, R3 at landing); kept, every swing clears the truth."""
    truth = np.full((50, 150), 0.16, dtype=np.float32)
    truth[:, :50] = 0.24
    mapped = (truth + np.random.default_rng(0).normal(0.0, 0.0005, truth.shape)
              ).astype(np.float32)
    ceiling = np.full(truth.shape, np.inf, dtype=np.float32)
    mapped[:, 50:52] = np.nan
    ceiling[:, 50], ceiling[:, 51] = 0.215, 0.20
    footsteps = with_drops(mapped, ceiling, TOL, MAX_DROP, REACH, RES)
    strict, _ = swing_maps(mapped, None, ceiling, TOL, 0.0, RES, footsteps, edge_rise=0.02)
    assert (strict[:, 49] == mapped[:, 49]).all()  # the edge: not lowered
    assert strict[0, 40] == pytest.approx(mapped[0, 40] - TOL)  # the landing's middle is
    lowered, _ = swing_maps(mapped, None, ceiling, TOL, 0.0, RES, footsteps)
    start = (0.80, 0.5, 0.24, 0.0)
    grazed = []
    for heel in (0.002, 0.004, 0.006, 0.008):
        land = (1.0 + HALF_LENGTH + heel, 0.5, 0.16, 0.0)
        exact = _swing(truth, start, land)
        assert _swing(strict, start, land) >= exact
        grazed.append(_swing(lowered, start, land) < exact)
    assert any(grazed)  # the edge lowered: some swing passes it below the truth
