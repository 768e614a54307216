"""Malformed worlds: each is rejected with FILE:LINE: key: what was expected."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from stairkit.errors import InputError, WorldError
from stairkit.world import WorldValidationError, load_world, parse_world

from .malformed_cases import BASE, CASES, insert_after, replace_lines

LINE_FORMAT = re.compile(r"^(?P<file>.+?):(?P<line>\d+): (?P<key>\S+): (?P<what>.+)$")


def test_base_document_is_valid() -> None:
    world = parse_world(BASE)
    assert world.name == "bad" and len(world.patches) == 1


def test_there_are_at_least_twenty_distinct_cases() -> None:
    ids = [case[0] for case in CASES]
    assert len(ids) >= 20 and len(set(ids)) == len(ids)
    assert len({case[1] for case in CASES}) == len(CASES)


@pytest.mark.parametrize(("case_id", "text", "line", "key"), CASES, ids=[c[0] for c in CASES])
def test_malformed_world_names_line_and_key(case_id: str, text: str, line: int, key: str) -> None:
    with pytest.raises(WorldError) as info:
        parse_world(text, source="bad.yaml")
    error = info.value
    assert isinstance(error, WorldValidationError) and error.exit_code == 2
    lines = str(error).splitlines()
    assert lines == error.errors and lines
    for entry in lines:
        match = LINE_FORMAT.match(entry)
        assert match is not None, entry
        assert match["file"] == "bad.yaml"
        assert match["what"].startswith(("expected", "missing", "unknown key", "criterion")), entry
    first = LINE_FORMAT.match(lines[0])
    assert first is not None
    assert int(first["line"]) == line, lines[0]
    assert key in first["key"], lines[0]


SOME_CASES = CASES[::7]


@pytest.mark.parametrize(("case_id", "text", "line", "key"), SOME_CASES,
                         ids=[c[0] for c in SOME_CASES])
def test_load_world_reports_the_file_path(tmp_path: Path, case_id: str, text: str, line: int,
                                          key: str) -> None:
    path = tmp_path / "world.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(WorldError) as info:
        load_world(path)
    assert str(info.value).startswith(f"{path}:{line}: ")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["world.yaml"]


def test_every_error_of_a_file_is_reported_in_line_order() -> None:
    text = replace_lines(4, 4, "  resolution: -1")
    text = text.replace("height: 0.2", "height: tall").replace("support: left", "support: up")
    text = text.replace("[3.5, 2.5]", "[3.5]") + "colour: red\n"
    with pytest.raises(WorldError) as info:
        parse_world(text, source="w.yaml")
    assert isinstance(info.value, WorldValidationError)
    errors = info.value.errors
    assert [int(e.split(":")[1]) for e in errors] == [4, 9, 14, 16, 17]
    assert [e.split(": ")[1] for e in errors] == [
        "map.resolution", "patches[0].height", "start.support", "goal.center", "colour"]


def test_unknown_key_suggests_the_closest_valid_key() -> None:
    with pytest.raises(WorldError, match=r"did you mean 'support'\?"):
        parse_world(BASE.replace("support: left", "suport: left"))


def test_missing_file_and_non_utf8_bytes(tmp_path: Path) -> None:
    with pytest.raises(WorldError, match="cannot read the world file"):
        load_world(tmp_path / "absent.yaml")
    path = tmp_path / "latin1.yaml"
    path.write_bytes(BASE.replace("name: bad", "name: caf\xe9").encode("latin-1"))
    with pytest.raises(WorldError) as info:
        load_world(path)
    assert str(info.value).startswith(f"{path}:2: ")


def test_memory_guard_limit_from_argument_and_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    # BASE is 40 x 30 = 1200 cells.
    assert parse_world(BASE, max_cells=1200).map.n_cells == 1200
    with pytest.raises(WorldError, match="at most 1199 cells"):
        parse_world(BASE, max_cells=1199)
    monkeypatch.setenv("STAIRKIT_MAX_CELLS", "1000")
    with pytest.raises(WorldError, match="STAIRKIT_MAX_CELLS"):
        parse_world(BASE)
    assert parse_world(BASE, max_cells=5000).map.n_cells == 1200
    monkeypatch.setenv("STAIRKIT_MAX_CELLS", "lots")
    with pytest.raises(InputError, match="STAIRKIT_MAX_CELLS: expected a positive integer"):
        parse_world(BASE)


def test_event_may_name_a_patch_added_earlier_but_not_later() -> None:
    add = "  - {at: 2, add: {name: crate, height: 0.3, circle: {center: [3, 1], radius: 0.2}}}"
    ok = insert_after(16, "events:\n" + add + "\n  - {at: 3, move: crate, by: [0.1, 0]}")
    assert len(parse_world(ok).events) == 2
    early = insert_after(16, "events:\n" + add + "\n  - {at: 1, move: crate, by: [0.1, 0]}")
    with pytest.raises(WorldError, match=r":19: events\[1\]\.move: .*t=1 s"):
        parse_world(early)


def test_crlf_line_endings_and_byte_order_mark_keep_line_numbers(tmp_path: Path) -> None:
    path = tmp_path / "windows.yaml"
    text = BASE.replace("resolution: 0.1", "resoltion: 0.1")
    path.write_bytes(b"\xef\xbb\xbf" + text.replace("\n", "\r\n").encode("utf-8"))
    with pytest.raises(WorldError) as info:
        load_world(path)
    assert str(info.value).startswith(f"{path}:4: map.resoltion: unknown key")
    path.write_bytes(b"\xef\xbb\xbf" + BASE.replace("\n", "\r\n").encode("utf-8"))
    assert load_world(path).name == "bad"
