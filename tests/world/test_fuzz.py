"""Property: any document either loads or raises WorldError, never another exception."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from stairkit.errors import WorldError
from stairkit.world import World, WorldValidationError, parse_world
from tests.fixtures.documents import document_paths

SMALL_TEXT = (Path(__file__).parent / "data" / "small.yaml").read_text(encoding="utf-8")
VALID = yaml.safe_load(SMALL_TEXT)
FUZZ = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])

scalars = st.one_of(
    st.none(), st.booleans(), st.integers(-10**6, 10**6),
    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=12),
    st.sampled_from(["hole", "left", "right", "steps", "block", "floor", "", "1e400"]),
)
values = st.recursive(scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=5), st.dictionaries(st.text(max_size=8), inner, max_size=4)),
    max_leaves=12)


ALL_PATHS = document_paths(VALID)[1:]


def _mutate(doc: Any, path: tuple[Any, ...], action: str, value: Any) -> Any:
    parent = doc
    for part in path[:-1]:
        parent = parent[part]
    last = path[-1]
    if action == "replace":
        parent[last] = value
    elif action == "delete":
        del parent[last]
    elif action == "rename" and isinstance(parent, dict):
        parent[f"{last}x"] = parent.pop(last)
    elif action == "add" and isinstance(parent, dict):
        parent[str(value)[:10] or "extra"] = value
    elif action == "add" and isinstance(parent, list):
        parent.append(value)
    return doc


def _loads_or_world_error(text: str) -> None:
    try:
        world = parse_world(text, source="fuzz.yaml")
    except WorldError as error:
        assert isinstance(error, WorldValidationError)
        assert error.errors and all(line.startswith("fuzz.yaml") for line in error.errors)
        assert str(error) == "\n".join(error.errors)
    else:
        assert isinstance(world, World)


def test_the_valid_document_loads() -> None:
    assert parse_world(yaml.safe_dump(VALID)).name == "small"


@FUZZ
@given(mutations=st.lists(st.tuples(st.sampled_from(ALL_PATHS),
                                    st.sampled_from(["replace", "delete", "rename", "add"]),
                                    values), min_size=1, max_size=4))
def test_mutated_documents_load_or_raise_world_error(
        mutations: list[tuple[tuple[Any, ...], str, Any]]) -> None:
    doc = copy.deepcopy(VALID)
    for path, action, value in mutations:
        try:
            doc = _mutate(doc, path, action, value)
        except (KeyError, IndexError, TypeError):
            continue  # an earlier mutation removed or replaced that path
    _loads_or_world_error(yaml.safe_dump(doc, allow_unicode=True))


@FUZZ
@given(text=st.text(st.characters(exclude_categories=()), max_size=200))  # surrogates too
def test_random_text_loads_or_raises_world_error(text: str) -> None:
    _loads_or_world_error(text)


@FUZZ
@given(position=st.integers(0, len(SMALL_TEXT)), cut=st.integers(0, 40),
       insert=st.text(alphabet=st.sampled_from(list("{}[]:-,&*!#|>'\"\n\t %@`0.5e")),
                      max_size=6))
def test_spliced_text_loads_or_raises_world_error(position: int, cut: int, insert: str) -> None:
    _loads_or_world_error(SMALL_TEXT[:position] + insert + SMALL_TEXT[position + cut:])
