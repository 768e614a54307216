"""Fuzzing every reader: whatever the bytes, only a StairkitError with exit code 2 escapes.

Strategies mutate valid files (replace, delete, add, rename a value anywhere; type swaps;
numeric extremes), truncate them, and corrupt their encoding. ``max_examples`` is small
and ``deadline`` off so the suite stays fast on a loaded machine; raise
``STAIRKIT_FUZZ_EXAMPLES`` for a longer campaign.
"""

from __future__ import annotations

import copy
import io
import json
import os
import shutil
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from stairkit.errors import StairkitError
from stairkit.export.gait_files import read_gait_npz
from stairkit.export.replay_files import read_replay_npz
from stairkit.planner.footsteps import load_plan
from stairkit.robot import load_robot
from stairkit.world.jsondoc import parse_json
from stairkit.world.yamldoc import YamlProblem, compose_document
from tests.fixtures.documents import document_paths
from tests.inputs.generate import _gait, _plan, _replay

REPO = Path(__file__).resolve().parents[2]
HRP4 = REPO / "robots" / "hrp4"
EXAMPLES = int(os.environ.get("STAIRKIT_FUZZ_EXAMPLES", "25"))
FUZZ = settings(max_examples=EXAMPLES, deadline=None, database=None,
                suppress_health_check=[HealthCheck.too_slow,
                                       HealthCheck.function_scoped_fixture])

extremes = st.sampled_from([0, -1, 1e308, -1e308, 1e-308, 2**63, -(2**63) - 1, 10**400,
                            float("nan"), float("inf"), float("-inf"), 1e30, -5])
scalars = st.one_of(st.none(), st.booleans(), st.integers(-10**6, 10**6), extremes,
                    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=8),
                    st.sampled_from(["left", "right", "", "steps", "hole", "x" * 300]))
values = st.recursive(scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=6), inner, max_size=3)),
    max_leaves=8)


def _mutate(doc: Any, data: st.DataObject, rounds: int = 3) -> Any:
    doc = copy.deepcopy(doc)
    for _ in range(rounds):
        paths = document_paths(doc, max_items=3)[1:]
        if not paths:
            break
        path = data.draw(st.sampled_from(paths))
        parent = doc
        for part in path[:-1]:
            parent = parent[part]
        action = data.draw(st.sampled_from(["replace", "replace", "delete", "add", "rename"]))
        last = path[-1]
        if action == "replace":
            parent[last] = data.draw(values)
        elif action == "delete":
            del parent[last]
        elif action == "rename" and isinstance(parent, dict):
            parent[f"{last}x"] = parent.pop(last)
        elif action == "add" and isinstance(parent, dict):
            parent[data.draw(st.text(max_size=6))] = data.draw(values)
        elif action == "add" and isinstance(parent, list):
            parent.append(data.draw(values))
    return doc


def _corrupt(raw: bytes, data: st.DataObject) -> bytes:
    how = data.draw(st.sampled_from(["truncate", "byte", "none"]))
    if how == "truncate":
        return raw[: data.draw(st.integers(0, len(raw)))]
    if how == "byte" and raw:
        at = data.draw(st.integers(0, len(raw) - 1))
        return raw[:at] + bytes([data.draw(st.integers(0, 255))]) + raw[at + 1:]
    return raw


def _assert_only_input_errors(call: Any) -> None:
    try:
        call()
    except StairkitError as exc:
        assert exc.exit_code == 2, exc
        assert str(exc).strip(), type(exc)


@FUZZ
@given(data=st.data())
def test_footsteps_reader(tmp_path_factory: Any, data: st.DataObject) -> None:
    doc = _mutate(_plan(), data)
    text = json.dumps(doc, indent=1, allow_nan=True)
    path = tmp_path_factory.mktemp("plan") / "footsteps.json"
    path.write_bytes(_corrupt(text.encode("utf-8", "surrogatepass"), data))
    _assert_only_input_errors(lambda: load_plan(path))


@FUZZ
@given(text=st.text(max_size=200))
def test_json_and_yaml_documents_raise_only_their_problem(text: str) -> None:
    for parse in (parse_json, compose_document):
        try:
            parse(text)
        except YamlProblem as problem:
            assert problem.line >= 1


@settings(parent=FUZZ, max_examples=max(5, EXAMPLES // 2))
@given(data=st.data())
def test_robot_yaml_reader(tmp_path_factory: Any, data: st.DataObject) -> None:
    doc = _mutate(yaml.safe_load((HRP4 / "robot.yaml").read_text(encoding="utf-8")), data)
    folder = tmp_path_factory.mktemp("robot") / "r"
    shutil.copytree(HRP4, folder)
    raw = yaml.safe_dump(doc, allow_unicode=True).encode("utf-8", "surrogatepass")
    (folder / "robot.yaml").write_bytes(_corrupt(raw, data))
    _assert_only_input_errors(lambda: load_robot(folder))


@settings(parent=FUZZ, max_examples=max(5, EXAMPLES // 2))
@given(data=st.data(), number=st.sampled_from(["nan", "-1", "1e400", "0", "x", "inf"]))
def test_urdf_reader(tmp_path_factory: Any, data: st.DataObject, number: str) -> None:
    urdf = (HRP4 / "hrp4.urdf").read_text(encoding="utf-8")
    values = [v for v in ("10.5", "0.063", "0.16 0.24 0.12", "0 0 0") if v in urdf]
    target = data.draw(st.sampled_from(values))
    urdf = urdf.replace(f'"{target}"', f'"{number}"', data.draw(st.integers(1, 3)))
    folder = tmp_path_factory.mktemp("urdf") / "r"
    shutil.copytree(HRP4, folder)
    (folder / "hrp4.urdf").write_bytes(_corrupt(urdf.encode(), data))
    _assert_only_input_errors(lambda: load_robot(folder))


def _npz_bytes(arrays: dict[str, Any]) -> bytes:
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    return buffer.getvalue()


npz_values = st.sampled_from([
    np.float64(1.0), np.zeros(0), np.full(5, np.nan), np.array(["a"] * 5), np.zeros((5, 2)),
    np.arange(5) * 1e9, np.zeros((5, 8), np.float32), np.array([True] * 5), np.zeros((2, 2, 2)),
    np.array(1e308) * np.ones(5), np.arange(5)[::-1] * 0.1])


@FUZZ
@given(data=st.data(), kind=st.sampled_from(["replay", "gait"]))
def test_npz_readers(tmp_path_factory: Any, data: st.DataObject, kind: str) -> None:
    raw = _replay() if kind == "replay" else _gait()
    with np.load(io.BytesIO(raw)) as npz:
        arrays = {k: npz[k] for k in npz.files}
    for _ in range(data.draw(st.integers(0, 2))):
        name = data.draw(st.sampled_from(sorted(arrays)))
        if data.draw(st.booleans()):
            arrays[name] = data.draw(npz_values)
        else:
            del arrays[name]
    path = tmp_path_factory.mktemp("npz") / f"{kind}.npz"
    path.write_bytes(_corrupt(_npz_bytes(arrays), data))
    reader = read_replay_npz if kind == "replay" else read_gait_npz
    _assert_only_input_errors(lambda: reader(path))


@pytest.mark.parametrize("kind", ["replay", "gait"])
def test_npz_of_an_unsupported_zip_version_is_an_input_error(tmp_path: Path, kind: str) -> None:
    """A byte flipped into "version needed to extract" (zipfile: NotImplementedError)."""
    raw = bytearray(_npz_bytes(dict(np.load(io.BytesIO(_replay() if kind == "replay"
                                                       else _gait())))))
    central = raw.find(b"PK\x01\x02")
    raw[central + 6] = 64  # version needed: 6.4, more than zipfile reads
    path = tmp_path / f"{kind}.npz"
    path.write_bytes(bytes(raw))
    reader = read_replay_npz if kind == "replay" else read_gait_npz
    with pytest.raises(StairkitError) as info:
        reader(path)
    assert info.value.exit_code == 2 and "zip file version 6.4" in str(info.value)
