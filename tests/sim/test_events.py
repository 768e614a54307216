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


def test_an_event_inside_the_robot_is_held_back_until_the_robot_has_left():
    """A crate scheduled onto the standing right foot (t = 3 s, the foot at x = 0.4 m)
    appears only once no robot geom would be inside it; the walk goes on without a fall
    and says so."""
    import numpy as np

    from stairkit.sim.event_clearance import terrain_inside_robot
    from stairkit.sim.run import event_scenes

    prepared = prepare_world(Path(__file__).parents[1] / "data" / "event_on_robot.yaml")
    plan = straight_plan(8, stride=0.2, first="left")
    out = run_walk(prepared, plan, options=SimOptions(mode="physics"))
    assert out.fall is None and out.result.metrics.steps_done == plan.n_steps
    assert out.result.events == (3.0,)
    (scheduled, applied, geom), = out.result.events_held
    assert scheduled == 3.0 and applied > 3.5 and geom
    held = out.result.summary()["events_held"]
    assert held == [{"scheduled_s": 3.0, "applied_s": applied, "robot_geom": geom}]
    # the premise: at t = 3 s the crate's terrain is inside the robot (it would strike it)
    rec = out.result.recording
    (_, build, _), = event_scenes(prepared.world, prepared.robot, prepared.robot.control)
    k = int(np.searchsorted(rec.time, 3.0))
    assert terrain_inside_robot(build(), rec.qpos[k]) is not None
    assert terrain_inside_robot(build(), rec.qpos[-1]) is None


def test_an_event_on_the_start_stance_after_the_robot_left_is_applied():
    """A crate on the start's right foot at t = 6 s (the robot 0.8 m ahead): the event's
    scene is built (its start key on the first terrain) and applied; the walk goes on."""
    prepared = prepare_world(Path(__file__).parents[1] / "data" / "event_on_start.yaml")
    plan = straight_plan(8, stride=0.2, first="left")
    out = run_walk(prepared, plan, options=SimOptions(mode="physics"))
    assert out.fall is None and out.result.metrics.steps_done == plan.n_steps
    assert out.result.events == (6.0,) and out.result.events_held == ()
