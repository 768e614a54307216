"""The stance search seed: R2-dense steps solve treads the lattice misses; kernel == twin."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from stairkit.errors import PlannerError
from stairkit.planner.checker import check_plan
from stairkit.planner.kernels.dense_field import NO_DENSE_FIELD, dense_field_hops
from stairkit.planner.kernels.requirements import r2_stance_ok
from stairkit.planner.offline.rrtstar import new_tree, run_rrtstar, search_inputs
from stairkit.planner.offline.seed_dense import seed_dense
from stairkit.planner.offline.seeding import (
    SEED_REFINE_WEIGHT,
    _stance_inputs,
    anytime_seed,
    lattice_seed,
    seed_fields,
    seed_search,
    seed_tree,
    stance_seed,
)
from stairkit.planner.offline.stance_search import (
    FOUND,
    FULL,
    S_STATES,
    S_STATUS,
    allocate_stances,
    dense_primitives,
    dense_steps,
    grow_stances,
    search_chain,
    stance_search,
    stance_search_reference,
)
from stairkit.planner.outcome import build_plan
from tests.planner.maps import BOUNDS, FOOT, flat, problem, staircase

#: 3.6 x 2 m floor, four steps of 0.15 m rises and 0.30 m treads from x = 1.2 (building
#: stairs: the catalogue's 0.20 m forward step is shorter than a tread), a landing.
TREADS = staircase(3.6, 2.0, 1.2, 0.3)
GOAL = (3.2, 1.0)


def _check(pb, found) -> None:
    plan = build_plan(pb, found.poses, 1 - pb.support_foot, found.apexes, (0.6, 0.4, 1.0),
                      {}, {"success": True})
    report = check_plan(plan, (pb.heights, pb.origin, pb.resolution), pb.params, GOAL, 0.3,
                        FOOT)
    assert report.ok, report.message


def test_every_dense_step_satisfies_r2_and_the_catalogue_comes_first() -> None:
    sup = np.array([1.0, 1.0, 0.0, 0.3])
    pb = problem(TREADS, GOAL)
    for right, catalogue in ((True, pb.prim_right), (False, pb.prim_left)):
        rows = dense_primitives(catalogue, BOUNDS, right)
        assert rows.shape[0] == catalogue.shape[0] + 75
        np.testing.assert_array_equal(rows[:catalogue.shape[0]], catalogue)
        grid = rows[catalogue.shape[0]:]
        assert np.ptp(grid[:, 0]) > 0.3 and np.ptp(grid[:, 2]) > 0.79  # all of R2
        for dx, dy, dt in grid:
            c, s = np.cos(sup[3]), np.sin(sup[3])
            x, y = sup[0] + c * dx - s * dy, sup[1] + s * dx + c * dy
            # the swing foot lands from a right support (foot 1) or a left one (foot 0)
            assert r2_stance_ok(1 if right else 0, *sup, x, y, 0.0, sup[3] + dt, BOUNDS)


def test_the_stance_search_climbs_treads_the_lattice_misses_and_its_plan_passes_check() -> None:
    pb = problem(TREADS, GOAL)
    assert seed_search(pb) == "stances"
    assert lattice_seed(pb, None, 3000, 3.0).poses is None  # the catalogue's lattice: none
    found = stance_seed(pb, None, 3000, 3.0)
    assert found.poses is not None and found.steps == len(found.poses) - 2
    assert max(p[2] for p in found.poses) == pytest.approx(0.6)
    terrain, search = search_inputs(pb)
    tree = new_tree(pb)  # every footstep passes the loop's R1-R3 tests
    assert seed_tree(tree, terrain, search, found.poses) == found.steps
    # the same search again: the same plan (nothing random)
    again = stance_seed(pb, None, 3000, 3.0)
    np.testing.assert_array_equal(np.asarray(found.poses), np.asarray(again.poses))


@pytest.mark.parametrize("with_dense", [False, True], ids=["stance_field", "dense_field"])
def test_the_compiled_search_and_its_twin_find_the_same_plan(with_dense: bool) -> None:
    pb = problem(TREADS, GOAL)
    fields = seed_fields(pb)
    dense = seed_dense(pb) if with_dense else NO_DENSE_FIELD
    terrain, search, right, left = _stance_inputs(pb)
    arr = allocate_stances(40000, pb.start_swing, pb.start_support, pb.support_foot)
    ran = 0
    while arr.counts[S_STATUS] == 0 and ran < 3000:  # in chunks: the search resumes
        ran += stance_search(7, terrain, search, right, left, fields.bounds, dense, 3.0, arr)
    assert arr.counts[S_STATUS] == FOUND
    twin, done = stance_search_reference(3000, terrain, search, right, left, fields.bounds,
                                         dense, 3.0, pb.start_swing, pb.start_support,
                                         pb.support_foot)
    assert twin is not None and done == ran
    np.testing.assert_array_equal(np.asarray(search_chain(arr)), np.asarray(twin))


def test_a_full_search_grows_and_resumes_exactly_like_the_twin() -> None:
    pb = problem(TREADS, GOAL)
    fields = seed_fields(pb)
    dense = seed_dense(pb)
    terrain, search, right, left = _stance_inputs(pb)
    arr = allocate_stances(right.shape[0] + 8, pb.start_swing, pb.start_support,
                           pb.support_foot)
    ran, grown = 0, 0
    while arr.counts[S_STATUS] in (0, FULL) and ran < 3000:
        if arr.counts[S_STATUS] == FULL:  # checked before a pop: nothing half-expanded
            assert arr.counts[S_STATES] + right.shape[0] > arr.sup.shape[0]
            arr, grown = grow_stances(arr, 2 * arr.sup.shape[0]), grown + 1
        ran += stance_search(50, terrain, search, right, left, fields.bounds, dense, 3.0,
                             arr)
    assert grown >= 4 and arr.counts[S_STATUS] == FOUND
    twin, done = stance_search_reference(3000, terrain, search, right, left, fields.bounds,
                                         dense, 3.0, pb.start_swing, pb.start_support,
                                         pb.support_foot)
    assert twin is not None and done == ran
    np.testing.assert_array_equal(np.asarray(search_chain(arr)), np.asarray(twin))


def _inserted_steps(stats: dict[str, float]) -> float:
    """Steps of the plan a seeded run inserts: the tube's when shorter, else the seed's."""
    return stats["tube_steps"] if stats.get("tube_steps", -1) >= 0 else stats["seed_steps"]


def test_a_small_iterations_run_gets_its_seed() -> None:
    # 300 iterations: at most 210 expansions; on open ground an expansion adds about 90
    # states, more than the arrays first hold (before they grew, the search stopped full
    # after about 24 expansions and this run, like ``plan maze --iterations 500``, had none)
    pb = problem(flat(7.0, 2.0), (6.5, 1.0))
    found = run_rrtstar(pb, iterations=300, seed=0)
    assert found.success and found.stats["seed_steps"] > 0
    assert 24 < found.stats["seed_expansions"] <= 210
    assert found.stats["seed_inserted"] == _inserted_steps(found.stats)


def test_an_iterations_run_is_seeded_by_the_stance_search_and_the_lattice_on_request() -> None:
    pb = problem(TREADS, GOAL)
    found = run_rrtstar(pb, iterations=6000, seed=0)
    assert found.success and found.stats["seed_steps"] > 0
    assert found.stats["seed_inserted"] == _inserted_steps(found.stats)
    assert len(found.apexes) <= found.stats["seed_inserted"] <= found.stats["seed_steps"]
    _check(pb, found)
    lattice = run_rrtstar(problem(TREADS, GOAL, extra={"seed_search": "lattice"}),
                          iterations=600, seed=0)
    assert lattice.stats["seed_steps"] == -1  # the lattice holds no plan within its share
    with pytest.raises(PlannerError, match="seed_search"):
        seed_search(problem(TREADS, GOAL, extra={"seed_search": "grid"}))


def _around(dense, x: float, y: float, yaw: float, foot: int) -> int:
    """Twin of ``dense_steps``: the least bound reached of the 8 lattice poses around."""
    q, a, n = 0.02, 0.1, dense.dist.shape[1]  # the yaw points -3.1 .. 3.1 (0.1 rad)
    ka = math.floor(yaw / a) + dense.offset
    found = [dense_field_hops(dense, px, py, ((k % n) - dense.offset) * a, foot)
             for px in (math.floor(x / q) * q, (math.floor(x / q) + 1) * q)
             for py in (math.floor(y / q) * q, (math.floor(y / q) + 1) * q)
             for k in (ka, ka + 1)]
    return min([v for v in found if v >= 0], default=0)


def test_the_dense_bound_reads_the_lattice_poses_around_a_stance() -> None:
    # the dense field is kept at the lattice's points (2 cm, 0.1 rad); a stance of the
    # search has any pose: it takes the least bound of the 8 lattice poses around it
    pb = problem(TREADS, GOAL)
    dense = seed_dense(pb)
    rng = np.random.default_rng(0)
    reached = 0
    for _ in range(400):
        x, y = rng.uniform(0.3, 3.3), rng.uniform(0.3, 1.7)
        yaw, foot = rng.uniform(-0.6, 0.6), int(rng.integers(2))
        v = dense_steps(dense, x, y, yaw, foot)
        assert v == _around(dense, x, y, yaw, foot)
        reached += v > 0
    assert reached > 200
    # the first tread, turned by 1 rad: footing at 2 of its 15 points (none facing ahead)
    on_tread = [dense_field_hops(dense, 1.2 + 0.02 * j, 0.9, 1.0, 0) for j in range(15)]
    assert sum(v > 0 for v in on_tread) == 2 and on_tread.count(-1) == 13
    j = on_tread.index(max(on_tread))
    assert dense_steps(dense, 1.2 + 0.02 * j - 0.015, 0.9, 1.0, 0) == on_tread[j]
    # 3.13 rad lies between the points 3.1 and -3.1 (the grid wraps)
    assert dense_steps(dense, 0.81, 0.91, np.pi - 0.01, 0) == _around(dense, 0.81, 0.91,
                                                                       np.pi - 0.01, 0) > 0
    assert dense_steps(NO_DENSE_FIELD, 0.8, 0.9, 0.0, 0) == 0  # no field: no bound
    assert dense_steps(dense, -1.0, 0.9, 0.0, 0) == 0  # off the map: no bound, no pruning


def test_a_slow_search_builds_the_dense_field_and_starts_again_with_it(monkeypatch) -> None:
    from stairkit.planner.offline import seed_dense as rules

    pb = problem(TREADS, GOAL)
    fast = stance_seed(pb, None, 3000, 6.0)  # 949 expansions: below SEED_DENSE_AFTER
    assert fast.poses is not None and fast.expansions < rules.SEED_DENSE_AFTER
    assert rules.held_dense(pb) is None and fast.field_s == 0.0
    monkeypatch.setattr(rules, "SEED_DENSE_AFTER", 20)
    pb = problem(TREADS, GOAL)
    slow = stance_seed(pb, None, 3000, 6.0)
    dense = rules.held_dense(pb)
    assert dense is not None and slow.field_s > 0.0  # built after 20 expansions, timed
    assert slow.poses is not None and slow.steps < fast.steps  # 19 steps against 24
    # from the root again with the field: the twin's search with it, after the 20
    terrain, search, right, left = _stance_inputs(pb)
    bounds = seed_fields(pb).bounds
    restarted, done = stance_search_reference(3000, terrain, search, right, left, bounds,
                                              dense, 6.0, pb.start_swing, pb.start_support,
                                              pb.support_foot)
    assert slow.expansions == 20 + done
    np.testing.assert_array_equal(np.asarray(slow.poses), np.asarray(restarted))
    pb = problem(TREADS, GOAL)
    again = stance_seed(pb, None, 3000, 6.0)
    np.testing.assert_array_equal(np.asarray(slow.poses), np.asarray(again.poses))
    assert again.expansions == slow.expansions  # deterministic, the restart included
    # a search of the held field's problem (the w = 2 search's) reads it from its start
    held = stance_seed(pb, None, 3000, 6.0)
    assert held.steps == slow.steps and held.expansions == slow.expansions - 20
    assert held.field_s == 0.0
    plain = stance_seed(pb, None, 3000, 6.0, dense=False)  # held, but not read
    assert plain.steps == fast.steps and plain.expansions == fast.expansions
    # the refining (w = 2) search of anytime_seed reads the stance field only
    seed, stats = anytime_seed(pb, None, 3000, 6.0)
    second = stance_seed(pb, None, 3000 - held.expansions, SEED_REFINE_WEIGHT, dense=False)
    assert stats["seed_first_steps"] == held.steps
    assert (stats["refine_steps"], stats["refine_expansions"]) == (second.steps,
                                                                    second.expansions)
    assert seed.steps == min(held.steps, second.steps if second.steps > 0 else held.steps)
    # rrt23's re-keyed queue (off): the 20 expansions kept, twin re-keyed by heapq at 20
    monkeypatch.setattr(rules, "SEED_DENSE_REQUEUE", True)
    kept = stance_seed(problem(TREADS, GOAL), None, 3000, 6.0)
    twin, done = stance_search_reference(3000, terrain, search, right, left, bounds,
                                         NO_DENSE_FIELD, 6.0, pb.start_swing,
                                         pb.start_support, pb.support_foot,
                                         switch=(20, dense))
    assert twin is not None and kept.expansions == done > 20
    np.testing.assert_array_equal(np.asarray(kept.poses), np.asarray(twin))
    monkeypatch.setattr(rules, "SEED_DENSE_REQUEUE", False)
    # a field expected not to fit in the time left: the search goes on without it
    monkeypatch.setattr(rules, "dense_fits", lambda left, fields_s: False)
    unfit_pb = problem(TREADS, GOAL)
    unfit = stance_seed(unfit_pb, None, 3000, 6.0)
    assert (unfit.steps, unfit.expansions) == (fast.steps, fast.expansions)
    assert rules.held_dense(unfit_pb) is None
    monkeypatch.setattr(rules, "SEED_DENSE_FIELD", False)
    off = stance_seed(problem(TREADS, GOAL), None, 3000, 6.0)
    assert off.steps == fast.steps and off.expansions == fast.expansions
    found = run_rrtstar(problem(TREADS, GOAL), iterations=3000, seed=0)
    assert found.success
    _check(problem(TREADS, GOAL), found)


def test_the_dense_bound_lets_the_first_search_climb_stairs_to_its_side_at_once() -> None:
    # rrt22: stairs_sideways' first search (w = 6) spent 13 000 of its 13 868 expansions on
    # stances facing up the flight, which the catalogue's stance field rates closer; with
    # the dense field, built after 1 000 expansions, it ends in 1 661 with 18 (optimum 17)
    from stairkit.cli.pipeline import prepare_world
    from stairkit.planner import PlanOptions
    from stairkit.planner.api import world_problem

    prepared = prepare_world(Path(__file__).resolve().parents[2] / "worlds" / "hard"
                             / "stairs_sideways.yaml")
    pb, _ = world_problem(prepared.world, prepared.robot, prepared.emap, prepared.clearance,
                          PlanOptions(criterion="steps", iterations=20000, seed=0))
    found = stance_seed(pb, None, 20000, 6.0)
    assert found.steps <= 18 and found.expansions < 2000
