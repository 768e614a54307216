"""Typed reading of document values that collects every error with its line.

A :class:`Checker` wraps a :class:`~stairkit.world.yamldoc.Doc`. Each reader returns the
validated value, or None after recording an error, so that validation goes on and one run
reports every problem of a file, each as ``FILE:LINE: key.path: what was expected``.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any, TypeVar

from stairkit.errors import StairkitError, WorldError
from stairkit.world.yamldoc import Doc, KeyPath, format_path

__all__ = ["Checker", "WorldValidationError", "HOLE_WORD"]

#: The word that stands for an infinitely deep hole in ``height`` and ``map.base``.
HOLE_WORD = "hole"

T = TypeVar("T")


class WorldValidationError(WorldError):
    """A world file with one or more errors.

    Attributes:
        errors: One line per error, ``FILE:LINE: key.path: what was expected``, in line order.
    """

    def __init__(self, errors: Sequence[str]) -> None:
        super().__init__("\n".join(errors))
        self.errors = list(errors)


def _show(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


class Checker:
    """Collects errors while reading values of one document.

    Args:
        doc: The parsed document.
        source: File name used in messages.
        error_class: Raised by :meth:`raise_if_errors` with the list of error lines (the
            one class of the file kind read: worlds, robot folders, data files).
    """

    def __init__(self, doc: Doc, source: str,
                 error_class: Callable[[list[str]], StairkitError] | None = None) -> None:
        self.doc = doc
        self.source = source
        self.error_class = error_class or WorldValidationError
        self._errors: list[tuple[int, int, str]] = []

    # -- errors -------------------------------------------------------------------------
    def error(self, path: KeyPath, what: str, line: int | None = None) -> None:
        """Record that the value at ``path`` is wrong; ``what`` says what was expected."""
        where = self.doc.line(path) if line is None else line
        text = f"{self.source}:{where}: {format_path(path)}: {what}"
        self._errors.append((where, len(self._errors), text))

    @property
    def ok(self) -> bool:
        """Whether no error was recorded."""
        return not self._errors

    @property
    def count(self) -> int:
        """Number of errors recorded so far."""
        return len(self._errors)

    def raise_if_errors(self) -> None:
        """Raise ``error_class`` with every error, sorted by line."""
        if self._errors:
            raise self.error_class([text for _, _, text in sorted(self._errors)])

    # -- structure ----------------------------------------------------------------------
    def mapping(self, path: KeyPath, value: Any, required: Mapping[str, str],
                optional: Mapping[str, str]) -> dict[str, Any] | None:
        """Check a mapping: unknown keys (with a did-you-mean) and missing required keys.

        Args:
            path: Key path of the mapping.
            value: The value found there.
            required: Required keys and what each expects (for the 'missing' message).
            optional: Optional keys and what each expects.

        Returns:
            The mapping, or None if it is not a mapping.
        """
        if not isinstance(value, dict):
            keys = ", ".join(list(required) + list(optional))
            self.error(path, f"expected a mapping with keys {keys}, got {_show(value)}")
            return None
        valid = list(required) + list(optional)
        for key in value:
            if key not in valid:
                self.error(path + (key,), self.unknown_key_message(key, valid))
        for key, what in required.items():
            if key not in value:
                self.error(path + (key,), f"missing (expected {what})", self.doc.line(path))
        return value

    @staticmethod
    def unknown_key_message(key: str, valid: Sequence[str]) -> str:
        """'unknown key; did you mean ...? valid keys: ...'."""
        close = difflib.get_close_matches(key, valid, n=1, cutoff=0.6)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        return f"unknown key{hint} (valid keys: {', '.join(valid)})"

    def sequence(self, path: KeyPath, value: Any, what: str) -> list[Any] | None:
        """Check that ``value`` is a list; ``what`` describes its items."""
        if not isinstance(value, list):
            self.error(path, f"expected a list of {what}, got {_show(value)}")
            return None
        return value

    def field(self, data: dict[str, Any], path: KeyPath, key: str,
              read: Callable[..., T | None], *args: Any, **kwargs: Any) -> T | None:
        """``read(path + (key,), data[key], ...)`` if ``key`` is present, else None."""
        if key not in data:
            return None
        return read(path + (key,), data[key], *args, **kwargs)

    # -- scalars ------------------------------------------------------------------------
    def number(self, path: KeyPath, value: Any, *, positive: bool = False,
               non_negative: bool = False, allow_hole: bool = False,
               at_most: float | None = None) -> float | None:
        """A finite number (or ``hole`` -> -inf when allowed), with optional sign bounds."""
        hole = f" or {HOLE_WORD!r}" if allow_hole else ""
        if allow_hole and value == HOLE_WORD:
            return -math.inf
        if not _is_number(value) or not math.isfinite(value):
            self.error(path, f"expected a finite number{hole}, got {_show(value)}")
            return None
        if positive and value <= 0:
            self.error(path, f"expected a positive number, got {_show(value)}")
            return None
        if non_negative and value < 0:
            self.error(path, f"expected a non-negative number, got {_show(value)}")
            return None
        if at_most is not None and value > at_most:
            self.error(path, f"expected a number at most {at_most:g}, got {_show(value)}")
            return None
        return float(value)

    def integer(self, path: KeyPath, value: Any, minimum: int) -> int | None:
        """An integer >= ``minimum`` (booleans and floats are rejected)."""
        if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
            kind = "a positive integer" if minimum == 1 else f"an integer >= {minimum}"
            self.error(path, f"expected {kind}, got {_show(value)}")
            return None
        return value

    def numbers(self, path: KeyPath, value: Any, length: int,
                what: str) -> tuple[float, ...] | None:
        """A list of exactly ``length`` finite numbers, described as ``what``."""
        ok = (isinstance(value, list) and len(value) == length
              and all(_is_number(v) and math.isfinite(v) for v in value))
        if not ok:
            self.error(path, f"expected {what} ({length} finite numbers), got {_show(value)}")
            return None
        return tuple(float(v) for v in value)

    def xy(self, path: KeyPath, value: Any, what: str = "[x, y]") -> tuple[float, float] | None:
        """A point or vector of two finite numbers."""
        pair = self.numbers(path, value, 2, what)
        return None if pair is None else (pair[0], pair[1])

    def string(self, path: KeyPath, value: Any, what: str = "a string") -> str | None:
        """A non-empty string."""
        if not isinstance(value, str) or not value:
            self.error(path, f"expected {what}, got {_show(value)}")
            return None
        return value

    def choice(self, path: KeyPath, value: Any, choices: Sequence[str]) -> str | None:
        """One of ``choices``."""
        if not isinstance(value, str) or value not in choices:
            self.error(path, f"expected one of {', '.join(choices)}, got {_show(value)}")
            return None
        return value

    def boolean(self, path: KeyPath, value: Any) -> bool | None:
        """A boolean (YAML true or false)."""
        if not isinstance(value, bool):
            self.error(path, f"expected true or false, got {_show(value)}")
            return None
        return value
