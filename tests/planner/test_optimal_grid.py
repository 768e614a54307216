"""The dense lattice with every R2 step between its poses (planner19), lazy edges included.

The optimal planner's lattice: each support reaches every lattice pose R2 admits
(``dense_steps.grid_steps``), not only the catalogue and a 5 x 3 x 5 grid; with lazy edges
(the body and the swing tested when a stance is popped), partial expansions and deferred
stances. Tested against the exhaustive search of ``test_optimal_dense`` on small maps (a
small R2 box keeps it short) and against a checker-valid plan off the old step set.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from stairkit.planner import load_plan
from stairkit.planner.api import solve_problem
from stairkit.planner.checker import check_plan
from stairkit.planner.kernels.requirements import r2_stance_ok
from stairkit.planner.offline.dense_cache import allocate_cache
from stairkit.planner.offline.dense_steps import grid_steps, root_steps
from stairkit.planner.offline.optimal_dense import (
    allocate_dense,
    dense_lattice,
    root_bound,
    run_dense,
)
from stairkit.planner.offline.optimal_dense_kernel import (
    POS_QUANTUM,
    YAW_QUANTUM,
    dense_best_first,
    snap_pose,
)
from stairkit.planner.offline.optimal_dense_reference import (
    dense_edges,
    dense_search_reference,
    stance_key_reference,
)
from stairkit.planner.offline.presets import apply_catalogue
from stairkit.planner.offline.stance_arrays import FOUND, S_FOUND, S_STATES, S_STATUS
from tests.planner.maps import BOUNDS, FOOT, PARAMS, flat, problem
from tests.planner.test_optimal_dense import exhaustive_steps

#: A small R2 box (5 x 3 offsets, 3 turns) and a catalogue inside it.
TINY_R2 = {"dx_minus": 0.02, "dx_plus": 0.06, "dy_minus": 0.02, "dy_plus": 0.02,
           "dtheta_minus": 0.1, "dtheta_plus": 0.1, "body_ahead": 0.0, "body_behind": 0.0}
TINY = dataclasses.replace(
    apply_catalogue(PARAMS, {"x": [0.0, 0.04], "y": [0.25], "theta": [0.0]}), **TINY_R2)
FIXTURE = Path(__file__).parent / "data" / "grid_plan_turn.json"


def _bar() -> np.ndarray:
    heights = flat(2.0, 2.0)
    heights[52:58, 62:64] = 0.27  # a 0.27 m bar beside the way: swings near it fail
    return heights


CASES = {
    "flat": (flat(2.0, 2.0), (1.3, 1.0)),
    "turn": (flat(2.0, 2.0), (1.25, 1.2)),
}
BAR = (_bar(), (1.4, 1.0))


def _tiny(name: str):
    heights, goal = BAR if name == "bar" else CASES[name]
    pb = problem(heights, goal, radius=0.06, start_x=1.0, start_y=1.0, extra=TINY_R2)
    return dataclasses.replace(
        pb, params=TINY, prim_right=np.ascontiguousarray(TINY.primitives_right_support),
        prim_left=np.ascontiguousarray(TINY.primitives_left_support))


@pytest.mark.parametrize("lazy", [False, True], ids=["eager", "lazy"])
@pytest.mark.parametrize("name", sorted(CASES))
def test_grid_lattice_matches_exhaustive_search_on_small_worlds(name, lazy) -> None:
    pb = _tiny(name)
    lat = dense_lattice(pb, points=True, all_steps=True, lazy=lazy)
    best = run_dense(pb, lattice=lat)
    expected = exhaustive_steps(pb, lat, depth=14)
    assert expected > 0 and best.steps == expected
    steps, expansions, _ = dense_search_reference(pb, lat)
    assert (steps, expansions) == (best.steps, best.expansions)
    report = check_plan(_plan(pb, best), (pb.heights, pb.origin, pb.resolution), TINY,
                        pb.goal_center, pb.goal_radius, FOOT)
    assert report.ok, report.message


def _plan(pb, best):
    out = solve_problem(dataclasses.replace(
        pb, params=dataclasses.replace(TINY, extra={**TINY.extra, "optimal_lattice": "dense"})),
        planner="optimal")
    assert out.n_steps == best.steps
    return out.plan


def test_the_lazy_search_finds_the_eager_searchs_fewest_steps_past_a_bar() -> None:
    # swings over the bar fail: the lazy search discards those steps when popped (their
    # keys free again) and wakes the stances it deferred on their supports
    pb = _tiny("bar")
    eager_lat = dense_lattice(pb, points=True, all_steps=True)
    lazy_lat = dense_lattice(pb, points=True, all_steps=True, lazy=True)
    eager, lazy = run_dense(pb, lattice=eager_lat), run_dense(pb, lattice=lazy_lat)
    assert eager.steps == lazy.steps > 0
    assert 0 < lazy.rejects["swing"] < eager.rejects["swing"]
    assert lazy.states < eager.states
    for lat, best in ((eager_lat, eager), (lazy_lat, lazy)):
        assert dense_search_reference(pb, lat)[:2] == (best.steps, best.expansions)


@pytest.mark.parametrize("right", [True, False], ids=["right", "left"])
def test_grid_steps_are_every_r2_step_between_lattice_poses(right) -> None:
    steps, starts = grid_steps(BOUNDS, right, POS_QUANTUM, YAW_QUANTUM)
    heights = np.zeros((4, 4))
    foot = 1 if right else 0
    for a in (0, 7, 31, 50, 62):  # yaw points -3.1, -2.4, 0, 1.9, 3.1
        sup = np.array([1.0, 0.6, 0.0, (a - 31) * YAW_QUANTUM])
        got = {_snapped(heights, sup, row) for row in steps[starts[a]:starts[a + 1]]}
        assert got == _r2_poses(sup, foot)
    root = np.array([1.007, 0.593, 0.0, 0.0137])
    got = {_snapped(heights, root, row) for row in root_steps(BOUNDS, foot, root, POS_QUANTUM,
                                                              YAW_QUANTUM)}
    assert got == _r2_poses(root, foot)


def _snapped(heights, sup, row) -> tuple[int, int, int]:
    c, s = math.cos(sup[3]), math.sin(sup[3])
    x, y = sup[0] + c * row[0] - s * row[1], sup[1] + s * row[0] + c * row[1]
    sx, sy, _, sa = snap_pose(heights, 0.0, 0.0, 1.0, x, y, sup[3] + row[2])
    assert math.hypot(sx - x, sy - y) < 1e-9  # the step lands on the lattice pose itself
    return round(sx / POS_QUANTUM), round(sy / POS_QUANTUM), round(sa / YAW_QUANTUM)


def _r2_poses(sup, foot) -> set[tuple[int, int, int]]:
    """Every lattice pose (grid x, y, yaw) R2 admits after ``sup``: one by one."""
    out = set()
    ix, iy = round(sup[0] / POS_QUANTUM), round(sup[1] / POS_QUANTUM)
    for i in range(ix - 20, ix + 21):
        for j in range(iy - 20, iy + 21):
            for k in range(-31, 32):
                if r2_stance_ok(foot, *sup, i * POS_QUANTUM, j * POS_QUANTUM, 0.0,
                                k * YAW_QUANTUM, BOUNDS):
                    out.add((i, j, k))
    return out


def test_the_lattice_accepts_every_step_of_a_checker_valid_plan() -> None:
    # A checker-valid plan on the lattice's points (the fixture: 4 steps, a turn the
    # catalogue and the old 5 x 3 x 5 R2 grid do in 5): every step is an edge of the
    # optimal planner's lattice, and its optimum is no longer than the plan.
    heights = flat(3.0, 2.4)
    pb = problem(heights, (1.4, 1.9), radius=0.15, start_x=1.0, start_y=1.2,
                 extra={"optimal_lattice": "dense"})
    plan = load_plan(FIXTURE)
    emap = (pb.heights, pb.origin, pb.resolution)
    assert check_plan(plan, emap, PARAMS, pb.goal_center, pb.goal_radius, FOOT).ok
    best = solve_problem(pb, planner="optimal")
    assert best.success and best.n_steps <= plan.n_steps
    lat = dense_lattice(pb, points=True, all_steps=True, lazy=True)
    poses, feet = plan.poses(), [0 if f == "left" else 1 for f in plan.feet()]
    key = ("start",)
    for j in range(2, len(poses)):
        edges = dense_edges(lat, poses[j - 2], poses[j - 1], feet[j - 1], root=j == 2)
        assert any(np.abs(cand - poses[j]).max() < 1e-9 for cand, _, _ in edges), j
        key = stance_key_reference(lat, poses[j], feet[j], poses[j - 1], key == ("start",))


def _lazy_kernel(pb, lat, deferred: int) -> tuple[int, int, int]:
    """(steps or -1, stances stored, deferred steps kept) of the compiled lazy A*."""
    arr = allocate_dense(400_000, pb.start_swing, pb.start_support, pb.support_foot)
    arr.heap_key[0] = float(root_bound(lat, pb))
    widest = int(max(np.diff(lat.starts_right).max(), np.diff(lat.starts_left).max()))
    cache = allocate_cache(widest, POS_QUANTUM, YAW_QUANTUM, slots=64, capacity=400_000,
                           deferred=deferred)
    dense_best_first(1 << 30, lat.terrain, lat.search, lat.prim_right, lat.prim_left,
                     lat.bounds, lat.dense, lat.cuts, 1.0, arr, cache, lat.starts_right,
                     lat.starts_left, True, lat.point_table)
    steps = int(arr.g[arr.counts[S_FOUND]]) if arr.counts[S_STATUS] == FOUND else -1
    return steps, int(arr.counts[S_STATES]), int(cache.step_count[0])


def test_deferred_steps_keep_the_fewest_steps_and_store_fewer_stances() -> None:
    # planner21: a step to a support already expanded with as few steps is kept as a
    # deferred step (parent and landing), a stance only if the support is woken; with no
    # room for deferred steps the same steps are deferred as stored stances
    pb = _tiny("bar")
    lat = dense_lattice(pb, points=True, all_steps=True, lazy=True)
    kept = _lazy_kernel(pb, lat, deferred=400_000)
    plain = _lazy_kernel(pb, lat, deferred=0)
    assert kept[0] == plain[0] == run_dense(pb, lattice=lat).steps > 0
    assert kept[2] > 0 and plain[2] == 0
    assert kept[1] + kept[2] >= plain[1] > kept[1]
