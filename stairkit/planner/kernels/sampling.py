"""Sample point p_rand of an RRT* iteration and the generator it is drawn with.

The paper draws p_rand uniformly over the map (§3.2.3). Two refinements are planner
parameters (docs/planner.md, "Sampling and selection"): a goal bias, the probability of
drawing p_rand uniformly over the goal disc instead, and sampling uniformly over the cells
a footstep could be centred on (:func:`~stairkit.planner.problem.walkable_cells`) instead of
the whole extent. All randomness comes from one xorshift64* state, so runs of a given
iteration count stay deterministic.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numba import njit

from stairkit.planner.problem import (
    P_GOAL_BIAS,
    P_GOAL_R,
    P_GOAL_X,
    P_GOAL_Y,
    P_XMAX,
    P_XMIN,
    P_YMAX,
    P_YMIN,
)

__all__ = ["random_unit", "sample_point", "sample_point_reference"]


@njit(cache=True)
def random_unit(rng: np.ndarray) -> float:
    """Next number in [0, 1) of the xorshift64* generator held in ``rng[0]`` (uint64)."""
    x = rng[0]
    x ^= x >> np.uint64(12)
    x ^= x << np.uint64(25)
    x ^= x >> np.uint64(27)
    rng[0] = x
    out = x * np.uint64(0x2545F4914F6CDD1D)
    return float(out >> np.uint64(11)) * (1.0 / 9007199254740992.0)


@njit(cache=True)
def sample_point(rng: np.ndarray, P: np.ndarray, cells: np.ndarray, nx: int, x0: float,
                 y0: float, res: float) -> tuple[float, float]:
    """Sample point p_rand of one iteration (docs/planner.md, "Sampling").

    With probability ``P[P_GOAL_BIAS]`` a point uniform over the goal disc; otherwise a
    point uniform over the cells ``cells`` (flat indices into a map ``nx`` cells wide), or
    over the map extent when ``cells`` is empty. The goal-bias draw is skipped when the
    bias is 0, so the paper's sampling (bias 0, no cells) draws exactly two numbers.
    """
    if P[P_GOAL_BIAS] > 0.0 and random_unit(rng) < P[P_GOAL_BIAS]:
        r = P[P_GOAL_R] * math.sqrt(random_unit(rng))
        a = 2.0 * math.pi * random_unit(rng)
        return P[P_GOAL_X] + r * math.cos(a), P[P_GOAL_Y] + r * math.sin(a)
    if cells.shape[0] == 0:
        px = P[P_XMIN] + random_unit(rng) * (P[P_XMAX] - P[P_XMIN])
        py = P[P_YMIN] + random_unit(rng) * (P[P_YMAX] - P[P_YMIN])
        return px, py
    k = min(int(random_unit(rng) * cells.shape[0]), cells.shape[0] - 1)
    iy = cells[k] // nx
    ix = cells[k] - iy * nx
    px = x0 + (ix + random_unit(rng)) * res
    py = y0 + (iy + random_unit(rng)) * res
    return px, py


def sample_point_reference(draw: Callable[[], float], goal: tuple[float, float, float],
                           bias: float, extent: tuple[float, float, float, float],
                           cells: np.ndarray, nx: int, origin: tuple[float, float],
                           res: float) -> tuple[float, float]:
    """Python twin of :func:`sample_point`; ``draw()`` returns the next number in [0, 1).

    Args:
        draw: The random stream.
        goal: Goal disc (x, y, radius) [m].
        bias: Goal-bias probability.
        extent: Map (xmin, ymin, xmax, ymax) [m].
        cells: Flat indices of the cells sampled from (empty: the whole extent).
        nx: Map width [cells].
        origin: Map corner (x, y) [m].
        res: Cell side [m].
    """
    if bias > 0.0 and draw() < bias:
        radius = goal[2] * math.sqrt(draw())
        angle = 2.0 * math.pi * draw()
        return goal[0] + radius * math.cos(angle), goal[1] + radius * math.sin(angle)
    if len(cells) == 0:
        px = extent[0] + draw() * (extent[2] - extent[0])
        return px, extent[1] + draw() * (extent[3] - extent[1])
    iy, ix = divmod(int(cells[min(int(draw() * len(cells)), len(cells) - 1)]), nx)
    px = origin[0] + (ix + draw()) * res
    return px, origin[1] + (iy + draw()) * res
