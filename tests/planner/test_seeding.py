"""RRT* seeded with a lattice plan: the branch is tested, the plan checked, the paper unchanged."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.errors import PlannerError
from stairkit.planner.checker import check_plan
from stairkit.planner.kernels.guide import GOAL_REACHED
from stairkit.planner.offline.presets import apply_preset
from stairkit.planner.offline.rrtstar import new_tree, run_rrtstar, search_inputs
from stairkit.planner.offline.seeding import lattice_seed, seed_options, seed_tree
from stairkit.planner.outcome import build_plan
from tests.planner.maps import FOOT, PARAMS, problem, staircase

#: 3 x 2 m floor, four steps of 0.15 m rises and 0.40 m treads from x = 1.0, a landing.
STAIRS = staircase(3.2, 2.0, 1.0, 0.4)
GOAL = (2.9, 1.0)


def _checked(pb, found) -> None:
    plan = build_plan(pb, found.poses, 1 - pb.support_foot, found.apexes, (0.6, 0.4, 1.0),
                      {}, {"success": True})
    report = check_plan(plan, (pb.heights, pb.origin, pb.resolution), pb.params, GOAL, 0.3,
                        FOOT)
    assert report.ok, report.message


def test_an_iterations_run_on_stairs_is_seeded_reaches_the_goal_and_passes_check_plan() -> None:
    pb = problem(STAIRS, GOAL)
    assert seed_options(pb)[0] > 0  # the robot file's guided sampling: seeding on
    found = run_rrtstar(pb, iterations=3000, seed=0)
    stats = found.stats
    assert stats["seed_steps"] > 0 and stats["seed_inserted"] == stats["seed_steps"]
    assert found.success and found.poses[-1][2] == pytest.approx(0.6)
    assert found.tree.counts[8] == GOAL_REACHED  # the guide is off from the first iteration
    assert len(found.apexes) <= stats["seed_steps"]  # RRT* only improves the seeded plan
    _checked(pb, found)
    # Deterministic: the same iterations and seed give the same plan.
    again = run_rrtstar(pb, iterations=3000, seed=0)
    np.testing.assert_array_equal(np.asarray(found.poses), np.asarray(again.poses))
    # seed_expansions: 0 turns it off (no lattice search, no seed numbers).
    bare = run_rrtstar(problem(STAIRS, GOAL, extra={"seed_expansions": 0}), iterations=3000,
                       seed=0)
    assert not bare.stats


def test_the_branch_stops_at_the_first_footstep_a_requirement_rejects() -> None:
    pb = problem(STAIRS, GOAL)
    seed = lattice_seed(pb, None, 5000, 3.0)
    assert seed.poses is not None and seed.steps == len(seed.poses) - 2
    bad = [p.copy() for p in seed.poses]
    k = 5
    bad[k][0] += 0.9  # a footstep far out of R2's reach of its support
    terrain, search = search_inputs(pb)
    tree = new_tree(pb, capacity=4)  # grown by seed_tree
    assert seed_tree(tree, terrain, search, bad) == k - 2
    assert tree.size == k - 1  # the root and the footsteps before the bad one
    whole = new_tree(pb)
    assert seed_tree(whole, terrain, search, seed.poses) == seed.steps


def test_a_seeded_run_keeps_every_subtree_and_footnote_8_removes_them_without(
        monkeypatch) -> None:
    # keep_subtrees (absent: on with field-guided sampling): a rewire that would fail a
    # child's swing is not made, so no vertex is ever removed and the seeded branch stays
    # (the goal disc itself, no goal margin, the first seed only: the runs this test was
    # written against; with the refining search or the tube the 11-step seed leaves no
    # subtree to cut)
    import stairkit.planner.offline.refine as refine
    import stairkit.planner.offline.rrtstar as rrtstar
    import stairkit.planner.offline.seeding as seeding

    monkeypatch.setattr(seeding, "SEED_REFINE_WEIGHT", 10.0)
    monkeypatch.setattr(refine, "REFINE_SHARE", 0.0)
    monkeypatch.setattr(rrtstar, "REFINE_SHARE", 0.0)
    disc = {"goal_margin": 0.0}
    kept = run_rrtstar(problem(STAIRS, GOAL, extra=disc), iterations=3000, seed=0)
    assert kept.success and search_inputs(problem(STAIRS, GOAL))[1].keep_subtrees
    assert kept.tree.counts[3] == 0 and kept.tree.counts[2] > 0  # rewired, none removed
    _checked(problem(STAIRS, GOAL, extra=disc), kept)
    paper_rule = run_rrtstar(problem(STAIRS, GOAL, extra={**disc, "keep_subtrees": False}),
                             iterations=3000, seed=0)
    assert paper_rule.success and paper_rule.tree.counts[3] > 0  # footnote 8's removals
    pp = apply_preset(PARAMS, "paper")
    assert pp.extra["keep_subtrees"] is False


def test_the_paper_preset_and_non_step_criteria_never_seed() -> None:
    import dataclasses

    pp = apply_preset(PARAMS, "paper")
    given = {f.name: getattr(pp, f.name) for f in dataclasses.fields(pp) if f.name != "extra"}
    paper = problem(STAIRS, GOAL, extra=dict(pp.extra), **given)
    assert paper.search.goal_bias == 0.0 and paper.params.extra["field_bias"] == 0.0
    assert seed_options(paper)[0] == 0
    found = run_rrtstar(paper, iterations=200, seed=3)
    assert not found.stats
    assert seed_options(problem(STAIRS, GOAL, criterion="height"))[0] == 0


@pytest.mark.parametrize("key, value", [("seed_expansions", -1), ("seed_expansions", 2.5),
                                        ("seed_weight", 0.5), ("seed_share", 1.5),
                                        ("seed_weight", True)])
def test_bad_seed_keys_are_refused(key: str, value: object) -> None:
    with pytest.raises(PlannerError, match=key):
        seed_options(problem(STAIRS, GOAL, extra={key: value}))


def test_the_robot_file_does_not_name_the_seed_keys() -> None:
    # World-only keys (like optimal_weight): the robot's planner block, and so a campaign's
    # robot key, is unchanged by seeding.
    assert not {"seed_expansions", "seed_weight", "seed_share"} & set(PARAMS.extra)


def test_a_world_planner_block_sets_the_seed_keys_and_bad_values_name_file_and_line() -> None:
    from pathlib import Path

    import yaml

    from stairkit.world import WorldValidationError, parse_world

    flat_world = Path(__file__).resolve().parents[1] / "data" / "flat_small.yaml"
    doc = yaml.safe_load(flat_world.read_text(encoding="utf-8"))
    doc["planner"] = {"seed_expansions": 0, "seed_weight": 2.5, "seed_share": 0.2}
    block = parse_world(yaml.safe_dump(doc), source="w.yaml").planner.extra
    assert block == doc["planner"]
    assert seed_options(problem(STAIRS, GOAL, extra=block)) == (0, 2.5, 0.2)
    doc["planner"] = {"seed_expansions": 500, "seed_weight": 4}
    block = parse_world(yaml.safe_dump(doc), source="w.yaml").planner.extra
    assert seed_options(problem(STAIRS, GOAL, extra=block)) == (500, 4.0, 0.7)
    for key, value, expected in [("seed_expansions", 2.5, r"an integer in \[0, 1e\+09\]"),
                                 ("seed_expansions", -1, r"an integer in \[0, 1e\+09\]"),
                                 ("seed_weight", 0.5, r"a finite number in \[1, 10\]"),
                                 ("seed_share", 1.5, r"a finite number in \[0, 1\]")]:
        doc["planner"] = {key: value}
        with pytest.raises(WorldValidationError, match=rf"^w\.yaml:\d+: planner\.{key}: "
                           rf"expected {expected}, got {value}$"):
            parse_world(yaml.safe_dump(doc), source="w.yaml")


def test_the_refining_search_replaces_the_first_seed_only_by_a_shorter_plan() -> None:
    import stairkit.planner.offline.seeding as seeding

    pb = problem(STAIRS, GOAL, extra={"goal_margin": 0.0})
    seed, stats = seeding.anytime_seed(pb, None, 2000, 6.0)
    first = seeding.find_seed(pb, None, 2000, 6.0)
    assert first.steps == 15 and stats["refine_steps"] == 11 and seed.steps == 11
    assert seed.expansions == first.expansions + stats["refine_expansions"]
    again, _ = seeding.anytime_seed(pb, None, 2000, 6.0)  # deterministic
    assert [p.tobytes() for p in again.poses] == [p.tobytes() for p in seed.poses]
    only, none = seeding.anytime_seed(pb, None, 2000, 2.0)  # w <= 2: one search
    assert none["refine_steps"] == -1 and none["refine_expansions"] == 0


def test_the_refining_search_stops_at_a_multiple_of_the_first_searchs_expansions(
        monkeypatch: pytest.MonkeyPatch) -> None:
    # rrt24: the w = 2 search gets at most SEED_REFINE_RATIO times the first's expansions
    # (deterministic, no budget): at the default it runs as before to its 11-step plan;
    # bounded by 1 times the first's, it stops without one and the first's plan is kept
    import stairkit.planner.offline.seeding as seeding

    pb = problem(STAIRS, GOAL, extra={"goal_margin": 0.0})
    first = seeding.find_seed(pb, None, 2000, 6.0)
    seed, stats = seeding.anytime_seed(pb, None, 2000, 6.0)
    assert stats["refine_steps"] == 11 and seed.steps == 11
    needed = int(stats["refine_expansions"])
    assert first.expansions < needed <= seeding.SEED_REFINE_RATIO * first.expansions
    monkeypatch.setattr(seeding, "SEED_REFINE_RATIO", 1.0)
    seed, stats = seeding.anytime_seed(pb, None, 2000, 6.0)
    assert stats["refine_steps"] == -1 and stats["refine_expansions"] == first.expansions
    assert seed.steps == first.steps == 15
    assert [p.tobytes() for p in seed.poses] == [p.tobytes() for p in first.poses]


def test_the_first_search_may_go_on_past_the_share_while_it_holds_no_plan(monkeypatch) -> None:
    # rrt20: the first search needs 61 expansions on STAIRS; an 80-iteration run's share
    # (0.7) allows 56, SEED_FIRST_SHARE (0.9) 72: the first search gets its plan, and the
    # second gets nothing (the share is spent); with the first bounded by the share, none
    import stairkit.planner.offline.seeding as seeding

    pb = problem(STAIRS, GOAL)
    first = seeding.find_seed(pb, None, 5000, 6.0)
    assert first.expansions == 61
    assert seeding.seed_bounds(20000, 0.7, None, 80) == seeding.SeedBounds(None, 56, None, 72)
    assert seeding.seed_bounds(20000, 0.7, 5.0, None) == seeding.SeedBounds(
        pytest.approx(3.5), 20000, pytest.approx(4.5), 20000)
    assert seeding.seed_bounds(100, 0.95, None, 1000).first_expansions == 100
    found = run_rrtstar(pb, iterations=80, seed=0)
    stats = found.stats
    assert stats["seed_first_steps"] == first.steps and stats["seed_expansions"] == 61
    assert stats["refine_expansions"] == 0 and stats["seed_inserted"] > 0
    assert found.success
    _checked(pb, found)
    import stairkit.planner.offline.seed_bounds as seed_bounds

    monkeypatch.setattr(seed_bounds, "SEED_FIRST_SHARE", 0.0)
    bounded = run_rrtstar(pb, iterations=80, seed=0)
    assert bounded.stats["seed_first_steps"] == -1 and bounded.stats["seed_expansions"] == 56
