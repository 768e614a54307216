"""Refinement of the branch to v* on the known map (planner.online.refine)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stairkit.planner.kernels.known_cells import Z_KNOWN, footstep_height_reference
from stairkit.planner.kernels.requirements import r2_stance_ok_reference
from stairkit.planner.kernels.tree import TreeArrays, allocate_tree, branch_to_root
from stairkit.planner.online import refine
from stairkit.planner.online.invocation_maps import invocation_maps
from stairkit.planner.online.planner import OnlinePlanner
from stairkit.planner.online.refine_kernel import insert_branch_online
from stairkit.planner.online.retrieval import Selection, goal_vertex
from tests.planner.maps import RES, flat
from tests.planner.test_online import START, next_stance, planner, snapshot

SLOW = 0.08  # [m] forward offset of every step of the hand-made slow branch


@pytest.fixture(autouse=True)
def _refine_on(monkeypatch: pytest.MonkeyPatch) -> None:
    """The refinement switched on (it is off by default)."""
    monkeypatch.setattr(refine, "REFINE_BRANCH", True)


def _maps(p: OnlinePlanner, heights: np.ndarray):  # type: ignore[no-untyped-def]
    """The invocation's maps for ``heights`` with the robot at START."""
    return invocation_maps(p.problem, p.online, snapshot(heights), START, p.clearance,
                           p.footprint_reach, p.body_margin, p.walkable).terrain


def _slow_tree(p: OnlinePlanner, maps, steps: int) -> TreeArrays:  # type: ignore[no-untyped-def]
    """A tree holding one branch of ``steps`` short forward steps from START."""
    tree = allocate_tree(np.asarray(START.swing, float), np.asarray(START.support, float),
                         START.support_foot, p.geo)
    chain, foot, sup = [], START.support_foot, np.asarray(START.support, float)
    for _ in range(steps):
        side = 0.25 if foot == 1 else -0.25  # the other foot, beside the support
        step = np.array([sup[0] + SLOW, sup[1] + side, 0.0, 0.0])
        chain.append(step)
        sup, foot = step, 1 - foot
    end = insert_branch_online(np.array(chain), steps, maps, p.search, tree.view())
    assert len(branch_to_root(tree.parent, end)) == steps + 1  # all inserted
    return tree


def _check_branch(p: OnlinePlanner, heights: np.ndarray, tree: TreeArrays, v: int) -> int:
    """R1 (known cells), R2 and the tree's links along the branch to ``v``; its steps."""
    branch = branch_to_root(tree.parent, v)
    s = p.search
    for a, b in zip(branch[:-1], branch[1:]):
        assert np.array_equal(tree.swg[b], tree.sup[a])  # the stance's swing: parent's support
        assert tree.sup_foot[b] == 1 - tree.sup_foot[a]
        z, status = footstep_height_reference(heights, 0.0, 0.0, RES, tree.sup[b, 0],
                                              tree.sup[b, 1], tree.sup[b, 3], s.half_length,
                                              s.half_width, s.known_ratio, s.height_tolerance,
                                              float(tree.swg[b, 2]))
        assert status == Z_KNOWN and z == pytest.approx(tree.sup[b, 2], abs=1e-6)
        assert r2_stance_ok_reference(int(tree.sup_foot[a]), tree.sup[a], tree.sup[b], s.r2)
        assert tree.apex[b] >= 0.0
        assert tree.cost[b] == pytest.approx(tree.cost[a] + s.w_steps)
    return len(branch) - 1


def test_a_slow_branch_to_a_frontier_vertex_is_refined_to_fewer_steps() -> None:
    """v* of 12 steps of 8 cm: the same v*, hung under a branch of fewer, longer steps."""
    heights = flat()
    p = planner(heights)
    maps = _maps(p, heights)
    tree = _slow_tree(p, maps, 12)
    v = int(tree.n - 1)
    target = tree.sup[v].copy()
    chosen = p.refiner.refine(tree, maps, Selection("frontier", v, 1), None,
                              lambda: Selection("stance", 0, 0))
    assert chosen.kind == "frontier" and chosen.vertex == v
    assert np.array_equal(tree.sup[v], target)  # the subgoal itself, not a stance near it
    steps = _check_branch(p, heights, tree, v)
    # 0.96 m at 0.20 m a step, one more step onto v*: 6 or 7 steps, not 12.
    assert steps <= 7
    assert p.refiner.last.before == 12 and p.refiner.last.after == steps
    assert p.refiner.last.inserted == steps - 1


def test_a_slow_goal_branch_is_refined_into_the_goal_disc() -> None:
    """A goal vertex 22 steps deep: the cheapest goal vertex afterwards is much closer."""
    heights = flat()
    p = planner(heights)
    maps = _maps(p, heights)
    tree = _slow_tree(p, maps, 25)
    v = goal_vertex(tree, p.goal)
    assert v > 0 and tree.cost[v] >= 20
    chosen = p.refiner.refine(tree, maps, Selection("goal", v, 0), None,
                              lambda: Selection("stance", 0, 0))
    assert chosen.kind == "goal"  # v itself, rewired, or a new goal vertex
    (gx, gy), radius = p.goal
    assert math.hypot(tree.sup[chosen.vertex, 0] - gx, tree.sup[chosen.vertex, 1] - gy) <= radius
    steps = _check_branch(p, heights, tree, chosen.vertex)
    assert steps <= 12  # 1.5 m to the disc at about 0.2 m a step
    assert chosen.vertex == goal_vertex(tree, p.goal)


def test_the_refined_branch_keeps_off_unknown_cells() -> None:
    """An unseen block across the straight line: every footstep walked to v* is known."""
    heights = flat()
    heights[35:65, 45:60] = np.nan  # x 0.9-1.2 m, y 0.7-1.3 m, on the way to the goal
    p = planner(heights)
    s = p.search
    stance, refined = START, 0
    for _ in range(5):  # deterministic: the fourth invocation refines (measured)
        plan = p.replan(stance, None, snapshot(heights), iterations=1500)
        last = p.refiner.last
        refined += last.after < last.before
        for a, b in zip(plan.poses[1:-1], plan.poses[2:]):
            _, status = footstep_height_reference(heights, 0.0, 0.0, RES, b[0], b[1], b[3],
                                                  s.half_length, s.half_width, s.known_ratio,
                                                  s.height_tolerance, float(a[2]))
            assert status == Z_KNOWN
        stance = next_stance(plan)
    assert refined > 0  # the check above saw refined branches


@pytest.mark.parametrize("on", [False, True])
def test_replans_are_deterministic_and_refined_plans_no_longer(on: bool,
                                                               monkeypatch: pytest.MonkeyPatch
                                                               ) -> None:
    """Same seed, same iterations: the same plans; with the refinement never more steps."""
    heights = flat()
    steps: dict[bool, list[int]] = {}
    for flag in (False, on):
        monkeypatch.setattr(refine, "REFINE_BRANCH", flag)
        runs = []
        for _ in range(2):
            p = planner(heights)
            first = p.replan(START, None, snapshot(heights), iterations=1500)
            second = p.replan(next_stance(first), None, snapshot(heights), iterations=300)
            runs.append((first.poses, second.poses, first.kind, second.kind))
        np.testing.assert_array_equal(runs[0][0], runs[1][0])
        np.testing.assert_array_equal(runs[0][1], runs[1][1])
        assert runs[0][2] == "goal" and runs[0][3] == "goal"
        steps[flag] = [len(runs[0][0]) - 2, len(runs[0][1]) - 2]
    assert steps[on][0] <= steps[False][0]
    if on:  # the tree's first goal plan on a known flat map is far from the fewest steps
        assert steps[True][0] < steps[False][0]
        assert steps[True][1] <= steps[True][0] - 1


def test_switched_off_nothing_is_searched(monkeypatch: pytest.MonkeyPatch) -> None:
    """``REFINE_BRANCH`` False: the selection and the tree are left as they are."""
    monkeypatch.setattr(refine, "REFINE_BRANCH", False)
    heights = flat()
    p = planner(heights)
    maps = _maps(p, heights)
    tree = _slow_tree(p, maps, 12)
    v = int(tree.n - 1)
    n = tree.n
    selection = Selection("frontier", v, 1)
    assert p.refiner.refine(tree, maps, selection, None, lambda: selection) == selection
    assert tree.n == n and p.refiner.last.popped == 0
