"""One search result for every planner, and one expansion loop for both RRT* planners."""

from __future__ import annotations

import numpy as np

from stairkit.planner.kernels.expand import expand_tree
from stairkit.planner.kernels.params import Terrain
from stairkit.planner.kernels.rng import seed_state
from stairkit.planner.offline.astar import run_astar
from stairkit.planner.offline.rrtstar import new_tree, run_rrtstar
from stairkit.planner.search import REJECTIONS
from tests.planner.maps import PARAMS, flat, problem, with_band

#: 3 x 2 m with a 0.5 m high wall that leaves a gap at y > 1.5.
WALL = with_band(flat(), 1.2, 1.4, 0.5, 0.0, 1.5)
#: 3 x 2 m flat, fenced by 0.1 m thick walls (no footprint reaches past the map's edge).
FENCED = with_band(with_band(with_band(with_band(flat(), 0.0, 0.1, 0.5), 2.9, 3.0, 0.5),
                             0.0, 3.0, 0.5, 0.0, 0.1), 0.0, 3.0, 0.5, 1.9, 2.0)


def _extra(**keys: object) -> dict:
    return {**PARAMS.extra, **keys}


def test_rrtstar_and_astar_return_the_same_record() -> None:
    pb = problem(WALL, goal=(2.4, 1.0))
    rrt = run_rrtstar(pb, iterations=3000, seed=2)
    astar = run_astar(pb, expansions=3000)
    for found in (rrt, astar):
        assert set(found.rejections) == set(REJECTIONS)
        assert sum(found.rejections.values()) > 0  # the wall rejects candidates
        assert found.closest_stance.shape == (2, 4)
        support = found.closest_stance[1]
        distance = np.hypot(support[0] - 2.4, support[1] - 1.0)
        assert distance == found.closest_goal_distance
        if found.success:
            assert found.poses is not None and len(found.poses) == len(found.apexes) + 2
            assert found.reason == "" and not found.infeasible
    assert rrt.tree is not None and astar.tree is None
    assert list(rrt.rejections.values()) == rrt.tree.counts[4:8].tolist()


def test_a_budget_that_runs_out_is_not_a_proof() -> None:
    found = run_astar(problem(WALL, goal=(2.4, 1.0)), expansions=5)
    assert not found.success and not found.infeasible
    assert "budget" in found.reason and found.cost == np.inf


def _grow(pb, online: bool, n: int = 1500):  # type: ignore[no-untyped-def]
    tree = new_tree(pb, capacity=1 << 13)
    terrain = Terrain(pb.heights, pb.heights, pb.heights, pb.clearance, pb.sample_cells,
                      *pb.origin, pb.resolution)
    search = pb.search._replace(known_ratio=0.9, height_tolerance=0.02)
    ran = expand_tree(n, terrain, search, pb.prim_right, pb.prim_left, seed_state(3),
                      tree.view(), online)
    assert ran == n
    return tree


def test_online_loop_follows_the_offline_sampling_parameters_on_a_known_map() -> None:
    # On a flat, fenced, fully known map the on-line z and R1 agree with the off-line ones, so
    # the one loop grows the same tree in both modes, whatever the sampling keys say.
    for extra in (_extra(goal_bias=0.0, retire_after=0, sampling="extent"),
                  _extra(goal_bias=0.3, retire_after=3, sampling="walkable")):
        pb = problem(FENCED, goal=(2.4, 1.0), extra=extra)
        off, on = _grow(pb, False), _grow(pb, True)
        n = off.n
        assert on.n == n
        for name in ("swg", "sup", "cost", "apex", "parent", "fails", "mid_cell"):
            np.testing.assert_array_equal(getattr(on, name)[:n], getattr(off, name)[:n])
    # And the keys act: a goal bias and retirement change the tree.
    paper = _grow(problem(FENCED, goal=(2.4, 1.0), extra=_extra(goal_bias=0.0)), True)
    biased = _grow(problem(FENCED, goal=(2.4, 1.0), extra=_extra(goal_bias=0.3)), True)
    assert not np.array_equal(paper.sup[:50], biased.sup[:50])
