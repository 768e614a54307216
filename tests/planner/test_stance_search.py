"""The stance search seed: R2-dense steps solve treads the lattice misses; kernel == twin."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.errors import PlannerError
from stairkit.planner.checker import check_plan
from stairkit.planner.kernels.requirements import r2_stance_ok
from stairkit.planner.offline.rrtstar import new_tree, run_rrtstar, search_inputs
from stairkit.planner.offline.seeding import (
    _stance_inputs,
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


def test_the_compiled_search_and_its_twin_find_the_same_plan() -> None:
    pb = problem(TREADS, GOAL)
    fields = seed_fields(pb)
    terrain, search, right, left = _stance_inputs(pb)
    arr = allocate_stances(40000, pb.start_swing, pb.start_support, pb.support_foot)
    ran = 0
    while arr.counts[S_STATUS] == 0 and ran < 3000:  # in chunks: the search resumes
        ran += stance_search(7, terrain, search, right, left, fields.bounds, 3.0, arr)
    assert arr.counts[S_STATUS] == FOUND
    twin, done = stance_search_reference(3000, terrain, search, right, left, fields.bounds,
                                         3.0, pb.start_swing, pb.start_support,
                                         pb.support_foot)
    assert twin is not None and done == ran
    np.testing.assert_array_equal(np.asarray(search_chain(arr)), np.asarray(twin))


def test_a_full_search_grows_and_resumes_exactly_like_the_twin() -> None:
    pb = problem(TREADS, GOAL)
    fields = seed_fields(pb)
    terrain, search, right, left = _stance_inputs(pb)
    arr = allocate_stances(right.shape[0] + 8, pb.start_swing, pb.start_support,
                           pb.support_foot)
    ran, grown = 0, 0
    while arr.counts[S_STATUS] in (0, FULL) and ran < 3000:
        if arr.counts[S_STATUS] == FULL:  # checked before a pop: nothing half-expanded
            assert arr.counts[S_STATES] + right.shape[0] > arr.sup.shape[0]
            arr, grown = grow_stances(arr, 2 * arr.sup.shape[0]), grown + 1
        ran += stance_search(50, terrain, search, right, left, fields.bounds, 3.0, arr)
    assert grown >= 4 and arr.counts[S_STATUS] == FOUND
    twin, done = stance_search_reference(3000, terrain, search, right, left, fields.bounds,
                                         3.0, pb.start_swing, pb.start_support,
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
