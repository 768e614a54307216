"""A campaign worker compiles (or loads) the kernels of every planner of its runs first."""

from __future__ import annotations

from pathlib import Path

import pytest

from stairkit.campaign.engine import CampaignWorker
from stairkit.maps.prepared import prepare_world
from stairkit.planner.api import world_params
from stairkit.planner.offline.warm_searches import search_kernels

WORLD = Path(__file__).resolve().parents[1] / "data" / "flat_small.yaml"


def test_a_worker_warms_each_planner_once_before_any_run() -> None:
    worker = CampaignWorker()
    planners = ("astar", "optimal", "rrtstar")
    first = worker.warm(str(WORLD), planners)["warm_s"]
    assert first > 0.0
    # the A* and optimal searches' kernels (the world's lattice's) are loaded
    prepared = prepare_world(WORLD)
    params = world_params(prepared.robot.planner, prepared.world.planner.extra)
    for planner in ("astar", "optimal"):
        kernels = search_kernels(planner, params)
        assert kernels and all(k.signatures for k in kernels), planner
    # warmed once per process: a second call (a later run's) adds next to nothing
    assert worker.warm(str(WORLD), planners)["warm_s"] == pytest.approx(first, abs=0.05)
