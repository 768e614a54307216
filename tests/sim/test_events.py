"""World events in an off-line walk: the scene changes at the event's time (issue 9, item 8)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import pytest

from stairkit.cli.pipeline import prepare_world
from stairkit.sim import SimOptions, run_walk
from tests.fixtures.walks import straight_plan

WORLD = Path(__file__).parents[1] / "data" / "online_event.yaml"


@pytest.fixture(scope="module")
def prepared():
    return prepare_world(WORLD)


def test_offline_walk_meets_the_crate_of_an_event(prepared):
    """A plan made before the crate appears (t = 1.5 s) walks into it; without the event
    the same plan walks to its end."""
    plan = straight_plan(8, stride=0.2, first="left")  # right sole at y = -0.125: the crate
    without = SimpleNamespace(world=replace(prepared.world, events=()),
                              robot=prepared.robot, emap=prepared.emap)
    calm = run_walk(without, plan, options=SimOptions(mode="physics"))
    assert calm.fall is None and calm.result.events == ()
    assert calm.result.metrics.steps_done == plan.n_steps
    met = run_walk(prepared, plan, options=SimOptions(mode="physics"))
    assert met.result.events == (1.5,)
    assert met.result.summary()["events_applied_s"] == [1.5]
    assert met.fall is not None  # the crate stops the walk ...
    assert met.result.recording.time[-1] > 1.5  # ... after it appeared
    assert met.result.metrics.steps_done < plan.n_steps
