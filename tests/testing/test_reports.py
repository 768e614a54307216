"""Reports of `stairkit test`: JUnit XML (validated against a JUnit XSD), JSON, HTML.

One CLI run of two worlds (one passes, one fails its cost bound) writes all three; the
HTML page is opened in headless Chromium when it is installed (`apt-get install chromium`).
"""

from __future__ import annotations

import json
import shutil
import subprocess
import xml.etree.ElementTree as ET
from html.parser import HTMLParser
from pathlib import Path

import pytest

from stairkit.cli.main import main
from tests.testing.worlds import DATA, world_copy

_PASSING = "expect:\n  plan: {iterations: 1500, seeds: [0], success_rate: 1.0, max_cost: 15}\n"
_FAILING = ("expect:\n  plan: {iterations: 1500, seeds: [0, 1], success_rate: 1.0, max_cost: 2}\n"
            "  simulate: {reaches_goal: true, falls: false}\n")
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
          "--disable-background-networking", "--disable-component-update", "--disable-sync"]


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> dict:
    folder = tmp_path_factory.mktemp("reports")
    good = world_copy(folder, "good.yaml", expect=_PASSING)
    bad = world_copy(folder, "bad.yaml", expect=_FAILING)
    bad.write_text(bad.read_text().replace("name: wall_small", "name: wall_bad"))
    out = {"junit": folder / "junit.xml", "json": folder / "report.json",
           "html": folder / "html", "art": folder / "art"}
    code = main(["test", str(good), str(bad), "--junit", str(out["junit"]), "--report",
                 str(out["json"]), "--html", str(out["html"]), "-o", str(out["art"])])
    return out | {"code": code}


def test_exit_3_and_json_keeps_numbers_per_seed(run: dict) -> None:
    assert run["code"] == 3
    doc = json.loads(run["json"].read_text())
    good, bad = doc["worlds"]
    assert good["passed"] and not bad["passed"] and not doc["passed"]
    checks = {c["name"]: c for c in bad["checks"]}
    cost = checks["plan.max_cost"]
    assert cost["status"] == "failed" and cost["bound"] == "<= 2" and cost["measured"] > 2
    runs = cost["details"]["runs"]
    assert [r["seed"] for r in runs] == [0, 1]
    assert all(r["iterations"] == 1500 and r["success"] for r in runs)
    assert cost["measured"] == max(r["cost"] for r in runs)
    # every seed over the bound left its plan.png in the report folder
    assert sorted(Path(a).name for a in cost["artifacts"]) == ["plan-seed0.png", "plan-seed1.png"]
    assert all(Path(a).is_file() for a in cost["artifacts"])
    # the walk is not run (nor the world re-planned) once a plan check failed
    for name in ("simulate.reaches_goal", "simulate.falls"):
        assert checks[name]["status"] == "skipped"
        assert "plan check failed (plan.max_cost)" in checks[name]["message"]


def test_junit_validates_against_the_junit_schema(run: dict) -> None:
    lxml = pytest.importorskip("lxml.etree")
    schema = lxml.XMLSchema(lxml.parse(str(DATA / "junit.xsd")))
    document = lxml.parse(str(run["junit"]))
    assert schema.validate(document), schema.error_log
    root = ET.parse(run["junit"]).getroot()
    suites = root.findall("testsuite")
    assert [s.get("name") for s in suites] == ["wall_small", "wall_bad"]
    cases = {(c.get("classname"), c.get("name")): c for c in root.iter("testcase")}
    assert len(cases) == int(root.get("tests")) == 2 + 4
    failure = cases[("stairkit.wall_bad", "plan.max_cost")].find("failure")
    assert failure is not None and "(expected <= 2)" in failure.get("message")
    assert "expected: <= 2" in failure.text and "measured: " in failure.text
    skipped = cases[("stairkit.wall_bad", "simulate.falls")].find("skipped")
    assert skipped is not None
    assert cases[("stairkit.wall_small", "plan.max_cost")].find("failure") is None
    assert float(cases[("stairkit.wall_small", "plan.max_cost")].get("time")) > 0
    assert root.get("failures") == "1" and root.get("skipped") == "2"


class _Page(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.sections: dict[str, str] = {}
        self.images: list[str] = []
        self.failed_rows = 0

    def handle_starttag(self, tag: str, attrs: list) -> None:
        a = dict(attrs)
        if tag == "section":
            self.sections[a["id"]] = a["data-status"]
        if tag == "img":
            self.images.append(a["src"])
        if tag == "tr" and a.get("class") == "check failed":
            self.failed_rows += 1


def test_html_page_lists_every_world_and_marks_the_failing_one(run: dict) -> None:
    index = run["html"] / "index.html"
    page = _Page()
    page.feed(index.read_text(encoding="utf-8"))
    assert page.sections == {"world-wall_small": "pass", "world-wall_bad": "fail"}
    assert page.failed_rows == 1
    assert "wall_small-world.png" in page.images and "wall_bad-plan.png" in page.images
    assert all((run["html"] / src).is_file() for src in page.images)


@pytest.mark.skipif(CHROMIUM is None, reason="headless Chromium not installed")
def test_html_page_loads_in_headless_chromium(run: dict, tmp_path: Path) -> None:
    url = (run["html"] / "index.html").resolve().as_uri()
    dom = subprocess.run([CHROMIUM, *_FLAGS, f"--user-data-dir={tmp_path / 'profile'}",
                          "--virtual-time-budget=5000", "--dump-dom", url],
                         capture_output=True, text=True, timeout=120, check=True).stdout
    page = _Page()
    page.feed(dom)
    assert page.sections == {"world-wall_small": "pass", "world-wall_bad": "fail"}
    images = len(page.images)
    assert images >= 4 and f'data-images="{images}/{images}"' in dom  # every picture decoded
