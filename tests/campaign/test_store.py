"""runs.jsonl: durable appends, a torn last line ignored and cut, corrupt rows refused."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from stairkit.campaign import CampaignError, RunLog, read_rows
from stairkit.campaign.stats import current_rows, summarize, wilson_interval


def _row(seed: int, success: bool = True, cost: float | None = 10.0) -> dict:
    return {"config_hash": f"h{seed}", "world": "rod", "criterion": "steps",
            "planner": "rrtstar", "preset": "paper", "budget_kind": "iterations",
            "budget_value": 100.0, "max_iterations": 100, "seed": seed, "success": success,
            "cost": cost if success else None, "iterations": 100, "tree_size": 50,
            "time_s": 0.1}


def test_a_torn_last_line_is_ignored_then_cut_before_the_next_append(tmp_path: Path) -> None:
    with RunLog(tmp_path) as log:
        log.append(_row(0))
        log.append(_row(1))
    path = tmp_path / "runs.jsonl"
    with path.open("ab") as handle:  # a write that never finished
        handle.write(json.dumps(_row(2)).encode()[:40])
    assert [r["seed"] for r in read_rows(path)] == [0, 1]
    with RunLog(tmp_path) as log:
        assert log.done() == {"h0", "h1"}
        log.append(_row(3))
    rows = read_rows(path)
    assert [r["seed"] for r in rows] == [0, 1, 3]
    assert path.read_bytes().endswith(b"\n")


def test_one_driver_at_a_time_writes_a_folder(tmp_path: Path) -> None:
    first = RunLog(tmp_path)
    first.append(_row(0))
    with pytest.raises(CampaignError, match="another campaign is writing its results"):
        RunLog(tmp_path)
    # the lock is held by another process too (flock is per open file, across processes)
    probe = ("import sys; from stairkit.campaign import CampaignError, RunLog\n"
             "try:\n    RunLog(sys.argv[1])\nexcept CampaignError as e:\n    print(e)")
    out = subprocess.run([sys.executable, "-c", probe, str(tmp_path)], capture_output=True,
                         text=True, check=True).stdout
    assert "another campaign is writing" in out
    first.close()
    with RunLog(tmp_path) as again:  # released at close (and by the kernel on a crash)
        assert again.done() == {"h0"}


def test_a_corrupt_middle_line_is_an_error_with_its_line(tmp_path: Path) -> None:
    path = tmp_path / "runs.jsonl"
    path.write_text(json.dumps(_row(0)) + "\nnot json\n" + json.dumps(_row(1)) + "\n")
    with pytest.raises(CampaignError, match=r"runs.jsonl:2:"):
        read_rows(path)


def test_rows_count_each_config_once_and_average_over_successes() -> None:
    rows = [_row(0, cost=10.0), _row(1, cost=14.0), _row(2, success=False), _row(0, cost=99.0)]
    (row,) = summarize(rows)
    assert (row.runs, row.successes) == (3, 2)
    assert row.cost_avg == 12.0 and row.cost_min == 10.0 and row.cost_max == 14.0
    assert row.cost_ci is not None and row.cost_ci[0] < 12.0 < row.cost_ci[1]
    low, high = row.success_ci
    assert low < 2 / 3 < high
    assert wilson_interval(100, 100)[1] == 1.0 and wilson_interval(100, 100)[0] > 0.95


def test_rows_of_an_earlier_world_version_are_left_out() -> None:
    old = [{**_row(s), "world_sha256": "old", "finished": 1.0} for s in range(3)]
    new = [{**_row(s), "config_hash": f"n{s}", "world_sha256": "new", "finished": 2.0}
           for s in range(2)]
    kept, dropped = current_rows(old + new)
    assert dropped == 3 and {r["world_sha256"] for r in kept} == {"new"}
    (row,) = summarize(kept)
    assert row.runs == 2


def test_plots_accept_rows_whose_runs_all_succeed_at_one_cost(tmp_path: Path) -> None:
    """Wilson's upper bound of 10/10 rounds to 1 - 1e-16; the plot must not fail."""
    from stairkit.campaign.plots import write_plots

    low, high = wilson_interval(10, 10)
    assert low <= 1.0 <= high  # the interval holds the observed rate
    rows = [_row(s, cost=0.64) for s in range(10)]
    table = summarize(rows)
    names = write_plots(table, lambda name: tmp_path / name)
    assert names and all((tmp_path / n).stat().st_size > 0 for n in names)
