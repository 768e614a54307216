"""RRT* on small synthetic worlds: tree invariants after rewiring, determinism, feasibility."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.planner import solve_problem
from stairkit.planner.kernels.costs import edge_cost_reference
from stairkit.planner.kernels.swing import swing_min_apex_reference
from stairkit.planner.kernels.tree import TreeArrays
from stairkit.planner.offline.rrtstar import new_tree, run_rrtstar
from tests.planner.maps import FOOT, HALF_LENGTH, HALF_WIDTH, PARAMS, RES, flat, problem, with_band
from tests.planner.validate import assert_valid_plan

#: 3 x 2 m: a 10 cm platform, then a 1.2 m wall with a 0.6 m gap.
OBSTACLES = with_band(with_band(flat(), 1.0, 1.6, 0.1), 2.0, 2.1, 1.2, 0.0, 0.7)
#: Vertices whose swing apex :func:`assert_tree_invariants` recomputes with the twin.
SWING_SAMPLE = 150


def assert_tree_invariants(pb, tree: TreeArrays) -> None:
    """No cycle, consistent links and grids, c(v) = c(parent) + l, swings regenerated."""
    n = tree.n
    alive = np.flatnonzero(tree.alive[:n])
    assert tree.size == alive.size
    assert tree.parent[0] == -1 and tree.alive[0] == 1
    for v in alive:
        seen, u = set(), int(v)
        while u != -1:  # walking up always ends at the root: no cycle
            assert u not in seen and tree.alive[u] == 1
            seen.add(u)
            u = int(tree.parent[u])
        assert 0 in seen
    children: dict[int, list[int]] = {int(v): [] for v in alive}
    for v in alive:
        c = int(tree.first_child[v])
        while c != -1:
            children[int(v)].append(c)
            c = int(tree.next_sibling[c])
    # the swing twin (pure Python, ~10 ms a vertex) on a fixed sample of the vertices
    rng = np.random.default_rng(0)
    swung = set(rng.choice(alive[1:], min(SWING_SAMPLE, alive.size - 1), replace=False).tolist())
    for v in alive[1:]:
        p = int(tree.parent[v])
        assert children[p].count(int(v)) == 1
        np.testing.assert_array_equal(tree.swg[v], tree.sup[p])
        assert tree.sup_foot[v] == 1 - tree.sup_foot[p]
        edge = edge_cost_reference(pb.weights, pb.clearance, pb.origin, RES, tree.swg[p, 2],
                                   tree.sup[v, :3])
        assert tree.cost[v] == pytest.approx(tree.cost[p] + edge, abs=1e-9)
        assert tree.apex[v] >= 0.0
        if int(v) in swung:
            h = swing_min_apex_reference(pb.heights, 0.0, 0.0, RES, tree.swg[p], tree.sup[v],
                                         HALF_LENGTH, HALF_WIDTH, PARAMS.h_min, PARAMS.h_max,
                                         PARAMS.dh)
            assert h == tree.apex[v]
    assert sum(len(c) for c in children.values()) == alive.size - 1
    in_grid = np.flatnonzero(tree.sup_cell[:n] >= 0)
    np.testing.assert_array_equal(in_grid, alive)


@pytest.mark.parametrize("criterion", ["steps", "steps+5*height", "steps+2*clearance"])
@pytest.mark.parametrize("neighbourhood", ["reach", "relocation"])
def test_rewiring_keeps_the_tree_a_tree_with_consistent_costs(criterion, neighbourhood) -> None:
    clearance = np.full(OBSTACLES.shape, 0.5, np.float32)
    clearance[:, 40:90] = 0.1
    extra = {**PARAMS.extra, "neighbourhood": neighbourhood}
    pb = problem(OBSTACLES, goal=(2.7, 1.4), criterion=criterion, clearance=clearance,
                 extra=extra)
    search = run_rrtstar(pb, iterations=2000, seed=3)
    assert search.tree.counts[2] > 0  # rewiring happened
    assert_tree_invariants(pb, search.tree)


def test_deterministic_bit_for_bit_and_independent_of_array_growth() -> None:
    pb = problem(OBSTACLES, goal=(2.5, 1.0), radius=0.4)
    first = solve_problem(pb, iterations=4000, seed=7)
    second = solve_problem(pb, iterations=4000, seed=7)
    assert first.success and second.success
    a, b = first.plan.to_dict(), second.plan.to_dict()
    assert a["footsteps"] == b["footsteps"] and a["swings"] == b["swings"]
    assert a["result"]["cost"] == b["result"]["cost"]
    small = run_rrtstar(pb, iterations=4000, seed=7, tree=new_tree(pb, capacity=2))
    large = run_rrtstar(pb, iterations=4000, seed=7, tree=new_tree(pb, capacity=1 << 14))
    for name in ("swg", "sup", "cost", "apex", "parent"):
        np.testing.assert_array_equal(getattr(small.tree, name)[:small.tree.n],
                                      getattr(large.tree, name)[:large.tree.n])
    # Another seed grows another tree (the seed search's plan, its branch, is the same: it
    # draws no random number, and RRT* may keep it as the best plan).
    other = run_rrtstar(pb, iterations=4000, seed=8)
    n = min(other.tree.n, large.tree.n)
    assert not np.array_equal(other.tree.sup[:n], large.tree.sup[:n])


def test_plans_satisfy_the_checker_and_start_at_the_start_stance() -> None:
    pb = problem(OBSTACLES, goal=(2.5, 1.0), radius=0.4)
    outcome = solve_problem(pb, iterations=3000, seed=1)
    assert outcome.success
    plan = outcome.plan
    assert_valid_plan(plan, (pb.heights, pb.origin, RES), PARAMS, pb.goal_center,
                      pb.goal_radius, FOOT)
    np.testing.assert_array_equal(plan.poses()[0], pb.start_swing)
    np.testing.assert_array_equal(plan.poses()[1], pb.start_support)
    assert plan.footsteps[0].foot == "left" and plan.footsteps[1].foot == "right"
    assert outcome.cost == plan.n_steps
    assert [f.t for f in plan.footsteps[:3]] == [1.0, 2.0, 3.0]  # T_first + k T_s


def test_minimizing_height_keeps_to_the_flat_route() -> None:
    # Straight ahead a 10 cm platform; around it (y > 1.5) flat ground.
    heights = with_band(flat(3.0, 2.2), 1.0, 2.0, 0.1, 0.0, 1.5)
    pb = problem(heights, goal=(2.6, 1.0), radius=0.4, start_y=1.0, criterion="height")
    outcome = solve_problem(pb, iterations=6000, seed=0)
    assert outcome.success
    assert outcome.cost == 0.0
    assert np.all(outcome.plan.poses()[:, 2] == 0.0)
    assert_valid_plan(outcome.plan, (heights, pb.origin, RES), PARAMS, pb.goal_center,
                      pb.goal_radius, FOOT)


def test_no_plan_reports_the_closest_distance() -> None:
    walled = with_band(flat(), 1.5, 1.6, 1.2)
    outcome = solve_problem(problem(walled, goal=(2.5, 1.0)), iterations=500, seed=0)
    assert not outcome.success and outcome.plan is None
    assert outcome.closest_goal_distance > 0.8
    assert "no plan" in outcome.summary()
