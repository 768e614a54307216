"""The terrain-aware cost to go of eq. (24) on a partial map (planner.online.cost_to_go)
and the previous subgoal kept unless beaten (planner.online.retrieval)."""

from __future__ import annotations

import numpy as np

from stairkit.planner.kernels.expand import FLAG_UNKNOWN
from stairkit.planner.kernels.spatial import make_grid_geometry
from stairkit.planner.kernels.tree import GRID_CELL, allocate_tree
from stairkit.planner.online.cost_to_go import (
    cost_to_go_field,
    field_levels,
    field_map,
    steps_to_go,
)
from stairkit.planner.online.retrieval import KEEP_MARGIN, select_vertex
from tests.planner.maps import HALF_WIDTH, PARAMS, RES, flat
from tests.planner.test_online_unobservable import START, views

GOAL = ((2.6, 1.0), 0.3)
WALL = (slice(0, round(1.6 / RES)), slice(round(1.4 / RES), round(1.6 / RES)))  # x 1.4-1.6


def _field(heights: np.ndarray):
    return cost_to_go_field(heights, (0.0, 0.0), RES, HALF_WIDTH, 0.02, PARAMS.longest_step,
                            PARAMS.dz_plus, PARAMS.dz_minus, PARAMS.z_b, PARAMS.r_b, *GOAL)


def _level(field, x: float, y: float) -> int:
    return int(field_levels(field, np.array([[x, y]]))[0])


def test_a_known_wall_lengthens_the_cost_to_go_and_unknown_ground_does_not() -> None:
    open_floor = _field(flat())
    walled = flat()
    walled[WALL] = 1.2  # a wall across x 1.4-1.6 m, open above y 1.6 m
    behind = _field(walled)
    # Straight across the wall: the field goes round its open end, the straight line
    # (and the open floor's field) does not.
    assert _level(behind, 1.0, 0.4) >= _level(open_floor, 1.0, 0.4) + 3
    # Unknown ground in the way (the wall unseen) is as free as floor.
    unseen = walled.copy()
    unseen[WALL] = np.nan
    assert _level(_field(unseen), 1.0, 0.4) == _level(open_floor, 1.0, 0.4)
    # A step of 1.2 m onto the wall's top is no hop: the top is unreached.
    assert _level(behind, 1.5, 0.8) == -1


def test_unseen_wall_with_seen_faces_or_viewed_cells_blocks_the_field() -> None:
    """An unknown wall whose side was imaged (face bounds) or whose cells were viewed from
    close by without being mapped is no free ground for the field (tenth session)."""
    open_floor = _level(_field(flat()), 1.0, 0.4)
    walled = flat()
    walled[WALL] = 1.2
    behind = _level(_field(walled), 1.0, 0.4)
    unseen = walled.copy()
    unseen[WALL] = np.nan
    faces = np.full(unseen.shape, np.nan, dtype=np.float32)
    faces[WALL] = 0.9  # the wall's side seen up to 0.9 m, its top never
    with_faces = field_map(unseen, faces, None)
    assert np.isnan(with_faces).sum() == 0 and np.all(with_faces[WALL] == np.float32(0.9))
    assert _level(_field(with_faces), 1.0, 0.4) == behind
    blocked = np.zeros(unseen.shape, dtype=bool)
    blocked[WALL] = True
    assert _level(_field(field_map(unseen, None, blocked)), 1.0, 0.4) >= open_floor + 3
    # Known cells keep their height; a low face bound (a riser's) stays walkable ground.
    low = faces.copy()
    low[WALL] = 0.02
    assert _level(_field(field_map(unseen, low, None)), 1.0, 0.4) <= open_floor + 1
    assert np.array_equal(field_map(walled, faces, blocked), walled.astype(np.float32))


def test_an_unreached_support_ranks_after_every_reached_one() -> None:
    walled = flat()
    walled[WALL] = 1.2
    field = _field(walled)
    xy = np.array([[1.0, 0.4], [1.5, 0.8]])
    straight = np.array([5.0, 3.0])
    to_go = steps_to_go(field, xy, straight)
    assert to_go[0] == _level(field, 1.0, 0.4) and to_go[1] > field.hops.max()
    assert np.array_equal(steps_to_go(None, xy, straight), straight)


def test_the_previous_subgoal_is_kept_unless_another_is_a_step_cheaper() -> None:
    geo = make_grid_geometry(0.0, 0.0, 3.0, 2.0, GRID_CELL)
    tree = allocate_tree(START.swing, START.support, 1, geo)
    counter = views()
    counter.refresh(np.zeros(flat().shape, dtype=bool))
    # 1 and 2: frontier vertices (3 and 4 their unknown children), 1 a little closer.
    for v, x in ((1, 1.0), (2, 0.9), (3, 1.2), (4, 1.1)):
        tree.swg[v] = START.swing + [x - 0.6, 0, 0, 0]
        tree.sup[v] = START.support + [x - 0.4, 0, 0, 0]
    tree.parent[1:5], tree.alive[1:5] = (0, 0, 1, 2), 1
    tree.cost[1:5] = (1.0, 1.0, 2.0, 2.0)
    tree.flags[3:5] = FLAG_UNKNOWN
    tree.counts[0] = 5
    assert select_vertex(tree, GOAL, 0.3, 1.0, counter).vertex == 1
    # 2 is 0.1 m / 0.3 m of a step farther: within the margin, the previous plan stays.
    assert select_vertex(tree, GOAL, 0.3, 1.0, counter, keep=2).vertex == 2
    tree.cost[2] = 1.0 + KEEP_MARGIN  # now 1 beats it by more than the margin
    assert select_vertex(tree, GOAL, 0.3, 1.0, counter, keep=2).vertex == 1
