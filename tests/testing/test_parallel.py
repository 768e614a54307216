"""`stairkit test -j N`: worlds as Ray tasks give the reports of a serial run, in order."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from stairkit.cli.main import main
from tests.testing.worlds import WALL_ON_PATH, world_copy

# The wall beside the path: 5 steps; across it: 8 steps at 800 iterations with R3's body
# volume (seeds 0, 1; 9 before the plan refinement of 4721087), so max_cost 6 passes
# wall_small and fails wall_on_path (exit 3).
_EXPECT = "expect:\n  plan: {iterations: 800, seeds: [0, 1], success_rate: 1.0, max_cost: 6}\n"


def test_ray_jobs_match_the_serial_run(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    pytest.importorskip("ray")
    beside = world_copy(tmp_path, "a.yaml", expect=_EXPECT)
    on_path = world_copy(tmp_path, "b.yaml", expect=_EXPECT, wall=WALL_ON_PATH)
    on_path.write_text(on_path.read_text().replace("name: wall_small", "name: wall_on_path"))
    serial, parallel = tmp_path / "serial.json", tmp_path / "parallel.json"
    art = str(tmp_path / "art")
    codes = [main(["test", str(beside), str(on_path), "--report", str(serial), "-o", art]),
             main(["test", str(beside), str(on_path), "--report", str(parallel), "-j", "2",
                   "-o", art])]
    assert codes == [3, 3]
    err = capsys.readouterr().err
    if "Ray did not start" in err:
        pytest.skip(f"Ray could not start on this machine: {err.strip()}")

    def numbers(path: Path) -> list:
        return [(w["world"], [(c["name"], c["status"], c["measured"],
                               [(r["seed"], r["cost"], r["iterations"])
                                for r in c["details"]["runs"]]) for c in w["checks"]])
                for w in json.loads(path.read_text())["worlds"]]

    assert numbers(parallel) == numbers(serial)  # same order, same numbers bit for bit
    assert [w for w, _ in numbers(serial)] == ["wall_small", "wall_on_path"]
