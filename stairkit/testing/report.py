"""The JSON report and console lines of a regression run.

``stairkit test --report FILE`` writes ``{"format": "stairkit.test-report/1", "passed",
"worlds": [...]}``: per world its checks, each with status, measured value, bound,
message, wall time, whether it is a performance check, details (per-seed runs, golden
differences) and the pictures saved.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from stairkit.export import atomic_write_text
from stairkit.testing.records import WorldReport

__all__ = ["REPORT_FORMAT", "report_document", "write_report", "console_lines"]

REPORT_FORMAT = "stairkit.test-report/1"


def report_document(reports: list[WorldReport]) -> dict[str, Any]:
    """The JSON document of a run."""
    return {"format": REPORT_FORMAT, "passed": all(r.passed for r in reports),
            "worlds": [r.to_dict() for r in reports]}


def _clean(value: Any) -> Any:
    """JSON-safe: NaN and infinities as None, tuples as lists, other objects as text."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    if value is None or isinstance(value, (str, int, bool)):
        return value
    return str(value)


def write_report(path: Path | str, reports: list[WorldReport]) -> None:
    """Write the JSON report atomically (NaN and infinities written as null)."""
    text = json.dumps(_clean(report_document(reports)), indent=1, allow_nan=False)
    atomic_write_text(path, text + "\n")


def console_lines(report: WorldReport, verbose: bool = False) -> list[str]:
    """The world's summary line, then one line per failing check (every check if verbose)."""
    lines = [report.summary_line()]
    for check in report.checks:
        if verbose or not check.passed:
            mark = {"passed": "ok  ", "failed": "FAIL", "skipped": "skip"}[check.status]
            perf = " [performance]" if check.performance else ""
            lines.append(f"  {mark} {check.name}{perf}: {check.message}")
            lines += [f"       picture: {a}" for a in check.artifacts]
    if report.golden_written:
        lines.append(f"  golden file written: {report.golden_written}")
    return lines
