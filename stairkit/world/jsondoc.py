"""Strict JSON reading with the line of every value (the JSON twin of yamldoc).

:func:`parse_json` turns a JSON text into a :class:`~stairkit.world.yamldoc.Doc` whose
:meth:`~JsonDoc.line` gives the line of any key path, so one
:class:`~stairkit.world.checker.Checker` reports errors of JSON and YAML files alike as
``FILE:LINE: key.path: expected ...``. The values are decoded by the standard library's C
decoder; a line is found only when an error is reported, by walking the text along the key
path (each sibling skipped by the C decoder's ``raw_decode``). Limits, checked before any
value is built:

* at most :data:`MAX_TEXT_CHARS` characters;
* nesting at most :data:`~stairkit.world.yamldoc.MAX_DEPTH` deep (measured on the text
  with the strings blanked out, so no decoder recursion is ever deep);
* number literals of at most :data:`MAX_NUMBER_CHARS` characters, integers within int64;
* no ``NaN``, ``Infinity`` or ``-Infinity`` (the standard library accepts them; JSON
  does not); duplicate keys refused.
"""

from __future__ import annotations

import json
import re
from typing import Any

import numpy as np

from stairkit.world.yamldoc import MAX_DEPTH, Doc, KeyPath, YamlProblem

__all__ = ["MAX_NUMBER_CHARS", "MAX_TEXT_CHARS", "JsonDoc", "parse_json"]

#: Longest number literal accepted [characters].
MAX_NUMBER_CHARS = 40
#: Longest JSON document accepted [characters].
MAX_TEXT_CHARS = 64_000_000
_INT64 = 2**63
_STRING = re.compile(r'"(?:[^"\\]|\\.)*"', re.DOTALL)
_WS = re.compile(r"[ \t\n\r]*")
_DECODER = json.JSONDecoder()


class _Refused(Exception):
    def __init__(self, message: str, needle: str = "") -> None:
        super().__init__(message)
        self.message, self.needle = message, needle


def _parse_int(literal: str) -> int:
    if len(literal) > MAX_NUMBER_CHARS:
        raise _Refused(f"expected a number of at most {MAX_NUMBER_CHARS} characters, got "
                       f"{len(literal)}", literal[:MAX_NUMBER_CHARS])
    value = int(literal)
    if not -_INT64 <= value < _INT64:
        raise _Refused(f"expected an integer within int64, got {literal}", literal)
    return value


def _parse_float(literal: str) -> float:
    if len(literal) > MAX_NUMBER_CHARS:
        raise _Refused(f"expected a number of at most {MAX_NUMBER_CHARS} characters, got "
                       f"{len(literal)}", literal[:MAX_NUMBER_CHARS])
    return float(literal)


def _parse_constant(literal: str) -> Any:
    raise _Refused(f"expected a JSON number, got {literal} (not part of JSON)", literal)


def _pairs(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise _Refused(f"expected each key once, {key!r} is given twice",
                           json.dumps(key))
        out[key] = value
    return out


class JsonDoc(Doc):
    """A parsed JSON document; lines are computed on demand from the text."""

    def __init__(self, data: Any, text: str) -> None:
        super().__init__(data=data)
        self._text = text

    def _line_at(self, pos: int) -> int:
        return self._text.count("\n", 0, pos) + 1

    def line(self, path: KeyPath) -> int:
        """Line of ``path``'s key if any, else of its value, else of the nearest ancestor."""
        text, pos = self._text, _WS.match(self._text, 0).end()  # type: ignore[union-attr]
        for part in path:
            found = self._child(text, pos, part)
            if found is None:
                break
            pos = found
        return self._line_at(pos)

    @staticmethod
    def _child(text: str, pos: int, part: str | int) -> int | None:
        """Position of the key (object) or value (list) ``part`` of the container at pos."""
        if pos >= len(text) or text[pos] not in "{[":
            return None
        is_object = text[pos] == "{"
        if is_object != isinstance(part, str):
            return None
        pos, index = pos + 1, 0
        try:
            while True:
                pos = _WS.match(text, pos).end()  # type: ignore[union-attr]
                if text[pos] in "]}":
                    return None
                if is_object:
                    key_pos = pos
                    key, pos = json.decoder.scanstring(text, pos + 1)  # type: ignore[attr-defined]
                    pos = _WS.match(text, pos).end() + 1  # type: ignore[union-attr]
                    pos = _WS.match(text, pos).end()  # type: ignore[union-attr]
                    if key == part:
                        return key_pos if text[pos] not in "{[" else pos
                elif index == part:
                    return pos
                _, pos = _DECODER.raw_decode(text, pos)
                pos = _WS.match(text, pos).end()  # type: ignore[union-attr]
                if text[pos] != ",":
                    return None
                pos, index = pos + 1, index + 1
        except (ValueError, IndexError):
            return None


def _depth_problem(text: str) -> YamlProblem | None:
    """The first place nested deeper than MAX_DEPTH, strings blanked out (no recursion)."""
    blank = _STRING.sub(lambda m: " " * (m.end() - m.start()), text)
    codes = np.frombuffer(blank.encode("utf-32-le"), dtype=np.uint32)
    step = np.isin(codes, (ord("{"), ord("["))).astype(np.int32)
    step -= np.isin(codes, (ord("}"), ord("]"))).astype(np.int32)
    depth = np.cumsum(step)
    too_deep = np.flatnonzero(depth > MAX_DEPTH)
    if too_deep.size == 0:
        return None
    pos = int(too_deep[0])
    return YamlProblem(text.count("\n", 0, pos) + 1,
                       f"expected objects and lists nested at most {MAX_DEPTH} deep")


def parse_json(text: str) -> JsonDoc:
    """Parse one JSON document into plain values with line numbers.

    Args:
        text: The JSON text.

    Returns:
        The :class:`JsonDoc`.

    Raises:
        YamlProblem: On a syntax error or a limit of the module docstring, with its line.
    """
    if len(text) > MAX_TEXT_CHARS:
        raise YamlProblem(1, f"expected a document of at most {MAX_TEXT_CHARS} characters, "
                          f"got {len(text)}")
    if not text.strip():
        raise YamlProblem(1, "expected a JSON document, got an empty file")
    problem = _depth_problem(text)
    if problem is not None:
        raise problem
    try:
        data = json.loads(text, parse_int=_parse_int, parse_float=_parse_float,
                          parse_constant=_parse_constant, object_pairs_hook=_pairs)
    except _Refused as exc:
        where = text.find(exc.needle) if exc.needle else -1
        line = text.count("\n", 0, where) + 1 if where >= 0 else 1
        raise YamlProblem(line, exc.message) from exc
    except json.JSONDecodeError as exc:
        raise YamlProblem(exc.lineno, f"expected valid JSON ({exc.msg})") from exc
    except (RecursionError, ValueError) as exc:
        raise YamlProblem(1, f"expected valid JSON ({exc})") from exc
    return JsonDoc(data, text)
