"""JUnit XML of a regression run, as Jenkins and GitLab read it.

One ``testsuite`` per world, one ``testcase`` per expectation (``classname``
``stairkit.<world>``, ``name`` the expectation, ``time`` the stage's wall time); a
``failure`` element for each that fails, whose ``message`` states the measured value
against the bound; a ``skipped`` element for each not run. The measured value and bound of
every check are also in the case's ``system-out``.
"""

from __future__ import annotations

import json
import socket
import xml.etree.ElementTree as ET
from datetime import datetime, timezone
from pathlib import Path

from stairkit.export import atomic_write_bytes
from stairkit.testing.records import FAILED, SKIPPED, CheckResult, WorldReport

__all__ = ["junit_tree", "write_junit"]


def _case(suite: ET.Element, world: str, check: CheckResult) -> None:
    case = ET.SubElement(suite, "testcase", name=check.name, classname=f"stairkit.{world}",
                         time=f"{check.seconds:.3f}")
    if check.status == FAILED:
        kind = "PerformanceCheckFailed" if check.performance else "ExpectationFailed"
        node = ET.SubElement(case, "failure", message=check.message, type=kind)
        node.text = "\n".join([check.message, f"measured: {json.dumps(check.measured)}",
                               f"expected: {check.bound}"] +
                              [f"artifact: {a}" for a in check.artifacts])
    elif check.status == SKIPPED:
        ET.SubElement(case, "skipped", message=check.message)
    out = ET.SubElement(case, "system-out")
    out.text = (f"measured: {json.dumps(check.measured)}\nexpected: {check.bound}\n"
                f"{'performance check (wall time)' if check.performance else 'deterministic'}"
                f"\n{check.message}")


def junit_tree(reports: list[WorldReport], name: str = "stairkit test") -> ET.ElementTree:
    """The JUnit document of ``reports``."""
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%S")
    checks = [c for r in reports for c in r.checks]
    root = ET.Element("testsuites", name=name, tests=str(len(checks)),
                      failures=str(sum(c.status == FAILED for c in checks)), errors="0",
                      skipped=str(sum(c.status == SKIPPED for c in checks)),
                      time=f"{sum(r.seconds for r in reports):.3f}")
    for i, report in enumerate(reports):
        suite = ET.SubElement(
            root, "testsuite", name=report.world, tests=str(len(report.checks)),
            failures=str(sum(c.status == FAILED for c in report.checks)), errors="0",
            skipped=str(sum(c.status == SKIPPED for c in report.checks)),
            time=f"{report.seconds:.3f}", timestamp=stamp, hostname=socket.gethostname(),
            id=str(i), package="stairkit")
        props = ET.SubElement(suite, "properties")
        ET.SubElement(props, "property", name="world_file", value=report.path)
        for kind, path in sorted(report.pictures.items()):
            ET.SubElement(props, "property", name=f"picture_{kind}", value=path)
        for check in report.checks:
            _case(suite, report.world, check)
    ET.indent(root)
    return ET.ElementTree(root)


def write_junit(path: Path | str, reports: list[WorldReport]) -> None:
    """Write the JUnit XML file atomically."""
    root = junit_tree(reports).getroot()
    assert root is not None
    data = ET.tostring(root, encoding="utf-8", xml_declaration=True)
    atomic_write_bytes(path, data + b"\n")
