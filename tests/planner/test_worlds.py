"""Every bundled world gets a feasible plan; in spacious, minimizing height gives cost 0."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import pytest

from stairkit.maps.prepared import Prepared, prepare_world
from stairkit.planner import PlanOptions, PlanOutcome, plan_world
from tests.planner.validate import assert_valid_plan

WORLDS = sorted((Path(__file__).resolve().parents[2] / "worlds").glob("*.yaml"))
#: Deterministic runs per world: up to this many seeds of this many iterations.
SEEDS, ITERATIONS = 3, 40_000


@lru_cache(maxsize=None)
def prepared(path: Path) -> Prepared:
    return prepare_world(path)


def first_plan(world: Prepared, criterion: str = "steps") -> PlanOutcome:
    outcome = None
    for seed in range(SEEDS):
        outcome = plan_world(world.world, world.robot, world.emap, world.clearance,
                             PlanOptions(criterion=criterion, iterations=ITERATIONS, seed=seed))
        if outcome.success:
            break
    assert outcome is not None
    return outcome


@pytest.mark.slow
@pytest.mark.parametrize("path", WORLDS, ids=[p.stem for p in WORLDS])
def test_bundled_world_gets_a_plan_the_checker_accepts(path: Path) -> None:
    world = prepared(path)
    outcome = first_plan(world)
    assert outcome.success, outcome.summary()
    assert_valid_plan(outcome.plan, world.emap, world.robot.planner,
                      tuple(world.world.goal.center), float(world.world.goal.radius),
                      world.robot.foot_size)
    assert outcome.plan.world == world.world.name
    assert outcome.plan.world_sha256 == world.world.sha256


def _least_height(world: Prepared, preset: str) -> PlanOutcome:
    """The lowest-cost plan of three seeds under the height criterion."""
    outcomes = [plan_world(world.world, world.robot, world.emap, world.clearance,
                           PlanOptions(criterion="height", iterations=ITERATIONS, seed=seed,
                                       preset=preset)) for seed in range(SEEDS)]
    assert all(o.success for o in outcomes), [o.summary() for o in outcomes]
    return min(outcomes, key=lambda o: float(o.cost))


@pytest.mark.slow
@pytest.mark.skipif(not any(p.stem == "spacious" for p in WORLDS), reason="no spacious world")
def test_spacious_minimizing_height_takes_the_flat_route() -> None:
    """Fig. 9 with the paper's RRT*: the least-height plan goes round the staircase."""
    world = prepared(next(p for p in WORLDS if p.stem == "spacious"))
    outcome = _least_height(world, "paper")
    assert outcome.cost == 0.0
    start_z = outcome.plan.footsteps[0].z
    assert all(f.z == start_z for f in outcome.plan.footsteps)


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="issue 8 open: with footstep adjustment the default "
                   "planner's height-criterion trees reach the goal over the staircase "
                   "(cost 0.64 on seeds 0-2 at 40 000 iterations, planner9 on af848fa; with "
                   "adjust_shift: 0 seeds 0 and 2 go round at cost 0, as the paper preset; "
                   "retire_after: 0 or goal_bias: 0 change nothing)")
@pytest.mark.skipif(not any(p.stem == "spacious" for p in WORLDS), reason="no spacious world")
def test_spacious_default_planner_minimizing_height_takes_the_flat_route() -> None:
    world = prepared(next(p for p in WORLDS if p.stem == "spacious"))
    assert _least_height(world, "default").cost == 0.0
