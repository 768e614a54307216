"""Key tables: one declarative row per key of a YAML section, read with line numbers.

A section of a stairkit file (a robot's ``planner`` or ``gait`` block, a world's
``planner`` overrides, a campaign file) is described once as a tuple of :class:`Key`
rows: the name, the kind of value, its documented range and its default. :func:`read_table`
validates a mapping against such a table through a :class:`~stairkit.world.checker.Checker`,
so every error is collected as ``FILE:LINE: key.path: expected ...`` (unknown keys with a
did-you-mean) and the defaults are written in the table only. Adding a key to a section is
one row.

Example:
    >>> ROWS = (Key("rate", NUMBER, "controller rate [Hz]", low=1.0, high=10000.0),)
    >>> values = read_table(checker, ("control",), data, ROWS)  # doctest: +SKIP
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from stairkit.errors import InputError
from stairkit.world.checker import Checker
from stairkit.world.criterion import parse_criterion
from stairkit.world.yamldoc import KeyPath

__all__ = ["Key", "REQUIRED", "NUMBER", "INTEGER", "CHOICE", "TEXT", "BOOL", "NUMBERS",
           "NUMBER_MAP", "SECTION", "SECTION_LIST", "CRITERION", "ANY", "INT64_MAX",
           "COORDINATE_MAX", "read_criterion", "read_table", "read_value", "table_keys"]

#: Marks a key without a default: it must be given.
REQUIRED: Any = object()
#: Largest integer accepted anywhere (int64).
INT64_MAX = 2**63 - 1
#: Largest absolute coordinate accepted anywhere [m].
COORDINATE_MAX = 1.0e4

NUMBER = "number"          # a finite number, returned as float
INTEGER = "integer"        # an integer (not a boolean, not a float)
CHOICE = "choice"          # one of ``choices``
TEXT = "text"              # a non-empty string of at most ``max_len`` characters
BOOL = "bool"              # true or false
NUMBERS = "numbers"        # a list of finite numbers (``length`` or ``min_len..max_len``)
NUMBER_MAP = "number_map"  # a mapping of names to finite numbers
SECTION = "section"        # a nested mapping described by ``table``
SECTION_LIST = "section_list"  # a list of mappings, each described by ``table``
CRITERION = "criterion"    # a planner criterion (``steps``, ``steps+0.5*clearance``, ...)
ANY = "any"                # any value: the caller validates it (large arrays, fast path)


@dataclass(frozen=True)
class Key:
    """One key of a section.

    Attributes:
        name: The key as written in the file.
        kind: One of the kind constants of this module.
        doc: What the value means, with its unit (shown in 'missing' messages).
        default: Value when the key is absent (:data:`REQUIRED`: it must be given).
        low: Smallest accepted number (inclusive), or None.
        high: Largest accepted number (inclusive), or None.
        above: Whether ``low`` itself is excluded (a positive number: ``low=0, above=True``).
        choices: The accepted words of a :data:`CHOICE`.
        length: Exact length of a :data:`NUMBERS` list, or None.
        min_len: Shortest :data:`NUMBERS` / :data:`SECTION_LIST` list.
        max_len: Longest list (or string, or mapping) accepted.
        table: Rows of a :data:`SECTION` or of each item of a :data:`SECTION_LIST`.
        world: Whether a world's ``planner`` block may override this key (planner table).
    """

    name: str
    kind: str
    doc: str
    default: Any = REQUIRED
    low: float | None = None
    high: float | None = None
    above: bool = False
    choices: tuple[str, ...] = ()
    length: int | None = None
    min_len: int = 1
    max_len: int = 10_000
    table: tuple[Key, ...] = field(default=(), repr=False)
    world: bool = False

    @property
    def required(self) -> bool:
        """Whether the key must be given."""
        return self.default is REQUIRED

    def range_text(self) -> str:
        """The documented range, for messages and docs: ``in (0, 0.5]``."""
        if self.low is None and self.high is None:
            return ""
        lo = "-inf" if self.low is None else f"{self.low:g}"
        hi = "inf" if self.high is None else f"{self.high:g}"
        return f" in {'(' if self.above or self.low is None else '['}{lo}, {hi}]"


def table_keys(table: Sequence[Key]) -> tuple[str, ...]:
    """The key names of a table, in table order."""
    return tuple(key.name for key in table)


def _show(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _in_range(key: Key, number: float) -> bool:
    if key.low is not None and (number < key.low or (key.above and number == key.low)):
        return False
    return key.high is None or number <= key.high


def _number(ck: Checker, path: KeyPath, key: Key, value: Any, what: str) -> float | None:
    if not _is_number(value) or (isinstance(value, int) and abs(value) > INT64_MAX):
        ck.error(path, f"expected {what}{key.range_text()}, got {_show(value)}")
        return None
    number = float(value)
    if not math.isfinite(number) or not _in_range(key, number):
        ck.error(path, f"expected {what}{key.range_text() or ' (finite)'}, got {_show(value)}")
        return None
    return number


def read_value(ck: Checker, path: KeyPath, key: Key, value: Any) -> Any:
    """The validated value of one key (None after recording an error)."""
    kind = key.kind
    if kind == NUMBER:
        return _number(ck, path, key, value, "a finite number")
    if kind == INTEGER:
        if isinstance(value, bool) or not isinstance(value, int):
            ck.error(path, f"expected an integer{key.range_text()}, got {_show(value)}")
            return None
        if _number(ck, path, key, value, "an integer") is None:
            return None
        return int(value)
    if kind == CHOICE:
        return ck.choice(path, value, key.choices)
    if kind == CRITERION:
        return read_criterion(ck, path, value)
    if kind == TEXT:
        if not isinstance(value, str) or not value or len(value) > key.max_len:
            ck.error(path, f"expected a non-empty string of at most {key.max_len} characters, "
                     f"got {_show(value)}")
            return None
        return value
    if kind == BOOL:
        return ck.boolean(path, value)
    if kind == NUMBERS:
        return _numbers(ck, path, key, value)
    if kind == NUMBER_MAP:
        return _number_map(ck, path, key, value)
    if kind == SECTION:
        return read_table(ck, path, value, key.table)
    if kind == SECTION_LIST:
        return _section_list(ck, path, key, value)
    if kind == ANY:
        return value
    raise ValueError(f"key table: unknown kind {kind!r} of {key.name!r}")


def read_criterion(ck: Checker, path: KeyPath, value: Any) -> str | None:
    """A criterion text that :func:`parse_criterion` accepts (at most 200 characters)."""
    if not isinstance(value, str) or len(value) > 200:
        ck.error(path, f"expected a criterion (steps, height, clearance or a weighted sum "
                 f"such as 'steps+0.5*clearance'), got {_show(value)}")
        return None
    try:
        parse_criterion(value)
    except InputError as exc:
        ck.error(path, str(exc))
        return None
    return value


def _numbers(ck: Checker, path: KeyPath, key: Key, value: Any) -> tuple[float, ...] | None:
    if key.length is not None:
        count = f"{key.length} numbers"
        ok_len = isinstance(value, list) and len(value) == key.length
    else:
        count = f"a list of {key.min_len} to {key.max_len} numbers"
        ok_len = isinstance(value, list) and key.min_len <= len(value) <= key.max_len
    if not ok_len:
        ck.error(path, f"expected {count}{key.range_text()}, got {_show(value)}")
        return None
    out = []
    for i, item in enumerate(value):
        number = _number(ck, path + (i,), key, item, "a finite number")
        if number is None:
            return None
        out.append(number)
    return tuple(out)


def _number_map(ck: Checker, path: KeyPath, key: Key, value: Any) -> dict[str, float] | None:
    if not isinstance(value, dict) or len(value) > key.max_len:
        ck.error(path, f"expected a mapping of names to numbers, got {_show(value)}")
        return None
    out: dict[str, float] = {}
    for name, item in value.items():
        number = _number(ck, path + (name,), key, item, "a finite number")
        if number is None:
            return None
        out[name] = number
    return out


def _section_list(ck: Checker, path: KeyPath, key: Key,
                  value: Any) -> tuple[dict[str, Any], ...] | None:
    if not isinstance(value, list) or not key.min_len <= len(value) <= key.max_len:
        ck.error(path, f"expected a list of {key.min_len} to {key.max_len} mappings "
                 f"({', '.join(table_keys(key.table))}), got {_show(value)}")
        return None
    items = [read_table(ck, path + (i,), item, key.table) for i, item in enumerate(value)]
    if any(item is None for item in items):
        return None
    return tuple(item for item in items if item is not None)


def read_table(ck: Checker, path: KeyPath, value: Any, table: Sequence[Key],
               allowed: Sequence[Key] = ()) -> dict[str, Any] | None:
    """Validate a mapping against a table: every key of the table, defaults filled in.

    Args:
        ck: The checker of the file (collects every error with its line).
        path: Key path of the mapping.
        value: The value found there.
        table: The rows of the section.
        allowed: Further rows accepted (read the same way) but not filled in when absent.

    Returns:
        Name -> validated value for every row of ``table`` (absent optional keys take their
        default) and the given keys of ``allowed``; None if any error was recorded.
    """
    rows = {key.name: key for key in (*table, *allowed)}
    filled = {key.name for key in table}
    required = {k.name: k.doc for k in table if k.required}
    optional = {k.name: k.doc for k in rows.values() if k.name not in required}
    before = ck.count
    data = ck.mapping(path, value, required, optional)
    if data is None:
        return None
    out: dict[str, Any] = {}
    for name, key in rows.items():
        if name in data:
            out[name] = read_value(ck, path + (name,), key, data[name])
        elif not key.required and name in filled:
            nested = key.kind == SECTION and key.default is not None
            out[name] = read_value(ck, path + (name,), key, key.default) if nested \
                else key.default
    if ck.count > before:
        return None
    return out
