"""The ground under the soles the robot stands on (planner.online.stance_ground)."""

from __future__ import annotations

import numpy as np

from stairkit.maps.mapping import MapSnapshot
from stairkit.planner.online.planner import OnlinePlanner, Stance
from stairkit.planner.online.stance_ground import pressed, sole_cells, stood_on
from tests.planner.maps import FOOT, PARAMS, RES, ROBOT, flat

START = Stance(np.array([0.6, 1.125, 0.0, 0.0]), np.array([0.6, 0.875, 0.0, 0.0]), 1)


def blind_map() -> MapSnapshot:
    """Known flat floor but for three cells at the rear edge of the support sole, unseen
    (the camera's blind zone) under a free-space ceiling 5 cm up (corridor_online)."""
    heights = flat()
    ceiling = np.full_like(heights, np.inf)
    rear = START.support[0] - 0.5 * FOOT[0]
    iy, ix = round(START.support[1] / RES), round(rear / RES)
    heights[iy - 1:iy + 2, ix] = np.nan
    ceiling[iy - 1:iy + 2, ix] = 0.05
    return MapSnapshot(heights=heights, origin=np.zeros(2), resolution=RES, ceiling=ceiling)


def test_unknown_cells_under_the_stance_soles_are_at_the_soles_height() -> None:
    snap = blind_map()
    out = stood_on(snap.heights, np.zeros(2), RES, (START.swing, START.support), FOOT,
                   PARAMS.footprint_margin)
    assert not np.isnan(out).any() and float(np.abs(out).max()) == 0.0
    # Cells away from the soles stay unknown.
    far = snap.heights.copy()
    far[0, 0] = np.nan
    out = stood_on(far, np.zeros(2), RES, (START.swing, START.support), FOOT,
                   PARAMS.footprint_margin)
    assert np.isnan(out[0, 0])
    assert sole_cells(far.shape, np.zeros(2), RES, START.support, FOOT, 0.0).sum() > 0


def test_the_support_foot_can_be_lifted_from_unseen_cells_under_it() -> None:
    """Counted at their ceiling, those cells made every swing of the support foot collide
    at lift-off: the tree never grew beyond the root's children."""
    planner = OnlinePlanner(PARAMS, ROBOT.online.planner, FOOT, (0.0, 0.0), flat().shape, RES,
                            (2.6, 1.0), 0.3, seed=0)
    planner.replan(START, None, blind_map(), iterations=1000)
    tree = planner.tree
    assert tree is not None
    alive = np.flatnonzero(tree.alive[:tree.n])
    parents = tree.parent[alive]
    grandchildren = alive[(parents > 0)]
    assert grandchildren.size > 100


def test_the_stood_on_cells_are_those_of_the_r1_footprint() -> None:
    """A cell counts as stood on exactly when R1's overlap rule reads it: one raised cell
    near the footprint's border breaks R1 iff it is one of ``sole_cells``."""
    from stairkit.planner.kernels.known_cells import Z_VIOLATED, footstep_height

    half = (0.5 * FOOT[0] + PARAMS.footprint_margin, 0.5 * FOOT[1] + PARAMS.footprint_margin)
    for pose in (np.array([1.013, 1.0, 0.0, 0.0]), np.array([1.0, 0.987, 0.0, 0.4]),
                 np.array([0.995, 1.004, 0.0, -1.3])):
        cells = sole_cells(flat().shape, np.zeros(2), RES, pose, FOOT, PARAMS.footprint_margin)
        for iy in range(round(0.7 / RES), round(1.3 / RES)):
            for ix in range(round(0.7 / RES), round(1.3 / RES)):
                heights = flat()
                heights[iy, ix] = 1.0
                _, status = footstep_height(heights, 0.0, 0.0, RES, pose[0], pose[1], pose[3],
                                            half[0], half[1], 0.9, 0.02, 0.0)
                assert (status == Z_VIOLATED) == bool(cells[iy, ix]), (pose, iy, ix)


def test_known_cells_under_the_soles_stood_on_are_at_most_their_height() -> None:
    """Noise 1 mm above a sole on its own cells is pressed down (the swing test keeps
    riser edges unlowered); cells off the soles and unknown ones are left alone."""
    heights = flat() + np.float32(0.001)
    heights[0, 0] = np.nan
    out = pressed(heights, np.zeros(2), RES, (START.swing, START.support), FOOT,
                  PARAMS.footprint_margin)
    under = sole_cells(heights.shape, np.zeros(2), RES, START.support, FOOT,
                       PARAMS.footprint_margin)
    assert float(out[under].max()) == 0.0
    far = sole_cells(heights.shape, np.zeros(2), RES, START.support - [0.5, 0, 0, 0], FOOT,
                     PARAMS.footprint_margin)
    assert np.allclose(out[far], 0.001) and np.isnan(out[0, 0])
