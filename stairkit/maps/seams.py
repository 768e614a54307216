"""Seams: one-cell slots left between patches whose edges were meant to meet.

A world author who writes two patches that should touch, say the last tread of a staircase
turned by 2.2 rad and the terrace above it, rounds their coordinates. When the rounded
edges leave a few millimetres between them, the rasterization rule (the last patch that
contains a cell's centre, else ``map.base``) gives every cell whose centre falls in that
sliver the base height: a line of single cells, often dotted along a turned edge, as deep
as the surfaces are high (or a hole under ``base: hole``). R1 then refuses every sole that
overlaps one of them, which can cut a staircase in two without anything saying so.

:func:`find_seams` finds such slots in an elevation map: cells lower than both of their
neighbours along a grid axis or diagonal by more than :data:`SEAM_MIN_DEPTH`, one cell
wide, with no 2 x 2 block as low as they are within :data:`SEAM_WIDE_CELLS` (so that the
narrow tip of a wedge of low ground is not a seam). Nearby seam cells (within
:data:`SEAM_JOIN_CELLS`) are joined into one seam, so a dotted line along a turned edge is
one seam. The commands that load a world print each seam as a note; nothing is changed: a
slot may be meant.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from stairkit.maps.elevation import ElevationMap
from stairkit.world import Patch

__all__ = ["SEAM_MIN_DEPTH", "SEAM_WIDE_CELLS", "SEAM_JOIN_CELLS", "SEAM_MIN_CELLS",
           "SEAM_MAX_CELLS", "Seam", "SeamCells",
           "seam_cells", "find_seams", "describe_seam"]

#: A cell is a seam cell when it lies more than this below both of its neighbours [m].
SEAM_MIN_DEPTH = 1e-3
#: A low cell with a 2 x 2 block of cells as low within this many cells (Chebyshev) belongs
#: to wider low ground (a wedge's tip, a seam's end at a cliff), not to a seam.
SEAM_WIDE_CELLS = 2
#: Seam cells at most this many cells apart (Chebyshev) belong to one seam.
SEAM_JOIN_CELLS = 2
#: Maps of more cells are not searched (the search is numpy over the whole grid: about
#: 0.1 s per million cells).
SEAM_MAX_CELLS = 16_000_000
#: Seams of fewer cells are not reported (a lone low cell is more often meant).
SEAM_MIN_CELLS = 3

# Opposite neighbour pairs: along x, along y and along both diagonals (row, column steps).
_DIRECTIONS = ((0, 1), (1, 0), (1, 1), (1, -1))


@dataclass(frozen=True)
class Seam:
    """One seam: a connected line of one-cell slots.

    Attributes:
        cells: Number of seam cells.
        length: Extent of the seam's cells along its longer side [m].
        level: Height of the lower of the two surfaces beside the slot, at ``at`` [m].
        depth: How far the slot lies below ``level`` [m] (``inf``: a hole).
        at: World (x, y) [m] of the seam cell nearest the seam's centroid.
        beside: World (x, y) [m] of the two neighbour cells of ``at`` across the slot.
    """

    cells: int
    length: float
    level: float
    depth: float
    at: tuple[float, float]
    beside: tuple[tuple[float, float], tuple[float, float]]


class SeamCells(NamedTuple):
    """The seam cells of a height grid (:func:`seam_cells`).

    Attributes:
        mask: (ny, nx) bool, the seam cells.
        level: (ny, nx) per seam cell, the height of the lower neighbour across its deepest
            slot [m] (``nan`` elsewhere).
        across: (ny, nx) int8 per seam cell, the index in ``_DIRECTIONS`` of that slot's
            neighbour pair (row, column step; -1 elsewhere).
    """

    mask: np.ndarray
    level: np.ndarray
    across: np.ndarray


def seam_cells(heights: np.ndarray, min_depth: float = SEAM_MIN_DEPTH) -> SeamCells:
    """Seam cells of a height grid, the lower side beside each and the pair across it.

    Args:
        heights: Heights (ny, nx) [m], holes ``-inf``.
        min_depth: Least depth of a slot below both neighbours [m].
    """
    h = np.asarray(heights)
    ny, nx = h.shape
    mask = np.zeros(h.shape, dtype=bool)
    level = np.full(h.shape, np.nan, dtype=h.dtype)
    best_depth = np.zeros(h.shape, dtype=h.dtype)
    across = np.full(h.shape, -1, dtype=np.int8)
    inner = (slice(1, ny - 1), slice(1, nx - 1))  # a cell on the map's edge has no pair
    centre = h[inner]
    for direction, (dr, dc) in enumerate(_DIRECTIONS):
        ahead = h[1 + dr:ny - 1 + dr, 1 + dc:nx - 1 + dc]
        behind = h[1 - dr:ny - 1 - dr, 1 - dc:nx - 1 - dc]
        sides = np.minimum(ahead, behind)
        with np.errstate(invalid="ignore"):
            depth = sides - centre  # inf: a hole between two surfaces; nan: hole by hole
            slot = np.isfinite(sides) & (depth > min_depth)
        deeper = slot & (depth > best_depth[inner])
        level[inner][deeper] = sides[deeper]
        best_depth[inner][deeper] = depth[deeper]
        across[inner][deeper] = direction
        mask[inner] |= slot
    if not mask.any():
        return SeamCells(mask, level, across)
    lowest_block = _lowest_block(h, SEAM_WIDE_CELLS)
    with np.errstate(invalid="ignore"):
        mask &= ~(lowest_block <= h + min_depth)
    level[~mask] = np.nan
    across[~mask] = -1
    return SeamCells(mask, level, across)


def _lowest_block(h: np.ndarray, w: int) -> np.ndarray:
    """Per cell, the least top of the 2 x 2 blocks whose corner lies within ``w`` cells.

    Numpy (separable shifted minima), not scipy.ndimage: the exit 3 of a proof loads no
    scipy. Edges repeat the nearest cell.
    """
    p = np.pad(h, ((0, 1), (0, 1)), mode="edge")
    top = np.maximum(np.maximum(p[:-1, :-1], p[1:, :-1]), np.maximum(p[:-1, 1:], p[1:, 1:]))
    p = np.pad(top, w, mode="edge")
    ny, nx = h.shape
    rows = p[0:ny, :].copy()
    for k in range(1, 2 * w + 1):
        np.minimum(rows, p[k:k + ny, :], out=rows)
    out = rows[:, 0:nx].copy()
    for k in range(1, 2 * w + 1):
        np.minimum(out, rows[:, k:k + nx], out=out)
    return out


def find_seams(emap: ElevationMap, min_depth: float = SEAM_MIN_DEPTH) -> list[Seam]:
    """The seams of an elevation map, the longest first.

    Args:
        emap: Elevation map.
        min_depth: Least depth of a slot below both neighbours [m].

    Returns:
        Seams of at least :data:`SEAM_MIN_CELLS` cells; none for a map of more than
        :data:`SEAM_MAX_CELLS` cells.
    """
    h = np.asarray(emap.heights)
    if h.size > SEAM_MAX_CELLS:
        return []
    mask, level, across = seam_cells(h, min_depth)
    if not mask.any():
        return []
    from scipy import ndimage  # only for a map with seams

    join = np.ones((2 * SEAM_JOIN_CELLS + 1,) * 2, dtype=bool)
    labels = np.where(mask, ndimage.label(ndimage.binary_dilation(mask, structure=join))[0], 0)
    r = float(emap.resolution)
    x0, y0 = (float(v) for v in np.asarray(emap.origin)[:2])

    def centre(row: int, col: int) -> tuple[float, float]:
        return (x0 + (col + 0.5) * r, y0 + (row + 0.5) * r)

    seams: list[Seam] = []
    for index, rows_cols in enumerate(ndimage.find_objects(labels), start=1):
        if rows_cols is None:
            continue
        rows, cols = np.nonzero(labels[rows_cols] == index)
        if rows.size < SEAM_MIN_CELLS:
            continue
        rows, cols = rows + rows_cols[0].start, cols + rows_cols[1].start
        nearest = int(np.argmin((rows - rows.mean()) ** 2 + (cols - cols.mean()) ** 2))
        row, col = int(rows[nearest]), int(cols[nearest])
        dr, dc = _DIRECTIONS[int(across[row, col])]
        span = max(rows.max() - rows.min(), cols.max() - cols.min()) + 1
        seams.append(Seam(cells=int(rows.size), length=float(span) * r,
                          level=float(level[row, col]),
                          depth=float(level[row, col] - h[row, col]),
                          at=centre(row, col),
                          beside=(centre(row + dr, col + dc), centre(row - dr, col - dc))))
    seams.sort(key=lambda s: -s.cells)
    return seams


def _painter(patches: tuple[Patch, ...], xy: tuple[float, float]) -> int | None:
    """Index of the last patch whose shape contains the point (the rasterization rule)."""
    x, y = np.array([xy[0]]), np.array([xy[1]])
    for index in range(len(patches) - 1, -1, -1):
        if bool(np.asarray(patches[index].shape.contains(x, y)).any()):
            return index
    return None


def _patch_name(patches: tuple[Patch, ...], index: int | None) -> str:
    if index is None:
        return "map.base"
    patch = patches[index]
    name = f"'{patch.name}'" if patch.name else f"patches[{index}]"
    return f"{name} (line {patch.line})" if patch.line else name


def describe_seam(seam: Seam, patches: tuple[Patch, ...]) -> str:
    """One line naming a seam, the patches either side and what to do.

    Args:
        seam: A seam of the map rasterized from ``patches``.
        patches: The world's patches in painting order.
    """
    sides = [_painter(patches, xy) for xy in seam.beside]
    names = [_patch_name(patches, index) for index in sides]
    pair = (f"inside {names[0]}" if sides[0] == sides[1]
            else f"between {names[0]} and {names[1]}")
    deep = "a hole" if math.isinf(seam.depth) else f"{seam.depth:.2f} m deep"
    return (f"a seam one cell wide, {deep}, below a surface at {seam.level:.2f} m, "
            f"{seam.cells} cells over {seam.length:.2f} m near ({seam.at[0]:.2f}, "
            f"{seam.at[1]:.2f}), {pair}: their edges do not meet, and R1 refuses a sole "
            f"over any of its cells (make the patches overlap if they should touch)")
