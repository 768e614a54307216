"""The optimal planner on the hard-world suite: solved worlds checked, the unsolvable one proved."""

from __future__ import annotations

import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest

from stairkit.cli.pipeline import prepare_world
from stairkit.planner import PlanOptions, check_plan, plan_world

ROOT = Path(__file__).resolve().parents[2]

#: Fewest steps of the dense lattice (the default since planner23: ``--planner optimal
#: --iterations 200000``, 9-204 expansions).
SOLVED = {"doorway": 9, "beam": 12, "building_stairs": 20, "corridor_yaw": 15}
#: Fewest steps of the catalogue lattice (the same with the distance field alone as the
#: heuristic, where that search ended: beam, building_stairs, doorway). doorway: 10 to the
#: goal disc itself, 11 with the robot file's goal margin (its 10-step plan ends 0.3 mm
#: inside the rim).
CATALOGUE = {"doorway": 11, "beam": 15, "building_stairs": 20, "corridor_yaw": 17}
#: Expansions allowed: a deterministic bound far above what each search needs.
EXPANSIONS = 200_000


@pytest.mark.slow
@pytest.mark.parametrize("lattice", ["dense", "catalogue"])
@pytest.mark.parametrize("name", sorted(SOLVED))
def test_optimal_planner_solves_the_world_and_the_checker_accepts_the_plan(
        name: str, lattice: str) -> None:
    from stairkit.planner.api import world_params

    prepared = prepare_world(ROOT / "worlds" / "hard" / f"{name}.yaml")
    world, robot = prepared.world, prepared.robot
    if lattice == "catalogue":  # planner: {optimal_lattice: catalogue}
        robot = replace(robot, planner=world_params(robot.planner,
                                                    {"optimal_lattice": "catalogue"}))
    out = plan_world(world, robot, prepared.emap, prepared.clearance,
                     PlanOptions(planner="optimal", iterations=EXPANSIONS))
    assert out.success, out.reason
    fewest = SOLVED if lattice == "dense" else CATALOGUE
    assert out.n_steps == fewest[name] and out.iterations < EXPANSIONS
    assert SOLVED[name] <= CATALOGUE[name]
    report = check_plan(out.plan, prepared.emap, robot.planner, tuple(world.goal.center),
                        float(world.goal.radius), robot.foot_size)
    assert report.ok, report.message


def test_unsolvable_world_is_proved_by_the_optimal_planner_without_a_search(tmp_path) -> None:
    run = subprocess.run([sys.executable, "-m", "stairkit", "plan",
                          str(ROOT / "worlds/hard/ledge_unsolvable.yaml"), "--planner", "optimal",
                          "-o", str(tmp_path / "out")], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 3, run.stderr
    assert "0 iterations" in run.stderr and "proof" in run.stderr
    assert "rise of 0.30 m > dz_plus 0.16 m" in run.stderr
    assert not (tmp_path / "out" / "footsteps.json").exists()


#: Fewest steps of the dense lattice known for worlds the search does not finish at a
#: test's expansions (benchmarks/results/optimal_known_planner22.json: 60 s runs).
KNOWN = {**SOLVED, "switchback": 37, "platform_far_side": 28, "l_stairs": 31}


@pytest.mark.parametrize("name", sorted(KNOWN))
def test_heuristic_at_the_start_is_at_most_the_fewest_steps(name: str) -> None:
    prepared = prepare_world(ROOT / "worlds" / "hard" / f"{name}.yaml")
    out = plan_world(prepared.world, prepared.robot, prepared.emap, prepared.clearance,
                     PlanOptions(planner="optimal", iterations=1))
    h0 = out.search.stats["h0"]
    assert 0 < h0 <= KNOWN[name]
