"""The optimal planner's dense lattice: A* against an exhaustive search of the same lattice."""

from __future__ import annotations

import dataclasses
import math
from collections import deque

import numpy as np
import pytest

from stairkit.errors import PlannerError
from stairkit.planner.api import solve_problem
from stairkit.planner.checker import check_plan
from stairkit.planner.offline.optimal_dense import (
    NEUTRAL_STANCE,
    dense_bound_reference,
    dense_lattice,
    r2_double_reach,
    r2_reach,
    root_bound,
    run_dense,
)
from stairkit.planner.offline.optimal_dense_kernel import POS_QUANTUM, YAW_QUANTUM
from stairkit.planner.offline.optimal_dense_reference import (
    dense_edges,
    dense_search_reference,
    stance_key_reference,
)
from stairkit.planner.offline.optimal_heuristic import lower_bound_reference
from stairkit.planner.offline.presets import apply_catalogue
from tests.planner.maps import BOUNDS, FOOT, PARAMS, flat, problem, with_band

#: A small catalogue and R2 grid keep the exhaustive search short.
# The paper's body cylinder: the posts of these small maps are laid out against r_b (the
# robot file's body volume, 0.40 m ahead, blocks the post cases; the volume's optimal
# searches are tested on the hard worlds, tests/planner/test_optimal_hard.py).
SMALL = dataclasses.replace(
    apply_catalogue(PARAMS, {"x": [0.0, 0.16], "y": [0.2], "theta": [0.0, 0.4]}),
    body_ahead=0.0, body_behind=0.0)
CYLINDER = {"body_ahead": 0.0, "body_behind": 0.0}  # the problem's search keys too
GRID = (3, 2, 2)


def _post(heights: np.ndarray, rows: slice, cols: slice) -> np.ndarray:
    out = heights.copy()
    out[rows, cols] = 1.0  # far above the body cylinder's base
    return out


# maps of 3.0 x 2.4 m (the middle is calm: every swing free), start (1.0, 1.2) facing +x
CASES = {
    "flat": (flat(3.0, 2.4), (2.0, 1.2)),
    "step": (with_band(flat(3.0, 2.4), 1.3, 3.0, 0.1), (2.0, 1.2)),
    "turn": (flat(3.0, 2.4), (1.3, 1.9)),
    "post": (_post(flat(3.0, 2.4), slice(70, 73), slice(65, 68)), (1.7, 1.2)),
}


def _problem(name: str, **extra):
    heights, goal = CASES[name]
    pb = problem(heights, goal, radius=0.15, start_x=1.0, start_y=1.2,
                 extra={**CYLINDER, **extra})
    return dataclasses.replace(
        pb, params=dataclasses.replace(SMALL, extra={**SMALL.extra, **extra}),
        prim_right=np.ascontiguousarray(SMALL.primitives_right_support),
        prim_left=np.ascontiguousarray(SMALL.primitives_left_support))


def _explore(pb, lat, depth: int, first: bool = False):
    """Breadth-first over every stance within ``depth`` steps: {key: (swg, sup, foot, d)},
    the edges into each key, and the keys whose support is in the goal disc (``first``:
    stop at the first level holding one)."""
    gx, gy = pb.goal_center
    k0 = ("start",)
    nodes = {k0: (np.asarray(pb.start_swing, float), pb.start_support.copy(),
                  pb.support_foot, 0)}
    into: dict[tuple, list[tuple]] = {k0: []}
    frontier, goal = [k0], []
    for d in range(depth + 1):
        if first and goal:
            break
        nxt = []
        for u in frontier:
            swg, sup, foot, _ = nodes[u]
            if math.hypot(sup[0] - gx, sup[1] - gy) <= pb.goal_radius:
                goal.append(u)
                continue
            if d == depth:
                continue
            for cand, _, _ in dense_edges(lat, swg, sup, foot, root=u == k0):
                v = stance_key_reference(lat, cand, 1 - foot, sup, u == k0)
                if v not in nodes:
                    nodes[v] = (sup, cand, 1 - foot, d + 1)
                    into[v] = []
                    nxt.append(v)
                into[v].append(u)
        frontier = nxt
    return nodes, into, goal


def exhaustive_steps(pb, lat, depth: int = 12) -> int:
    """Fewest steps by breadth-first search over every stance of the lattice (-1: none)."""
    nodes, _, goal = _explore(pb, lat, depth, first=True)
    return min((nodes[k][3] for k in goal), default=-1)


@pytest.mark.parametrize("points", [False, True], ids=["blocks", "points"])
@pytest.mark.parametrize("name", sorted(CASES))
def test_dense_search_matches_exhaustive_search_on_small_worlds(name, points) -> None:
    pb = _problem(name)
    lat = dense_lattice(pb, GRID, points=points)
    best = run_dense(pb, lattice=lat)
    expected = exhaustive_steps(pb, lat)
    assert best.steps == expected
    steps, expansions, _ = dense_search_reference(pb, lat)
    assert (steps, expansions) == (best.steps, best.expansions)
    if expected >= 0:
        assert best.status == "found" and len(best.poses) == best.steps + 2
        for pose in best.poses[2:]:  # every footstep placed is on the grid
            assert abs(pose[0] / POS_QUANTUM - round(pose[0] / POS_QUANTUM)) < 1e-6
            assert abs(pose[3] / YAW_QUANTUM - round(pose[3] / YAW_QUANTUM)) < 1e-6


def _overestimates(stances, bound) -> list[tuple[int, int]]:
    bad = []
    for swg, sup, foot, left in stances:
        h = bound(swg, sup, foot)
        if h < 0 or h > left:
            bad.append((h, left))
    return bad


@pytest.mark.parametrize("points", [False, True], ids=["blocks", "points"])
@pytest.mark.parametrize("name", ["flat", "turn", "step"])
def test_every_stance_near_the_plans_is_bounded_admissibly(name, points) -> None:
    # The heuristic (the distance field with R2's reach and the dense stance field, on 4 cm
    # blocks or on the lattice's points) never exceeds the exact steps left from any stance
    # within the optimum + 1 steps of the start whose shortest plan lies in that part of
    # the lattice; one step more would be seen.
    pb = _problem(name)
    lat = dense_lattice(pb, GRID, points=points)
    best = run_dense(pb, lattice=lat)
    assert best.status == "found"
    depth = best.steps + 1
    nodes, into, goal = _explore(pb, lat, depth)
    left = dict.fromkeys(goal, 0)
    todo = deque(goal)
    while todo:
        v = todo.popleft()
        for u in into[v]:
            if u not in left:
                left[u] = left[v] + 1
                todo.append(u)
    known = [(None if k == ("start",) else nodes[k][0], nodes[k][1], nodes[k][2], n)
             for k, n in left.items() if nodes[k][3] + n <= depth]
    assert len(known) >= 20 and left[("start",)] == best.steps
    assert 0 <= root_bound(lat, pb) <= best.steps == best.lower_bound

    def bound(swg, sup, foot):
        return dense_bound_reference(lat, sup, foot, swg)

    def old(swg, sup, foot):
        return lower_bound_reference(lat.field, NEUTRAL_STANCE, sup, foot, swg)

    assert _overestimates(known, bound) == []
    # the dense stance field is tighter than the distance field somewhere near the plans
    assert any(bound(*s[:3]) > old(*s[:3]) for s in known)
    assert _overestimates(known, lambda swg, sup, foot: bound(swg, sup, foot) + 1)


def test_r2_reach_bounds_every_single_and_double_step() -> None:
    rng = np.random.default_rng(3)
    n = 20000
    dx = rng.uniform(-BOUNDS[0], BOUNDS[1], (2, n))
    lat = rng.uniform(BOUNDS[8] - BOUNDS[2], BOUNDS[8] + BOUNDS[3], (2, n))
    turn = rng.uniform(-BOUNDS[6], BOUNDS[7], n)
    one = np.hypot(dx[0], lat[0])
    two = np.hypot(dx[0] + np.cos(turn) * dx[1] - np.sin(turn) * lat[1],
                   -lat[0] + np.sin(turn) * dx[1] + np.cos(turn) * lat[1])
    assert one.max() <= r2_reach(BOUNDS) and two.max() <= r2_double_reach(BOUNDS)
    assert two.max() > 0.9 * r2_double_reach(BOUNDS)  # not loose (random: corners are rare)


def test_the_memory_bound_is_a_clear_stop_with_a_proven_bound() -> None:
    pb = _problem("post")
    best = run_dense(pb, lattice=dense_lattice(pb, GRID))
    bounded = run_dense(_problem("post", max_states=60), lattice=dense_lattice(pb, GRID))
    assert bounded.status == "memory" and "max_states" in bounded.reason
    assert best.status == "found" and 0 <= bounded.lower_bound <= best.steps


def test_closed_region_is_a_proof() -> None:
    heights = with_band(flat(3.0, 2.4), 1.3, 1.9, -np.inf)
    pb = problem(heights, (2.5, 1.2), radius=0.15, start_x=1.0, start_y=1.2)
    best = run_dense(pb, lattice=dense_lattice(pb, GRID))
    assert best.status == "unreachable" and best.poses is None and "proof" in best.reason


def test_optimal_lattice_key_picks_the_search() -> None:
    # the robot's whole catalogue: the catalogue lattice holds a plan here too
    heights, goal = CASES["step"]

    def full(**extra):
        return problem(heights, goal, radius=0.15, start_x=1.0, start_y=1.2, extra=extra)

    pb = full()
    dense = solve_problem(pb, planner="optimal")  # the default (planner23)
    named = solve_problem(full(optimal_lattice="dense"), planner="optimal")
    catalogue = solve_problem(full(optimal_lattice="catalogue"), planner="optimal")
    assert dense.success and catalogue.success and dense.n_steps <= catalogue.n_steps
    poses = np.asarray(dense.plan.poses())
    assert np.array_equal(poses, np.asarray(named.plan.poses()))
    assert poses.shape != np.asarray(catalogue.plan.poses()).shape or not np.allclose(
        poses, np.asarray(catalogue.plan.poses()))
    report = check_plan(dense.plan, (pb.heights, pb.origin, pb.resolution), PARAMS,
                        pb.goal_center, pb.goal_radius, FOOT)
    assert report.ok, report.message
    with pytest.raises(PlannerError, match="optimal_lattice"):
        solve_problem(full(optimal_lattice="grid"), planner="optimal")


def test_the_landing_cache_returns_the_snapped_landing_bit_for_bit() -> None:
    from stairkit.planner.offline.dense_cache import (
        UNKNOWN,
        allocate_cache,
        store_landing,
        stored_landing,
        support_row,
    )
    from stairkit.planner.offline.optimal_dense_kernel import dense_successor

    pb = _problem("step")
    lat = dense_lattice(pb, GRID)
    cache = allocate_cache(lat.prim_right.shape[0], POS_QUANTUM, YAW_QUANTUM, slots=1)
    rng = np.random.default_rng(5)
    held = 0
    for _ in range(300):
        sup = np.array([round(rng.uniform(0.5, 2.5) / POS_QUANTUM) * POS_QUANTUM,
                        round(rng.uniform(0.5, 1.9) / POS_QUANTUM) * POS_QUANTUM, 0.0,
                        round(rng.uniform(-3.0, 3.0) / YAW_QUANTUM) * YAW_QUANTUM])
        sup[2] = pb.heights[int(sup[1] / 0.02), int(sup[0] / 0.02)]
        foot = int(rng.integers(2))
        row = support_row(cache, sup, foot)  # one slot: every new support empties it
        assert (cache.status[row] == UNKNOWN).all()
        prims = lat.prim_right if foot == 1 else lat.prim_left
        for k in range(prims.shape[0]):
            ok, _, x, y, z, yaw = dense_successor(lat.terrain, lat.search, sup, foot, prims[k])
            store_landing(cache, row, k, ok, x, y, yaw)
            got = stored_landing(cache, row, k, lat.terrain)
            assert got[0] == ok
            if ok:
                held += 1
                assert got[1:] == (x, y, z, yaw)  # bit for bit
    assert held > 1000
