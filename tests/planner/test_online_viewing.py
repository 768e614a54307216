"""Viewing stances: the robot steps back to map ground hidden in its blind zone
(planner.online.viewing, planner.online.retrieval)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from stairkit.planner.kernels.expand import FLAG_UNKNOWN
from stairkit.planner.kernels.spatial import make_grid_geometry
from stairkit.planner.kernels.tree import GRID_CELL, allocate_tree
from stairkit.planner.online.planner import OnlinePlanner
from stairkit.planner.online.retrieval import select_vertex
from stairkit.planner.online.viewing import view_vertex, viewing_stances
from tests.planner.maps import FOOT, PARAMS, RES, ROBOT, flat
from tests.planner.test_online_unobservable import PATCH, START, patch_map, views

#: Centres of the unknown patch's cells (x 0.9-1.02 m, y 1.0-1.3 m: rows are y).
TARGETS = np.array([[x, y] for x in np.arange(0.91, 1.02, RES) for y in np.arange(1.01, 1.3, RES)])


def _stance(x: float, yaw: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    return np.array([[x, 1.125, 0.0, yaw]]), np.array([[x, 0.875, 0.0, yaw]])


def test_a_stance_views_hidden_ground_beyond_its_blind_zone_and_facing_it() -> None:
    near, far = 0.5, 1.0
    assert viewing_stances(*_stance(0.35), TARGETS, near, far)[0]
    # Within the blind zone (0.3 m from the near edge), facing away, or too far: no.
    assert not viewing_stances(*_stance(0.6), TARGETS, near, far)[0]
    assert not viewing_stances(*_stance(0.35, np.pi), TARGETS, near, far)[0]
    assert not viewing_stances(*_stance(-1.2), TARGETS, near, far)[0]


def test_the_viewing_vertex_is_the_cheapest_far_enough_one_turns_counted() -> None:
    geo = make_grid_geometry(0.0, 0.0, 3.0, 2.0, GRID_CELL)
    tree = allocate_tree(START.swing, START.support, 1, geo)
    # 1: too close; 2: far enough, facing away, cost 2; 3: far enough, facing, cost 3;
    # 4: as 3 but its z unspecified.
    poses = [(0.62, 0.0, 1.0), (0.35, np.pi, 2.0), (0.35, 0.0, 3.0), (0.35, 0.0, 0.5)]
    for v, (x, yaw, cost) in enumerate(poses, start=1):
        swing, support = _stance(x, yaw)
        tree.swg[v], tree.sup[v] = swing[0], support[0]
        tree.cost[v], tree.parent[v], tree.alive[v] = cost, 0, 1
    tree.flags[4] = FLAG_UNKNOWN
    tree.counts[0] = 5
    to_go = np.zeros(5)
    # Facing away costs ceil((pi - 1.0) / 0.4) = 6 turning steps more: 3 wins.
    assert view_vertex(tree, TARGETS, 0.5, 1.0, to_go, 1.0, 0.4) == 3
    # Turning cheap enough: 2 wins.
    assert view_vertex(tree, TARGETS, 0.5, 1.0, to_go, 0.1, 0.4) == 2
    assert view_vertex(tree, TARGETS, 2.0, 1.0, to_go, 1.0, 0.4) == 0


def test_the_roots_own_stance_with_the_feet_swapped_is_no_frontier_vertex() -> None:
    geo = make_grid_geometry(0.0, 0.0, 3.0, 2.0, GRID_CELL)
    tree = allocate_tree(START.swing, START.support, 1, geo)
    counter = views()
    counter.refresh(np.zeros(flat().shape, dtype=bool))
    # 1: the swing foot re-landed where it stands; 2: its unknown child.
    tree.swg[1], tree.sup[1] = START.support, START.swing
    tree.swg[2], tree.sup[2] = START.swing, START.support + [0.2, 0, 0, 0]
    tree.parent[1:3], tree.alive[1:3], tree.cost[1:3] = (0, 1), 1, (1.0, 2.0)
    tree.flags[2] = FLAG_UNKNOWN
    tree.counts[0] = 3
    assert select_vertex(tree, ((2.6, 1.0), 0.3), 0.3, 1.0, counter).kind == "stance"
    tree.swg[1] = START.support + [0.1, 0, 0, 0]  # a real step: a frontier vertex
    assert select_vertex(tree, ((2.6, 1.0), 0.3), 0.3, 1.0, counter).vertex == 1


def _plans(view_distance: float, invocations: int) -> list:
    online = replace(ROBOT.online.planner, view_distance=view_distance)
    # The paper's cylinder: with the robot file's body volume (0.40 m ahead of the stance
    # midpoint) every forward stance's body meets the unknown patch (read as an obstacle
    # by the strict map) and no frontier vertex is found (body10's note: for online10).
    cylinder = replace(PARAMS, body_ahead=0.0, body_behind=0.0)
    planner = OnlinePlanner(cylinder, online, FOOT, (0.0, 0.0), flat().shape, RES,
                            (2.6, 1.0), 0.3, seed=0)
    return [planner.replan(START, None, patch_map(), iterations=600)
            for _ in range(invocations)]


def test_with_hidden_ground_left_the_planner_plans_to_a_viewing_stance() -> None:
    """The patch 0.4 m ahead of the feet, in the blind zone: after the frontier views the
    plan goes to a stance from which it is seen, the gaze on it; without viewing
    stances (view_distance 0) there is no subgoal (the §4.5 fallback)."""
    plans = _plans(0.5, 4)
    assert [p.kind for p in plans] == ["frontier"] * 3 + ["view"]
    view = plans[3]
    assert view.n_steps > 0
    last = view.poses[-2:]
    swing, support = (last[0], last[1])
    nearest = min(np.hypot(*(TARGETS - f[:2]).T).min() for f in (swing, support))
    assert nearest >= 0.5
    rows, columns = PATCH  # rows: y, columns: x
    assert columns.start * RES <= view.look_at[0] <= columns.stop * RES
    assert rows.start * RES <= view.look_at[1] <= rows.stop * RES
    assert [p.kind for p in _plans(0.0, 4)][3] in ("fallback", "stance")
