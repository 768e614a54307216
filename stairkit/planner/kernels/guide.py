"""Field-guided sampling of RRT*: p_rand drawn just beyond the tree's frontier in the field.

The guide field (:mod:`~stairkit.planner.kernels.guide_field`: the distance field of
:mod:`~stairkit.planner.kernels.distance_field` with hops through walls dropped) gives each
4 cm block a lower bound on the steps from a support footstep there to the goal. A
:class:`FieldGuide` lists the reachable blocks level by level (level = that bound), and the
tree keeps its *frontier level*, the lowest level of a support footstep it holds
(``TreeArrays.counts[8]``). With probability ``field_bias`` an iteration draws p_rand
uniformly in a block of level ``max(frontier - 1, 0) + e``, ``e`` a geometric number of
extra levels of mean ``field_spread`` (docs/planner.md, "Field-guided sampling"): the
nearest vertex by mu is then one near the front of the tree along the terrain-aware
distance (round walls, towards stairs approached from their far side, up flights whose
treads the straight line ignores), rather than the vertex nearest to the goal in the
plane. Blocks the goal cannot be reached from are never drawn. Everything else of the
iteration (nearest vertex, primitive, R1-R3, choose-parent, rewire) is the paper's.

:func:`sample_level` and :func:`guide_level` are compiled; their readable twins
(``*_reference``) are used by the tests.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from stairkit.planner.kernels.jit import inner_kernel
from stairkit.planner.kernels.rng import random_unit

__all__ = ["FieldGuide", "GOAL_REACHED", "NO_GUIDE", "NO_LEVEL", "descending_primitive",
           "descending_primitive_reference", "field_guide", "guide_level",
           "guide_level_reference", "next_frontier", "next_frontier_reference", "sample_level",
           "scan_frontier",
           "sample_level_reference", "tree_level"]

#: Frontier level of a tree without any vertex in a reachable block.
NO_LEVEL = 1 << 30

#: Frontier level of a tree holding a goal stance: the guide is off (negative, like the
#: -1 of a tree whose frontier is not tracked, so no field-guided number is drawn).
GOAL_REACHED = -2


class FieldGuide(NamedTuple):
    """Reachable blocks of a distance field, grouped by level.

    Attributes:
        hops: (bny, bnx) int32: the field's lower bound on the steps left per block (-1:
            the goal cannot be reached from it); empty (0, 0): no guide.
        order: Flat indices (row-major) of the reachable blocks, by increasing level.
        start: ``order[start[h]:start[h + 1]]`` are the blocks of level h (levels + 1,).
        x0: Grid corner x [m].
        y0: Grid corner y [m].
        side: Side of a block [m].
    """

    hops: np.ndarray
    order: np.ndarray
    start: np.ndarray
    x0: float
    y0: float
    side: float


#: The guide of a search without a field (the paper's planner, the on-line planner).
NO_GUIDE = FieldGuide(np.zeros((0, 0), np.int32), np.zeros(0, np.int64),
                      np.zeros(1, np.int64), 0.0, 0.0, 1.0)


def field_guide(hops: np.ndarray, origin: tuple[float, float], side: float) -> FieldGuide:
    """The guide of a field of hop counts ((bny, bnx), -1 unreachable) on blocks of ``side``."""
    hops = np.ascontiguousarray(hops, dtype=np.int32)
    flat = hops.reshape(-1)
    reach = np.flatnonzero(flat >= 0)
    order = reach[np.argsort(flat[reach], kind="stable")].astype(np.int64)
    top = int(flat[reach].max()) if reach.size else -1
    counts = np.bincount(flat[reach], minlength=top + 1) if reach.size else np.zeros(0, int)
    start = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
    return FieldGuide(hops, order, start, float(origin[0]), float(origin[1]), float(side))


@inner_kernel
def guide_level(guide: FieldGuide, x: float, y: float) -> int:
    """Level of the block holding (x, y); -1 outside the grid or where the goal is unreachable."""
    bny, bnx = guide.hops.shape
    ix = int(math.floor((x - guide.x0) / guide.side))
    iy = int(math.floor((y - guide.y0) / guide.side))
    if ix < 0 or iy < 0 or ix >= bnx or iy >= bny:
        return -1
    return int(guide.hops[iy, ix])


@inner_kernel
def descending_primitive(guide: FieldGuide, prims: np.ndarray, sx: float, sy: float,
                         syaw: float, u: float) -> int:
    """A primitive whose landing centre has the lowest guide level from support (sx, sy, syaw).

    ``u`` in [0, 1) picks among the primitives of that level (catalogue order); when no
    landing is in a reachable block, ``u`` picks among all of them, as a uniform choice.
    """
    c = math.cos(syaw)
    s = math.sin(syaw)
    best = NO_LEVEL
    count = 0
    for k in range(prims.shape[0]):
        level = guide_level(guide, sx + c * prims[k, 0] - s * prims[k, 1],
                            sy + s * prims[k, 0] + c * prims[k, 1])
        if level < 0:
            continue
        if level < best:
            best = level
            count = 1
        elif level == best:
            count += 1
    if count == 0:
        return min(int(u * prims.shape[0]), prims.shape[0] - 1)
    pick = min(int(u * count), count - 1)
    for k in range(prims.shape[0]):
        level = guide_level(guide, sx + c * prims[k, 0] - s * prims[k, 1],
                            sy + s * prims[k, 0] + c * prims[k, 1])
        if level == best:
            if pick == 0:
                return k
            pick -= 1
    return prims.shape[0] - 1


def descending_primitive_reference(guide: FieldGuide, prims: np.ndarray, sx: float,
                                   sy: float, syaw: float, u: float) -> int:
    """Python twin of :func:`descending_primitive`."""
    c, s = math.cos(syaw), math.sin(syaw)
    levels = [guide_level_reference(guide, sx + c * dx - s * dy, sy + s * dx + c * dy)
              for dx, dy, _ in prims]
    reach = [lv for lv in levels if lv >= 0]
    if not reach:
        return min(int(u * len(prims)), len(prims) - 1)
    ties = [k for k, lv in enumerate(levels) if lv == min(reach)]
    return ties[min(int(u * len(ties)), len(ties) - 1)]


def guide_level_reference(guide: FieldGuide, x: float, y: float) -> int:
    """Python twin of :func:`guide_level`."""
    ix, iy = math.floor((x - guide.x0) / guide.side), math.floor((y - guide.y0) / guide.side)
    if not (0 <= iy < guide.hops.shape[0] and 0 <= ix < guide.hops.shape[1]):
        return -1
    return int(guide.hops[iy, ix])


@inner_kernel
def next_frontier(guide: FieldGuide, frontier: int, x: float, y: float, gx: float, gy: float,
                  gr: float) -> int:
    """Frontier level after adding a support footstep at (x, y) [m] (goal disc (gx, gy, gr)).

    A footstep in the goal disc switches the guide off (:data:`GOAL_REACHED`): the tree
    holds a plan, and the budget goes to improving its cost by the paper's uniform sampling,
    choose-parent and rewire instead of pulling the tree along the field (until a rewiring
    removes every goal stance: :func:`scan_frontier`). A tree
    whose frontier is not tracked (negative) stays so; otherwise the frontier is lowered to
    the footstep's level.
    """
    if frontier < 0:
        return frontier
    if math.hypot(x - gx, y - gy) <= gr:  # the goal test of retrieval, eq. (8)
        return GOAL_REACHED
    level = guide_level(guide, x, y)
    if 0 <= level < frontier:
        return level
    return frontier


@inner_kernel
def scan_frontier(guide: FieldGuide, sup: np.ndarray, alive: np.ndarray, n: int, gx: float,
                  gy: float, gr: float) -> int:
    """Frontier level of the first ``n`` slots of a tree, from scratch (twin: :func:`tree_level`).

    :data:`GOAL_REACHED` when an alive support footstep lies in the goal disc (gx, gy, gr)
    [m]; else the lowest level of an alive support footstep (:data:`NO_LEVEL`: none). Used
    when a rewiring removed vertices from a tree that held a goal stance: if none is left,
    the guide steers again from the tree's frontier.
    """
    best = NO_LEVEL
    for v in range(n):
        if alive[v] == 0:
            continue
        if math.hypot(sup[v, 0] - gx, sup[v, 1] - gy) <= gr:
            return GOAL_REACHED
        level = guide_level(guide, sup[v, 0], sup[v, 1])
        if 0 <= level < best:
            best = level
    return best


def next_frontier_reference(guide: FieldGuide, frontier: int, x: float, y: float, gx: float,
                            gy: float, gr: float) -> int:
    """Python twin of :func:`next_frontier`."""
    if frontier < 0:
        return frontier
    if math.hypot(x - gx, y - gy) <= gr:
        return GOAL_REACHED
    level = guide_level_reference(guide, x, y)
    return level if 0 <= level < frontier else frontier


@inner_kernel
def sample_level(rng: np.ndarray, guide: FieldGuide, frontier: int,
                 spread: float) -> tuple[float, float]:
    """A point uniform in a block of level ``max(frontier - 1, 0) + e`` (three draws).

    ``e`` is geometric with mean ``spread`` (0: always the level just below the frontier);
    the first non-empty level at or above the drawn one is used (the highest otherwise).
    """
    levels = guide.start.shape[0] - 1
    u = random_unit(rng)
    extra = 0
    if spread > 0.0:
        extra = int(math.floor(math.log(1.0 - u) / math.log(spread / (1.0 + spread))))
    level = min(max(frontier - 1, 0) + extra, levels - 1)
    while level < levels - 1 and guide.start[level + 1] == guide.start[level]:
        level += 1
    first, count = guide.start[level], guide.start[level + 1] - guide.start[level]
    k = first + min(int(random_unit(rng) * count), count - 1)
    bnx = guide.hops.shape[1]
    iy = guide.order[k] // bnx
    ix = guide.order[k] - iy * bnx
    px = guide.x0 + (ix + random_unit(rng)) * guide.side
    py = guide.y0 + (iy + random_unit(rng)) * guide.side
    return px, py


def sample_level_reference(draw: Callable[[], float], guide: FieldGuide, frontier: int,
                           spread: float) -> tuple[float, float]:
    """Python twin of :func:`sample_level`; ``draw()`` returns the next number in [0, 1)."""
    levels = len(guide.start) - 1
    u = draw()
    extra = math.floor(math.log(1.0 - u) / math.log(spread / (1.0 + spread))) if spread > 0 else 0
    level = min(max(frontier - 1, 0) + int(extra), levels - 1)
    while level < levels - 1 and guide.start[level + 1] == guide.start[level]:
        level += 1
    blocks = guide.order[guide.start[level]:guide.start[level + 1]]
    iy, ix = divmod(int(blocks[min(int(draw() * len(blocks)), len(blocks) - 1)]),
                    guide.hops.shape[1])
    px = guide.x0 + (ix + draw()) * guide.side
    return px, guide.y0 + (iy + draw()) * guide.side


def tree_level(guide: FieldGuide, sup: np.ndarray, alive: np.ndarray,
               goal: tuple[float, float, float] | None = None) -> int:
    """Frontier level of a tree: lowest level of its alive support footsteps (or NO_LEVEL).

    With ``goal`` (x, y, radius) [m], a tree with an alive support footstep in the goal
    disc has :data:`GOAL_REACHED` (the guide is off, :func:`next_frontier`).
    """
    live = [(float(x), float(y)) for (x, y), a in zip(sup[:, :2], alive, strict=True) if a]
    if goal is not None and any(math.hypot(x - goal[0], y - goal[1]) <= goal[2]
                                for x, y in live):
        return GOAL_REACHED
    levels = [h for h in (guide_level_reference(guide, x, y) for x, y in live) if h >= 0]
    return min(levels) if levels else NO_LEVEL
