"""``stairkit build``: the five files, their formats, exit codes, atomic output."""

from __future__ import annotations

import contextlib
import importlib.util
import io
import re
import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

from stairkit.cli.main import main
from stairkit.export.build_files import BUILD_FILES
from stairkit.export.ply import read_point_cloud_ply

REPO = Path(__file__).resolve().parents[2]
SMALL = REPO / "tests" / "data" / "stairs_small.yaml"


def load_malformed_cases() -> list[tuple[str, str, int, str]]:
    path = REPO / "tests" / "world" / "malformed_cases.py"
    spec = importlib.util.spec_from_file_location("malformed_cases", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return list(module.CASES)


MALFORMED = load_malformed_cases()


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> tuple[Path, str]:
    out = tmp_path_factory.mktemp("build") / "stairs"
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        assert main(["build", str(SMALL), "-o", str(out)]) == 0
    return out, stdout.getvalue()


def test_build_writes_the_five_files(built) -> None:
    out, stdout = built
    assert sorted(p.name for p in out.iterdir()) == sorted(BUILD_FILES)
    assert re.search(r"\d+ x \d+ cells", stdout)
    assert "distinct heights" in stdout and "boxes" in stdout


def test_elevation_and_clearance_npz_follow_the_contract(built) -> None:
    out, _ = built
    with np.load(out / "elevation.npz") as npz:
        heights, origin, resolution = npz["heights"], npz["origin"], npz["resolution"]
    assert heights.dtype == np.float32 and heights.shape == (80, 210)
    assert origin.dtype == np.float64 and origin.tolist() == [-0.4, -0.8]
    assert resolution.dtype == np.float64 and resolution.shape == () and resolution == 0.02
    # row iy is y, column ix is x: the staircase climbs along x
    assert heights[40, 5] == 0.0 and heights[40, 80] == pytest.approx(0.24)
    with np.load(out / "clearance.npz") as npz:
        clearance = npz["clearance"]
        assert clearance.dtype == np.float32 and clearance.shape == heights.shape
        assert float(npz["threshold"]) == pytest.approx(0.16)
        np.testing.assert_array_equal(npz["origin"], origin)
        assert float(npz["resolution"]) == 0.02


def test_scene_loads_in_mujoco_with_the_robot(built) -> None:
    out, _ = built
    model = mujoco.MjModel.from_xml_path(str(out / "scene.xml"))
    assert model.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
    assert model.nkey >= 1 and model.nu > 0


def test_terrain_ply_has_one_point_per_finite_cell(built) -> None:
    out, _ = built
    heights = np.load(out / "elevation.npz")["heights"]
    points, colours = read_point_cloud_ply(out / "terrain.ply")
    finite = np.isfinite(heights)
    assert points.shape == (int(finite.sum()), 3)
    assert colours is not None and colours.shape == points.shape
    np.testing.assert_allclose(np.sort(points[:, 2]), np.sort(heights[finite]), atol=1e-6)
    # colours follow the height: two distinct heights, two distinct colours
    low = colours[points[:, 2] == 0.0][0]
    high = colours[np.isclose(points[:, 2], 0.24)][0]
    assert not np.array_equal(low, high)


def test_elevation_png_is_a_png(built) -> None:
    out, _ = built
    assert (out / "elevation.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_default_output_folder_is_build_world_name(tmp_path, monkeypatch, capsys) -> None:
    monkeypatch.chdir(tmp_path)
    flat = REPO / "tests" / "data" / "flat_small.yaml"
    assert main(["build", str(flat), "--no-robot"]) == 0
    folder = tmp_path / "build" / "flat_small"
    assert sorted(p.name for p in folder.iterdir()) == sorted(BUILD_FILES)
    model = mujoco.MjModel.from_xml_path(str(folder / "scene.xml"))
    assert model.njnt == 0  # --no-robot: terrain only
    assert "flat_small" in capsys.readouterr().out


@pytest.mark.parametrize(("case_id", "text", "line", "key"), MALFORMED,
                         ids=[case[0] for case in MALFORMED])
def test_malformed_world_exits_2_naming_line_and_key(
    case_id: str, text: str, line: int, key: str, tmp_path, capsys
) -> None:
    world = tmp_path / "bad.yaml"
    world.write_text(text, encoding="utf-8")
    out = tmp_path / "out"
    assert main(["build", str(world), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    first = err.splitlines()[0]
    assert f"{world}:{line}:" in first, err
    assert key in first.split(f"{world}:{line}:", 1)[1]
    assert "Traceback" not in err
    assert not out.exists() or not any(out.iterdir())


def test_malformed_world_through_the_entry_point(tmp_path) -> None:
    case_id, text, line, _ = MALFORMED[0]
    world = tmp_path / "bad.yaml"
    world.write_text(text, encoding="utf-8")
    out = tmp_path / "out"
    done = subprocess.run([sys.executable, "-m", "stairkit", "build", str(world), "-o", str(out)],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 2
    assert "Traceback" not in done.stderr and f"{world}:{line}:" in done.stderr
    assert not out.exists() or not any(out.iterdir())


@pytest.mark.parametrize("content", [b"\x00\xff binary", b"key: [unclosed", b"- just\n- a list\n"])
def test_not_a_world_file_exits_2(content: bytes, tmp_path, capsys) -> None:
    world = tmp_path / "junk.yaml"
    world.write_bytes(content)
    assert main(["build", str(world), "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert "junk.yaml" in err and "Traceback" not in err
    assert not (tmp_path / "out").exists()


def test_missing_world_file_exits_2(tmp_path, capsys) -> None:
    assert main(["build", str(tmp_path / "nope.yaml"), "-o", str(tmp_path / "out")]) == 2
    assert "nope.yaml" in capsys.readouterr().err


def test_failure_while_writing_leaves_nothing(tmp_path, monkeypatch, capsys) -> None:
    from stairkit.errors import ExportError
    from stairkit.export import build_files

    def fail(*args, **kwargs):
        raise ExportError("disk full (simulated)")

    monkeypatch.setattr(build_files, "write_terrain_ply", fail)
    out = tmp_path / "out"
    assert main(["build", str(SMALL), "-o", str(out), "--no-robot"]) == 2
    assert "disk full" in capsys.readouterr().err
    assert not out.exists() or not any(out.iterdir())  # no elevation.npz left behind


def test_help_explains_the_command(capsys) -> None:
    with pytest.raises(SystemExit) as info:
        main(["build", "--help"])
    assert info.value.code == 0
    text = capsys.readouterr().out
    for name in BUILD_FILES:
        assert name in text
    assert "-o" in text and "exit 2" in text


def test_unknown_robot_exits_2_listing_the_bundled_robots(tmp_path, capsys) -> None:
    text = (REPO / "tests" / "data" / "flat_small.yaml").read_text(encoding="utf-8")
    world = tmp_path / "robotless.yaml"
    world.write_text(text + "robot: no-such-robot\n", encoding="utf-8")
    out = tmp_path / "out"
    assert main(["build", str(world), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert "no-such-robot" in err and "hrp4" in err and "Traceback" not in err
    assert not out.exists() or not any(out.iterdir())
