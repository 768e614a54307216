"""Frontier children no measurement can make a foothold leave V_fron (planner.online.footholds)."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.maps.mapping import MapSnapshot
from stairkit.planner.kernels.expand import FLAG_UNKNOWN
from stairkit.planner.online.footholds import (
    FootholdMaps,
    foothold_possible_reference,
    possible_footholds,
    upper_bounds,
)
from stairkit.planner.online.planner import OnlinePlanner, Stance
from stairkit.planner.online.retrieval import select_vertex
from stairkit.planner.online.unobservable import FrontierViews
from tests.planner.maps import FOOT, HALF_LENGTH, HALF_WIDTH, PARAMS, RES, ROBOT, flat

R2_DZ = (float(PARAMS.dz_minus), float(PARAMS.dz_plus))
Z_BAR = float(ROBOT.online.planner.height_tolerance)
N_BAR = float(ROBOT.online.planner.known_ratio)
EDGE = 0.6  # the terrace ends at y = EDGE [m]


def _over_an_edge(height: float, first: float, per_cell: float,
                  floor: float) -> MapSnapshot:
    """A terrace at ``height`` for y < EDGE, unseen ground beyond it.

    The unseen cells' ceilings start ``first`` m under the terrace and fall ``per_cell``
    per cell, down to ``floor`` (the free space of rays over the edge).
    """
    heights = flat(1.2, 1.2, height)
    ys = (np.arange(heights.shape[0]) + 0.5) * RES
    beyond = ys >= EDGE
    heights[beyond, :] = np.nan
    ceiling = np.full(heights.shape, np.inf, dtype=np.float32)
    levels = np.maximum(height - first - (ys[beyond] - EDGE) / RES * per_cell, floor)
    ceiling[beyond, :] = levels[:, None]
    return MapSnapshot(heights=heights, origin=np.zeros(2), resolution=RES, ceiling=ceiling)


def pit() -> MapSnapshot:
    """descend_bridge's terrace over its pit: 0.45 m, the ceilings 4 cm under the edge at
    the first cell and 3 cm lower per cell (measured there, physics, the first
    invocations; the far floor of the rays' ends well under the terrace)."""
    return _over_an_edge(0.45, 0.04, 0.03, -0.5)


def step_down() -> MapSnapshot:
    """A 0.15 m step down, the lower tread (at 0) unseen: the ceilings fall from 2 cm
    under the edge to 4 cm over the tread (rays stop 3 sigma + 4 cm short of their hit)."""
    return _over_an_edge(0.15, 0.02, 0.03, 0.04)


def _maps(snapshot: MapSnapshot) -> FootholdMaps:
    return FootholdMaps.build(snapshot.heights, snapshot.ceiling, R2_DZ, Z_BAR, N_BAR)


def _views(snapshot: MapSnapshot) -> FrontierViews:
    return FrontierViews(np.shape(snapshot.heights), (0.0, 0.0), RES, (HALF_LENGTH, HALF_WIDTH),
                         3, 1.0)


#: Children facing +y: wholly beyond the edge, straddling it by 6 cm, wholly on the terrace.
BEYOND = np.array([0.6, EDGE + HALF_LENGTH + 0.02, 0.0, np.pi / 2])
STRADDLING = np.array([0.6, EDGE + 0.06 - HALF_LENGTH, 0.0, np.pi / 2])
ON_TERRACE = np.array([0.6, 0.3, 0.0, np.pi / 2])


def _possible(snapshot: MapSnapshot, poses: np.ndarray, parent_z: float) -> np.ndarray:
    poses = np.atleast_2d(poses)
    return _maps(snapshot).possible(_views(snapshot).cells(poses), np.full(len(poses), parent_z))


def test_unseen_ground_over_a_pit_is_no_foothold_but_an_unseen_tread_below_a_step_is() -> None:
    # Over the pit the ceilings lie more than R2's 0.16 m under the terrace within the
    # footprint: no foothold after a parent on the terrace.
    assert not _possible(pit(), BEYOND, 0.45).any()
    # The unseen tread of a 0.15 m step down: its ceilings lie above the tread.
    assert _possible(step_down(), BEYOND, 0.15).all()
    # From a parent on that lower level the pit's ground is within R2 again.
    assert _possible(pit(), BEYOND, 0.1).all()


def test_a_footprint_over_the_edge_of_a_drop_is_no_foothold() -> None:
    # Known cells at the terrace, unseen cells whose ceilings are more than 2 z-bar under it.
    for snapshot, z in ((pit(), 0.45), (step_down(), 0.15)):
        assert not _possible(snapshot, STRADDLING, z).any()
    # Ceilings within z-bar of the terrace over the first row (a ramp down may be there).
    gentle = _over_an_edge(0.45, 0.0, 0.002, -0.5)
    assert _possible(gentle, STRADDLING, 0.45).all()


def test_cells_without_a_free_space_bound_never_remove_a_child() -> None:
    snapshot = pit()
    ceiling = np.array(snapshot.ceiling)
    ceiling[:] = np.inf
    bare = MapSnapshot(heights=snapshot.heights, origin=np.zeros(2), resolution=RES,
                       ceiling=ceiling)
    assert _possible(bare, np.stack([BEYOND, STRADDLING]), 0.45).all()
    none = FootholdMaps.build(snapshot.heights, None, R2_DZ, Z_BAR, N_BAR)
    cells = _views(snapshot).cells(np.stack([BEYOND, STRADDLING]))
    assert none.possible(cells, np.full(2, 0.45)).all()
    # An unseen patch on the terrace, under free rays 1 cm over it: a foothold.
    heights = np.array(snapshot.heights)
    heights[10:20, 25:35] = np.nan
    ceiling = np.array(snapshot.ceiling)
    ceiling[10:20, 25:35] = 0.46
    patch = MapSnapshot(heights=heights, origin=np.zeros(2), resolution=RES, ceiling=ceiling)
    assert _possible(patch, ON_TERRACE, 0.45).all()


@pytest.mark.parametrize("seed", range(8))
def test_possible_footholds_match_their_twin(seed: int) -> None:
    rng = np.random.default_rng(700 + seed)
    # Patches of one level, unknown and gap cells sprinkled, holes rare.
    levels = rng.choice(np.array([0.0, 0.15, 0.3], np.float32), size=(5, 5))
    support = np.kron(levels, np.ones((8, 8), np.float32))
    support += rng.uniform(-0.015, 0.015, support.shape).astype(np.float32)
    sprinkle = rng.random(support.shape)
    support[sprinkle < 0.35] = np.nan
    support[(sprinkle >= 0.35) & (sprinkle < 0.42)] = np.inf
    support[(sprinkle >= 0.42) & (sprinkle < 0.43)] = -np.inf
    ceiling = np.where(rng.random(support.shape) < 0.8,
                       rng.uniform(-0.2, 0.4, support.shape), np.inf).astype(np.float32)
    bounds = upper_bounds(support, ceiling)
    # Footprints of 3 x 4 cells, some reaching off the map (-1).
    corner = rng.integers(-1, 38, size=(300, 2))
    dy, dx = np.meshgrid(np.arange(3), np.arange(4), indexing="ij")
    iy, ix = corner[:, :1] + dy.reshape(1, -1), corner[:, 1:] + dx.reshape(1, -1)
    cells = np.where((iy >= 0) & (ix >= 0) & (iy < 40) & (ix < 40), iy * 40 + ix, -1)
    parent = rng.choice(np.array([0.0, 0.15, 0.3]), size=300)
    fast = possible_footholds(cells, parent, support, bounds, R2_DZ, Z_BAR, N_BAR)
    flat_support, flat_bounds = support.reshape(-1), bounds.reshape(-1)
    slow = []
    for row, z in zip(cells, parent):
        inside = row >= 0
        values = np.where(inside, flat_support[np.maximum(row, 0)], -np.inf)
        upper = np.where(inside, flat_bounds[np.maximum(row, 0)], -np.inf)
        slow.append(foothold_possible_reference(values, upper, float(z), R2_DZ, Z_BAR, N_BAR))
    np.testing.assert_array_equal(fast, np.array(slow))
    assert fast.any() and not fast.all()


def test_the_planner_at_a_terrace_over_a_pit_has_no_frontier_over_the_pit() -> None:
    """The robot at the terrace's edge, the goal beyond the pit: every unknown child of the
    tree lies over the pit; by eq. (24) alone they make a frontier, with the rule none."""
    snapshot = pit()
    online = ROBOT.online.planner
    planner = OnlinePlanner(PARAMS, online, FOOT, (0.0, 0.0), np.shape(snapshot.heights), RES,
                            (0.6, 1.05), 0.1, seed=0)
    stance = Stance(np.array([0.475, 0.3, 0.45, np.pi / 2]),
                    np.array([0.725, 0.3, 0.45, np.pi / 2]), 1)
    plan = planner.replan(stance, None, snapshot, iterations=600)
    tree = planner.tree
    assert tree is not None
    n = tree.n
    unknown = (tree.alive[:n] != 0) & ((tree.flags[:n] & FLAG_UNKNOWN) != 0)
    assert unknown.sum() > 10  # the tree reached the edge
    assert plan.kind != "frontier"
    without = select_vertex(tree, planner.goal, float(PARAMS.longest_step), 1.0,
                            planner.views)
    assert without.kind == "frontier"
