"""Sample point p_rand of an RRT* iteration and the generator it is drawn with.

The paper draws p_rand uniformly over the map (§3.2.3). Two refinements are planner
parameters (docs/planner.md, "Sampling and selection"): a goal bias, the probability of
drawing p_rand uniformly over the goal disc instead, and sampling uniformly over the cells
a footstep could be centred on (:func:`~stairkit.planner.problem.walkable_cells`) instead of
the whole extent. All randomness comes from the generator of
:mod:`~stairkit.planner.kernels.rng`, so runs of a given iteration count stay deterministic.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from stairkit.planner.kernels.guide import FieldGuide, sample_level, sample_level_reference
from stairkit.planner.kernels.jit import inner_kernel
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.rng import random_unit

__all__ = ["sample_point", "sample_point_reference"]


@inner_kernel
def sample_point(rng: np.ndarray, params: SearchParams, terrain: Terrain,
                 frontier: int = -1) -> tuple[float, float, bool]:
    """Sample point p_rand of one iteration (docs/planner.md, "Sampling").

    With probability ``params.goal_bias`` a point uniform over the goal disc; else, when
    the terrain carries a field guide and the tree's ``frontier`` level is known (>= 0),
    with probability ``params.field_bias`` a point just beyond the frontier
    (:func:`~stairkit.planner.kernels.guide.sample_level`); otherwise a point uniform over
    the cells ``terrain.cells`` (flat indices into the map), or over the map extent when
    there are none. A draw of probability 0 is skipped, so the paper's sampling (no bias,
    no guide, no cells) draws exactly two numbers.

    Returns:
        (x, y) of p_rand [m] and whether it is a field-guided point.
    """
    if params.goal_bias > 0.0 and random_unit(rng) < params.goal_bias:
        r = params.goal_r * math.sqrt(random_unit(rng))
        a = 2.0 * math.pi * random_unit(rng)
        return params.goal_x + r * math.cos(a), params.goal_y + r * math.sin(a), False
    guide = terrain.guide
    if (params.field_bias > 0.0 and frontier >= 0 and guide.order.shape[0] > 0
            and random_unit(rng) < params.field_bias):
        px, py = sample_level(rng, guide, frontier, params.field_spread)
        return px, py, True
    cells = terrain.cells
    if cells.shape[0] == 0:
        px = params.xmin + random_unit(rng) * (params.xmax - params.xmin)
        py = params.ymin + random_unit(rng) * (params.ymax - params.ymin)
        return px, py, False
    nx = terrain.heights.shape[1]
    k = min(int(random_unit(rng) * cells.shape[0]), cells.shape[0] - 1)
    iy = cells[k] // nx
    ix = cells[k] - iy * nx
    px = terrain.x0 + (ix + random_unit(rng)) * terrain.res
    py = terrain.y0 + (iy + random_unit(rng)) * terrain.res
    return px, py, False


def sample_point_reference(draw: Callable[[], float], goal: tuple[float, float, float],
                           bias: float, extent: tuple[float, float, float, float],
                           cells: np.ndarray, nx: int, origin: tuple[float, float],
                           res: float, guide: FieldGuide | None = None,
                           field: tuple[float, float] = (0.0, 0.0),
                           frontier: int = -1) -> tuple[float, float]:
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
        guide: The field guide (None: none).
        field: (field_bias, field_spread).
        frontier: The tree's frontier level (-1: unknown).
    """
    if bias > 0.0 and draw() < bias:
        radius = goal[2] * math.sqrt(draw())
        angle = 2.0 * math.pi * draw()
        return goal[0] + radius * math.cos(angle), goal[1] + radius * math.sin(angle)
    if (guide is not None and field[0] > 0.0 and frontier >= 0 and len(guide.order)
            and draw() < field[0]):
        return sample_level_reference(draw, guide, frontier, field[1])
    if len(cells) == 0:
        px = extent[0] + draw() * (extent[2] - extent[0])
        return px, extent[1] + draw() * (extent[3] - extent[1])
    iy, ix = divmod(int(cells[min(int(draw() * len(cells)), len(cells) - 1)]), nx)
    px = origin[0] + (ix + draw()) * res
    return px, origin[1] + (iy + draw()) * res
