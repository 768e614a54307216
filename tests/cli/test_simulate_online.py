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


def test_a_violated_landing_is_named_with_its_cells() -> None:
    from stairkit.cli.online import landing_summary
    from stairkit.sim.online.checks import LandingCheck

    good = LandingCheck(index=3, time=4.0, ok=True, requirement=None, message="ok",
                        height_error=0.0)
    bad = LandingCheck(index=7, time=9.25, ok=False, requirement="R1",
                       message="footstep 2 (left): R1: the enlarged footprint does not lie "
                               "on one patch", height_error=0.01, map_wrong=0, map_unknown=5)
    assert landing_summary([good, good]) == "ok"
    line = landing_summary([good, bad, bad])
    assert line.startswith("VIOLATED at 2 of 3 (first: step 7 at t = 9.2 s: footstep 2")
    assert line.endswith("; under it 5 cells unknown, 0 wrong on the robot's map)")
