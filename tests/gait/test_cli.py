"""``stairkit gait``: files, exit codes, nothing half-written."""

from pathlib import Path

import pytest

from stairkit.cli.main import main
from stairkit.export.gait_files import read_gait_npz
from tests.fixtures.gait_plans import stair_walk, straight_walk

WORLDS = Path(__file__).resolve().parents[2] / "worlds"


def test_gait_from_footsteps_file(tmp_path, capsys):
    plan_file = tmp_path / "footsteps.json"
    plan_file.write_text(stair_walk(n_up=2, n_down=2).to_json())
    out = tmp_path / "out"
    assert main(["gait", str(WORLDS / "rod.yaml"), "--footsteps", str(plan_file),
                 "-o", str(out)]) == 0
    assert "rod: 8 steps" in capsys.readouterr().out
    data = read_gait_npz(out / "gait.npz")
    assert data["qp_solve_s"].min() > 0.0 and data["com"][:, 2].max() > 0.9
    assert (out / "gait.png").stat().st_size > 20_000
    assert sorted(p.name for p in out.iterdir()) == ["gait.npz", "gait.png"]


def test_unrealizable_plan_exits_3_and_writes_nothing(tmp_path, capsys):
    plan_file = tmp_path / "footsteps.json"
    plan_file.write_text(straight_walk(n_steps=4, length=0.65).to_json())
    out = tmp_path / "out"
    assert main(["gait", str(WORLDS / "rod.yaml"), "--footsteps", str(plan_file),
                 "-o", str(out)]) == 3
    err = capsys.readouterr().err
    assert "stairkit gait: step 0 at t = 1.60 s" in err and "v_max" in err
    assert not out.exists() or not any(out.iterdir())


def test_bad_footsteps_file_exits_2(tmp_path, capsys):
    bad = tmp_path / "footsteps.json"
    bad.write_text("{\"format\": \"stairkit.footsteps/1\", \"footsteps\": 3}")
    assert main(["gait", str(WORLDS / "rod.yaml"), "--footsteps", str(bad),
                 "-o", str(tmp_path / "o")]) == 2
    assert "footsteps: expected a list" in capsys.readouterr().err
    assert main(["gait", str(WORLDS / "rod.yaml"), "--footsteps", str(tmp_path / "none"),
                 "-o", str(tmp_path / "o")]) == 2


@pytest.mark.parametrize("method", ["fast"])
def test_gait_plans_the_world_itself(tmp_path, method):
    out = tmp_path / "spacious"
    code = main(["gait", str(WORLDS / "spacious.yaml"), "--iterations", "20000", "--seed", "0",
                 "--method", method, "-o", str(out)])
    assert code == 0
    data = read_gait_npz(out / "gait.npz")
    assert data["footsteps"].shape[0] >= 4
