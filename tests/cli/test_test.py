"""``stairkit test``: worlds' expectations pass, fail with exit 3, and bad input exits 2."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from stairkit.cli.main import main

DATA = Path(__file__).resolve().parents[1] / "data"


def _world(tmp_path: Path, expect: str, name: str = "flat.yaml") -> Path:
    text = (DATA / "flat_small.yaml").read_text(encoding="utf-8")
    head = text.split("expect:")[0]
    path = tmp_path / name
    path.write_text(head + expect, encoding="utf-8")
    return path


def test_plan_expectations_pass_and_report(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    world = _world(tmp_path, "expect:\n  plan: {iterations: 1000, seeds: [0, 1], "
                             "success_rate: 1.0, max_cost: 20}\n")
    report = tmp_path / "report.json"
    assert main(["test", str(world), "--report", str(report), "-v"]) == 0
    out = capsys.readouterr().out
    assert "PASS flat_small" in out and "2/2 runs" in out
    doc = json.loads(report.read_text())
    assert doc["format"] == "stairkit.test-report/1" and doc["passed"] is True
    checks = {c["name"]: c for c in doc["worlds"][0]["checks"]}
    assert set(checks) == {"plan.success_rate", "plan.max_cost"}
    assert checks["plan.success_rate"]["measured"] == 1.0
    assert checks["plan.max_cost"]["bound"] == "<= 20"
    assert not checks["plan.max_cost"]["performance"]  # iterations: deterministic
    # deterministic under iterations: the same numbers on a second run
    assert main(["test", str(world), "--report", str(tmp_path / "again.json")]) == 0
    again = json.loads((tmp_path / "again.json").read_text())
    assert [r["cost"] for r in again["worlds"][0]["checks"][1]["details"]["runs"]] == \
        [r["cost"] for r in checks["plan.max_cost"]["details"]["runs"]]


def test_failed_expectation_is_exit_3(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    world = _world(tmp_path, "expect:\n  plan: {budget: 0.5, seeds: [0], max_cost: 2}\n")
    report = tmp_path / "report.json"
    assert main(["test", str(world), "--no-simulate", "--report", str(report),
                 "-o", str(tmp_path / "art")]) == 3
    out = capsys.readouterr().out
    assert "FAIL flat_small" in out and "plan.max_cost [performance]" in out
    assert "(expected <= 2)" in out
    check = json.loads(report.read_text())["worlds"][0]["checks"][0]
    assert check["performance"] is True and check["measured"] > 2


def test_simulate_expectations_walk_the_plan(tmp_path: Path,
                                             capsys: pytest.CaptureFixture) -> None:
    world = _world(tmp_path, "expect:\n  plan: {iterations: 1000, seeds: [0]}\n"
                             "  simulate: {reaches_goal: true, falls: false, "
                             "max_landing_error: 0.05, min_zmp_margin: 0.0, steps: [2, 12], "
                             "max_force_ratio: 1.0, duration: [1, 30]}\n")
    report = tmp_path / "report.json"
    assert main(["test", str(world), "-v", "--report", str(report)]) == 0
    out = capsys.readouterr().out
    assert "ok   simulate.falls" in out and "ok   simulate.reaches_goal" in out
    checks = {c["name"]: c for c in json.loads(report.read_text())["worlds"][0]["checks"]}
    assert len(checks) == 7
    landing = checks["simulate.max_landing_error"]["details"]["landing_errors"]
    assert checks["simulate.max_landing_error"]["measured"] == max(landing)
    assert checks["simulate.steps"]["measured"] == len(landing)
    # a bound the walk cannot meet fails with measured against expected
    strict = _world(tmp_path, "expect:\n  plan: {iterations: 1000, seeds: [0]}\n"
                              "  simulate: {mode: kinematic, max_landing_error: 0.0, "
                              "steps: 1}\n", "strict.yaml")
    capsys.readouterr()
    assert main(["test", str(strict), "-o", str(tmp_path / "art")]) == 3
    out = capsys.readouterr().out
    assert "simulate.max_landing_error: largest landing error" in out
    assert "(expected <= 0)" in out and "(expected == 1)" in out


def test_online_expectations(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    world = _world(tmp_path, "expect:\n  simulate: {online: true, iterations: 600, "
                             "reaches_goal: true, map_known: 0.5, map_wrong_cells: 20, "
                             "steps: [2, 30], max_replan_s: 60}\n")
    report = tmp_path / "report.json"
    assert main(["test", str(world), "--report", str(report)]) == 0, capsys.readouterr().out
    checks = {c["name"]: c for c in json.loads(report.read_text())["worlds"][0]["checks"]}
    assert checks["simulate.max_replan_s"]["performance"] is True
    known = checks["simulate.map_known"]["measured"]
    assert 0.5 <= known <= 1.0 and checks["simulate.map_wrong_cells"]["measured"] >= 0


def test_online_physics_expectations(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    """`mode: physics` runs the on-line walk on the simulated robot (online_event.yaml: a
    crate appears at t = 1.5 s), and its falls, landings and R1-R3 at landing are checked."""
    text = (DATA / "online_event.yaml").read_text(encoding="utf-8").split("expect:")[0]
    world = tmp_path / "online_physics.yaml"
    world.write_text(text + "expect:\n  simulate: {online: true, mode: physics, iterations: "
                     "2000, reaches_goal: true, falls: false, landings_valid: true, "
                     "max_landing_error: 0.05}\n", encoding="utf-8")
    report = tmp_path / "report.json"
    assert main(["test", str(world), "--report", str(report)]) == 0, capsys.readouterr().out
    checks = {c["name"]: c for c in json.loads(report.read_text())["worlds"][0]["checks"]}
    assert set(checks) == {"simulate.reaches_goal", "simulate.falls",
                           "simulate.landings_valid", "simulate.max_landing_error"}
    details = checks["simulate.falls"]["details"]
    assert details["mode"] == "physics" and details["online"] is True
    assert details["fall"] is None and details["landing_failures"] == []
    # the simulated soles land near, not exactly on, their footsteps
    assert 0.0 < checks["simulate.max_landing_error"]["measured"] <= 0.05


def test_a_folder_stands_for_its_worlds(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    folder = tmp_path / "suite"
    (folder / "deeper").mkdir(parents=True)
    _world(folder, "expect:\n  plan: {iterations: 300, success_rate: 1.0}\n", "a.yaml")
    _world(folder / "deeper", "expect:\n  plan: {iterations: 300, max_cost: 0}\n", "b.yaml")
    report = tmp_path / "report.json"
    assert main(["test", str(folder), "--report", str(report)]) == 3
    assert "1 of 2 worlds passed" in capsys.readouterr().out
    files = [w["path"] for w in json.loads(report.read_text())["worlds"]]
    assert [Path(f).name for f in files] == ["a.yaml", "b.yaml"]
    (tmp_path / "empty").mkdir()
    assert main(["test", str(tmp_path / "empty")]) == 2
    assert "a folder with no *.yaml world file" in capsys.readouterr().err


def test_world_without_expectations_passes(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    world = _world(tmp_path, "")
    assert main(["test", str(world)]) == 0
    assert "no expectations" in capsys.readouterr().out


def test_bad_world_is_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("stairkit: 1\nname: Bad Name\n", encoding="utf-8")
    good = _world(tmp_path, "expect:\n  plan: {iterations: 100}\n")
    report = tmp_path / "report.json"
    # every world is validated before any runs: nothing is written
    assert main(["test", str(good), str(bad), "--report", str(report)]) == 2
    assert "bad.yaml:2" in capsys.readouterr().err
    assert not report.exists()
    assert main(["test", str(tmp_path / "missing.yaml")]) == 2
    typo = _world(tmp_path, "expect:\n  simulate: {max_landing_eror: 0.1}\n", "typo.yaml")
    assert main(["test", str(typo)]) == 2
    assert "did you mean 'max_landing_error'?" in capsys.readouterr().err
    assert main(["test", str(good), "-j", "0"]) == 2
