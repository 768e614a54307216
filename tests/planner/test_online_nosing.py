"""Nosing cells (planner.online.nosing) and footsteps over gap cells (known_cells.Z_GAP)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from stairkit.maps.mapping import MapSnapshot
from stairkit.planner.kernels.expand import FLAG_UNKNOWN
from stairkit.planner.kernels.known_cells import (
    Z_GAP,
    Z_KNOWN,
    Z_VIOLATED,
    footstep_height,
    footstep_height_reference,
)
from stairkit.planner.online.gaps import with_gaps
from stairkit.planner.online.invocation_maps import invocation_maps
from stairkit.planner.online.nosing import nosing_cells_reference, with_nosings
from stairkit.planner.online.planner import OnlinePlanner
from stairkit.planner.online.shadow import with_drops
from stairkit.planner.online.types import Stance
from tests.planner.maps import (
    FOOT,
    HALF_LENGTH,
    HALF_WIDTH,
    PARAMS,
    RES,
    ROBOT,
    flat,
    problem,
    with_band,
)

REACH = 2.0 * float(np.hypot(HALF_LENGTH, HALF_WIDTH))
MAX_DROP = float(PARAMS.clearance_threshold)
NOISE = float(ROBOT.online.planner.swing_tolerance)  # 5 mm
Z_BAR = float(ROBOT.online.planner.height_tolerance)  # 2 cm
EDGE = 1.0  # the step down from 0.16 m to 0.08 m [m]
XS = (np.arange(100) + 0.5) * RES


def _step_down(slope: float, nosing_seen: bool = False) -> tuple[np.ndarray, np.ndarray,
                                                                np.ndarray]:
    """Upper tread 0.16 m for x < 1.0 m, lower 0.08 m beyond, seen from the upper side.

    The shadow x in [1.0, 1.1) is unseen, and so is the upper tread's last cell (its
    nosing, [0.98, 1.0): the normal test drops its points) unless ``nosing_seen``. Each
    unseen cell's ceiling is the lowest height within it of the ray grazing the edge
    (``slope``: its drop per metre, about 1.4 from the landing of stairs_small, 0.2 seen
    from 3 m), above the lower tread: at the edge for the nosing. Returns (snapshot
    heights, ceilings, true heights).
    """
    truth = with_band(flat(2.0, 1.0, 0.16), EDGE, 2.0, 0.08)
    heights = truth.copy()
    ceiling = np.full(truth.shape, np.inf, dtype=np.float32)
    shadow = (XS >= EDGE) & (XS < EDGE + 0.1)
    heights[:, shadow] = np.nan
    far_side = XS[shadow] + 0.5 * RES - EDGE
    ceiling[:, shadow] = (0.16 - slope * far_side).clip(0.085)
    if not nosing_seen:
        heights[:, 49] = np.nan
        ceiling[:, 49] = 0.1605
    return heights, ceiling, truth


def _support(heights: np.ndarray, ceiling: np.ndarray, nosings: bool = True) -> np.ndarray:
    """R1's support map as the planner builds it (drops, nosings, gaps)."""
    footsteps = with_drops(heights, ceiling, NOISE, MAX_DROP, REACH, RES)
    if nosings:
        footsteps = with_nosings(heights, footsteps, ceiling, NOISE, Z_BAR)
    return with_gaps(footsteps, Z_BAR, REACH, RES)


def test_the_unseen_nosing_before_a_shadow_is_read_at_its_tread() -> None:
    """The nosing's ceiling at the tread's height and the shadow cell beyond it more than
    z-bar under it: the nosing is read at the tread, and a footstep on the tread reaching
    it has its z known (as on the true map); without the rule the nosing is a gap cell and
    that footstep's z is not known (Z_GAP), the one-cell strip that stalled stairs_small."""
    heights, ceiling, truth = _step_down(1.4)
    mask, value = nosing_cells_reference(heights, ceiling, NOISE, Z_BAR)
    assert mask[:, 49].all() and mask.sum() == mask.shape[0]
    np.testing.assert_allclose(value[:, 49], 0.16)
    fast = with_nosings(heights, heights, ceiling, NOISE, Z_BAR)
    np.testing.assert_allclose(fast[:, 49], 0.16)
    np.testing.assert_array_equal(np.isnan(fast), np.isnan(heights) & ~mask)
    # the toe 1 cm into the nosing
    args = (0.0, 0.0, RES, EDGE - 0.01 - HALF_LENGTH, 0.5, 0.0, HALF_LENGTH, HALF_WIDTH, 0.9,
            Z_BAR, 0.16)
    assert footstep_height(truth, *args) == (pytest.approx(0.16), Z_KNOWN)
    assert footstep_height(_support(heights, ceiling), *args) == (pytest.approx(0.16), Z_KNOWN)
    z, status = footstep_height(_support(heights, ceiling, nosings=False), *args)
    assert status == Z_GAP and z == pytest.approx(0.16)
    # a footstep on the tread reaching over the edge still breaks R1
    args = (0.0, 0.0, RES, EDGE + 0.01 - HALF_LENGTH, 0.5, 0.0, HALF_LENGTH, HALF_WIDTH, 0.9,
            Z_BAR, 0.16)
    assert footstep_height(truth, *args)[1] != Z_KNOWN
    assert footstep_height(_support(heights, ceiling), *args)[1] != Z_KNOWN


@pytest.mark.parametrize("slope", [0.05, 0.2, 0.25, 0.4, 0.5, 0.7, 1.0, 1.4, 3.0])
def test_the_first_shadow_cell_is_never_a_nosing(slope: float) -> None:
    """The tread known to its edge, the shadow beyond it seen at any angle: a first shadow
    cell whose ceiling is within the noise of the edge (rays of slope <= 0.25) has a second
    one less than z-bar under the edge, so no shadow cell is read at the tread."""
    heights, ceiling, truth = _step_down(slope, nosing_seen=True)
    mask, _ = nosing_cells_reference(heights, ceiling, NOISE, Z_BAR)
    assert not mask.any()
    fast = with_nosings(heights, heights, ceiling, NOISE, Z_BAR)
    np.testing.assert_array_equal(np.isnan(fast), np.isnan(heights))


def test_a_cell_in_front_of_a_riser_going_up_is_no_nosing() -> None:
    """Seen from the lower side, the unseen cells at a riser's foot have ceilings rising
    towards the camera (rays over them hit the riser's face): the cell beside the upper
    tread has its ceiling at that tread's height but no shadow beyond it."""
    heights = with_band(flat(2.0, 1.0, 0.0), EDGE, 2.0, 0.08)
    ceiling = np.full(heights.shape, np.inf, dtype=np.float32)
    heights[:, 46:50] = np.nan
    ceiling[:, 46:50] = np.array([0.16, 0.13, 0.105, 0.083], dtype=np.float32)
    mask, _ = nosing_cells_reference(heights, ceiling, NOISE, Z_BAR)
    assert not mask.any()
    assert np.array_equal(np.isnan(with_nosings(heights, heights, ceiling, NOISE, Z_BAR)),
                          np.isnan(heights))


@pytest.mark.parametrize("seed", range(12))
def test_compiled_nosing_fill_matches_its_twin(seed: int) -> None:
    rng = np.random.default_rng(300 + seed)
    heights = rng.choice(np.array([0.0, 0.08, 0.16, np.nan, -np.inf], np.float32),
                         size=(20, 26), p=[0.2, 0.2, 0.2, 0.35, 0.05])
    ceiling = np.where(rng.random(heights.shape) < 0.8,
                       rng.choice(np.array([0.0, 0.05, 0.078, 0.082, 0.13, 0.158, 0.163]),
                                  heights.shape), np.inf).astype(np.float32)
    mask, value = nosing_cells_reference(heights, ceiling, NOISE, Z_BAR)
    fast = with_nosings(heights, heights, ceiling, NOISE, Z_BAR)
    assert mask.any()  # the draw has nosing cells
    np.testing.assert_array_equal(np.isnan(fast), np.isnan(heights) & ~mask)
    np.testing.assert_allclose(fast[mask], value[mask], rtol=1e-6)
    np.testing.assert_array_equal(fast[~mask], heights[~mask])
    # a cell already filled (a drop cell) is left as it is
    filled = np.where(mask, np.float32(0.5), heights)
    np.testing.assert_array_equal(with_nosings(heights, filled, ceiling, NOISE, Z_BAR)[mask],
                                  filled[mask])


def test_the_planner_reads_the_nosing_at_its_tread() -> None:
    """invocation_maps applies the rule: R1's support map has the nosing at 0.16 m."""
    heights, ceiling, _ = _step_down(1.4)
    snapshot = MapSnapshot(heights=heights, origin=np.zeros(2), resolution=RES,
                           ceiling=ceiling)
    prob = problem(heights, (1.8, 0.5), start_x=0.3, start_y=0.5)
    stance = Stance(np.array([0.3, 0.625, 0.16, 0.0]), np.array([0.3, 0.375, 0.16, 0.0]), 1)
    maps = invocation_maps(prob, ROBOT.online.planner, snapshot, stance,
                           np.full(heights.shape, np.inf, np.float32), REACH, 0.0, False)
    np.testing.assert_allclose(maps.terrain.heights[:, 49], 0.16)
    np.testing.assert_allclose(maps.footsteps[:, 49], 0.16)


def test_a_footprint_over_gap_cells_has_no_known_z_in_both_twins() -> None:
    heights = with_band(flat(2.0, 1.0, 0.0), EDGE, 2.0, 0.08)
    heights[:, 50] = np.inf  # a gap strip at the riser's top
    args = (0.0, 0.0, RES, EDGE + 0.01 - HALF_LENGTH, 0.5, 0.0, HALF_LENGTH, HALF_WIDTH, 0.9,
            Z_BAR, 0.0)
    assert footstep_height(heights, *args) == (pytest.approx(0.0), Z_GAP)
    assert footstep_height_reference(heights, *args) == (pytest.approx(0.0), Z_GAP)
    # known cells of both levels under it: R1 broken, gap or not
    args = (0.0, 0.0, RES, EDGE + 0.04 - HALF_LENGTH, 0.5, 0.0, HALF_LENGTH, HALF_WIDTH, 0.9,
            Z_BAR, 0.0)
    assert footstep_height(heights, *args)[1] == Z_VIOLATED
    assert footstep_height_reference(heights, *args)[1] == Z_VIOLATED


def test_footsteps_over_a_gap_strip_are_frontier_children_never_walked() -> None:
    """A strip of gap cells (unseen, between the floor and a 5 cm step up) across the way,
    the footstep adjustment off: the footsteps whose toe reaches the strip are unknown
    children (frontier ground to look at), and no footstep of known z covers the strip.
    Before (Z_VIOLATED) such footsteps were dropped and the strip made no frontier."""
    heights = with_band(flat(3.0, 2.0, 0.0), 1.5, 3.0, 0.05)
    heights[:, 75] = np.nan  # x in [1.50, 1.52): no ceiling, between 0 and 0.05 m
    snapshot = MapSnapshot(heights=heights, origin=np.zeros(2), resolution=RES)
    online = replace(ROBOT.online.planner, adjust_shift=0.0)
    cylinder = replace(PARAMS, body_ahead=0.0, body_behind=0.0)
    planner = OnlinePlanner(cylinder, online, FOOT, (0.0, 0.0), heights.shape, RES,
                            (2.6, 1.0), 0.3, seed=0)
    start = Stance(np.array([1.0, 1.125, 0.0, 0.0]), np.array([1.0, 0.875, 0.0, 0.0]), 1)
    planner.replan(start, None, snapshot, iterations=800)
    tree = planner.tree
    assert tree is not None
    n = tree.n
    alive = tree.alive[:n] != 0
    unknown = alive & ((tree.flags[:n] & FLAG_UNKNOWN) != 0)
    sup = tree.sup[:n]
    reach = HALF_LENGTH + RES  # footprints (any yaw) that may cover the strip
    toe_on_strip = np.abs(sup[:, 0] - 1.51) < reach
    assert (unknown & toe_on_strip).sum() >= 3
    support = with_gaps(heights, Z_BAR, REACH, RES)
    for v in np.flatnonzero(alive & ~unknown):
        z, status = footstep_height(support, 0.0, 0.0, RES, sup[v, 0], sup[v, 1], sup[v, 3],
                                    HALF_LENGTH, HALF_WIDTH, 0.9, Z_BAR, sup[v, 2])
        if v > 0:
            assert status == Z_KNOWN, (v, sup[v])
