"""Campaigns on a local Ray cluster: results, resume, a killed worker, an interrupted driver.

One Ray session (two CPUs) is shared by the module: Ray takes long to start.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

import stairkit
from stairkit.campaign import expand, parse_campaign, read_rows, run_campaign, write_report
from stairkit.campaign.engine import connect_ray

ROOT = Path(__file__).resolve().parents[2]
WORLD = ROOT / "tests" / "data" / "flat_small.yaml"
CONTRACT_FIELDS = ("world", "criterion", "planner", "preset", "budget_s", "max_iterations",
                   "seed", "success", "cost", "steps", "iterations", "tree_size", "time_s",
                   "config_hash", "world_sha256", "machine")


def _campaign(runs: int, iterations: int = 300, presets: str = "[paper, default]"):
    return parse_campaign(f"campaign: 1\nname: t\nworlds: [{WORLD}]\ncriteria: [steps]\n"
                          f"presets: {presets}\nbudgets: [{{iterations: {iterations}}}]\n"
                          f"runs: {runs}\n")


@pytest.fixture(scope="module")
def ray_session():
    ray, owned = connect_ray(None, 2)
    yield ray
    if owned:
        ray.shutdown()


def _unique_complete(folder: Path, expected: int) -> list[dict]:
    text = (folder / "runs.jsonl").read_bytes()
    assert text.endswith(b"\n")
    rows = [json.loads(line) for line in text.splitlines()]
    assert len(rows) == expected
    assert len({r["config_hash"] for r in rows}) == expected
    return rows


def test_runs_resume_and_report(ray_session, tmp_path: Path) -> None:
    campaign = _campaign(runs=2)
    summary = run_campaign(campaign, tmp_path)
    assert (summary.total, summary.finished, summary.skipped) == (4, 4, 0)
    rows = _unique_complete(tmp_path, 4)
    for row in rows:
        assert all(key in row for key in CONTRACT_FIELDS)
        assert row["iterations"] == 300 and row["max_iterations"] == 300
        assert row["success"] == (row["cost"] is not None)
        assert row["code"]["version"] == stairkit.__version__
    # a planner run is deterministic under an iteration budget: same seed, same result
    by_seed = {(r["preset"], r["seed"]): (r["cost"], r["tree_size"]) for r in rows}
    assert len(by_seed) == 4
    again = run_campaign(campaign, tmp_path)
    assert (again.finished, again.skipped) == (0, 4)
    files = write_report(tmp_path)
    names = {p.name for p in files}
    assert {"tables.md", "tables.csv", "success_steps.png", "cost_steps.png"} <= names
    table = (tmp_path / "tables.md").read_text()
    assert "| flat_small | 300 it | rrtstar / paper | 2 |" in table


def test_a_killed_worker_loses_no_row(ray_session, tmp_path: Path) -> None:
    campaign = _campaign(runs=6, iterations=3000, presets="[default]")
    killed: list[int] = []

    def kill_first_worker() -> None:
        # a safety stop, not a budget: the workers compile their kernels on a cold cache first
        deadline = time.monotonic() + 600
        while time.monotonic() < deadline and not killed:
            rows = read_rows(tmp_path / "runs.jsonl")
            if rows:
                pid = int(rows[0]["pid"])
                os.kill(pid, signal.SIGKILL)
                killed.append(pid)
            time.sleep(0.05)

    thread = threading.Thread(target=kill_first_worker)
    thread.start()
    summary = run_campaign(campaign, tmp_path)
    thread.join()
    assert killed, "no row appeared to find a worker to kill"
    assert summary.finished == 6
    rows = _unique_complete(tmp_path, 6)
    assert {r["seed"] for r in rows} == set(range(6))


def test_an_interrupted_campaign_resumes_without_duplicates(ray_session, tmp_path: Path
                                                            ) -> None:
    path = tmp_path / "c.yaml"
    runs = 8
    path.write_text(f"campaign: 1\nname: t\nworlds: [{WORLD}]\ncriteria: [steps]\n"
                    f"presets: [default]\nbudgets: [{{iterations: 4000}}]\nruns: {runs}\n"
                    "workers: 1\n")
    out = tmp_path / "out"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen([sys.executable, "-m", "stairkit", "campaign", "run", str(path),
                             "-o", str(out)], cwd=ROOT, env=env, stderr=subprocess.PIPE,
                            text=True)
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and proc.poll() is None:
        if len(read_rows(out / "runs.jsonl")) >= 1:
            break
        time.sleep(0.1)
    assert proc.poll() is None, proc.stderr.read() if proc.stderr else ""
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert "Traceback" not in err
    before = read_rows(out / "runs.jsonl")
    assert 1 <= len(before) < runs
    summary = run_campaign(parse_campaign(path.read_text(), str(path)), out)
    assert summary.skipped == len(before) and summary.finished == runs - len(before)
    rows = _unique_complete(out, runs)
    expected = {r.config_hash for r in expand(parse_campaign(path.read_text(), str(path)))}
    assert {r["config_hash"] for r in rows} == expected
