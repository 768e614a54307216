"""Edge cells: the known cells at the top of a level change, kept out of known footprints.

The mapper fuses points into 2 cm cells; at a tread's nosing the points of the upper
tread's edge (and of the riser's top) fall into the first cell of the lower tread as
often as not, so that cell is known at the upper tread's height while the true map has
it on the lower one: the *smear*. A footstep of known z on the upper tread whose enlarged
footprint covers that cell satisfies R1 on the robot's map and breaks it on the true map.
Measured on the bundled Corridor on-line (physics, 1500 iterations, seed 0, eighth
session): all 3 R1 landings (footsteps 68, 70, 71 on the staircase, z 0.16 m) had 1-3
cells of their footprint on the lower tread (0.08 m) in the true map, held at 0.157-0.161
m in the robot's map.

The rule (``online.edge_cells`` = N, 0: off): the known cells more than z-bar above a
known cell or a hole within N cells (Chebyshev distance: N = 1 is the eight neighbours)
are *edge cells*; in the footstep rule's map they are :data:`EDGE` (``-inf``, as a hole):
a footstep whose footprint covers one breaks R1 (the on-line adjustment then slides it
back). Until 2026-12-25 (online14) they were gap cells (``+inf``), which broke R1 only
under a footprint of known z; a footprint of known z over a gap cell is now a frontier
child (:data:`~stairkit.planner.kernels.known_cells.Z_GAP`: the robot goes to look), and
looking changes nothing at a known cell. The footprint thus keeps N cells from every known
drop: 2 cm of every tread with N = 1, the smeared cell when there is one. The cost, measured: the
0.30 m treads of ``stairs_small`` leave a 1 cm window for the 0.27 m footprint instead of
3 cm, and the tree of ``tests/planner/test_online_faces.py`` (3 x 3000 iterations, seeds
0 and 1) reaches the second tread with 110 and 3 vertices and the goal never (N = 0: the
fourth tread, 977 and 2034 vertices, a goal plan). So only the nosings of treads at
least :func:`tread_depth` deep get edge cells (:func:`deep_edges`); the same probe then
keeps the 0.30 m treads but ends on the third (1052 and 1335 vertices there, no goal):
the step onto the deep top tread needs the 2 cm taken from its nosing. **Off by default**
(N = 0; docs/online.md, "Edge cells").

The swing test (:func:`~stairkit.planner.online.swing_maps.swing_maps`) does not lower
the cells of :func:`edge_mask` within ``1 + edge_cells`` cells by ``swing_tolerance``
either: lowered, the swings that pass a riser's top edge at the lowest apex the test
accepts passed it 5 mm low on the true map (measured on ``stairs_small``, physics, 1500
iterations, adjustment 0.06: 3 of 30 steps, R3 at landing, the heel's corner over the
upper tread's edge as the foot came down onto the lower one, and the toe's at lift-off
below the next riser's edge); with a smeared nosing the true edge is the cell behind the
mapped one.

:func:`with_edges` applies the footstep rule, :func:`edge_mask` is the mask alone.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

__all__ = ["EDGE", "deep_edges", "edge_mask", "low_within", "tread_depth", "with_edges"]

#: Map value of an edge cell in the footstep rule's map (no footstep covers it).
EDGE = np.float32(-np.inf)


def tread_depth(search: Any, resolution: float, cells: int) -> int:
    """Shallowest tread that gets edge cells [cells].

    The enlarged footprint's length, the margin and 2 cells of room: 0.34 m for HRP-4
    with 1 cell (the 0.40 m treads of Corridor and the Maze, not the 0.30 m ones of
    ``stairs_small``).

    Args:
        search: Has ``half_length``, the enlarged footprint's half length [m].
        resolution: Cell side [m].
        cells: ``online.edge_cells``.
    """
    return math.ceil(2.0 * float(search.half_length) / resolution - 1e-9) + int(cells) + 2


def low_within(heights: np.ndarray, cells: int) -> np.ndarray:
    """The lowest known cell (holes included) within ``cells`` of each cell (Chebyshev) [m].

    Unknown cells count as ``+inf``; cells off the grid do not count.
    """
    values = np.where(np.isnan(heights), np.inf, heights).astype(np.float32)
    out = values.copy()
    ny, nx = values.shape
    for dy in range(-cells, cells + 1):
        for dx in range(-cells, cells + 1):
            ys, yd = slice(max(dy, 0), ny + min(dy, 0)), slice(max(-dy, 0), ny + min(-dy, 0))
            xs, xd = slice(max(dx, 0), nx + min(dx, 0)), slice(max(-dx, 0), nx + min(-dx, 0))
            np.minimum(out[yd, xd], values[ys, xs], out=out[yd, xd])
    return out


def edge_mask(heights: np.ndarray, rise: float, cells: int,
              below: np.ndarray | None = None) -> np.ndarray:
    """(ny, nx) mask of the known cells more than ``rise`` above a cell within ``cells``.

    Args:
        heights: (ny, nx) heights [m] (NaN unknown: ignored; -inf hole: low).
        rise: z-bar [m].
        cells: Chebyshev radius of the neighbourhood [cells] (0: no cell).
        below: (ny, nx) upper bounds of unknown cells [m] (NaN: none), or None: an
            unknown cell whose bound (its free-space ceiling, or its drop-cell fill) is
            more than ``rise`` below a known cell makes that cell an edge too (the top of
            a step down whose lower side is the unseen occlusion shadow).

    Returns:
        (ny, nx) bool array.
    """
    if cells <= 0:
        return np.zeros(np.shape(heights), dtype=bool)
    source = heights if below is None else np.where(np.isnan(heights), below, heights)
    low = low_within(source, int(cells))
    with np.errstate(invalid="ignore"):
        return np.isfinite(heights) & (heights > low + np.float32(rise))


def _shift(values: np.ndarray, dy: int, dx: int, fill: float) -> np.ndarray:
    """``out[y, x] = values[y + dy, x + dx]`` (``fill`` off the grid)."""
    out = np.full_like(values, fill)
    ny, nx = values.shape
    ys, yd = slice(max(dy, 0), ny + min(dy, 0)), slice(max(-dy, 0), ny + min(-dy, 0))
    xs, xd = slice(max(dx, 0), nx + min(dx, 0)), slice(max(-dx, 0), nx + min(-dx, 0))
    out[yd, xd] = values[ys, xs]
    return out


def deep_edges(heights: np.ndarray, rise: float, depth: int) -> np.ndarray:
    """(ny, nx) mask of the edge cells whose level runs ``depth`` cells back from the drop.

    An edge cell here has a neighbour along x or y more than ``rise`` lower (or a hole);
    it counts when the ``depth`` cells from it in the opposite direction (itself included)
    are all known within ``rise`` of it: a tread at least that deep. ``depth`` <= 1: every
    such edge cell.
    """
    h = np.asarray(heights, dtype=np.float32)
    known = np.isfinite(h)
    out = np.zeros(h.shape, dtype=bool)
    with np.errstate(invalid="ignore"):
        for dy, dx in ((0, 1), (0, -1), (1, 0), (-1, 0)):
            low = _shift(np.where(np.isnan(h), np.inf, h), dy, dx, np.inf)
            run = known & (h > low + np.float32(rise))
            for k in range(1, max(int(depth), 1)):
                back = _shift(h, -dy * k, -dx * k, np.nan)
                run &= np.abs(back - h) <= np.float32(rise)
            out |= run
    return out


def with_edges(support: np.ndarray, heights: np.ndarray, rise: float, cells: int,
               depth: int = 0) -> np.ndarray:
    """``support`` (the footstep rule's map) with the edge cells of ``heights`` as EDGE.

    Args:
        support: (ny, nx) map the footstep rule reads [m].
        heights: (ny, nx) known heights the edges are found on [m].
        rise: z-bar [m].
        cells: ``online.edge_cells`` (0: ``support`` unchanged).
        depth: Only the edges of treads at least this deep [cells] count
            (:func:`deep_edges`, then grown to ``cells``); 0: every edge.

    Returns:
        A float32 array (``support`` itself when nothing is marked).
    """
    mask = edge_mask(heights, rise, cells)
    if depth > 0 and mask.any():
        deep = deep_edges(heights, rise, depth)
        # The edge cells within ``cells`` of a deep edge cell, on its level.
        near = np.zeros_like(deep)
        for dy in range(-cells + 1, cells):
            for dx in range(-cells + 1, cells):
                near |= _shift(deep, dy, dx, False)
        mask &= near
    if not mask.any():
        return support
    out = np.array(support, dtype=np.float32)
    out[mask] = EDGE
    return out
