"""Reading any stairkit input file strictly: one helper for YAML and JSON documents.

:func:`read_document` is what every reader of a structured file calls (robot.yaml,
footsteps.json, campaign files): it refuses special files (``/dev/zero``, FIFOs, folders)
and files over a size limit before reading, decodes UTF-8 (a bad byte is reported with
its line), parses YAML with :func:`~stairkit.world.yamldoc.compose_document` (no aliases,
no tags, depth and size limits) or JSON with :func:`~stairkit.world.jsondoc.parse_json`
(int64, depth and size limits, no NaN), and returns a
:class:`~stairkit.world.checker.Checker` raising the caller's error class, so that every
error reads ``FILE:LINE: key.path: expected ...``. Validate the values with
:func:`stairkit.world.keytable.read_table` (one row per key).

Example (a campaign file)::

    ck, data, raw = read_document(path, DataFileError, "a campaign file")
    values = read_table(ck, (), data, CAMPAIGN_KEYS)   # every error collected
    ck.raise_if_errors()                               # DataFileError, exit 2
"""

from __future__ import annotations

import stat
from collections.abc import Callable
from pathlib import Path
from typing import Any

from stairkit.errors import StairkitError
from stairkit.world.checker import Checker
from stairkit.world.jsondoc import parse_json
from stairkit.world.yamldoc import Doc, YamlProblem, compose_document, format_path

__all__ = ["DEFAULT_MAX_BYTES", "read_regular_file", "read_document", "parse_document"]

#: Default largest input document [bytes].
DEFAULT_MAX_BYTES = 16_000_000

ErrorClass = Callable[[list[str]], StairkitError]


def read_regular_file(path: Path, limit: int, what: str, error_class: ErrorClass) -> bytes:
    """The bytes of a regular file of at most ``limit`` bytes.

    Special files (``/dev/zero``, FIFOs, sockets, folders) are refused before reading.

    Raises:
        error_class: If ``path`` is not a regular file, is too large or cannot be read.
    """
    try:
        info = path.stat()
        if not stat.S_ISREG(info.st_mode):
            raise error_class([f"{path}: expected {what} that is a regular file"])
        if info.st_size > limit:
            raise error_class([f"{path}: expected {what} of at most {limit} bytes, got "
                               f"{info.st_size}"])
        with path.open("rb") as handle:
            data = handle.read(limit + 1)
    except OSError as exc:
        raise error_class([f"{path}: cannot read {what} ({exc.strerror or exc})"]) from exc
    if len(data) > limit:
        raise error_class([f"{path}: expected {what} of at most {limit} bytes"])
    return data


def parse_document(raw: bytes, source: str, error_class: ErrorClass,
                   kind: str = "yaml") -> Checker:
    """Decode and parse a document's bytes (``kind``: ``yaml`` or ``json``).

    Raises:
        error_class: On bad UTF-8 or a syntax error or limit, with its line.
    """
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw.count(b"\n", 0, exc.start) + 1
        raise error_class([f"{source}:{line}: (document): expected UTF-8 text, got byte "
                           f"0x{raw[exc.start]:02x}"]) from exc
    try:
        doc: Doc = parse_json(text) if kind == "json" else compose_document(text)
    except YamlProblem as problem:
        raise error_class([f"{source}:{problem.line}: {format_path(problem.path)}: "
                           f"{problem.message}"]) from problem
    return Checker(doc, source, error_class=error_class)


def read_document(path: str | Path, error_class: ErrorClass, what: str, *,
                  max_bytes: int = DEFAULT_MAX_BYTES,
                  kind: str | None = None) -> tuple[Checker, Any, bytes]:
    """Read a YAML or JSON file strictly.

    Args:
        path: The file.
        error_class: Class raised for every problem (called with the list of lines).
        what: What the file is, for messages (``a campaign file``).
        max_bytes: Largest file accepted.
        kind: ``yaml`` or ``json``; default from the suffix (``.json``: JSON, else YAML).

    Returns:
        (checker, the document's plain data, the file's bytes).

    Raises:
        error_class: If the file cannot be read or parsed.
    """
    file = Path(path)
    raw = read_regular_file(file, max_bytes, what, error_class)
    kind = kind or ("json" if file.suffix.lower() == ".json" else "yaml")
    ck = parse_document(raw, str(file), error_class, kind)
    return ck, ck.doc.data, raw
