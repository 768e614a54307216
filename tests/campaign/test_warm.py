"""A campaign worker compiles (or loads) the kernels of every planner of its runs first."""

from __future__ import annotations

from pathlib import Path

import pytest

from stairkit.campaign.engine import CampaignWorker
from stairkit.planner.offline.astar import successors
from stairkit.planner.offline.optimal_kernel import best_first, requeue

WORLD = Path(__file__).resolve().parents[1] / "data" / "flat_small.yaml"


def test_a_worker_warms_each_planner_once_before_any_run() -> None:
    worker = CampaignWorker()
    planners = ("astar", "optimal", "rrtstar")
    first = worker.warm(str(WORLD), planners)["warm_s"]
    assert first > 0.0
    # the A* and optimal searches' kernels, fine field's re-queue included, are loaded
    assert successors.signatures and best_first.signatures and requeue.signatures
    # warmed once per process: a second call (a later run's) adds next to nothing
    assert worker.warm(str(WORLD), planners)["warm_s"] == pytest.approx(first, abs=0.05)
