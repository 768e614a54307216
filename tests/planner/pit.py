"""A 0.45 m terrace over an unseen pit, for the on-line planner's pit-side rules.

Shared by the deep-drop (``planner.online.shadow``) and sunk-cell (``planner.online.sunk``)
tests: the same terrace, the pit's ceilings as the rays over it left them, a footstep on
the terrace with one corner over the edge, and R1's support map standing on the terrace.
"""

from __future__ import annotations

import numpy as np

from stairkit.maps.mapping import MapSnapshot
from stairkit.planner.online.invocation_maps import invocation_maps
from stairkit.planner.online.types import Stance
from tests.planner.maps import HALF_LENGTH, HALF_WIDTH, RES, ROBOT, flat, problem

__all__ = ["REACH", "Z_BAR", "corner_over_the_edge", "terrace_over_a_pit", "terrace_support"]

#: The enlarged footprint's diagonal, twice [m]: the reach of the pit-side rules.
REACH = 2.0 * float(np.hypot(HALF_LENGTH, HALF_WIDTH))
#: z-bar, R1's height tolerance on-line [m].
Z_BAR = float(ROBOT.online.planner.height_tolerance)


def terrace_over_a_pit(first_ceiling: float, drop_per_cell: float
                       ) -> tuple[MapSnapshot, np.ndarray]:
    """A 0.45 m terrace for y < 0.6 m, a pit beyond (a hole, never imaged).

    Args:
        first_ceiling: Free-space ceiling of the pit's first row of cells [m].
        drop_per_cell: How much lower each further row's ceiling is [m].

    Returns:
        (snapshot: the pit's cells unknown with those ceilings, true heights).
    """
    truth = flat(1.2, 1.0, 0.45)
    ys = (np.arange(truth.shape[0]) + 0.5) * RES
    pit = ys >= 0.6
    truth[pit, :] = -np.inf
    heights = truth.copy()
    heights[pit, :] = np.nan
    ceiling = np.full(truth.shape, np.inf, dtype=np.float32)
    ceiling[pit, :] = (first_ceiling - (ys[pit] - 0.6) / RES * drop_per_cell)[:, None]
    return MapSnapshot(heights=heights, origin=np.zeros(2), resolution=RES,
                       ceiling=ceiling), truth


def corner_over_the_edge() -> tuple[float, ...]:
    """footstep_height's arguments: a footstep on the terrace, one corner 2 cm over the edge."""
    yaw = 0.85
    y = 0.62 - HALF_LENGTH * np.sin(yaw) - HALF_WIDTH * np.cos(yaw)
    return (0.0, 0.0, RES, 0.5, float(y), yaw, HALF_LENGTH, HALF_WIDTH, 0.9, Z_BAR, 0.45)


def terrace_support(snapshot: MapSnapshot) -> np.ndarray:
    """R1's support map of the on-line planner on ``snapshot``, standing on the terrace."""
    prob = problem(snapshot.heights, (0.9, 0.3), start_x=0.3, start_y=0.3)
    stance = Stance(np.array([0.3, 0.425, 0.45, 0.0]), np.array([0.3, 0.175, 0.45, 0.0]), 1)
    maps = invocation_maps(prob, ROBOT.online.planner, snapshot, stance,
                           np.full(snapshot.heights.shape, np.inf, np.float32), REACH, 0.0,
                           False)
    return maps.terrain.heights
