"""robot.yaml read once against the key tables: every error with its line, defaults once."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest
import yaml

from stairkit.cli.main import main
from stairkit.errors import RobotError
from stairkit.robot import load_robot
from stairkit.robot.online_params import CameraParams, MappingParams, OnlineParams
from stairkit.world import PLANNER_KEYS, parse_world
from stairkit.world.planner_keys import DEFAULT_MAX_STATES

REPO = Path(__file__).resolve().parents[2]
HRP4 = REPO / "robots" / "hrp4"
TEXT = (HRP4 / "robot.yaml").read_text(encoding="utf-8")
FLAT = REPO / "tests" / "data" / "flat_small.yaml"


def _folder(tmp_path: Path, text: str | None = None, urdf: str | None = None) -> Path:
    folder = tmp_path / "robot"
    shutil.copytree(HRP4, folder)
    if text is not None:
        (folder / "robot.yaml").write_text(text, encoding="utf-8")
    if urdf is not None:
        (folder / "hrp4.urdf").write_text(urdf, encoding="utf-8")
    return folder


def _line_of(text: str, needle: str) -> int:
    return text[: text.index(needle)].count("\n") + 1


def test_the_bundled_robot_loads_every_section_with_its_defaults() -> None:
    robot = load_robot("hrp4")
    assert robot.control is not None and robot.control.torso_link == "torso"
    assert robot.online.planner == OnlineParams()  # robot.yaml repeats the paper's values
    assert robot.online.camera == CameraParams() and robot.online.mapping == MappingParams()
    assert robot.planner.goal_bias == 0.05 and robot.planner.retire_after == 15
    assert robot.planner.neighbourhood == "reach"
    assert robot.planner.extra == {"preset": "default", "max_states": DEFAULT_MAX_STATES,
                                   "field_bias": 0.8, "field_spread": 2.0, "field_k_mu": 0.0,
                                   "adjust_shift": 0.06, "adjust_turn": 0.2,
                                   "goal_margin": 0.015}
    assert robot.planner.primitives_right_support.shape == (20, 3)
    assert len(robot.sha256) == 64


def test_every_error_is_reported_at_once_with_its_line(tmp_path: Path) -> None:
    text = (TEXT.replace("r_b: 0.25", "r_b: wide").replace("horizon: 100", "horizon: 1.5")
            .replace("outlier_count: 2 ", "outlier_count: 0 ").replace("width: 240", "widht: 240"))
    with pytest.raises(RobotError) as info:
        load_robot(_folder(tmp_path, text))
    errors = info.value.errors
    assert info.value.exit_code == 2 and len(errors) == 4, errors
    want = [("r_b: wide", "planner.r_b: expected a finite number"),
            ("horizon: 1.5", "gait.horizon: expected an integer"),
            ("widht: 240", "online.camera.widht: unknown key; did you mean 'width'?"),
            ("outlier_count: 0 ", "online.mapping.outlier_count: expected an integer in [1")]
    for needle, message in want:
        line = _line_of(text, needle)
        assert any(re.fullmatch(rf".*robot\.yaml:{line}: {re.escape(message)}.*", e)
                   for e in errors), (needle, errors)


@pytest.mark.parametrize(("old", "new", "key"), [
    ("delta: 0.01", "delta: 1.0e-9", "gait.delta"),
    ("horizon: 100", "horizon: 100000000", "gait.horizon"),
    ("footprint_margin: 0.01", "footprint_margin: 100", "planner.footprint_margin"),
    ("size: [0.25, 0.13]", "size: [-0.25, 0]", r"feet.size\[0\]"),
    ("dh: 0.02", "dh: 1.0e-4", "planner.dh"),
    ("left_frame: l_sole", "left_frame: l_ankle_r", "feet.left_frame"),
    ("physics_timestep: 0.002", "physics_timestep: 0.05", "control.physics_timestep"),
])
def test_out_of_range_values_name_their_key(tmp_path: Path, old: str, new: str,
                                            key: str) -> None:
    text = TEXT.replace(old, new, 1)
    with pytest.raises(RobotError, match=rf"robot\.yaml:{_line_of(text, new)}: {key}: "):
        load_robot(_folder(tmp_path, text))


@pytest.mark.parametrize(("old", "new", "message"), [
    ('<mass value="10.5"/>', '<mass value="-1"/>', "mass: expected a positive finite mass"),
    ('<box size="0.16 0.24 0.12"/>', '<mesh filename="package://hrp4/../../x.stl"/>',
     "outside the robot folder"),
    ('<box size="0.16 0.24 0.12"/>', '<mesh filename="/dev/zero"/>', "outside the robot folder"),
    ('<robot name="hrp4">', '<!DOCTYPE r [<!ENTITY a "aaaa">]>\n<robot name="&a;">',
     "expected no <!DOCTYPE>"),
])
def test_untrusted_urdf_is_refused_before_any_library_reads_it(tmp_path: Path, old: str,
                                                                new: str, message: str) -> None:
    urdf = (HRP4 / "hrp4.urdf").read_text(encoding="utf-8").replace(old, new, 1)
    with pytest.raises(RobotError, match=re.escape(message)) as info:
        load_robot(_folder(tmp_path, urdf=urdf))
    assert re.match(r".*hrp4\.urdf:\d+: ", str(info.value))


def test_a_mesh_inside_the_folder_is_accepted(tmp_path: Path) -> None:
    urdf = (HRP4 / "hrp4.urdf").read_text(encoding="utf-8").replace(
        '<box size="0.16 0.24 0.12"/>', '<mesh filename="package://hrp4/meshes/a.stl"/>', 1)
    folder = _folder(tmp_path, urdf=urdf)
    (folder / "meshes").mkdir()
    (folder / "meshes" / "a.stl").write_bytes(b"solid a\nendsolid a\n")
    assert load_robot(folder).name == "hrp4"


def test_world_overrides_use_the_same_planner_table() -> None:
    overridable = {k.name for k in PLANNER_KEYS if k.world}
    assert {"footprint_margin", "r_neigh", "goal_bias", "sampling"} <= overridable
    doc = yaml.safe_load(FLAT.read_text(encoding="utf-8"))
    doc["planner"] = {"footprint_margin": 0.7}
    with pytest.raises(Exception, match=r"planner.footprint_margin: expected a finite number "
                       r"in \[0, 0.5\]"):
        parse_world(yaml.safe_dump(doc))


def test_optimal_weight_is_a_world_key_and_not_a_robot_default() -> None:
    # A world may ask the optimal planner for a bounded-suboptimal search; the robot's
    # planner section does not carry the key (its defaults, and campaign robot keys, stay).
    assert "optimal_weight" not in load_robot("hrp4").planner.extra
    doc = yaml.safe_load(FLAT.read_text(encoding="utf-8"))
    doc["planner"] = {"optimal_weight": 1.5}
    assert parse_world(yaml.safe_dump(doc)).planner.extra["optimal_weight"] == 1.5
    doc["planner"] = {"optimal_weight": 0.5}
    with pytest.raises(Exception, match=r"planner.optimal_weight: expected a finite number "
                       r"in \[1, 10\]"):
        parse_world(yaml.safe_dump(doc))


def test_check_applies_the_world_planner_overrides_like_plan(tmp_path: Path, capsys) -> None:
    out = tmp_path / "plan"
    assert main(["plan", str(FLAT), "--iterations", "1500", "-o", str(out)]) == 0
    plan = out / "footsteps.json"
    assert main(["check", str(FLAT), str(plan)]) == 0
    doc = yaml.safe_load(FLAT.read_text(encoding="utf-8"))
    doc["planner"]["dx_plus"] = 0.05  # the world allows shorter steps than the plan's
    tight = tmp_path / "tight.yaml"
    tight.write_text(yaml.safe_dump(doc), encoding="utf-8")
    capsys.readouterr()
    assert main(["check", str(tight), str(plan)]) == 3
    assert "R2" in capsys.readouterr().err


def test_docs_list_every_key_of_the_robot_tables() -> None:
    from stairkit.robot.loader import ROBOT_KEYS
    from stairkit.world.keytable import SECTION, SECTION_LIST

    def names(table, prefix=""):
        for key in table:
            yield prefix + key.name
            if key.kind in (SECTION, SECTION_LIST):
                yield from names(key.table, prefix + key.name
                                 + ("[]." if key.kind == SECTION_LIST else "."))

    text = (REPO / "docs" / "formats.md").read_text(encoding="utf-8")
    missing = [name for name in names(ROBOT_KEYS) if f"| `{name}` |" not in text]
    assert not missing, missing


def test_the_long_step_variant_carries_the_same_urdf() -> None:
    long, base = load_robot("hrp4-long"), load_robot("hrp4")
    assert long.urdf_path.read_bytes() == base.urdf_path.read_bytes()
    assert long.urdf_path.parent.name == "hrp4-long"
    assert long.planner.dx_plus > base.planner.dx_plus
