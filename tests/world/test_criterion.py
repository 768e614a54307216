"""Criterion strings: single names and weighted sums."""

from __future__ import annotations

import pytest

from stairkit.errors import InputError
from stairkit.world import format_criterion, parse_criterion


@pytest.mark.parametrize(("text", "terms"), [
    ("steps", (("steps", 1.0),)),
    ("clearance", (("clearance", 1.0),)),
    ("steps+0.5*clearance", (("steps", 1.0), ("clearance", 0.5))),
    (" 2 * height + steps ", (("height", 2.0), ("steps", 1.0))),
    ("height*1e-1+clearance", (("height", 0.1), ("clearance", 1.0))),
])
def test_valid_criteria(text: str, terms: tuple[tuple[str, float], ...]) -> None:
    assert parse_criterion(text) == terms
    assert parse_criterion(format_criterion(terms)) == terms


@pytest.mark.parametrize("text", [
    "", "speed", "steps+", "steps++height", "0*steps", "-1*steps", "steps+steps",
    "2*steps*3", "steps-height", "inf*steps", "Steps",
])
def test_invalid_criteria_list_the_choices(text: str) -> None:
    with pytest.raises(InputError, match="steps, height, clearance"):
        parse_criterion(text)
