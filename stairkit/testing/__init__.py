"""Scenario regression testing: worlds' ``expect`` blocks, golden files, reports, pytest.

Stage after :mod:`stairkit.sim` and :mod:`stairkit.export`, before :mod:`stairkit.cli`.
``stairkit test`` and the pytest plugin (:mod:`stairkit.testing.plugin`) both run
:func:`check_world`. Details: docs/testing.md.

The names below are loaded on first use: pytest imports this package for its plugin at
every start-up, which must not pay for numpy, matplotlib or MuJoCo.
"""

from __future__ import annotations

import importlib
from typing import Any

__all__ = [
    "CheckResult",
    "RunOptions",
    "Scenario",
    "SeedRun",
    "WalkMetrics",
    "WorldReport",
    "check_world",
    "check_worlds",
    "expectation_names",
    "golden_path",
    "load_scenario",
    "validate_worlds",
    "walk_metrics",
    "write_html",
    "write_junit",
    "write_report",
]

_WHERE = {
    "CheckResult": "records", "RunOptions": "records", "SeedRun": "records",
    "WorldReport": "records", "Scenario": "scenario", "load_scenario": "scenario",
    "validate_worlds": "scenario", "WalkMetrics": "metrics", "walk_metrics": "metrics",
    "check_world": "runner", "check_worlds": "parallel", "expectation_names": "expectations",
    "golden_path": "golden", "write_html": "html", "write_junit": "junit",
    "write_report": "report",
}


def __getattr__(name: str) -> Any:
    if name not in _WHERE:
        raise AttributeError(f"module 'stairkit.testing' has no attribute {name!r}")
    return getattr(importlib.import_module(f"stairkit.testing.{_WHERE[name]}"), name)
