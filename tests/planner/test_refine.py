"""The plan refinement: the dense lattice searched in a tube around RRT*'s plan."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from stairkit.planner.checker import check_plan
from stairkit.planner.offline.optimal_dense import run_dense
from stairkit.planner.offline.refine import refine_plan
from stairkit.planner.offline.rrtstar import new_tree, search_inputs
from stairkit.planner.offline.seeding import seed_tree
from stairkit.planner.offline.tube import TUBE_WALL, tube_mask, tube_problem
from stairkit.planner.outcome import build_plan
from stairkit.planner.search import tree_branch
from tests.planner.maps import FOOT, RES, flat, problem

ROOT = Path(__file__).resolve().parents[2]
GOAL = (2.1, 1.2)


def _detour(pb, n: int = 14) -> list[np.ndarray]:
    """A plan's footsteps from the start to the goal by a bow 0.3 m to the side (only the
    tube is read from them: they need not be steps)."""
    start = pb.start_support
    out = [pb.start_swing.copy(), start.copy()]
    for t in np.linspace(0.0, 1.0, n + 1)[1:]:
        x = start[0] + t * (GOAL[0] - start[0])
        y = start[1] + t * (GOAL[1] - start[1]) + 0.3 * np.sin(np.pi * t)
        out.append(np.array([x, y, 0.0, 0.0]))
    return out


def _segment_distance(px, py, a, b):
    d = b - a
    t = np.clip(((px - a[0]) * d[0] + (py - a[1]) * d[1]) / max(float(d @ d), 1e-12), 0, 1)
    return np.hypot(px - a[0] - t * d[0], py - a[1] - t * d[1])


def test_the_tube_is_the_cells_within_the_radius_of_the_polyline() -> None:
    heights = flat(3.0, 2.4)
    pb = problem(heights, GOAL, start_x=1.0, start_y=1.2)
    poses = _detour(pb, 6)
    radius = 0.3
    mask = tube_mask(heights, (0.0, 0.0), RES, poses, radius)
    ny, nx = heights.shape
    xs, ys = np.meshgrid((np.arange(nx) + 0.5) * RES, (np.arange(ny) + 0.5) * RES)
    pts = np.asarray([p[:2] for p in poses])
    dist = np.min([_segment_distance(xs, ys, a, b) for a, b in zip(pts[:-1], pts[1:])], axis=0)
    assert np.all(dist[mask] <= radius + 1e-9)  # nothing outside the radius
    assert np.all(mask[dist <= radius - 0.5 * RES])  # all within it, up to the sampling
    assert 0.1 * mask.size < mask.sum() < 0.6 * mask.size


def test_the_tube_problem_walls_the_cells_outside_and_is_cropped() -> None:
    pb = problem(flat(3.0, 2.4), GOAL, start_x=1.0, start_y=1.2)
    tube, cells = tube_problem(pb, _detour(pb), 0.3)
    assert tube.heights.size < pb.heights.size
    inside = tube.heights == 0.0
    assert inside.sum() == cells and np.all(tube.heights[~inside] == TUBE_WALL)
    assert tube.goal_radius == pytest.approx(pb.goal_radius)
    np.testing.assert_array_equal(tube.start_support, pb.start_support)
    # the crop starts on whole 4 cm blocks of the fields
    assert round(tube.origin[0] / (4 * RES)) * 4 * RES == pytest.approx(tube.origin[0])


def test_a_detour_is_refined_to_the_lattice_optimum_and_passes_check_plan() -> None:
    pb = problem(flat(3.0, 2.4), GOAL, radius=0.15, start_x=1.0, start_y=1.2)
    best = run_dense(pb)
    assert best.status == "found"
    detour = _detour(pb)
    found = refine_plan(pb, detour, None, 20000, radius=0.4, gap=20)
    assert found.proved and found.poses is not None
    assert found.steps == best.steps < len(detour) - 2  # the straight line is in the tube
    # RRT*'s own tests on the real map accept every footstep (the branch insertion)
    terrain, search = search_inputs(pb)
    tree = new_tree(pb, capacity=8)
    assert seed_tree(tree, terrain, search, found.poses) == found.steps
    poses, apexes, _ = tree_branch(tree, tree.n - 1)
    plan = build_plan(pb, poses, 1 - pb.support_foot, apexes, (0.6, 0.4, 1.0), {},
                      {"success": True})
    report = check_plan(plan, (pb.heights, pb.origin, pb.resolution), pb.params, GOAL, 0.15,
                        FOOT)
    assert report.ok, report.message
    # every footstep stays inside the tube
    mask = tube_mask(pb.heights, pb.origin, RES, detour, 0.4)
    for p in found.poses:
        assert mask[int(p[1] / RES), int(p[0] / RES)]


def test_no_search_when_the_plan_is_already_the_shortest_or_the_bound_too_loose() -> None:
    pb = problem(flat(3.0, 2.4), GOAL, radius=0.15, start_x=1.0, start_y=1.2)
    best = run_dense(pb)
    short = refine_plan(pb, best.poses, None, 20000, radius=0.4, gap=20)
    assert short.poses is None and short.proved  # no plan with fewer steps in its tube
    # the gap rule holds the A* back (weight 1 alone: nothing expanded) ...
    loose = refine_plan(pb, _detour(pb, 30), None, 20000, radius=0.4, gap=2, weights=(1.0,))
    assert loose.poses is None and not loose.proved and loose.expansions == 0
    assert loose.h0 > 0
    # ... not the weighted searches: w = 2 finds a plan of at most twice the fewest steps
    weighted = refine_plan(pb, _detour(pb, 30), None, 20000, radius=0.4, gap=2,
                           weights=(2.0,))
    assert weighted.poses is not None and weighted.weight == 2.0 and weighted.rounds == 1
    assert best.steps <= weighted.steps <= 2 * best.steps


def test_the_point_bound_is_at_least_the_block_bound_and_the_rounds_reach_the_optimum(
) -> None:
    pb = problem(flat(3.0, 2.4), GOAL, radius=0.15, start_x=1.0, start_y=1.2)
    best = run_dense(pb)
    detour = _detour(pb, 30)
    blocks = refine_plan(pb, detour, None, 20000, radius=0.4, gap=40, points=False,
                         weights=(1.0,))
    points = refine_plan(pb, detour, None, 20000, radius=0.4, gap=20)
    assert 0 < blocks.h0 <= points.h0 <= best.steps
    # the A* alone, and the rounds (weighted, then the A* bounded by their plan, until a
    # plan meets the bound): the tube's optimum, proved
    assert blocks.proved and points.proved and points.steps == blocks.steps == best.steps
    assert points.rounds >= 1 and points.weight in (2.0, 1.2, 1.0)
    assert points.expansions < blocks.expansions
    # the same searches in the same order: deterministic
    again = refine_plan(pb, detour, None, 20000, radius=0.4, gap=20)
    assert (again.expansions, again.steps) == (points.expansions, points.steps)


def test_doorway_iterations_run_inserts_the_tube_plan_of_the_dense_optimum() -> None:
    """``stairkit plan worlds/hard/doorway.yaml --iterations 10000 --seed 0``: RRT* alone
    keeps its seed's 11 steps; the tube holds the dense lattice's 9 (its known optimum)."""
    from stairkit.cli.pipeline import prepare_world
    from stairkit.planner import PlanOptions, plan_world

    p = prepare_world(ROOT / "worlds" / "hard" / "doorway.yaml")
    out = plan_world(p.world, p.robot, p.emap, p.clearance,
                     PlanOptions(iterations=10000, seed=0))
    stats = out.search.stats
    assert stats["tube_from_steps"] > 9 and stats["tube_steps"] == 9
    assert stats["tube_inserted"] == 9 and out.plan.n_steps == 9
    report = check_plan(out.plan, p.emap, p.robot.planner, tuple(p.world.goal.center),
                        float(p.world.goal.radius), p.robot.foot_size)
    assert report.ok, report.message


def test_the_seed_tube_is_skipped_when_the_process_gets_too_little_cpu_for_its_fields() -> None:
    # rrt20: a budgeted run's tube needs REFINE_MIN_S of CPU, not of wall time: at the CPU
    # rate the process got since the budget started (here none: the clocks say 0.5 s of
    # wall time and no CPU) its 1.75 s would give the fields too little
    import time

    import stairkit.planner.offline.refine as refine
    from stairkit.planner.offline.budget import cpu_rate

    pb = problem(flat(3.0, 2.4), GOAL, radius=0.15, start_x=1.0, start_y=1.2)
    detour = _detour(pb)
    cpu = time.process_time()
    stats: dict[str, float] = {}
    assert refine.refine_seed(pb, detour, 5.0, None, time.perf_counter() - 0.5, stats,
                              cpu + 0.01) is None
    assert stats["tube_skipped"] == 2.0 and stats["cpu_rate"] < 0.1 and "tube_h0" not in stats
    # an --iterations run ignores the rate (it shortens the detour); at a whole core the
    # tube runs (what it finds in its seconds depends on the machine: not asserted)
    stats = {}
    assert refine.refine_seed(pb, detour, None, 20000, time.perf_counter() - 0.5, stats,
                              cpu + 0.01) is not None
    assert "cpu_rate" not in stats and stats["tube_steps"] < len(detour) - 2
    stats = {}
    refine.refine_seed(pb, detour, 5.0, None, time.perf_counter(), stats, time.process_time())
    assert stats["cpu_rate"] == 1.0 and "tube_skipped" not in stats and stats["tube_h0"] > 0
    # the rate: 1 within RATE_MIN_WALL_S, CPU per wall second after, at most 1
    now = time.perf_counter()
    assert cpu_rate(now, time.process_time()) == 1.0
    assert cpu_rate(now - 1.0, time.process_time() - 0.25) == pytest.approx(0.25, 0.1)
    assert cpu_rate(now - 1.0, time.process_time() - 3.0) == 1.0


def test_the_seed_tube_leaves_rrtstars_loop_its_share_of_the_budget(
        monkeypatch: pytest.MonkeyPatch) -> None:
    # rrt24 (budget.LOOP_SHARE): the tube after the seeds ends by 1 - LOOP_SHARE of the
    # budget; 3.2 s into a 5 s budget that leaves it 0.8 s, under REFINE_MIN_S: not run,
    # and the rest is the loop's; without the share it gets its 1.75 s and runs (what its
    # rounds find then depends on the machine: not asserted)
    import time

    import stairkit.planner.offline.refine as refine
    from stairkit.planner.offline.budget import LOOP_SHARE

    assert 0.0 < LOOP_SHARE and (1.0 - LOOP_SHARE) * 5.0 - 3.2 < refine.REFINE_MIN_S
    pb = problem(flat(3.0, 2.4), GOAL, radius=0.15, start_x=1.0, start_y=1.2)
    detour = _detour(pb)
    stats: dict[str, float] = {}
    assert refine.refine_seed(pb, detour, 5.0, None, time.perf_counter() - 3.2, stats) is None
    assert "tube_h0" not in stats
    monkeypatch.setattr(refine, "LOOP_SHARE", 0.0)
    refine.refine_seed(pb, detour, 5.0, None, time.perf_counter() - 3.2, stats)
    assert stats["tube_h0"] > 0 and stats["cpu_rate"] == 1.0


def test_the_seed_tube_rules_measured_by_rrt21_skip_or_bound_it_only_when_switched_on(
        monkeypatch: pytest.MonkeyPatch) -> None:
    # rrt21: the tube after a w = 2 search that ran and found none is run by default
    # (REFINE_UNREFINED_SEED), skipped when the constant is off; REFINE_SEED_EXPANSIONS
    # bounds all its rounds together (default: no bound). Deterministic: --iterations runs.
    import time

    import stairkit.planner.offline.refine as refine

    pb = problem(flat(3.0, 2.4), GOAL, radius=0.15, start_x=1.0, start_y=1.2)
    detour = _detour(pb)
    failed_w2 = {"seed_first_steps": 14.0, "refine_steps": -1.0, "refine_expansions": 500.0}
    stats = dict(failed_w2)
    full = refine.refine_seed(pb, detour, None, 20000, time.perf_counter(), stats)
    assert full is not None and "tube_skipped" not in stats
    assert stats["tube_steps"] < len(detour) - 2
    spent = stats["tube_expansions"]
    monkeypatch.setattr(refine, "REFINE_UNREFINED_SEED", False)
    stats = dict(failed_w2)
    assert refine.refine_seed(pb, detour, None, 20000, time.perf_counter(), stats) is None
    assert stats["tube_skipped"] == 3.0 and "tube_h0" not in stats
    # a w = 2 search that did not run (no expansions), or found a plan, keeps the tube
    for w2 in ({"refine_steps": -1.0, "refine_expansions": 0.0},
               {"refine_steps": 14.0, "refine_expansions": 500.0}):
        stats = {"seed_first_steps": 14.0, **w2}
        assert refine.refine_seed(pb, detour, None, 20000, time.perf_counter(),
                                  stats) is not None
        assert "tube_skipped" not in stats
    # the bound: fewer expansions than the unbounded tube spent, and no more than it
    monkeypatch.setattr(refine, "REFINE_UNREFINED_SEED", True)
    cap = max(1, int(spent) // 2)
    monkeypatch.setattr(refine, "REFINE_SEED_EXPANSIONS", cap)
    stats = dict(failed_w2)
    refine.refine_seed(pb, detour, None, 20000, time.perf_counter(), stats)
    assert stats["tube_expansions"] <= cap < spent


def test_with_a_cap_the_tube_searches_get_their_seconds_after_the_fields(monkeypatch) -> None:
    # rrt23 (REFINE_FIELDS_FREE): a refinement whose fields take longer than its budget
    # searches nothing when they count in it, and searches with ``cap`` (the budget then
    # bounds the searches from the end of the build, the cap the whole refinement)
    import time

    from stairkit.planner.offline import refine

    build = refine.tube_lattice

    def slow_build(*args, **kwargs):  # the fields, 0.3 s slower than the budget below
        t0 = time.perf_counter()
        tube = build(*args, **kwargs)
        time.sleep(0.3)
        return tube._replace(fields_s=time.perf_counter() - t0)

    monkeypatch.setattr(refine, "tube_lattice", slow_build)
    pb = problem(flat(3.0, 2.4), GOAL, radius=0.15, start_x=1.0, start_y=1.2)
    counted = refine_plan(pb, _detour(pb), 0.2, 20000, radius=0.4, gap=20)
    assert counted.rounds == 0 and counted.expansions == 0 and counted.poses is None
    free = refine_plan(pb, _detour(pb), 0.2, 20000, radius=0.4, gap=20, cap=30.0)
    assert free.rounds >= 1 and free.expansions > 0
    capped = refine_plan(pb, _detour(pb), 30.0, 20000, radius=0.4, gap=20, cap=0.2)
    assert capped.rounds == 0  # the cap counts the fields
