"""pytest plugin: world files with an ``expect`` block are test files, expectations items.

``pytest worlds/`` collects every ``*.yaml`` / ``*.yml`` file whose top level has both a
``stairkit:`` and an ``expect:`` key, with one item per expectation
(``worlds/maze.yaml::plan.max_cost``, ``...::simulate.falls``, ``...::golden.plan``).
Other YAML files are left alone; a world file with an error is a collection error naming
its file, line and key. The first item of a world runs the stages that the *selected*
items of that world need (``-k plan`` plans but does not walk) and the others read its
report; a failing item states the measured value against the bound.

Registered through the ``pytest11`` entry point ``stairkit.testing.plugin`` when stairkit
is installed; otherwise load it with ``-p stairkit.testing.plugin``. Disable it with
``-p no:stairkit.testing.plugin``. Fixture worlds that are not regression scenarios are
kept out with pytest's own ``collect_ignore_glob`` (a conftest) or ``--ignore-glob``.

With pytest-xdist use ``--dist loadfile``: every item of a world then runs in one worker,
which checks the world once.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

__all__ = ["ExpectationFailed", "WorldFile", "ExpectationItem", "is_world_with_expect",
           "pytest_addoption", "pytest_collect_file", "pytest_collection_finish"]

_STAIRKIT_KEY = re.compile(r"^stairkit\s*:", re.MULTILINE)
_EXPECT_KEY = re.compile(r"^expect\s*:", re.MULTILINE)
_SUFFIXES = (".yaml", ".yml")


class ExpectationFailed(AssertionError):
    """An expectation of a world did not hold (carries its check)."""

    def __init__(self, check: Any) -> None:
        super().__init__(check.message)
        self.check = check


def is_world_with_expect(path: Path) -> bool:
    """Whether ``path`` is a YAML file with top-level ``stairkit:`` and ``expect:`` keys."""
    if path.suffix not in _SUFFIXES:
        return False
    try:
        text = path.read_text(encoding="utf-8-sig", errors="replace")
    except OSError:
        return False
    return bool(_STAIRKIT_KEY.search(text) and _EXPECT_KEY.search(text))


def pytest_addoption(parser: pytest.Parser) -> None:
    """The plugin's options."""
    group = parser.getgroup("stairkit", "stairkit world expectations")
    group.addoption("--stairkit-artifacts", default=None, metavar="DIR",
                    help="report folder for the pictures of failing checks (a failing seed's "
                    "plan.png, golden-diff.png); default: none saved")
    group.addoption("--stairkit-no-simulate", action="store_true",
                    help="skip the simulate expectations")
    group.addoption("--stairkit-update-golden", action="store_true",
                    help="write <world stem>.golden.json next to each world from this run")


def pytest_collect_file(file_path: Path, parent: pytest.Collector) -> pytest.Collector | None:
    """Collect world files with an ``expect`` block."""
    if is_world_with_expect(file_path):
        node: pytest.Collector = WorldFile.from_parent(parent, path=file_path)
        return node
    return None


class WorldFile(pytest.File):
    """A world file: one item per expectation of its ``expect`` block."""

    def collect(self) -> Iterator[pytest.Item]:
        """Validate the world and yield its expectations."""
        from stairkit.testing.expectations import expectation_names
        from stairkit.testing.scenario import validate_worlds
        from stairkit.world.checker import WorldValidationError

        updating = bool(self.config.getoption("stairkit_update_golden"))
        try:
            (world,) = validate_worlds([self.path], updating)
        except WorldValidationError as exc:
            raise self.CollectError("\n".join(exc.errors)) from exc
        from stairkit.testing.golden import golden_path, load_golden

        golden = load_golden(golden_path(self.path))
        for name in expectation_names(world.expect, golden, updating):
            yield ExpectationItem.from_parent(self, name=name)


class _Runs:
    """Reports of the worlds run in this process, and the names selected per world."""

    def __init__(self) -> None:
        self.selected: dict[Path, frozenset[str]] = {}
        self.reports: dict[Path, Any] = {}

    def report(self, config: pytest.Config, path: Path) -> Any:
        if path not in self.reports:
            from stairkit.testing.records import RunOptions
            from stairkit.testing.runner import check_world

            folder = config.getoption("stairkit_artifacts")
            options = RunOptions(
                simulate=not config.getoption("stairkit_no_simulate"),
                update_golden=bool(config.getoption("stairkit_update_golden")),
                artifacts=Path(folder) if folder else None,
                select=self.selected.get(path))
            self.reports[path] = check_world(path, options)
        return self.reports[path]


_RUNS = pytest.StashKey[_Runs]()


def _runs(config: pytest.Config) -> _Runs:
    if _RUNS not in config.stash:
        config.stash[_RUNS] = _Runs()
    return config.stash[_RUNS]


def pytest_collection_finish(session: pytest.Session) -> None:
    """Record which expectations of each world are selected (after -k, --lf, ...)."""
    names: dict[Path, set[str]] = {}
    for item in session.items:
        if isinstance(item, ExpectationItem):
            names.setdefault(item.path, set()).add(item.name)
    _runs(session.config).selected = {p: frozenset(n) for p, n in names.items()}


class ExpectationItem(pytest.Item):
    """One expectation of a world, e.g. ``plan.max_cost``."""

    def runtest(self) -> None:
        """Check the world (once) and report this expectation."""
        report = _runs(self.config).report(self.config, self.path)
        check = next((c for c in report.checks if c.name == self.name), None)
        if check is None:
            raise AssertionError(f"{self.name}: not measured by this run")
        self.user_properties += [("measured", check.measured), ("bound", check.bound),
                                 ("seconds", round(check.seconds, 3)),
                                 ("performance", check.performance)]
        self.user_properties += [("artifact", a) for a in check.artifacts]
        if check.status == "skipped":
            pytest.skip(check.message)
        if not check.passed:
            raise ExpectationFailed(check)

    def repr_failure(self, excinfo: pytest.ExceptionInfo[BaseException],
                     style: Any = None) -> str:
        """Measured against expected, then the details, without a traceback."""
        if isinstance(excinfo.value, ExpectationFailed):
            check = excinfo.value.check
            lines = [f"{self.path.name}::{self.name}: {check.message}",
                     f"  measured: {check.measured!r}", f"  expected: {check.bound}"]
            if check.performance:
                lines.append("  (a performance check: it depends on the machine's load)")
            for run in check.details.get("runs", []):
                lines.append(f"  seed {run['seed']}: {'ok' if run['success'] else 'no plan'}, "
                             f"cost {run['cost']}, {run['iterations']} iterations, closest "
                             f"{run['closest_goal_distance']:.3f} m")
            lines += [f"  picture: {a}" for a in check.artifacts]
            return "\n".join(lines)
        from stairkit.errors import StairkitError

        if isinstance(excinfo.value, StairkitError):
            return f"{self.path.name}::{self.name}: {excinfo.value}"
        return str(super().repr_failure(excinfo))

    def reportinfo(self) -> tuple[Path, int | None, str]:
        """Location shown in reports: ``plan.max_cost (maze.yaml)``.

        (A domain that ends the node id would have its dots shown as ``::`` by pytest.)
        """
        return self.path, None, f"{self.name} ({self.path.name})"
