"""An on-line walk's invocation replayed offline from map_sequence.npz (sim.online.replay)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from stairkit.cli.main import main
from stairkit.cli.pipeline import prepare_world
from stairkit.errors import InputError
from stairkit.export.online_files import read_map_sequence, write_map_sequence_npz
from stairkit.sim.online.replay import frame_stance, replay_frame
from stairkit.sim.online.result import MapFrame
from tests.planner.maps import FOOT, PARAMS, RES, ROBOT
from tests.sim.test_online_stall import GOAL, _unmeasured_edge

DATA = Path(__file__).resolve().parents[1] / "data"


def test_the_first_invocation_replays_exactly_from_the_file(tmp_path: Path) -> None:
    """The file keeps what the planner read (heights, ceilings, faces, stance): a fresh
    planner with the walk's seed and iterations returns the plan the walk got."""
    world = DATA / "flat_small.yaml"
    out = tmp_path / "out"
    assert main(["simulate", str(world), "--online", "--mode", "kinematic",
                 "--iterations", "1500", "-o", str(out)]) == 0
    sequence = read_map_sequence(out / "map_sequence.npz")
    assert sequence.ceiling is not None and sequence.stances is not None
    assert sequence.ceiling.shape == sequence.heights.shape
    assert np.isinf(sequence.ceiling).any()  # "no ceiling" comes back as inf
    prepared = prepare_world(str(world))
    goal = (np.asarray(prepared.world.goal.center), float(prepared.world.goal.radius))
    first = sequence.frame(0)
    plan = replay_frame(prepared.robot, goal, first, sequence.origin, sequence.resolution,
                        1500, seed=0)
    assert plan.kind == first.kind
    np.testing.assert_array_equal(plan.poses, first.plan)
    # The stance of each later frame is the plan's stance it was planned from.
    assert frame_stance(sequence.frame(1)).support.shape == (4,)


def test_a_frame_with_ceilings_round_trips_through_the_file(tmp_path: Path) -> None:
    """A stance before a band of unmeasured cells between two levels (ceilings just above
    the upper one, the stall fixture): written and read back, the frame replays as the
    in-memory snapshot plans; the heights alone (what the file kept before) are another
    map for the planner (the band's cells read as unbounded)."""
    snapshot = _unmeasured_edge()
    stance = np.array([[0.5, 0.625, 0.24, 0.0], [0.5, 0.375, 0.24, 0.0]])
    frame = MapFrame(3.0, snapshot.heights, stance.copy(), "stance", snapshot.ceiling, None,
                     stance, 1, True)
    final = SimpleNamespace(heights=snapshot.heights, origin=snapshot.origin,
                            resolution=snapshot.resolution)
    walk = SimpleNamespace(frames=[frame], final_map=final)
    write_map_sequence_npz(tmp_path / "m.npz", walk, (GOAL, 0.3), (0.25, 0.13))
    back = read_map_sequence(tmp_path / "m.npz").frame(0)
    assert back.standstill and back.support_foot == 1
    np.testing.assert_array_equal(back.ceiling, snapshot.ceiling)
    robot = SimpleNamespace(planner=PARAMS, online=ROBOT.online, foot_size=FOOT)
    args = ((GOAL, 0.3), np.zeros(2), RES, 1500)
    replayed = replay_frame(robot, args[0], back, *args[1:], until_found=False)
    direct = replay_frame(robot, args[0], frame, *args[1:], until_found=False)
    np.testing.assert_array_equal(replayed.poses, direct.poses)
    assert replayed.tree_size == direct.tree_size
    bare = replay_frame(robot, args[0], replace(back, ceiling=None), *args[1:],
                        until_found=False)
    assert (bare.tree_size, bare.frontier) != (replayed.tree_size, replayed.frontier)
    with pytest.raises(InputError, match="no stance"):
        frame_stance(MapFrame(0.0, snapshot.heights, stance, "stance"))
