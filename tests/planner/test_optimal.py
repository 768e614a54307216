"""The optimal planner against an exhaustive breadth-first search of the same lattice."""

from __future__ import annotations

import dataclasses
import math
from collections import deque

import numpy as np
import pytest

from stairkit.errors import PlannerError
from stairkit.planner.api import solve_problem
from stairkit.planner.checker import check_plan
from stairkit.planner.kernels.distance_field import (
    footable_cells,
    footable_cells_reference,
    hop_bfs,
    hop_bfs_reference,
    hop_offsets,
)
from stairkit.planner.kernels.fine_double import NO_DOUBLE
from stairkit.planner.kernels.fine_field import NO_FINE
from stairkit.planner.kernels.requirements import apply_primitive, r1_footstep_ok_reference
from stairkit.planner.offline.optimal import heuristic_reference, problem_field, run_optimal
from stairkit.planner.offline.optimal_heuristic import build_bounds, lower_bound, problem_guides
from stairkit.planner.offline.optimal_kernel import (
    COARSE_EXPANSIONS,
    DOUBLE_EXPANSIONS,
    ROOT_PRIM,
    state_key,
)
from stairkit.planner.offline.optimal_reference import search_reference
from stairkit.planner.offline.presets import apply_catalogue
from stairkit.planner.problem import build_problem
from tests.planner.maps import FOOT, PARAMS, RES, flat, problem, with_band

#: A small catalogue keeps the exhaustive search short.
# The paper's body cylinder: the posts of these small maps are laid out against r_b (the
# robot file's body volume, 0.40 m ahead, blocks the post cases; the volume's optimal
# searches are tested on the hard worlds, tests/planner/test_optimal_hard.py).
SMALL = dataclasses.replace(
    apply_catalogue(PARAMS, {"x": [0.0, 0.16], "y": [0.2], "theta": [0.0, 0.4]}),
    body_ahead=0.0, body_behind=0.0)


def _small_problem(heights: np.ndarray, goal: tuple[float, float], **kw):
    pb = problem(heights, goal, **kw)
    return dataclasses.replace(
        pb, params=SMALL,
        prim_right=np.ascontiguousarray(SMALL.primitives_right_support),
        prim_left=np.ascontiguousarray(SMALL.primitives_left_support))


def exhaustive_steps(pb, max_states: int = 200_000) -> int:
    """Fewest steps by breadth-first search over every stance of the lattice (-1: none)."""
    from stairkit.planner.offline.optimal_reference import step_ok_reference

    x0, y0 = pb.origin
    hl, hw = pb.half_footprint
    gx, gy = pb.goal_center
    start = (None, pb.start_support.copy(), pb.support_foot, ROOT_PRIM, 0)
    seen = {int(state_key(*pb.start_support[[0, 1, 3]], pb.support_foot, ROOT_PRIM))}
    todo = deque([start])
    while todo and len(seen) < max_states:
        swg, sup, foot, _, depth = todo.popleft()
        if math.hypot(sup[0] - gx, sup[1] - gy) <= pb.goal_radius:
            return depth
        swg = pb.start_swing if swg is None else swg
        prims = pb.prim_right if foot == 1 else pb.prim_left
        for p, (dx, dy, dth) in enumerate(prims):
            cand = np.array(apply_primitive(pb.heights, x0, y0, pb.resolution, sup[0], sup[1],
                                            sup[3], dx, dy, dth))
            key = int(state_key(cand[0], cand[1], cand[3], 1 - foot, p))
            if key in seen:
                continue
            if not r1_footstep_ok_reference(pb.heights, x0, y0, pb.resolution, *cand, hl, hw):
                continue
            if not step_ok_reference(pb, swg, sup, foot, cand, pb.r2_bounds):
                continue
            seen.add(key)
            todo.append((sup, cand, 1 - foot, p, depth + 1))
    return -1


def _with_post(heights: np.ndarray, rows: slice, cols: slice) -> np.ndarray:
    out = heights.copy()
    out[rows, cols] = 1.0  # a post far above the body cylinder's base
    return out


CASES = {
    "flat": (flat(1.6, 1.2), (1.0, 0.6), 0.4),
    "step": (with_band(flat(1.6, 1.2), 0.7, 1.6, 0.1), (1.1, 0.6), 0.4),
    "gap": (with_band(flat(1.6, 1.2), 0.7, 0.8, -np.inf), (1.1, 0.6), 0.4),
    # the goal is ahead and to the left: the plan turns (the stance field's headings)
    "turn": (flat(1.0, 1.2), (0.55, 0.95), 0.4),
    # tall posts beside and across the straight route: the body cylinder keeps the
    # midpoints 0.25 m off them (the stance field's body rule, kernels/body_field.py,
    # changes the field here; across the route it proves the goal unreachable)
    "post": (_with_post(flat(1.6, 1.2), slice(38, 60), slice(35, 40)), (1.1, 0.6), 0.4),
    "post_across": (_with_post(flat(1.6, 1.2), slice(36, 60), slice(30, 45)), (1.1, 0.6),
                    0.4),
}


@pytest.mark.parametrize(("coarse", "double"), [(0, 0), (3, 3), (0, 4),
                                               (COARSE_EXPANSIONS, DOUBLE_EXPANSIONS)])
@pytest.mark.parametrize("name", sorted(CASES))
def test_optimal_matches_exhaustive_search_on_small_worlds(name, coarse, double) -> None:
    # coarse, double: expansions before the fine field and its double steps are built and
    # the queue re-keyed with each (0: from the start; 3, 4: mid-search; the defaults:
    # these small searches end before)
    heights, goal, start_x = CASES[name]
    pb = _small_problem(heights, goal, start_x=start_x, start_y=0.6, radius=0.15)
    best = run_optimal(pb, coarse=coarse, double=double)
    expected = exhaustive_steps(pb)
    assert best.steps == expected
    field = problem_field(pb)
    stance, cuts = problem_guides(pb, field)
    twin_steps, twin_expansions = search_reference(pb, field, stance, cuts, coarse=coarse,
                                                   double_at=double)
    assert (twin_steps, twin_expansions) == (best.steps, best.expansions)
    if expected >= 0:
        assert best.status == "found" and len(best.poses) == best.steps + 2


def test_optimal_plan_passes_the_checker_and_is_no_longer_than_weighted_astar() -> None:
    # (RRT* may beat it: choose-parent and rewire join stances by any R2-feasible step,
    # not only catalogue steps, so its plans leave the lattice; docs/planner.md.)
    heights = with_band(flat(2.0, 1.6), 1.0, 2.0, 0.1)
    pb = problem(heights, (1.6, 0.8), start_y=0.8)
    outcome = solve_problem(pb, planner="optimal")
    assert outcome.success and outcome.plan.planner["name"] == "optimal"
    report = check_plan(outcome.plan, (heights, (0.0, 0.0), 0.02), PARAMS, pb.goal_center,
                        pb.goal_radius, FOOT)
    assert report.ok, report.message
    astar = solve_problem(pb, planner="astar", iterations=5000)
    assert astar.success and outcome.n_steps <= astar.n_steps


def test_a_stopped_search_proves_a_lower_bound_between_the_start_bound_and_the_optimum() -> None:
    # A 0.30 m ridge 0.15 m high across the way (a tread to step over): the fields bound
    # 8 steps at the start, the lattice needs 11 (on a plain step up the fine field's bound
    # is the optimum, and no bound can rise).
    heights = with_band(flat(2.4, 1.6), 1.0, 1.3, 0.15)
    pb = problem(heights, (2.0, 0.8), start_y=0.8)
    best = run_optimal(pb, coarse=0)  # the fine field from the start: h0 is its bound
    assert best.status == "found" and best.lower_bound == best.steps
    bounds = []
    for n in (1, best.expansions // 4, best.expansions // 2, best.expansions - 1):
        part = run_optimal(pb, expansions=n, coarse=0)
        assert part.status == "stopped" and f"at least {part.lower_bound} steps" in part.reason
        assert best.h0 == part.h0 <= part.lower_bound <= best.steps
        bounds.append(part.lower_bound)
    assert bounds == sorted(bounds) and bounds[-1] > best.h0  # it rises as the search goes


def test_weighted_search_is_bounded_suboptimal_and_says_so() -> None:
    # optimal_weight w > 1: weighted A* on the same lattice; its plan has at most w times
    # the fewest steps, is checked like any plan and is recorded as such, apart from w = 1.
    heights = with_band(flat(3.0, 1.6), 1.2, 3.0, 0.1)
    pb = problem(heights, (2.6, 0.8), start_y=0.8)
    best = run_optimal(pb)
    assert best.status == "found" and best.weight == 1.0
    for w in (1.5, 2.0, 3.0):
        weighted = problem(heights, (2.6, 0.8), start_y=0.8, extra={"optimal_weight": w})
        found = run_optimal(weighted)
        assert found.status == "found" and found.weight == w
        assert best.steps <= found.steps <= w * best.steps
        assert found.h0 <= found.lower_bound <= best.steps
        outcome = solve_problem(weighted, planner="optimal")
        assert outcome.plan.planner["optimal_weight"] == w
        report = check_plan(outcome.plan, (heights, (0.0, 0.0), 0.02), PARAMS,
                            weighted.goal_center, weighted.goal_radius, FOOT)
        assert report.ok, report.message
    assert solve_problem(pb, planner="optimal").plan.planner["optimal_weight"] == 1.0
    with pytest.raises(PlannerError, match="optimal_weight"):
        run_optimal(problem(heights, (2.6, 0.8), start_y=0.8, extra={"optimal_weight": 0.5}))


def test_closed_region_is_proved_to_hold_no_plan() -> None:
    # The goal pad is cut off by a 0.6 m wide hole: no step crosses it.
    heights = with_band(flat(3.0, 2.0), 1.2, 1.8, -np.inf)
    pb = problem(heights, (2.5, 1.0))
    best = run_optimal(pb)
    assert best.status == "unreachable" and best.poses is None
    outcome = solve_problem(pb, planner="rrtstar", iterations=5000)
    assert not outcome.success and outcome.iterations == 0
    assert "proof by the distance field" in outcome.reason and "closest stance" in outcome.reason


def _fenced(height: float) -> np.ndarray:
    """A ring of one-cell posts of ``height``, 0.30 m apart, around the start."""
    heights = flat(2.0, 2.0)
    for k in range(0, 61, 15):
        for a, b in ((20, 20 + k), (80, 20 + k), (20 + k, 20), (20 + k, 80)):
            heights[a, b] = height
    return heights


def _fenced_problem(height: float):
    pb = _small_problem(_fenced(height), (1.9, 1.0), start_x=1.0)
    # Without turning primitives the stances inside the ring are few enough to exhaust.
    return dataclasses.replace(pb, prim_right=pb.prim_right[pb.prim_right[:, 2] == 0],
                               prim_left=pb.prim_left[pb.prim_left[:, 2] == 0])


def _walled_problem():
    """A ring of one-cell walls 0.27 m high around the start, and a catalogue without turns
    whose 0.32 m step crosses its far side (R2's dx_plus widened to 0.4 m)."""
    heights = flat(2.0, 2.0)
    heights[20:81, 20] = heights[20:81, 73] = 0.27
    heights[20, 20:74] = heights[80, 20:74] = 0.27
    params = apply_catalogue(dataclasses.replace(PARAMS, dx_plus=0.4),
                             {"x": [0.0, 0.16, 0.32], "y": [0.2], "theta": [0.0]})
    return build_problem(heights, (0.0, 0.0), RES, None, (1.0, 1.125, 0.0, 0.0),
                         (1.0, 0.875, 0.0, 0.0), "right", (1.9, 1.0), 0.15, params, FOOT,
                         "steps")


def test_exhausted_lattice_is_a_proof_and_the_memory_bound_a_clear_stop() -> None:
    # Walls of 0.27 m, below the body cylinder's base (0.3 m) and above the highest swing
    # apex (0.24 m): a sole fits on each side of the far wall and the 0.32 m step joins
    # them, so the fields (which leave the swing out) reach the goal; the lattice does not.
    pb = _walled_problem()
    best = run_optimal(pb)
    assert best.h0 > 0 and best.status == "no-plan" and "holds no plan" in best.reason
    assert best.rejects["swing"] > 0 and best.expansions > 0
    bounded = run_optimal(dataclasses.replace(
        pb, params=dataclasses.replace(pb.params, extra={**pb.params.extra, "max_states": 5})))
    assert bounded.status == "memory" and "max_states" in bounded.reason


def test_the_fine_field_sees_that_no_sole_passes_between_the_posts() -> None:
    # Posts of 0.27 m 0.30 m apart, and a catalogue without turns: the feet keep their
    # lateral positions, and no sole there passes between two posts. The 4 cm stance field
    # lets footsteps slide sideways in their blocks and cross; the fine field (1 cm cells,
    # exact footing) proves the goal unreachable before any expansion; searched with the
    # coarse bounds first, the proof comes when the fine field is built (after 5
    # expansions), or from the exhaustion of the 10 stances inside the ring (default).
    best = run_optimal(_fenced_problem(0.27), coarse=0)
    assert best.status == "unreachable" and best.expansions == 0
    later = run_optimal(_fenced_problem(0.27), coarse=5)
    assert later.status == "unreachable" and later.expansions == 5 and later.h0 == -1
    default = run_optimal(_fenced_problem(0.27))
    assert default.status == "no-plan" and default.expansions == 10
    field = problem_field(_fenced_problem(0.27))
    stance, _ = problem_guides(_fenced_problem(0.27), field)
    pb = _fenced_problem(0.27)
    s0 = pb.start_support
    assert heuristic_reference(field, stance, s0, pb.support_foot, None) > 0
    assert best.fine.dist[pb.support_foot, 0].max() >= 0  # reached near the goal only


def test_the_stance_field_sees_a_fence_the_body_cylinder_cannot_pass() -> None:
    # 1 m posts: the body cylinder (0.5 m wide) does not pass between them; the stance
    # field's body rule proves it before any expansion (kernels/body_field.py), where the
    # lattice used to be exhausted (with body-cylinder rejections).
    best = run_optimal(_fenced_problem(1.0))
    assert best.status == "unreachable" and best.expansions == 0
    assert "stance field" in best.reason


def test_distance_field_kernels_match_their_twins() -> None:
    rng = np.random.default_rng(1)
    heights = np.round(rng.random((30, 40)) * 2).astype(np.float32) * 0.1
    heights[rng.random((30, 40)) < 0.05] = -np.inf
    heights[5:25, 5:30] = 0.0
    assert np.array_equal(footable_cells(heights, 0.02, 0.075),
                          footable_cells_reference(heights, 0.02, 0.075))
    walk = rng.random((20, 25)) < 0.7
    z = np.round(rng.random((20, 25)) * 3) * 0.1
    seeds = np.zeros_like(walk)
    seeds[10, 12] = True
    off = hop_offsets(0.04, 0.2)
    for backwards in (True, False):
        assert np.array_equal(hop_bfs(walk, z, z, seeds, off, 0.16, 0.16, backwards),
                              hop_bfs_reference(walk, z, z, seeds, off, 0.16, 0.16,
                                                backwards))


@pytest.mark.parametrize("goal", [(1.6, 0.8), (0.3, 1.35)])
def test_heuristic_never_exceeds_the_optimal_steps_along_the_plan(goal) -> None:
    heights = with_band(flat(2.0, 1.6), 1.0, 2.0, 0.1)
    pb = problem(heights, goal, start_x=0.6, start_y=0.8)
    best = run_optimal(pb)
    assert best.status == "found"
    field, stance, fine, double = best.field, best.stance, best.fine, best.double
    bounds = build_bounds(field, stance, fine, double)
    poses = best.poses
    foot = pb.support_foot
    for k in range(1, len(poses)):
        left = best.steps - (k - 1)
        sup, swg = poses[k], poses[k - 1]
        h = heuristic_reference(field, stance, sup, foot, None if k == 1 else swg, fine,
                                double)
        assert 0 <= h <= left
        assert h == lower_bound(bounds, sup[0], sup[1], sup[3], foot, swg[0], swg[1], swg[3],
                                k > 1)
        foot = 1 - foot


def lattice_distances(pb, depth: int) -> list[tuple[object, np.ndarray, int, int, int]]:
    """Every stance of the lattice within ``depth`` steps of the start, with its exact steps
    to the goal: (swing or None, support, foot, depth, steps left or -1).

    Breadth-first over every primitive (keys as in :func:`exhaustive_steps`, the first
    stance of a key its representative), then backwards from the stances in the goal disc
    over the edges found. Steps left are exact where depth + steps left <= ``depth`` (the
    whole shortest path then lies in the enumerated part); -1 elsewhere (not known).
    """
    from stairkit.planner.offline.optimal_reference import step_ok_reference

    x0, y0 = pb.origin
    hl, hw = pb.half_footprint
    gx, gy = pb.goal_center
    k0 = int(state_key(*pb.start_support[[0, 1, 3]], pb.support_foot, ROOT_PRIM))
    nodes = {k0: (None, pb.start_support.copy(), pb.support_foot, 0)}
    into: dict[int, list[int]] = {k0: []}
    frontier, goal = [k0], []
    for d in range(depth + 1):
        nxt = []
        for u in frontier:
            swg, sup, foot, _ = nodes[u]
            if math.hypot(sup[0] - gx, sup[1] - gy) <= pb.goal_radius:
                goal.append(u)  # a plan ends there
                continue
            if d == depth:
                continue
            swg = pb.start_swing if swg is None else swg
            prims = pb.prim_right if foot == 1 else pb.prim_left
            for p, (dx, dy, dth) in enumerate(prims):
                cand = np.array(apply_primitive(pb.heights, x0, y0, pb.resolution, sup[0],
                                                sup[1], sup[3], dx, dy, dth))
                if not r1_footstep_ok_reference(pb.heights, x0, y0, pb.resolution, *cand,
                                                hl, hw):
                    continue
                if not step_ok_reference(pb, swg, sup, foot, cand, pb.r2_bounds):
                    continue
                v = int(state_key(cand[0], cand[1], cand[3], 1 - foot, p))
                if v not in nodes:
                    nodes[v] = (sup, cand, 1 - foot, d + 1)
                    into[v] = []
                    nxt.append(v)
                into[v].append(u)
        frontier = nxt
    left = dict.fromkeys(goal, 0)
    todo = deque(goal)
    while todo:
        v = todo.popleft()
        for u in into[v]:
            if u not in left:
                left[u] = left[v] + 1
                todo.append(u)
    out = []
    for k, (swg, sup, foot, d) in nodes.items():
        n = left.get(k, -1)
        out.append((swg, sup, foot, d, n if 0 <= n and d + n <= depth else -1))
    return out


def _overestimates(stances, bound) -> list[tuple[int, int]]:
    """(bound, exact steps left) of every stance whose bound exceeds its exact steps left
    or claims the goal unreachable from it."""
    bad = []
    for swg, sup, foot, _, left in stances:
        if left < 0:
            continue
        h = bound(swg, sup, foot)
        if h < 0 or h > left:
            bad.append((h, left))
    return bad


@pytest.mark.parametrize("name", ["flat", "turn", "post"])
def test_every_stance_near_the_plans_is_bounded_admissibly(name) -> None:
    # The heuristic with all its terms (the fine field and its double steps too) never
    # exceeds the exact steps left from any stance of the lattice whose shortest plan lies
    # within the optimum + 2 steps of the start (hundreds of stances, not only those along
    # one plan), nor calls such a stance cut off; an overestimate of one step would be seen,
    # and so would a double-step field one double step too high.
    heights, goal, start_x = CASES[name]
    pb = _small_problem(heights, goal, start_x=start_x, start_y=0.6, radius=0.15)
    best = run_optimal(pb, coarse=0, double=0)
    assert best.status == "found" and best.double is not NO_DOUBLE
    stances = lattice_distances(pb, best.steps + 2)
    known = [s for s in stances if s[4] >= 0]
    assert len(known) >= 20 and stances[0][4] == best.steps  # the start's: the optimum

    def bound(swg, sup, foot, double=best.double):
        return heuristic_reference(best.field, best.stance, sup, foot, swg, best.fine, double)

    assert _overestimates(stances, bound) == []
    assert _overestimates(stances, lambda swg, sup, foot: bound(swg, sup, foot) + 1)
    raised = best.double._replace(dist=np.where(best.double.dist > 0, best.double.dist + 1,
                                                best.double.dist).astype(np.int16))
    assert _overestimates(stances, lambda swg, sup, foot: bound(swg, sup, foot, raised))
    bounds = build_bounds(best.field, best.stance, best.fine, best.double)
    for swg, sup, foot, _, _ in known:
        w = sup if swg is None else swg
        assert bound(swg, sup, foot) == lower_bound(bounds, sup[0], sup[1], sup[3], foot,
                                                    w[0], w[1], w[3], swg is not None)


@pytest.mark.parametrize("fits", [True, False])
def test_under_a_wall_budget_the_fine_field_is_built_only_if_expected_to_fit(monkeypatch,
                                                                              fits) -> None:
    # (No clock in the assertion: fine_fits is replaced by a fixed answer.) When the build
    # is not expected to end within the budget, the search goes on with the coarse bounds
    # and still returns the optimum; --iterations runs build it regardless.
    import stairkit.planner.offline.optimal as optimal

    assert optimal.fine_fits(3.1, 1.0) and not optimal.fine_fits(2.9, 1.0)
    heights, goal, start_x = CASES["turn"]
    pb = _small_problem(heights, goal, start_x=start_x, start_y=0.6, radius=0.15)
    exact = run_optimal(pb, coarse=0)
    monkeypatch.setattr(optimal, "fine_fits", lambda left, guides: fits)
    timed = run_optimal(pb, budget=1e6, coarse=1, double=1)
    assert timed.steps == exact.steps and timed.status == "found"
    assert (timed.fine is not NO_FINE) == fits
    assert timed.double is NO_DOUBLE  # never under a wall budget (docs/planner.md)
    counted = run_optimal(pb, expansions=10**6, coarse=1, double=1)
    assert counted.steps == exact.steps and counted.fine is not NO_FINE
    assert counted.double is not NO_DOUBLE
