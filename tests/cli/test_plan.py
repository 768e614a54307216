"""``stairkit plan`` and ``stairkit check``: outputs, exit codes, determinism."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from stairkit.cli.main import main
from tests.planner.validate import schema

ROOT = Path(__file__).resolve().parents[2]
SPACIOUS = str(ROOT / "worlds" / "spacious.yaml")


def plan(tmp: Path, *options: str) -> int:
    return main(["plan", SPACIOUS, "-o", str(tmp), *options])


@pytest.fixture(scope="module")
def planned(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("plan")
    assert plan(folder, "--iterations", "8000", "--seed", "0", "--tree-ply") == 0
    return folder


def test_plan_writes_valid_files_and_a_summary(planned, capsys) -> None:
    import jsonschema

    doc = json.loads((planned / "footsteps.json").read_text())
    jsonschema.validate(doc, schema())
    assert doc["world"] == "spacious" and doc["planner"]["name"] == "rrtstar"
    assert doc["planner"]["max_iterations"] == 8000 and doc["planner"]["budget_s"] is None
    assert doc["result"]["success"] and doc["result"]["iterations"] == 8000
    assert (planned / "plan.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    header = (planned / "tree.ply").read_text().splitlines()[:4]
    assert header[0] == "ply" and header[3].startswith("element vertex ")
    assert main(["check", SPACIOUS, str(planned / "footsteps.json")]) == 0
    out = capsys.readouterr().out
    assert "plan ok" in out


def test_summary_line(tmp_path, capsys) -> None:
    assert plan(tmp_path, "--iterations", "8000") == 0
    line = capsys.readouterr().out.strip()
    for word in ("success", "cost", "steps", "iterations", "tree size", "time"):
        assert word in line


def test_iterations_mode_is_bit_for_bit(planned, tmp_path) -> None:
    assert plan(tmp_path, "--iterations", "8000", "--seed", "0") == 0
    a = json.loads((planned / "footsteps.json").read_text())
    b = json.loads((tmp_path / "footsteps.json").read_text())
    assert a["footsteps"] == b["footsteps"] and a["swings"] == b["swings"]
    assert a["result"]["cost"] == b["result"]["cost"]


def test_no_plan_exits_3_and_writes_only_the_picture_of_the_search(tmp_path, capsys) -> None:
    assert plan(tmp_path / "out", "--iterations", "20") == 3
    err = capsys.readouterr().err
    assert "no plan" in err and "iterations" in err and "tree size" in err
    assert "closest distance" in err and "plan.png" in err
    # issue 8: an exit 3 draws the search so far; no footsteps.json is ever written
    assert {p.name for p in (tmp_path / "out").iterdir()} == {"plan.png"}


def test_a_failed_plan_removes_the_earlier_plan_of_its_folder(planned, tmp_path) -> None:
    folder = tmp_path / "again"
    folder.mkdir()
    for name in ("footsteps.json", "tree.ply"):
        (folder / name).write_bytes((planned / name).read_bytes())
    assert plan(folder, "--iterations", "20") == 3
    assert {p.name for p in folder.iterdir()} == {"plan.png"}


@pytest.mark.parametrize("options", [["--criterion", "speed"], ["--budget", "-1"],
                                     ["--iterations", "-5"], ["--planner", "dijkstra"]])
def test_bad_options_exit_2(tmp_path, options, capsys) -> None:
    try:
        code = plan(tmp_path, *options)
    except SystemExit as exc:  # argparse rejects unknown choices itself
        code = int(exc.code)
    assert code == 2
    assert "Traceback" not in capsys.readouterr().err


def test_check_names_the_first_failing_footstep(planned, tmp_path, capsys) -> None:
    doc = json.loads((planned / "footsteps.json").read_text())
    doc["footsteps"][3]["z"] += 0.05
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc))
    assert main(["check", SPACIOUS, str(bad)]) == 3
    err = capsys.readouterr().err
    assert "footstep 3" in err and "R1" in err
    assert main(["check", SPACIOUS, str(tmp_path / "missing.json")]) == 2


def test_astar_planner(tmp_path) -> None:
    assert plan(tmp_path, "--planner", "astar", "--iterations", "2000") == 0
    doc = json.loads((tmp_path / "footsteps.json").read_text())
    assert doc["planner"]["name"] == "astar"
    assert main(["check", SPACIOUS, str(tmp_path / "footsteps.json")]) == 0
