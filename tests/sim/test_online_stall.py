"""The on-line walk's stall says which requirement and which cells block it (sim.online.stall)."""

from __future__ import annotations

import re

import numpy as np

from stairkit.maps.mapping import MapSnapshot
from stairkit.planner.online.planner import OnlinePlanner, Stance
from stairkit.robot import load_robot
from stairkit.sim.online.stall import stall_reason, stall_steps
from tests.planner.maps import FOOT, PARAMS, RES, ROBOT, flat, with_band

GOAL = np.array([1.8, 0.5])


def _unmeasured_edge() -> MapSnapshot:
    """A 0.24 m landing for x < 1.0 m, 0.16 m beyond; x in [0.98, 1.10) never measured.

    Rays passed over the band just above the landing (ceiling 0.245 m): its cells lie
    between the two levels and might be at either (gap cells), a band wider than R2's
    reach leaves between footprints on both sides.
    """
    heights = with_band(flat(2.4, 1.0, 0.24), 1.0, 2.4, 0.16)
    ceiling = np.full(heights.shape, np.inf, dtype=np.float32)
    heights[:, 49:55] = np.nan
    ceiling[:, 49:55] = 0.245
    return MapSnapshot(heights=heights, origin=np.zeros(2), resolution=RES, ceiling=ceiling)


def test_the_stall_names_the_unmeasured_cells_between_two_levels() -> None:
    snapshot = _unmeasured_edge()
    planner = OnlinePlanner(PARAMS, ROBOT.online.planner, FOOT, (0.0, 0.0),
                            snapshot.heights.shape, RES, tuple(GOAL), 0.3, seed=0)
    stance = Stance(np.array([0.5, 0.625, 0.24, 0.0]), np.array([0.5, 0.375, 0.24, 0.0]), 1)
    for _ in range(2):
        plan = planner.replan(stance, None, snapshot, iterations=1500, until_found=False)
        assert plan.kind != "goal"
    found = stall_steps(planner, snapshot, GOAL)
    assert found is not None
    # the tree's stance nearest the goal stands on the landing, before the band
    assert found.stance.support[0] < 1.0 and abs(found.stance.support[2] - 0.24) < 0.01
    assert found.counts["gap"] > 0 and found.gap_box is not None
    x0, x1, _, _ = found.gap_box
    assert 0.98 - 1e-6 <= x0 and x1 <= 1.10 + 1e-6
    line = stall_reason(planner, snapshot, GOAL)
    assert "gap cells" in line
    assert re.search(r"x 0\.9[89]-1\.(0\d|10) m", line), line
    assert sum(found.counts.values()) == len(planner.problem.prim_right)


def test_a_landing_slid_into_r1s_window_is_counted_by_what_it_then_fails() -> None:
    """hrp4-long on 0.30 m treads of 0.16 m rise, the last row of cells of the second
    tread before its riser never seen (no ray above it: an obstacle for the swing test).
    The catalogue's 0.30 m landings straddle the tread's edge (R1), the planner's
    adjustment slides them into the window, and there the swing meets the unseen row: the
    stall counts them by R3, slid, landing at the second tread's height (counted by the
    catalogue pose alone, building_stairs' stall read "24 break R1", online20)."""
    long = load_robot("hrp4-long")
    heights = flat(3.0, 2.0)
    for k in range(3):
        heights = with_band(heights, 0.8 + 0.30 * k, 3.0, 0.16 * (k + 1))
    heights[:, round(1.38 / RES):round(1.40 / RES)] = np.nan
    snapshot = MapSnapshot(heights=heights, origin=np.zeros(2), resolution=RES)
    goal = np.array([2.6, 1.0])
    planner = OnlinePlanner(long.planner, long.online.planner, long.foot_size, (0.0, 0.0),
                            heights.shape, RES, tuple(goal), 0.3, seed=0)
    stance = Stance(np.array([0.95, 1.125, 0.16, 0.0]), np.array([0.95, 0.875, 0.16, 0.0]),
                    1)
    for _ in range(2):
        plan = planner.replan(stance, None, snapshot, iterations=1500, until_found=False)
        assert plan.kind != "goal"
    found = stall_steps(planner, snapshot, goal)
    assert found is not None
    assert abs(found.stance.support[2] - 0.16) < 0.01  # the tree stays on the first tread
    assert found.slid["R3"] > 0
    low, high = found.landing_z["R3"]
    assert abs(low - 0.32) < 0.01 and abs(high - 0.32) < 0.01
    line = stall_reason(planner, snapshot, goal)
    assert "slid into R1's window first) landing at z 0.32 m" in line, line
