"""``--quiet``, ``--verbose`` and ``--json`` of every command, in one place.

:func:`add_output_options` adds the three options to a command's parser (the dispatcher
does it for every command); :class:`CommandOutput` runs a command under a
:class:`~stairkit.progress.Reporter` at the chosen level:

- normal: stage lines (``stairkit plan: plan ...``) and bars on stderr, the command's
  summary line on stdout, then a per-stage time summary on stderr;
- ``--quiet``: errors only;
- ``--verbose``: also each stage's time and the details stages report;
- ``--json``: stdout holds exactly one JSON object, the summary (command, exit code,
  stage times, the command's printed lines and the values it recorded).
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import math
import sys
from types import TracebackType
from typing import Any

from stairkit.progress import Reporter, use_reporter

__all__ = ["SUMMARY_MIN_S", "CommandOutput", "add_output_options", "json_safe"]

#: The per-stage time summary is printed for commands that ran at least this long [s].
SUMMARY_MIN_S = 2.0


def add_output_options(parser: argparse.ArgumentParser) -> None:
    """Add ``-q/--quiet``, ``-v/--verbose`` and ``--json`` to a command's parser.

    A command with actions (``campaign run``) gets them on each action's parser too, so
    they may follow the action's arguments; there they default to the command's value.
    """
    _add(parser, nested=False)
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for nested in dict.fromkeys(action.choices.values()):
                _add(nested, nested=True)


def _add(parser: argparse.ArgumentParser, nested: bool) -> None:
    unset: dict[str, Any] = {"default": argparse.SUPPRESS} if nested else {}
    group = parser.add_argument_group("output")
    level = group.add_mutually_exclusive_group()
    level.add_argument("-q", "--quiet", action="store_true",
                       help="print nothing but errors", **unset)
    level.add_argument("-v", "--verbose", action="store_true",
                       help="also print each stage's time and details", **unset)
    group.add_argument("--json", action="store_true",
                       help="print the summary as one JSON object on stdout (for scripts)",
                       **unset)


def json_safe(value: Any) -> Any:
    """``value`` with numpy scalars and arrays as plain numbers and lists, NaN as None."""
    if isinstance(value, dict):
        return {str(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    if hasattr(value, "tolist"):
        return json_safe(value.tolist())
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, (str, int, float, bool)) or value is None:
        return value
    return str(value)


class CommandOutput:
    """Runs one command's output: the reporter, captured stdout, the final summary.

    Use as a context manager around the command, then call :meth:`finish` with its exit
    code (and :meth:`error` with its error lines, if any).
    """

    def __init__(self, args: argparse.Namespace) -> None:
        self.command = str(getattr(args, "command", "") or "")
        self.as_json = bool(getattr(args, "json", False))
        quiet = bool(getattr(args, "quiet", False))
        level = "quiet" if quiet else ("verbose" if getattr(args, "verbose", False)
                                       else "normal")
        self.reporter = Reporter(level=level, label=f"stairkit {self.command}".strip())
        self._stdout = sys.stdout
        self._captured = io.StringIO()
        self._errors: list[str] = []
        self._stack = contextlib.ExitStack()

    def __enter__(self) -> CommandOutput:
        self._stack.enter_context(use_reporter(self.reporter))
        if self.as_json or self.reporter.silent:
            self._stack.enter_context(contextlib.redirect_stdout(self._captured))
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self._stack.close()

    def error(self, lines: list[str]) -> None:
        """Record the command's error lines (already printed on stderr)."""
        self._errors.extend(lines)

    def finish(self, exit_code: int) -> None:
        """Close the reporter and print the time summary or the JSON object."""
        reporter = self.reporter
        reporter.close()
        if self.as_json:
            lines = [line for line in self._captured.getvalue().splitlines() if line.strip()]
            doc = {"command": self.command, "exit_code": int(exit_code), "ok": exit_code == 0,
                   "total_s": round(reporter.total_s, 3),
                   "stages_s": reporter.stage_times(), "output": lines,
                   "notes": reporter.notes, "errors": self._errors}
            doc.update(json_safe(reporter.data))
            self._stdout.write(json.dumps(json_safe(doc), allow_nan=False) + "\n")
            self._stdout.flush()
        elif not reporter.silent and reporter.stages and reporter.total_s >= SUMMARY_MIN_S:
            print(f"{reporter.label}: {reporter.summary_line()}", file=sys.stderr)
