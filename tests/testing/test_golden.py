"""Golden files: comparison rules, the --update-golden round trip, a regression caught."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest

from stairkit.cli.main import main
from stairkit.testing.golden import compare_plans, compare_walks, golden_path
from stairkit.world import GoldenTolerance
from tests.testing.worlds import WALL_ON_PATH, world_copy


def _plan(n: int) -> dict:
    steps = [{"foot": "left" if k % 2 else "right", "x": 0.1 * k, "y": 0.0, "z": 0.0,
              "yaw": 0.0, "t": float(k)} for k in range(n)]
    swings = [{"from": j, "to": j + 2, "apex": 0.02, "points": [[0.0, 0.0, 0.0]]}
              for j in range(n - 2)]
    return {"cost": float(n - 2), "footsteps": steps, "swings": swings}


def test_compare_plans_names_the_first_differing_footstep() -> None:
    golden = _plan(8)
    assert compare_plans(golden, copy.deepcopy(golden)) is None
    moved = copy.deepcopy(golden)
    moved["footsteps"][5]["y"] += 1e-12  # bit for bit: the smallest change counts
    moved["footsteps"][6]["x"] += 0.3
    diff = compare_plans(golden, moved)
    assert diff is not None and diff.footstep == 5 and "footstep 5 differs" in diff.message
    longer = _plan(10)
    diff = compare_plans(golden, longer)
    assert diff is not None and diff.footstep == 8 and "footstep 8 is new" in diff.message
    diff = compare_plans(longer, golden)
    assert diff is not None and diff.footstep == 8 and "missing" in diff.message
    swing = copy.deepcopy(golden)
    swing["swings"][3]["apex"] = 0.05
    diff = compare_plans(golden, swing)
    assert diff is not None and diff.footstep == 5 and "swing 3" in diff.message


def test_compare_walks_uses_the_world_tolerances() -> None:
    golden = {"mode": "physics", "online": False, "reaches_goal": True, "falls": False,
              "steps": 4, "duration_s": 8.0, "landing_errors": [0.001, 0.002, 0.003, 0.004],
              "com_error_max": 0.01, "zmp_error_max": 0.05, "zmp_error_rms": 0.02}
    now = dict(golden, landing_errors=[0.001, 0.002, 0.009, 0.004], zmp_error_max=0.052)
    assert compare_walks(golden, now, GoldenTolerance(landing_error=0.01)) == []
    found = compare_walks(golden, now, GoldenTolerance(landing_error=0.005))
    assert len(found) == 1 and found[0].startswith("footstep 4: landing error")
    found = compare_walks(golden, dict(now, falls=True), GoldenTolerance(tracking=0.001,
                                                                         landing_error=1))
    assert found[0] == "falls: golden False, now True"
    assert any(f.startswith("zmp_error_max") for f in found)


def test_update_golden_round_trip_and_regression_caught(tmp_path: Path,
                                                         capsys: pytest.CaptureFixture) -> None:
    world = world_copy(tmp_path)
    art = tmp_path / "report"
    golden_file = golden_path(world)
    assert golden_file == tmp_path / "wall_small.golden.json"
    assert main(["test", str(world), "--update-golden", "-o", str(art)]) == 0
    doc = json.loads(golden_file.read_text())
    assert doc["format"] == "stairkit.golden/1" and doc["walk"] is None
    plan = doc["plan"]
    assert plan["seed"] == 0 and plan["iterations"] == 1500 and len(plan["footsteps"]) >= 3
    # Unchanged world and code: the golden plan is met bit for bit, and writing it again
    # gives the same file (deterministic under iterations).
    capsys.readouterr()
    assert main(["test", str(world), "-v", "-o", str(art)]) == 0
    assert "ok   golden.plan" in capsys.readouterr().out
    before = golden_file.read_bytes()
    assert main(["test", str(world), "--update-golden", "-o", str(art)]) == 0
    assert golden_file.read_bytes() == before
    # The wall moved onto the golden path: the plan changes, the check names the first
    # differing footstep and draws the golden plan beside the new one.
    moved = world_copy(tmp_path, "moved.yaml", wall=WALL_ON_PATH)
    golden_path(moved).write_bytes(before)
    report = tmp_path / "moved.json"
    capsys.readouterr()
    assert main(["test", str(moved), "-o", str(art), "--report", str(report)]) == 3
    out = capsys.readouterr().out
    assert "FAIL wall_small" in out and "golden.plan" in out
    assert main(["plan", str(moved), "--iterations", "1500", "--seed", "0",
                 "-o", str(tmp_path / "plan")]) == 0
    now = json.loads((tmp_path / "plan" / "footsteps.json").read_text())["footsteps"]
    first = next(i for i, (a, b) in enumerate(zip(plan["footsteps"], now)) if a != b)
    assert f"footstep {first} differs" in out
    check = next(c for w in json.loads(report.read_text())["worlds"] for c in w["checks"]
                 if c["name"] == "golden.plan")
    assert check["status"] == "failed" and check["measured"] == first
    picture = art / "wall_small" / "golden-diff.png"
    assert check["artifacts"] == [str(picture)] and picture.read_bytes()[:4] == b"\x89PNG"


def test_update_golden_needs_iterations(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    world = world_copy(tmp_path, expect="expect:\n  plan: {budget: 0.2}\n")
    assert main(["test", str(world), "--update-golden"]) == 2
    assert "set expect.plan.iterations" in capsys.readouterr().err
    assert not golden_path(world).exists()


def test_corrupt_golden_file_is_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    world = world_copy(tmp_path)
    golden_path(world).write_text('{"format": "other"}', encoding="utf-8")
    assert main(["test", str(world)]) == 2
    assert "wall_small.golden.json: format: expected 'stairkit.golden/1'" in \
        capsys.readouterr().err


def test_golden_walk_round_trip_and_tolerance(tmp_path: Path,
                                              capsys: pytest.CaptureFixture) -> None:
    world = world_copy(tmp_path, expect=(
        "expect:\n  plan: {iterations: 1500, seeds: [0]}\n"
        "  simulate: {mode: kinematic, reaches_goal: true}\n"
        "  golden: {landing_error: 0.002}\n"))
    art = str(tmp_path / "art")
    assert main(["test", str(world), "--update-golden", "-o", art]) == 0
    golden_file = golden_path(world)
    doc = json.loads(golden_file.read_text())
    walk = doc["walk"]
    assert walk["mode"] == "kinematic" and walk["reaches_goal"] is True
    assert len(walk["landing_errors"]) == len(doc["plan"]["footsteps"]) - 2
    capsys.readouterr()
    assert main(["test", str(world), "-v", "-o", art]) == 0
    assert "ok   golden.walk: walk summary within the golden tolerances" in \
        capsys.readouterr().out
    # a golden landing error 3 mm off the walk's, beyond the world's 2 mm tolerance
    walk["landing_errors"][1] += 0.003
    golden_file.write_text(json.dumps(doc), encoding="utf-8")
    assert main(["test", str(world), "-o", art]) == 3
    out = capsys.readouterr().out
    assert "FAIL golden.walk: walk differs from the golden summary: footstep 3: landing " \
           "error" in out and "(tolerance 0.002 m)" in out
