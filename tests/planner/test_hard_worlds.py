"""The hard-world suite: valid worlds, solved ones checked, the unsolvable one proved at once."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from stairkit.cli.pipeline import prepare_world
from stairkit.planner.api import _pose3, world_params
from stairkit.planner.problem import build_problem

ROOT = Path(__file__).resolve().parents[2]
HARD = sorted((ROOT / "worlds" / "hard").glob("*.yaml"))


def _stairkit(*args: str) -> subprocess.CompletedProcess:
    """``stairkit ARGS`` in a fresh process (what a proof costs from start-up on)."""
    return subprocess.run([sys.executable, "-m", "stairkit", *args], capture_output=True,
                          text=True, cwd=ROOT)


def _in_process(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str]:
    """``(exit code, stdout + stderr)`` of ``stairkit ARGS`` run in this process (a worker
    imports and loads the kernels once for every world, not once per command)."""
    from stairkit.cli.main import main

    capsys.readouterr()
    code = main(list(args))
    out = capsys.readouterr()
    return code, out.out + out.err


def test_the_suite_has_the_issues_worlds() -> None:
    names = {p.stem for p in HARD}
    assert len(names) >= 10 and "building_stairs" in names and "ledge_unsolvable" in names


@pytest.mark.parametrize("path", HARD, ids=[p.stem for p in HARD])
def test_hard_world_is_valid_with_a_feasible_start_and_an_expect_block(path: Path) -> None:
    prepared = prepare_world(path)
    world = prepared.world
    assert world.expect is not None and world.expect.plan is not None
    params = world_params(prepared.robot.planner, world.planner.extra if world.planner else {})
    swing = "right" if world.start.support == "left" else "left"
    build_problem(prepared.emap.heights, prepared.emap.origin, prepared.emap.resolution,
                  prepared.clearance.clearance, _pose3(prepared.emap, getattr(world.start, swing)),
                  _pose3(prepared.emap, getattr(world.start, world.start.support)),
                  world.start.support, tuple(world.goal.center), world.goal.radius, params,
                  prepared.robot.foot_size)  # raises if the start stance violates R1


def test_trench_world_exits_3_at_once_naming_the_gap_and_the_widest_crossing(tmp_path) -> None:
    # planner11's 0.24 m trench: no R2 step crosses more than 0.191 m (0.17 m sideways). The
    # R2 reachability field (the soles' yaw in bins, R2's box) proves it before any search.
    out = tmp_path / "gap"
    run = _stairkit("plan", str(ROOT / "worlds/hard/gap_unsolvable.yaml"), "--budget", "30",
                    "-o", str(out))
    assert run.returncode == 3, run.stderr
    assert "0 iterations" in run.stderr  # the budget was not spent
    assert "proof by the distance field of R2 steps" in run.stderr and "a hole at" in run.stderr
    assert re.search(r"0\.2[4-9] m wide on the way to the goal", run.stderr), run.stderr
    assert "0.17 m sideways" in run.stderr and "0.19 m at best" in run.stderr
    assert (out / "plan.png").is_file() and not (out / "footsteps.json").exists()


def test_unsolvable_world_exits_3_at_once_with_its_reason_and_a_picture(tmp_path) -> None:
    out = tmp_path / "ledge"
    run = _stairkit("plan", str(ROOT / "worlds/hard/ledge_unsolvable.yaml"), "--budget", "30",
                    "-o", str(out), "--tree-ply")
    assert run.returncode == 3, run.stderr
    assert "0 iterations" in run.stderr  # the budget was not spent
    assert "proof by the distance field of R2 steps" in run.stderr
    assert "rise of 0.30 m" in run.stderr
    assert "closest stance" in run.stderr
    assert (out / "plan.png").is_file() and (out / "tree.ply").is_file()
    assert not (out / "footsteps.json").exists()


@pytest.mark.parametrize("name", ["doorway", "beam"])
def test_optimal_planner_solves_and_the_checker_accepts(name: str, tmp_path, capsys) -> None:
    world = str(ROOT / "worlds" / "hard" / f"{name}.yaml")
    code, out = _in_process(capsys, "plan", world, "--planner", "optimal", "-o", str(tmp_path))
    assert code == 0, out
    doc = json.loads((tmp_path / "footsteps.json").read_text())
    assert doc["planner"]["name"] == "optimal" and doc["result"]["success"]
    code, out = _in_process(capsys, "check", world, str(tmp_path / "footsteps.json"))
    assert code == 0, out


def _tread_stance(robot: str):
    """The problem of building_stairs for ``robot`` and a stance facing up on tread 4."""
    import dataclasses

    import numpy as np
    import yaml

    from stairkit.robot import load_robot

    doc = yaml.safe_load((ROOT / "worlds/hard/building_stairs.yaml").read_text())
    prepared = prepare_world(ROOT / "worlds/hard/building_stairs.yaml")
    rob = load_robot(robot)
    emap = prepared.emap
    pb = build_problem(emap.heights, emap.origin, emap.resolution, prepared.clearance.clearance,
                       _pose3(emap, doc["start"]["left"]), _pose3(emap, doc["start"]["right"]),
                       "right", tuple(prepared.world.goal.center), 0.3, rob.planner,
                       rob.foot_size)
    pb = dataclasses.replace(pb, params=rob.planner)
    support = np.array([2.65, 0.90, 0.64, 0.0])  # right foot, centred on tread 4 (0.64 m)
    swing = np.array([2.65, 1.15, 0.64, 0.0])
    return pb, swing, support


def test_long_step_catalogue_climbs_a_building_tread_per_step_facing_forward() -> None:
    from stairkit.planner.offline.explain import primitive_verdicts

    # From the centre of a 0.30 m tread, facing up: both catalogues can stay on the tread
    # (x = 0, two lateral offsets); only hrp4-long's 0.30 m step reaches the next tread
    # (R1-R3 all pass); every turned or other forward step straddles an edge (R1).
    counts = {}
    for robot in ("hrp4-long", "hrp4"):
        pb, swing, support = _tread_stance(robot)
        counts[robot] = primitive_verdicts(pb, swing, support, 1)
    assert counts["hrp4-long"]["ok"] == 4 and counts["hrp4"]["ok"] == 2, counts
    assert counts["hrp4"]["R1"] == len(_tread_stance("hrp4")[0].prim_right) - 2


def test_default_robot_climbs_building_stairs_only_turned_and_longer(tmp_path,
                                                                     capsys) -> None:
    # hrp4's catalogue cannot step from tread to tread facing up (the test above), and
    # until rrt22 (8218fee) RRT* found no plan at 3000 iterations (exit 3). Its first seed
    # search now reads the dense stance field after 1 000 expansions and climbs turned:
    # a plan the checker accepts, longer than hrp4-long's 20 steps facing forward.
    import yaml

    doc = yaml.safe_load((ROOT / "worlds/hard/building_stairs.yaml").read_text())
    doc["robot"] = "hrp4"
    doc.pop("expect", None)
    path = tmp_path / "short.yaml"
    path.write_text(yaml.safe_dump(doc))
    code, out = _in_process(capsys, "plan", str(path), "--iterations", "3000", "-o",
                            str(tmp_path / "o"))
    assert code == 0, out
    plan = json.loads((tmp_path / "o" / "footsteps.json").read_text())
    steps = plan["result"]["steps"]
    assert steps > 20, steps
    code, out = _in_process(capsys, "check", str(path), str(tmp_path / "o" / "footsteps.json"))
    assert code == 0 and "plan ok" in out, out
    on_flights = [f for f in plan["footsteps"] if 0.01 < f["z"] < 0.95]
    assert on_flights and all(abs(f["yaw"]) > 0.2 for f in on_flights), on_flights


#: Every solvable hard world with the deterministic run of the default planner (RRT*, the
#: robot file's refinements) that solves it: (world, seed, iterations). Measured by
#: ``python -m stairkit plan worlds/hard/WORLD.yaml --iterations N --seed S``. 25 000
#: iterations allow the seed search 17 500 expansions (the slowest world, stairs_sideways,
#: needed 14 085 until its first search read the dense field: 1 661 since rrt22). Until
#: keep_subtrees (planner9) ``causeway_yaw`` seed 0 reached the goal and then lost every
#: goal stance to a rewiring's subtree removal (footnote 8).
SOLVED_BY_DEFAULT = [
    ("beam", 0, 20000),
    ("building_stairs", 0, 20000),
    ("causeway_yaw", 0, 20000),
    ("corridor_yaw", 0, 20000),
    ("dead_end", 0, 25000),
    ("doorway", 0, 20000),
    ("l_stairs", 0, 25000),
    ("platform_far_side", 0, 20000),
    ("stairs_head_on", 0, 25000),
    ("stairs_sideways", 0, 20000),
    ("stepping_stones", 0, 20000),
    ("stones_mixed", 0, 25000),
    ("switchback", 0, 25000),
    ("winder", 0, 25000),
    # planner11's worlds, written from docs/worlds.md before any planner ran on them; the
    # fewest of 3000, 6000, 10000 iterations that solve seed 0 (measured 10:55 UTC).
    ("corridor_135", 0, 3000),
    ("descent_first", 0, 3000),
    ("stairs_from_walkway", 0, 10000),
    ("stairs_yaw_1p1", 0, 3000),
    ("stones_generated", 0, 3000),
    ("three_flights", 0, 6000),
]


def test_every_solvable_hard_world_has_a_deterministic_solved_run() -> None:
    unsolvable = {"ledge_unsolvable", "gap_unsolvable"}
    assert {w for w, _, _ in SOLVED_BY_DEFAULT} == {p.stem for p in HARD} - unsolvable


@pytest.mark.parametrize(("name", "seed", "iterations"), SOLVED_BY_DEFAULT,
                         ids=[w for w, _, _ in SOLVED_BY_DEFAULT])
def test_default_planner_solves_the_hard_world_and_the_checker_accepts(
        name: str, seed: int, iterations: int, tmp_path, capsys) -> None:
    world = str(ROOT / "worlds" / "hard" / f"{name}.yaml")
    code, out = _in_process(capsys, "plan", world, "--iterations", str(iterations), "--seed",
                            str(seed), "-o", str(tmp_path))
    assert code == 0, out
    doc = json.loads((tmp_path / "footsteps.json").read_text())
    assert doc["planner"]["name"] == "rrtstar" and doc["planner"]["preset"] == "default"
    assert doc["result"]["success"] and doc["result"]["iterations"] == iterations
    code, out = _in_process(capsys, "check", world, str(tmp_path / "footsteps.json"))
    assert code == 0 and "plan ok" in out, out


def test_default_planner_run_of_a_hard_world_is_deterministic() -> None:
    from stairkit.planner import PlanOptions, plan_world

    prepared = prepare_world(ROOT / "worlds" / "hard" / "stairs_head_on.yaml")
    runs = [plan_world(prepared.world, prepared.robot, prepared.emap, prepared.clearance,
                       PlanOptions(criterion="steps", iterations=3000, seed=5))
            for _ in range(2)]
    trees = [r.search_tree for r in runs]
    n = trees[0].n
    assert n == trees[1].n and n > 100
    assert trees[0].sup[:n].tobytes() == trees[1].sup[:n].tobytes()
    assert trees[0].parent[:n].tobytes() == trees[1].parent[:n].tobytes()
