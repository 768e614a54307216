"""World events triggered by the walk's progress (``when``), walked on-line (kinematic)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from stairkit.cli.pipeline import prepare_world
from stairkit.sim.online import run_online_walk

DATA = Path(__file__).resolve().parents[1] / "data"


def test_an_event_triggered_by_footsteps_fires_after_that_many_landings(tmp_path: Path) -> None:
    """The crate of online_event.yaml at the second landing instead of t = 1.5 s; a second
    event, near a point the robot never reaches, stays pending (and nothing after it)."""
    text = (DATA / "online_event.yaml").read_text(encoding="utf-8")
    timed = "  - {at: 1.5, add: {name: crate,"
    assert timed in text
    text = text.replace(timed, "  - {when: {steps: 2}, add: {name: crate,")
    never = "  - {when: {near: [2.4, -0.75], radius: 0.05}, remove: crate}\n"
    text = text.replace("expect:\n", never + "expect:\n")
    world = tmp_path / "online_event_steps.yaml"
    world.write_text(text, encoding="utf-8")
    prepared = prepare_world(world)
    walk = run_online_walk(prepared, prepared.robot, mode="kinematic", iterations=300,
                           max_steps=12)
    assert len(walk.events_applied) == 1 and walk.events_pending == 1
    fired = walk.events_applied[0]
    # The second footstep touches down during the second executed step: after the first
    # landing was checked, by the time the second one is.
    first, second = walk.landings[0].time, walk.landings[1].time
    assert first < fired <= second + 1e-9, (first, fired, second)
    # The crate is in the world from then on: the camera mapped it.
    heights = walk.final_map.heights
    xs, ys = walk.final_map.cell_centers()
    crate = (xs[None, :] > 0.82) & (xs[None, :] < 1.08) & (ys[:, None] > -0.78) & (
        ys[:, None] < 0.03)
    seen = crate & np.isfinite(heights)
    assert seen.sum() > 10
    np.testing.assert_allclose(np.median(heights[seen]), 0.3, atol=0.02)
