"""``stairkit test``: worlds' expectations pass, fail with exit 3, and bad input exits 2."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from stairkit.cli.main import main

DATA = Path(__file__).resolve().parents[1] / "data"


def _world(tmp_path: Path, expect: str) -> Path:
    text = (DATA / "flat_small.yaml").read_text(encoding="utf-8")
    head = text.split("expect:")[0]
    path = tmp_path / "flat.yaml"
    path.write_text(head + expect, encoding="utf-8")
    return path


def test_plan_expectations_pass_and_report(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    world = _world(tmp_path, "expect:\n  plan: {budget: 0.5, seeds: [0, 1], success_rate: 1.0,"
                             " max_cost: 20}\n")
    report = tmp_path / "report.json"
    assert main(["test", str(world), "--report", str(report)]) == 0
    out = capsys.readouterr().out
    assert "PASS flat_small" in out and "2/2 runs" in out
    doc = json.loads(report.read_text())
    assert doc["worlds"][0]["passed"] is True
    assert {c["name"] for c in doc["worlds"][0]["checks"]} == {"plan.success_rate",
                                                                "plan.max_cost"}


def test_failed_expectation_is_exit_3(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    world = _world(tmp_path, "expect:\n  plan: {budget: 0.5, seeds: [0], max_cost: 2}\n")
    assert main(["test", str(world), "--no-simulate"]) == 3
    out = capsys.readouterr().out
    assert "FAIL flat_small" in out and "plan.max_cost" in out


def test_simulate_expectations_walk_the_plan(tmp_path: Path,
                                             capsys: pytest.CaptureFixture) -> None:
    world = _world(tmp_path, "expect:\n  plan: {budget: 0.5, seeds: [0]}\n"
                             "  simulate: {reaches_goal: true, falls: false}\n")
    assert main(["test", str(world)]) == 0
    out = capsys.readouterr().out
    assert "simulate.falls" in out and "simulate.reaches_goal" in out


def test_world_without_expectations_passes(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    world = _world(tmp_path, "")
    assert main(["test", str(world)]) == 0
    assert "no expectations" in capsys.readouterr().out


def test_bad_world_is_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("stairkit: 1\nname: Bad Name\n", encoding="utf-8")
    assert main(["test", str(bad)]) == 2
    assert "bad.yaml:2" in capsys.readouterr().err
    assert main(["test", str(tmp_path / "missing.yaml")]) == 2
