"""Unknown frontier ground viewed from close by leaves V_fron (planner.online.unobservable)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from stairkit.maps.mapping import MapSnapshot
from stairkit.planner.online.planner import OnlinePlanner, Stance
from stairkit.planner.online.unobservable import FrontierViews
from tests.planner.maps import FOOT, HALF_LENGTH, HALF_WIDTH, PARAMS, RES, ROBOT, flat

START = Stance(np.array([0.6, 1.125, 0.0, 0.0]), np.array([0.6, 0.875, 0.0, 0.0]), 1)
#: Unknown floor 0.3-0.42 m ahead of the stance (x), beside the left foot (y).
PATCH = (slice(round(1.0 / RES), round(1.3 / RES)), slice(round(0.9 / RES), round(1.02 / RES)))


def patch_map(patch: bool = True) -> MapSnapshot:
    """Known floor everywhere, the goal disc on a 1 m block (no goal vertex), and the
    unknown patch: the only frontier ground of the map."""
    heights = flat()
    heights[round(0.6 / RES):round(1.4 / RES), round(2.3 / RES):round(2.9 / RES)] = 1.0
    if patch:
        heights[PATCH] = np.nan
    return MapSnapshot(heights=heights, origin=np.zeros(2), resolution=RES)


def views(count: int = 3) -> FrontierViews:
    return FrontierViews(flat().shape, (0.0, 0.0), RES, (HALF_LENGTH, HALF_WIDTH), count, 1.0)


def test_cells_viewed_from_close_by_become_unobservable_and_count_again_when_they_change(
) -> None:
    unknown = np.isnan(patch_map().heights)
    child = np.array([[0.96, 1.15, 0.0, 0.0]])  # a footstep over the patch
    counter = views()
    counter.refresh(unknown)
    for _ in range(2):
        assert counter.record(child, (START.swing, START.support)) > 0
        assert counter.observable(child).all()
    counter.record(child, (START.swing, START.support))
    assert not counter.observable(child).any()
    # A child with unknown cells not yet counted stays observable.
    other = np.array([[0.96, 1.35, 0.0, 0.0]])
    assert counter.observable(other).all()
    # Ground behind the stance or farther than the radius is not counted.
    behind = Stance(START.swing, START.support.copy(), 1)
    behind.support[3] = np.pi
    assert views().record(child, (behind.swing, behind.support)) == 0
    far = Stance(START.swing - [1.0, 0, 0, 0], START.support - [1.0, 0, 0, 0], 1)
    fresh = views()
    fresh.refresh(unknown)
    assert fresh.record(child, (far.swing, far.support)) == 0
    # Seen and forgotten again (an obstacle moved away): counted from zero.
    counter.refresh(np.zeros_like(unknown))
    counter.refresh(unknown)
    assert counter.observable(child).all()
    # frontier_views 0: never unobservable.
    never = views(0)
    never.refresh(unknown)
    for _ in range(5):
        never.record(child, (START.swing, START.support))
    assert never.observable(child).all()


def _kinds(frontier_views: int, invocations: int) -> list[str]:
    online = replace(ROBOT.online.planner, frontier_views=frontier_views)
    # The paper's cylinder: with the robot file's body volume (0.40 m ahead of the stance
    # midpoint) every forward stance's body meets the unknown patch (read as an obstacle
    # by the strict map) and no frontier vertex is found (body10's note: for online10).
    cylinder = replace(PARAMS, body_ahead=0.0, body_behind=0.0)
    planner = OnlinePlanner(cylinder, online, FOOT, (0.0, 0.0), flat().shape, RES,
                            (2.6, 1.0), 0.3, seed=0)
    return [planner.replan(START, None, patch_map(), iterations=600).kind
            for _ in range(invocations)]


def test_the_planner_stops_aiming_at_a_patch_it_cannot_map_from_where_it_stands() -> None:
    """The robot standing beside the patch: after ``frontier_views`` frontier plans to it
    the patch is no frontier (stance, then the §4.5 fallback); without the rule the
    planner aims at it for ever (the Corridor's dead-end room, 149 steps)."""
    kinds = _kinds(3, 5)
    assert kinds[:3] == ["frontier"] * 3, kinds
    assert "frontier" not in kinds[3:], kinds
    assert _kinds(0, 5) == ["frontier"] * 5
