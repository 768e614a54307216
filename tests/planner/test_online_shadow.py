"""Drop cells: unseen cells behind a step down read at the lower surface beside them."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.maps.mapping import MapSnapshot
from stairkit.planner.kernels.known_cells import Z_KNOWN, footstep_height
from stairkit.planner.online.invocation_maps import invocation_maps
from stairkit.planner.online.shadow import drop_cells, drop_cells_reference, with_drops
from stairkit.planner.online.types import Stance
from tests.planner.maps import HALF_LENGTH, HALF_WIDTH, PARAMS, RES, ROBOT, flat, problem, with_band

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


def _descent(first: float, second: float,
             edge: float = 0.24) -> tuple[MapSnapshot, np.ndarray]:
    """A 0.24 m landing for x < 1.0 m, a 0.16 m tread beyond; its first two cells unseen.

    ``first``, ``second``: how far the ceilings of the two shadow cells lie under the
    landing [m] (rays grazing the edge; measured on stairs_small's stall, seed 0: 2.2-3.2
    and 3.4-4.1 cm, 0.4-2 cm seen from 2-3 m away). ``edge``: the landing's last cell as
    the map knows it (3 mm low there). Returns (snapshot, true heights).
    """
    truth = with_band(flat(2.0, 1.0, 0.24), 1.0, 2.0, 0.16)
    heights = truth.copy()
    heights[:, 49] = edge
    ceiling = np.full(truth.shape, np.inf, dtype=np.float32)
    heights[:, 50:52] = np.nan
    ceiling[:, 50] = 0.24 - first
    ceiling[:, 51] = 0.24 - second
    return MapSnapshot(heights=heights, origin=np.zeros(2), resolution=RES,
                       ceiling=ceiling), truth


def _footstep_rule(snapshot: MapSnapshot) -> tuple[np.ndarray, np.ndarray]:
    """(the footstep rule's map, R1's support map) of the on-line planner on ``snapshot``."""
    online = ROBOT.online.planner
    prob = problem(snapshot.heights, (1.8, 0.5), start_x=0.3, start_y=0.5)
    stance = Stance(np.array([0.3, 0.625, 0.24, 0.0]), np.array([0.3, 0.375, 0.24, 0.0]), 1)
    maps = invocation_maps(prob, online, snapshot, stance,
                           np.full(snapshot.heights.shape, np.inf, np.float32), REACH, 0.0,
                           False)
    return maps.footsteps, maps.terrain.heights


@pytest.mark.parametrize("first", [0.008, 0.015])
def test_a_shadow_cell_less_than_z_bar_under_the_edge_is_read_at_the_lower_tread(
        first: float) -> None:
    """The first shadow cell's ceiling lies 0.8-1.5 cm under the landing: more than the
    map's noise, less than z-bar. The planner reads it at the lower tread, so a footstep
    on the lower tread may cover the whole shadow, as on the true map. Before (z-bar as
    the margin) it was a gap cell and the 0.30 m treads of stairs_small kept 0.26 m of
    support for the 0.24 m enlarged footprint: the on-line walk stalled above the
    descent."""
    snapshot, truth = _descent(first, 0.035)
    footsteps, support = _footstep_rule(snapshot)
    np.testing.assert_allclose(footsteps[:, 50:52], 0.16)
    x = 1.0 + HALF_LENGTH + 0.001  # the heel over the first shadow cell
    args = (0.0, 0.0, RES, x, 0.5, 0.0, HALF_LENGTH, HALF_WIDTH, 0.9, 0.02, 0.16)
    assert footstep_height(truth, *args)[1] == Z_KNOWN
    z, status = footstep_height(support, *args)
    assert status == Z_KNOWN and z == pytest.approx(0.16)
    # and a footstep on the landing reaching over the edge still fails R1
    x = 1.0 - HALF_LENGTH + 0.021
    args = (0.0, 0.0, RES, x, 0.5, 0.0, HALF_LENGTH, HALF_WIDTH, 0.9, 0.02, 0.24)
    assert footstep_height(truth, *args)[1] != Z_KNOWN
    assert footstep_height(support, *args)[1] != Z_KNOWN


def test_a_drop_cell_is_never_read_at_the_surface_it_lies_under() -> None:
    """The first shadow cell's ceiling 2.1 cm under the landing, whose last cell the map
    knows 3 mm low (0.237 m): with z-bar as the fill's margin that cell (within 2 cm of
    the ceiling) was the drop cell's "lower surface", and a footstep on the lower tread
    covering it broke R1 on the robot's map (5 of 40 rows of stairs_small's stall)."""
    snapshot, truth = _descent(0.021, 0.035, edge=0.237)
    footsteps, support = _footstep_rule(snapshot)
    np.testing.assert_allclose(footsteps[:, 50:52], 0.16)
    x = 1.0 + HALF_LENGTH + 0.001
    args = (0.0, 0.0, RES, x, 0.5, 0.0, HALF_LENGTH, HALF_WIDTH, 0.9, 0.02, 0.16)
    assert footstep_height(support, *args)[1] == Z_KNOWN


@pytest.mark.parametrize("noise", [0.02, 0.005])
def test_unseen_floor_under_low_rays_is_no_drop(noise: float) -> None:
    """Unseen floor whose ceiling lies 1 cm over it (rays stop 4 cm short of their hit)
    and a tread's unseen middle: their ceilings lie above the known level, no drop at
    either margin."""
    heights = flat(2.0, 1.0, 0.0)
    heights = with_band(heights, 1.0, 2.0, 0.08)
    ceiling = np.full(heights.shape, np.inf, dtype=np.float32)
    heights[:, 20:30] = np.nan
    ceiling[:, 20:30] = 0.01
    heights[:, 70:75] = np.nan
    ceiling[:, 70:75] = 0.083
    assert not drop_cells(heights, ceiling, noise, MAX_DROP, REACH, RES).any()
