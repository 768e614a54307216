"""Planner optimality criteria: a single name or a weighted sum of names.

Grammar (spaces are ignored)::

    criterion := term ('+' term)*
    term      := [weight '*'] name | name '*' weight
    name      := steps | height | clearance
    weight    := a positive decimal number, at most 1e6 (default 1)

Examples: ``steps``, ``steps+0.5*clearance``, ``2*height + steps``.
"""

from __future__ import annotations

import math
import re

from stairkit.errors import InputError

__all__ = ["CRITERIA", "MAX_WEIGHT", "parse_criterion", "format_criterion"]

#: The base criteria of the paper (§3.2.4).
CRITERIA = ("steps", "height", "clearance")
#: Largest weight of a term (costs stay finite in float64 over any plan).
MAX_WEIGHT = 1.0e6

_NUMBER = r"(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?"
_TERM = re.compile(rf"^(?:(?P<w1>{_NUMBER})\*)?(?P<name>[a-z_]+)(?:\*(?P<w2>{_NUMBER}))?$")


def _fail(text: str, why: str) -> InputError:
    names = ", ".join(CRITERIA)
    return InputError(
        f"criterion {text!r}: {why}; expected one of {names} or a weighted sum such as "
        "'steps+0.5*clearance'"
    )


def parse_criterion(text: str) -> tuple[tuple[str, float], ...]:
    """Parse a criterion into (name, weight) terms, in the order written.

    Args:
        text: For example ``steps`` or ``steps+0.5*clearance``.

    Returns:
        Terms ``((name, weight), ...)``; a single name gives ``((name, 1.0),)``.

    Raises:
        InputError: On an unknown name, a bad or non-positive weight, a repeated name, or
            any other syntax error; the message lists the valid names.
    """
    if not isinstance(text, str) or not text.strip():
        raise _fail(str(text), "empty")
    terms: list[tuple[str, float]] = []
    for raw in "".join(text.split()).split("+"):
        match = _TERM.match(raw)
        if match is None or (match["w1"] and match["w2"]):
            raise _fail(text, f"cannot read the term {raw!r}")
        name = match["name"]
        if name not in CRITERIA:
            raise _fail(text, f"unknown criterion {name!r}")
        if any(name == seen for seen, _ in terms):
            raise _fail(text, f"{name!r} appears twice")
        weight = float(match["w1"] or match["w2"] or 1.0)
        if not math.isfinite(weight) or not 0.0 < weight <= MAX_WEIGHT:
            raise _fail(text, f"the weight of {name!r} must be positive and at most "
                        f"{MAX_WEIGHT:g}")
        terms.append((name, weight))
    return tuple(terms)


def format_criterion(terms: tuple[tuple[str, float], ...]) -> str:
    """Canonical text of parsed terms: ``steps+0.5*clearance`` (weight 1 omitted)."""
    return "+".join(name if weight == 1.0 else f"{weight:g}*{name}" for name, weight in terms)
