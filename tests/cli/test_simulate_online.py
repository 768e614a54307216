"""``stairkit simulate --online``: the on-line walk through the command line."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from stairkit.cli.main import main
from stairkit.maps import ElevationMap
from stairkit.planner.footsteps import load_plan

DATA = Path(__file__).resolve().parents[1] / "data"


def test_online_walk_writes_its_files(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    out = tmp_path / "out"
    code = main(["simulate", str(DATA / "flat_small.yaml"), "--online", "--mode", "kinematic",
                 "--iterations", "1500", "-o", str(out)])
    assert code == 0, capsys.readouterr().err
    assert "goal reached" in capsys.readouterr().out
    assert {p.name for p in out.iterdir()} == {"replay.npz", "trajectory.ply", "footsteps.json",
                                               "map.npz", "map.ply", "map_sequence.npz",
                                               "online.png"}
    plan = load_plan(out / "footsteps.json")
    assert plan.n_steps >= 3
    final = ElevationMap.load_npz(out / "map.npz")
    assert np.isnan(final.heights).any() and np.isfinite(final.heights).any()
    with np.load(out / "replay.npz") as replay:
        assert str(replay["mode"]) == "kinematic"


def test_online_footsteps_are_rejected(tmp_path: Path) -> None:
    world = str(DATA / "flat_small.yaml")
    assert main(["simulate", world, "--online", "--footsteps", "x.json",
                 "-o", str(tmp_path)]) == 2
    assert not any(tmp_path.iterdir())
