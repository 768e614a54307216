"""Write the corpus of bad inputs of tests/inputs/ (issue 15): ``python tests/inputs/generate.py``.

Every file written here must be refused by stairkit with exit 2, a one-line reason naming
the file, no traceback and no output file. The layout says how each file is used
(tests/inputs/test_corpus.py, benchmarks/robustness_corpus.py):

* ``footsteps/*.json``: ``stairkit check tests/data/flat_small.yaml FILE`` (and ``gait``);
* ``worlds/*.yaml``: ``stairkit build FILE``;
* ``robots/*.yaml``: the ``robot.yaml`` of a copy of robots/hrp4 built with ``build``;
* ``urdf/*.urdf``: the URDF of a copy of robots/hrp4;
* ``npz/replay_*.npz``: ``stairkit replay FILE --video out.mp4``;
* ``npz/gait_*.npz``, ``npz/elevation_*.npz``: read back by the strict npz readers;
* ``cli/*.args``: one command line per file (``{world}``: the small flat world).

The files are committed; this script documents how each was made and rewrites them.
"""

from __future__ import annotations

import copy
import io
import json
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import yaml

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
ROBOT_YAML = (REPO / "robots" / "hrp4" / "robot.yaml").read_text(encoding="utf-8")
URDF = (REPO / "robots" / "hrp4" / "hrp4.urdf").read_text(encoding="utf-8")
WORLD = (REPO / "tests" / "data" / "flat_small.yaml").read_text(encoding="utf-8")


def _plan() -> dict[str, Any]:
    """A valid plan on flat_small (two footsteps, one step), the base of the mutations."""
    points = [[0.0, 0.125 * (1 - k / 4), 0.04 * (1 - abs(k - 2) / 2)] for k in range(5)]
    points[-1] = [0.2, -0.125 + 0.25, 0.0]
    return {
        "format": "stairkit.footsteps/1", "world": "flat_small", "world_sha256": "",
        "robot": "hrp4",
        "planner": {"name": "rrtstar", "criterion": "steps", "budget_s": 1.0, "seed": 0},
        "result": {"success": False, "cost": 1.0, "iterations": 10, "tree_size": 3,
                   "time_s": 0.1},
        "timing": {"single_support_s": 0.6, "double_support_s": 0.4},
        "footsteps": [
            {"foot": "left", "x": 0.0, "y": 0.125, "z": 0.0, "yaw": 0.0, "t": 1.0},
            {"foot": "right", "x": 0.0, "y": -0.125, "z": 0.0, "yaw": 0.0, "t": 2.0},
            {"foot": "left", "x": 0.2, "y": 0.125, "z": 0.0, "yaw": 0.0, "t": 3.0},
        ],
        "swings": [{"from": 0, "to": 2, "apex": 0.04, "points": points}],
    }


def _mutated(edit: Any) -> str:
    doc = copy.deepcopy(_plan())
    edit(doc)
    return json.dumps(doc, indent=1)


def footsteps() -> dict[str, str | bytes]:
    """footsteps.json cases."""
    text = json.dumps(_plan(), indent=1)
    big = _plan()
    big["footsteps"] = [dict(big["footsteps"][k % 2], x=0.01 * k) for k in range(2000)]
    return {
        "apex_string": _mutated(lambda d: d["swings"][0].update(apex="high")),
        "t_null": _mutated(lambda d: d["footsteps"][1].update(t=None)),
        "t_string": _mutated(lambda d: d["footsteps"][1].update(t="x")),
        "points_ragged": _mutated(lambda d: d["swings"][0]["points"].__setitem__(2, [1, 2])),
        "points_string": _mutated(lambda d: d["swings"][0].update(points="[[0,0,0]]")),
        "timing_list": _mutated(lambda d: d.update(timing=[0.6, 0.4])),
        "result_list": _mutated(lambda d: d.update(result=[1])),
        "planner_string": _mutated(lambda d: d.update(planner="rrtstar")),
        "nan_coordinate": text.replace('"x": 0.2', '"x": NaN', 1),
        "infinity_coordinate": text.replace('"y": -0.125', '"y": -Infinity', 1),
        "huge_coordinate": _mutated(lambda d: d["footsteps"][2].update(x=1e308)),
        "huge_integer": text.replace('"seed": 0', '"seed": ' + "7" * 5000, 1),
        "non_utf8": text.encode().replace(b"rrtstar", b"rrt\xffstar", 1),
        "deep_nesting": "[" * 50_000 + "]" * 50_000,
        "feet_not_alternating": _mutated(lambda d: d["footsteps"][1].update(foot="left")),
        "too_many_footsteps": json.dumps(big),
        "wrong_format": _mutated(lambda d: d.update(format="stairkit.footsteps/9")),
        "not_an_object": "[1, 2, 3]",
        "empty": "",
        "truncated": text[: len(text) // 2],
        "duplicate_key": text.replace('"world": "flat_small",',
                                      '"world": "flat_small", "world": "x",', 1),
        "swing_indices": _mutated(lambda d: d["swings"][0].update(to=5)),
        "missing_swings": _mutated(lambda d: d.pop("swings")),
        "foot_number": _mutated(lambda d: d["footsteps"][0].update(foot=1)),
        "boolean_coordinate": _mutated(lambda d: d["footsteps"][0].update(x=True)),
    }


def _world(edit: Any) -> str:
    doc = yaml.safe_load(WORLD)
    edit(doc)
    return yaml.safe_dump(doc, sort_keys=False)


def worlds() -> dict[str, str | bytes]:
    """World cases (the world loader's own malformed cases live in tests/world)."""
    many = [{"rect": {"min": [0, 0], "max": [0.1, 0.1]}, "height": 0.1}] * 20_000
    return {
        "coordinate_1e308": _world(lambda d: d["goal"].update(center=[1e308, 0.0])),
        "radius_1e308": _world(lambda d: d["goal"].update(radius=1e308)),
        "extent_huge_integer": WORLD.replace("extent: [-0.5, -0.6, 2.3, 0.6]",
                                             "extent: [-0.5, -0.6, " + "9" * 400 + ", 0.6]"),
        "height_1e30": _world(lambda d: d.update(patches=[
            {"rect": {"min": [1, -0.5], "max": [1.2, 0.5]}, "height": 1e30}])),
        "height_1e308": _world(lambda d: d.update(patches=[
            {"circle": {"center": [1, 0], "radius": 0.2}, "height": 1e308}])),
        "many_patches": _world(lambda d: d.update(patches=many)),
        "long_name": WORLD.replace("name: flat_small", "name: " + "a" * 1_000_000),
        "many_events": _world(lambda d: d.update(
            patches=[{"name": "b", "rect": {"min": [1, 0.3], "max": [1.1, 0.4]}, "height": 0.1}],
            events=[{"at": 0.001 * k, "move": "b", "by": [0.0, 0.0]} for k in range(5000)])),
        "footprint_margin_100": _world(lambda d: d["planner"].update(footprint_margin=100)),
        "planner_nan": WORLD.replace("seed: 0}", "seed: 0, k_mu: .nan}"),
        "planner_unknown_key": _world(lambda d: d["planner"].update(r_negh=0.2)),
        "criterion_infinite_weight": _world(lambda d: d["planner"].update(
            criterion="1e999*steps")),
        "alias_bomb": "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
            f"{c}: &{c} [*{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}]\n"
            for p, c in zip("abcdefgh", "bcdefghi")) + WORLD,
        "deep_nesting": "stairkit: 1\nname: " + "[" * 100_000 + "]" * 100_000 + "\n",
        "non_utf8": WORLD.encode().replace(b"Small", b"Sm\xe9ll", 1),
        "python_tag": WORLD.replace("stairkit: 1", "stairkit: !!python/object/apply:os.system "
                                    "['echo pwned']"),
        "stairs_huge_rise": _world(lambda d: d.update(patches=[
            {"stairs": {"start": [1, 0], "yaw": 0, "width": 1, "tread": 0.3, "rise": 1e300,
                        "steps": 3, "from": 0}}])),
        "seed_negative": _world(lambda d: d["planner"].update(seed=-5)),
        "budget_infinite": WORLD.replace("budget: 1.0, seed", "budget: .inf, seed", 1),
    }


def _robot(edit: str, old: str) -> str:
    assert old in ROBOT_YAML, old
    return ROBOT_YAML.replace(old, edit, 1)


MARGIN = "  footprint_margin: 0.01"


def robots() -> dict[str, str | bytes]:
    """robot.yaml cases."""
    bomb = "x0: &x0 [a, a, a, a, a, a, a, a, a, a]\n" + "".join(
        f"x{i}: &x{i} [" + ", ".join([f"*x{i - 1}"] * 10) + "]\n" for i in range(1, 9))
    return {
        "alias_bomb": bomb + ROBOT_YAML,
        "non_utf8": ROBOT_YAML.encode().replace(b"HRP-4-like", b"HRP\xff4", 1),
        "deep_nesting": ROBOT_YAML + "extra: " + "[" * 100_000 + "]" * 100_000 + "\n",
        "r_neigh_string": _robot(f"  r_neigh: wide\n{MARGIN}", MARGIN),
        "r_neigh_list": _robot(f"  r_neigh: [0.1]\n{MARGIN}", MARGIN),
        "sole_frame_is_joint": _robot("left_frame: l_ankle_r", "left_frame: l_sole"),
        "sole_frame_missing": _robot("right_frame: nowhere", "right_frame: r_sole"),
        "delta_tiny": _robot("delta: 1.0e-9", "delta: 0.01"),
        "horizon_huge": _robot("horizon: 100000000", "horizon: 100"),
        "footprint_margin_100": _robot("footprint_margin: 100", "footprint_margin: 0.01"),
        "feet_size_negative": _robot("size: [-0.25, 0]", "size: [0.25, 0.13]"),
        "primitive_nan": _robot("x: [-0.08, .nan, 0.08, 0.16, 0.20]",
                                "x: [-0.08, 0.00, 0.08, 0.16, 0.20]"),
        "dh_tiny": _robot("dh: 1.0e-12", "dh: 0.02"),
        "unknown_key": _robot("  retire_aftr: 15", "  retire_after: 15"),
        "camera_width_string": _robot("width: wide", "width: 240"),
        "mapping_fuse_count_zero": _robot("fuse_count: 0", "fuse_count: 20"),
        "online_known_ratio": _robot("known_ratio: 1.5", "known_ratio: 0.9"),
        "control_rate_nan": _robot("rate: .nan", "rate: 100.0"),
        "urdf_outside_folder": _robot("urdf: ../../etc/passwd", "urdf: hrp4.urdf"),
        "urdf_dev_zero": _robot("urdf: /dev/zero", "urdf: hrp4.urdf"),
        "python_tag": _robot("gravity: !!python/object/apply:os.getcwd []", "gravity: 9.81"),
        "top_level_list": "- 1\n- 2\n",
        "empty": "",
    }


def _urdf(new: str, old: str) -> str:
    assert old in URDF, old
    return URDF.replace(old, new, 1)


def urdfs() -> dict[str, str | bytes]:
    """URDF cases."""
    first_mass = '<mass value="10.5"/>'
    mesh = '<geometry><mesh filename="{}"/></geometry>'
    box = '<geometry><box size="0.16 0.24 0.12"/></geometry>'
    return {
        "mass_negative": _urdf('<mass value="-1"/>', first_mass),
        "mass_nan": _urdf('<mass value="nan"/>', first_mass),
        "inertia_invalid": _urdf('ixx="0.063" ixy="0" ixz="0" iyy="0.035" iyz="0" izz="1.0"',
                                 'ixx="0.063" ixy="0" ixz="0" iyy="0.035" iyz="0" izz="0.0728"'),
        "mesh_outside_folder": _urdf(mesh.format("../../../etc/hostname"), box),
        "mesh_package_outside": _urdf(mesh.format("package://hrp4/../../../etc/hostname"), box),
        "mesh_package_missing": _urdf(mesh.format("package://hrp4/meshes/none.stl"), box),
        "mesh_dev_zero": _urdf(mesh.format("/dev/zero"), box),
        "billion_laughs": '<?xml version="1.0"?>\n<!DOCTYPE lolz [<!ENTITY lol "lol">' + "".join(
            f'<!ENTITY lol{i} "' + f"&lol{i - 1 if i > 1 else ''};" * 10 + '">'
            for i in range(1, 10)) + ']>\n' + URDF.split("?>", 1)[-1].replace(
            "<robot name=\"hrp4\">", "<robot name=\"&lol9;\">", 1),
        "external_entity": '<?xml version="1.0"?>\n<!DOCTYPE r [<!ENTITY x SYSTEM '
                           '"file:///etc/passwd">]>\n<robot name="&x;"></robot>\n',
        "not_xml": "robot: not xml\n",
        "origin_nan": _urdf('<origin xyz="nan 0 0" rpy="0 0 0"/>',
                            '<origin xyz="0 0 0" rpy="0 0 0"/>'),
    }


def _npz(**arrays: Any) -> bytes:
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    return buffer.getvalue()


def _replay(**changes: Any) -> bytes:
    t = np.arange(5) * 0.1
    arrays: dict[str, Any] = dict(
        format=np.array("stairkit.replay/1"), mjcf=np.array("<mujoco/>"),
        mode=np.array("kinematic"), time=t, qpos=np.zeros((5, 8)), com=np.zeros((5, 3)),
        zmp=np.zeros((5, 3)), com_ref=np.zeros((5, 3)), zmp_ref=np.zeros((5, 3)))
    arrays.update(changes)
    return _npz(**{k: v for k, v in arrays.items() if v is not None})


def _gait(**changes: Any) -> bytes:
    n = 5
    arrays: dict[str, Any] = dict(
        format=np.array("stairkit.gait/1"), time=np.arange(n) * 0.01, com=np.zeros((n, 3)),
        com_vel=np.zeros((n, 3)), zmp=np.zeros((n, 3)), box_center=np.zeros((n, 3)),
        box_yaw=np.zeros(n), qp_solve_s=np.zeros(n), box_size=np.full(3, 0.05),
        eta=np.float64(3.6))
    arrays.update(changes)
    return _npz(**{k: v for k, v in arrays.items() if v is not None})


def npzs() -> dict[str, str | bytes]:
    """npz cases (replay_, gait_, elevation_ prefixes say the reader)."""
    good = _replay()
    zip_bomb = io.BytesIO()
    with zipfile.ZipFile(zip_bomb, "w", zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("time.npy", b"\0" * 200_000_000)
    return {
        "replay_truncated": good[: len(good) // 2],
        "replay_empty": b"",
        "replay_time_0d": _replay(time=np.float64(1.0)),
        "replay_time_nan": _replay(time=np.array([0.0, np.nan, 0.2, 0.3, 0.4])),
        "replay_time_not_increasing": _replay(time=np.array([0.0, 0.2, 0.1, 0.3, 0.4])),
        "replay_time_last_1e9": _replay(time=np.array([0.0, 0.1, 0.2, 0.3, 1e9])),
        "replay_time_inf": _replay(time=np.array([0.0, 0.1, 0.2, 0.3, np.inf])),
        "replay_qpos_string": _replay(qpos=np.array([["a"] * 8] * 5)),
        "replay_qpos_short": _replay(qpos=np.zeros((4, 8))),
        "replay_missing_mjcf": _replay(mjcf=None),
        "replay_object_array": _npz(time=np.array([object()], dtype=object)),
        "replay_not_npy_members": zip_bomb.getvalue(),
        "replay_wrong_format": _replay(format=np.array("stairkit.gait/1")),
        "gait_time_nan": _gait(time=np.array([0.0, np.nan, 0.02, 0.03, 0.04])),
        "gait_com_string": _gait(com=np.array([["x"] * 3] * 5)),
        "gait_empty_time": _gait(time=np.zeros(0)),
        "gait_eta_missing": _gait(eta=None),
        "elevation_heights_float64": _npz(heights=np.zeros((2, 2)), origin=np.zeros(2),
                                          resolution=np.float64(0.1)),
        "elevation_resolution_zero": _npz(heights=np.zeros((2, 2), np.float32),
                                          origin=np.zeros(2), resolution=np.float64(0.0)),
    }


def cli_cases() -> dict[str, str | bytes]:
    """Command lines that must exit 2 (``{world}``: tests/data/flat_small.yaml)."""
    return {
        "budget_inf": "plan {world} --budget inf",
        "budget_nan": "plan {world} --budget nan",
        "budget_negative": "plan {world} --budget -1",
        "seed_negative": "plan {world} --seed -5",
        "iterations_zero": "plan {world} --iterations 0",
        "criterion_infinite_weight": "plan {world} --criterion 1e999*steps --iterations 10",
        "criterion_unknown": "plan {world} --criterion speed --iterations 10",
        "base_noise_nan": "simulate {world} --base-noise nan --iterations 10",
        "fps_huge": "replay {replay} --fps 1000000000 --video {out}/v.mp4",
        "video_directory": "replay {replay} --video {out}",
        "world_missing": "build {out}/none.yaml",
        "world_is_directory": "build {out}",
        "world_dev_zero": "build /dev/zero",
        "footsteps_dev_zero": "check {world} /dev/zero",
    }


KINDS = {"footsteps": (footsteps, ".json"), "worlds": (worlds, ".yaml"),
         "robots": (robots, ".yaml"), "urdf": (urdfs, ".urdf"), "npz": (npzs, ".npz"),
         "cli": (cli_cases, ".args")}


def main() -> None:
    """Rewrite every corpus file."""
    for kind, (make, suffix) in KINDS.items():
        folder = HERE / kind
        folder.mkdir(exist_ok=True)
        for old in folder.glob(f"*{suffix}"):
            old.unlink()
        for name, content in make().items():
            data = content if isinstance(content, bytes) else content.encode("utf-8")
            (folder / f"{name}{suffix}").write_bytes(data)
    print(sum(1 for _ in HERE.rglob("*") if _.is_file() and _.suffix != ".py"), "files")


if __name__ == "__main__":
    main()
