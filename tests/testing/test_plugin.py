"""The pytest plugin under pytester: world files with `expect` are collected and run."""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

# pytester runs pytest in this process and drops the modules a run imported when it ends;
# numpy and the compiled kernels cannot be imported twice, so they are imported here.
import stairkit.maps  # noqa: F401
import stairkit.planner  # noqa: F401
import stairkit.robot  # noqa: F401
import stairkit.testing.pictures  # noqa: F401
import stairkit.testing.runner  # noqa: F401
from tests.testing.worlds import world_copy

pytest_plugins = ["pytester"]

ROOT = Path(__file__).resolve().parents[2]
PLUGIN = ("-p", "stairkit.testing.plugin")
_PASS = "expect:\n  plan: {iterations: 1500, seeds: [0], success_rate: 1.0, max_cost: 15}\n"
_FAIL = "expect:\n  plan: {iterations: 1500, seeds: [0], success_rate: 1.0, max_cost: 2}\n"


@pytest.fixture
def folder(pytester: pytest.Pytester) -> Path:
    """A worlds folder: a passing world, a failing one, and YAML files that are no tests."""
    root = pytester.path / "worlds"
    root.mkdir()
    world_copy(root, "good.yaml", expect=_PASS)
    world_copy(root, "bad_cost.yaml", expect=_FAIL)
    world_copy(root, "no_expect.yaml", expect="")
    (root / "other.yaml").write_text("expect: not a world\n", encoding="utf-8")
    data = root / "data"
    data.mkdir()
    world_copy(data, "fixture.yaml", expect=_PASS)
    (root / "conftest.py").write_text('collect_ignore_glob = ["data/*.yaml"]\n')
    return root


def test_collects_one_item_per_expectation(pytester: pytest.Pytester, folder: Path) -> None:
    result = pytester.runpytest(*PLUGIN, "worlds", "--collect-only", "-q")
    ids = sorted(line for line in result.outlines if "::" in line)
    assert ids == ["worlds/bad_cost.yaml::plan.max_cost", "worlds/bad_cost.yaml::plan.success_rate",
                   "worlds/good.yaml::plan.max_cost", "worlds/good.yaml::plan.success_rate"]
    # without the plugin, no YAML file is a test
    assert pytester.runpytest("-p", "no:stairkit.testing.plugin", "worlds", "--collect-only",
                              "-q").ret == pytest.ExitCode.NO_TESTS_COLLECTED


def test_run_failure_message_junitxml_and_last_failed(pytester: pytest.Pytester,
                                                      folder: Path) -> None:
    junit = pytester.path / "junit.xml"
    result = pytester.runpytest(*PLUGIN, "worlds", "-v", f"--junitxml={junit}")
    result.assert_outcomes(passed=3, failed=1)
    result.stdout.fnmatch_lines([
        "*bad_cost.yaml::plan.max_cost: worst cost * (seed 0, 1500 iterations)*"
        "(expected <= 2)*",
        "*measured: *", "*expected: <= 2*", "*seed 0: ok, cost *, 1500 iterations*"])
    assert "Traceback" not in result.stdout.str()
    cases = {c.get("name"): c for c in ET.parse(junit).getroot().iter("testcase")}
    assert set(cases) == {"plan.max_cost", "plan.success_rate"} or len(cases) == 2
    failures = [c for c in ET.parse(junit).getroot().iter("testcase") if c.find("failure")
                is not None]
    assert len(failures) == 1 and failures[0].get("classname") == "worlds.bad_cost.yaml"
    # --lf reruns only the failed expectation; -k selects by expectation name
    again = pytester.runpytest(*PLUGIN, "worlds", "--lf")
    again.assert_outcomes(failed=1)
    only = pytester.runpytest(*PLUGIN, "worlds", "-k", "success_rate")
    only.assert_outcomes(passed=2, deselected=2)
    first = pytester.runpytest(*PLUGIN, "worlds", "-x", "-k", "max_cost", "-p", "no:randomly")
    assert first.ret == pytest.ExitCode.TESTS_FAILED
    first.assert_outcomes(failed=1, deselected=2)  # -x: stops at the first failure


def test_bad_world_is_a_collection_error(pytester: pytest.Pytester, folder: Path) -> None:
    world_copy(folder, "typo.yaml", expect="expect:\n  plan: {iteratons: 10}\n")
    result = pytester.runpytest(*PLUGIN, "worlds", "--collect-only")
    assert result.ret == pytest.ExitCode.INTERRUPTED
    result.stdout.fnmatch_lines(["*typo.yaml:*: expect.plan.iteratons: unknown key; did you "
                                 "mean 'iterations'?*"])


@pytest.mark.slow
def test_golden_items_and_xdist(pytester: pytest.Pytester, folder: Path,
                                monkeypatch: pytest.MonkeyPatch) -> None:
    (folder / "bad_cost.yaml").unlink()
    result = pytester.runpytest(*PLUGIN, "worlds", "--stairkit-update-golden", "-v")
    result.assert_outcomes(passed=3)
    result.stdout.fnmatch_lines(["*worlds/good.yaml::golden.plan PASSED*"])
    assert (folder / "good.golden.json").is_file()
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([str(ROOT), os.environ.get(
        "PYTHONPATH", "")]))
    result = pytester.runpytest(*PLUGIN, "worlds", "-v", "-n", "2", "--dist", "loadfile")
    result.assert_outcomes(passed=3)
    result.stdout.fnmatch_lines(["*PASSED worlds/good.yaml::golden.plan*"])


def test_bundled_worlds_are_collected_and_a_subset_runs(pytester: pytest.Pytester) -> None:
    # every world file with an expect block, in worlds/ and its folders (hard/, online/)
    worlds = sorted(p.relative_to(ROOT).as_posix() for p in (ROOT / "worlds").rglob("*.yaml")
                    if "\nexpect:" in p.read_text(encoding="utf-8"))
    result = pytester.runpytest(*PLUGIN, str(ROOT / "worlds"), "--collect-only", "-q")
    ids = [line for line in result.outlines if "::" in line]
    assert {i.split("::")[0] for i in ids} == set(worlds)
    top = sorted((ROOT / "worlds").glob("*.yaml"))
    assert all(f"worlds/{w.name}::plan.success_rate" in ids for w in top)
    run = pytester.runpytest(*PLUGIN, str(ROOT / "worlds" / "maze.yaml"), "-k", "plan",
                             "--stairkit-no-simulate", "-v")
    run.assert_outcomes(passed=2)
