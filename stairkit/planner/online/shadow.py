"""Drop cells: unseen cells in the occlusion shadow behind a step down.

Behind a step down (a tread's edge, a crate's top edge seen from above) the camera does
not see the first centimetres of the lower surface: those cells stay unknown. The
known-cell rule of §4.3 (z known when a fraction n-bar of the footprint's cells is known,
all within z-bar) then accepts a footstep on the upper surface whose footprint reaches
over the edge into the shadow: on the true map it straddles the edge and breaks R1
(measured on Corridor: every footstep that broke R1 at its landing covered 7 to 10
unknown cells behind the step down of its tread).

The free space says more than "unknown" there: a ray that grazed the edge went on down
over the shadow to the lower surface, so each shadow cell's free-space *ceiling* (an
upper bound of its height, :mod:`stairkit.maps.free_space`) lies below the edge.
:func:`drop_cells` marks the unknown cells whose ceiling lies more than ``tolerance``
below a known surface within ``reach`` of them, at most ``max_drop`` below (a step, not a
wall's top): such a cell is certainly lower than that surface. The on-line footstep rule
reads it at the lower surface beside it, the highest known height within ``reach`` not
more than ``tolerance`` above its ceiling (:func:`with_drops`; the shadow lies between
the edge and the first lower cells the camera saw): a footstep on the upper surface
reaching over it fails R1 as it does on the true map, and one on the lower surface may
cover it. A drop cell with no lower surface in reach stays unknown (a frontier to look
at).

The margin ``tolerance`` is the map's noise, not z-bar (the planner passes
``swing_tolerance``, 5 mm; eleventh session). The ceiling itself has no noise: the camera
pose is known and a ray is carved only up to 3 sigma + 4 cm short of its measured hit
(:mod:`stairkit.maps.free_space`), so every cell lies below every ray that passed over it.
What is uncertain is the known surface the ceiling is compared with (a fused cell's sigma
is 1-3 mm). So a ceiling more than the noise below a known surface proves the cell is not
on it, and a known height more than the noise above a drop cell's ceiling is not its
lower surface. With z-bar (2 cm) as the margin, the first shadow cell behind an 8 cm step
down seen from 1-3 m (its ceiling 0.4-2 cm under the edge: the grazing ray over 2 cm of
cell) was no drop but a gap cell (:mod:`~stairkit.planner.online.gaps`), and each 0.30 m
tread of ``stairs_small`` kept 0.26 m of support for the 0.24 m enlarged footprint: the
robot stalled on the landing above the descent (physics, seed 0, 1500 iterations); and a
drop cell whose ceiling lay 2.0-2.2 cm under the edge was read at the *upper* surface
(the edge cell, 3 mm low, was within z-bar of its ceiling), so a footstep on the lower
tread covering it broke R1.

Measured (Corridor, physics, 1500 iterations): reading drop cells at their ceiling
instead made every footstep near a step down fail, and the robot found no way over the
staircase (stalled at its foot).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from stairkit.planner.online.sunk import sunk_cells, sunk_cells_reference

__all__ = ["deep_drop_fill", "deep_drops_reference", "drop_cells", "drop_cells_reference",
           "lower_surface", "shadow_fill", "with_deep_drops", "with_drops",
           "with_drops_reference"]


def _max3(values: np.ndarray) -> np.ndarray:
    """Maximum over each cell's 3 x 3 neighbourhood (edges padded with -inf)."""
    padded = np.pad(values, 1, mode="constant", constant_values=-np.inf)
    ny, nx = values.shape
    out = np.full_like(values, -np.inf)
    for dy in range(3):
        for dx in range(3):
            np.maximum(out, padded[dy:dy + ny, dx:dx + nx], out=out)
    return out


def drop_cells(heights: np.ndarray, ceiling: np.ndarray | None, tolerance: float,
               max_drop: float, reach: float, resolution: float) -> np.ndarray:
    """(ny, nx) mask of the unknown cells certainly lower than a known surface near them.

    The reference surface of an unknown cell is the highest known cell reached from it
    through unknown cells under free space, in at most ``reach`` (Chebyshev distance,
    one cell per 3 x 3 step), counting only surfaces at most ``max_drop`` above the
    cell's ceiling; the cell is a drop cell when its ceiling lies more than
    ``tolerance`` below that surface.

    Args:
        heights: (ny, nx) heights [m] (NaN unknown, -inf hole).
        ceiling: (ny, nx) free-space upper bounds [m] (inf: none), or None (no cell).
        tolerance: The map's noise [m] (module docstring).
        max_drop: Largest drop considered (a step, not a wall) [m].
        reach: Farthest known surface considered [m] (the footprint's diagonal).
        resolution: Cell side [m].
    """
    heights = np.asarray(heights, dtype=np.float64)
    if ceiling is None:
        return np.zeros(heights.shape, dtype=bool)
    ceiling = np.asarray(ceiling, dtype=np.float64)
    candidate = np.isnan(heights) & np.isfinite(ceiling)
    if not candidate.any():
        return candidate
    ref = np.where(np.isfinite(heights), heights, -np.inf)
    for _ in range(max(1, math.ceil(reach / resolution))):
        near = _max3(ref)
        grow = candidate & (near > ref) & (near - ceiling <= max_drop)
        if not grow.any():
            break
        ref[grow] = near[grow]
    return candidate & (ceiling < ref - tolerance)


def drop_cells_reference(heights: np.ndarray, ceiling: np.ndarray | None, tolerance: float,
                         max_drop: float, reach: float, resolution: float) -> np.ndarray:
    """Readable twin of :func:`drop_cells`: one breadth-first pass per unknown cell."""
    heights = np.asarray(heights, dtype=np.float64)
    out = np.zeros(heights.shape, dtype=bool)
    if ceiling is None:
        return out
    ceiling = np.asarray(ceiling, dtype=np.float64)
    ny, nx = heights.shape
    steps = max(1, math.ceil(reach / resolution))
    candidate = np.isnan(heights) & np.isfinite(ceiling)
    ref = np.where(np.isfinite(heights), heights, -np.inf)
    # Synchronous relaxation, as the vectorized version: each round reads the last one.
    for _ in range(steps):
        new = ref.copy()
        for y, x in zip(*np.nonzero(candidate)):
            best = ref[y, x]
            for dy in (-1, 0, 1):
                for dx in (-1, 0, 1):
                    v, u = y + dy, x + dx
                    if 0 <= v < ny and 0 <= u < nx and ref[v, u] > best:
                        best = ref[v, u]
            if best > ref[y, x] and best - ceiling[y, x] <= max_drop:
                new[y, x] = best
        if np.array_equal(new, ref):
            break
        ref = new
    for y, x in zip(*np.nonzero(candidate)):
        out[y, x] = ceiling[y, x] < ref[y, x] - tolerance
    return out


def _shifts(values: np.ndarray) -> list[np.ndarray]:
    """The 9 arrays of each cell's 3 x 3 neighbours (edges padded with -inf)."""
    padded = np.pad(values, 1, mode="constant", constant_values=-np.inf)
    ny, nx = values.shape
    return [padded[dy:dy + ny, dx:dx + nx] for dy in range(3) for dx in range(3)]


def lower_surface(heights: np.ndarray, ceiling: np.ndarray, cells: np.ndarray,
                  tolerance: float, reach: float, resolution: float) -> np.ndarray:
    """For each of ``cells``, the highest known height within ``reach`` not above its ceiling.

    Reached through ``cells`` (one cell per 3 x 3 step); -inf where there is none. A
    height within ``tolerance`` above the ceiling counts (the ceiling's noise).

    Args:
        heights: (ny, nx) heights [m] (NaN unknown, -inf hole).
        ceiling: (ny, nx) free-space upper bounds [m].
        cells: (ny, nx) mask of the cells to fill.
        tolerance: The map's noise [m].
        reach: Farthest known surface considered [m].
        resolution: Cell side [m].
    """
    heights = np.asarray(heights, dtype=np.float64)
    ceiling = np.asarray(ceiling, dtype=np.float64)
    low = np.where(np.isfinite(heights), heights, -np.inf)
    bound = ceiling + tolerance
    for _ in range(max(1, math.ceil(reach / resolution))):
        near = np.full_like(low, -np.inf)
        for shifted in _shifts(low):
            np.maximum(near, np.where(shifted <= bound, shifted, -np.inf), out=near)
        grow = cells & (near > low)
        if not grow.any():
            break
        low[grow] = near[grow]
    return np.where(cells, low, -np.inf)


def with_drops_reference(heights: np.ndarray, ceiling: np.ndarray | None, tolerance: float,
                         max_drop: float, reach: float, resolution: float) -> np.ndarray:
    """Readable numpy twin of :func:`with_drops` (:func:`drop_cells`, :func:`lower_surface`)."""
    out = np.array(heights, dtype=np.float32)
    drops = drop_cells(out, ceiling, tolerance, max_drop, reach, resolution)
    if drops.any():
        assert ceiling is not None
        low = lower_surface(out, ceiling, drops, tolerance, reach, resolution)
        fill = drops & np.isfinite(low)
        out[fill] = low[fill].astype(np.float32)
    return out


@njit(cache=True, nogil=True)
def _relax_max(values: np.ndarray, cells: np.ndarray, ceiling: np.ndarray, limit: float,
               below: bool) -> bool:
    """One synchronous 3 x 3 max relaxation of ``values`` on ``cells`` (in place).

    ``below``: a neighbour counts when at most ``ceiling + limit`` (lower surface);
    otherwise a larger value is taken when at most ``limit`` above the cell's ceiling.
    """
    ny, nx = values.shape
    old = values.copy()
    grew = False
    for y in range(ny):
        for x in range(nx):
            if not cells[y, x]:
                continue
            best = -np.inf
            for v in range(max(y - 1, 0), min(y + 2, ny)):
                for u in range(max(x - 1, 0), min(x + 2, nx)):
                    w = old[v, u]
                    if below and not w <= ceiling[y, x] + limit:
                        continue
                    if w > best:
                        best = w
            if best > old[y, x] and (below or best - ceiling[y, x] <= limit):
                values[y, x] = best
                grew = True
    return grew


@njit(cache=True, nogil=True)
def _surface_and_ceiling(heights: np.ndarray, ceiling: np.ndarray
                         ) -> tuple[np.ndarray, np.ndarray]:
    """float64 copies: the known surface (-inf where unknown or a hole) and the ceiling."""
    ny, nx = heights.shape
    surface = np.empty((ny, nx), dtype=np.float64)
    cell = np.empty((ny, nx), dtype=np.float64)
    for y in range(ny):
        for x in range(nx):
            h = heights[y, x]
            surface[y, x] = h if np.isfinite(h) else -np.inf
            cell[y, x] = ceiling[y, x]
    return surface, cell


@njit(cache=True, nogil=True)
def _drop_mask(heights: np.ndarray, ceiling: np.ndarray, tolerance: float, max_drop: float,
               steps: int) -> np.ndarray:
    """Compiled :func:`drop_cells` (float32 maps, reach in cells)."""
    ny, nx = heights.shape
    ref, cell = _surface_and_ceiling(heights, ceiling)
    candidate = np.isnan(heights) & np.isfinite(ceiling)
    for _ in range(steps):
        if not _relax_max(ref, candidate, cell, max_drop, False):
            break
    drops = np.zeros((ny, nx), dtype=np.bool_)
    for y in range(ny):
        for x in range(nx):
            drops[y, x] = candidate[y, x] and cell[y, x] < ref[y, x] - tolerance
    return drops


@njit(cache=True, nogil=True)
def shadow_fill(heights: np.ndarray, ceiling: np.ndarray, tolerance: float, max_drop: float,
                steps: int) -> np.ndarray:
    """:func:`with_drops` in one compiled call (no interpreter lock held while it runs).

    Args:
        heights: (ny, nx) float32 heights [m] (NaN unknown, -inf hole).
        ceiling: (ny, nx) float32 free-space upper bounds [m] (inf: none).
        tolerance: The map's noise [m].
        max_drop: Largest drop considered [m].
        steps: Relaxation rounds (the reach in cells).

    Returns:
        (ny, nx) float32 heights with the drop cells at their lower surface.
    """
    ny, nx = heights.shape
    out = heights.copy()
    low, cell = _surface_and_ceiling(heights, ceiling)
    drops = _drop_mask(heights, ceiling, tolerance, max_drop, steps)
    for _ in range(steps):
        if not _relax_max(low, drops, cell, tolerance, True):
            break
    for y in range(ny):
        for x in range(nx):
            if drops[y, x] and np.isfinite(low[y, x]):
                out[y, x] = np.float32(low[y, x])
    return out


def with_drops(heights: np.ndarray, ceiling: np.ndarray | None, tolerance: float,
               max_drop: float, reach: float, resolution: float) -> np.ndarray:
    """``heights`` (float32) as the on-line footstep rule reads them (see module).

    A drop cell is read at the lower surface next to it (the highest known height within
    ``reach`` not above its ceiling): a footstep on the upper surface reaching over it
    then fails R1 as on the true map, one on the lower surface may cover it. A drop cell
    with no lower surface in reach stays unknown. Compiled (:func:`shadow_fill`), so the
    planner's worker thread does not hold the interpreter lock for it; its twin is
    :func:`with_drops_reference`.
    """
    out = np.ascontiguousarray(heights, dtype=np.float32)
    if ceiling is None:
        return out.copy()
    return shadow_fill(out, np.ascontiguousarray(ceiling, dtype=np.float32), float(tolerance),
                       float(max_drop), max(1, math.ceil(reach / resolution)))


#: A deep drop cell in the footstep rule's map: a gap cell (``+inf``, planner.online.gaps).
_GAP = np.float32(np.inf)


@njit(cache=True, nogil=True)
def deep_drop_fill(support: np.ndarray, footsteps: np.ndarray, ceiling: np.ndarray,
                   depth: float, max_drop: float, steps: int) -> np.ndarray:
    """:func:`with_deep_drops` in one compiled call (nogil).

    Args:
        support: (ny, nx) float32 footstep-rule map (gap and edge cells applied) [m].
        footsteps: (ny, nx) float32 heights after :func:`with_drops` (NaN unknown) [m].
        ceiling: (ny, nx) float32 free-space upper bounds [m] (inf: none).
        depth: z-bar [m]: how far under the known surface the ceiling must lie.
        max_drop: Largest drop considered [m].
        steps: Relaxation rounds (the reach in cells).

    Returns:
        (ny, nx) float32 copy of ``support``, deep drop cells ``+inf``.
    """
    deep = _drop_mask(footsteps, ceiling, depth, max_drop, steps)
    out = support.copy()
    ny, nx = support.shape
    for y in range(ny):
        for x in range(nx):
            if deep[y, x] and np.isnan(support[y, x]):
                out[y, x] = _GAP
    return out


def deep_drops_reference(support: np.ndarray, footsteps: np.ndarray,
                         ceiling: np.ndarray | None, depth: float, max_drop: float,
                         reach: float, resolution: float) -> np.ndarray:
    """Readable numpy twin of :func:`with_deep_drops` (:func:`drop_cells` at z-bar)."""
    out = np.array(support, dtype=np.float32)
    deep = drop_cells(footsteps, ceiling, depth, max_drop, reach, resolution)
    if ceiling is not None:
        deep |= sunk_cells_reference(footsteps, ceiling, depth, reach, resolution)
    out[deep & np.isnan(out)] = _GAP
    return out


def with_deep_drops(support: np.ndarray, footsteps: np.ndarray, ceiling: np.ndarray | None,
                    depth: float, max_drop: float, reach: float,
                    resolution: float) -> np.ndarray:
    """``support`` with the drop cells no lower surface explains at ``+inf`` (gap cells).

    A drop cell with no known surface below it in reach (the far side of a pit, a lower
    floor the camera has not seen) stays unknown after :func:`with_drops`, and the
    known-cell rule lets a footprint of known z on the edge cover a tenth of unknown
    cells: at a terrace's edge over a pit that footprint breaks R1 on the true map.
    Measured (``descend_bridge``, physics, seed 0, 1500 iterations, main 16eac7b): 22 of
    100 landings broke R1 so, with 2-25 unknown cells of their footprint over the pit,
    whose ceilings lay 3 cm and more under the 0.45 m terrace (0 of 115 with the rule). When the
    ceiling lies more than ``depth`` (z-bar) under the surface, the cell is certainly not
    within z-bar of it: it is read as a gap cell, so a footstep of known z covering it
    has no known z (``Z_GAP``: slid off by the adjustment, or a frontier child, never
    walked). Frontier children (unspecified z) are unchanged. So are the sunk cells of
    :mod:`~stairkit.planner.online.sunk` (more than z-bar under every known height within
    ``reach``, at any depth: the far side of a pit, beyond Delta_z).

    Args:
        support: The footstep rule's map (gap and edge cells applied) [m].
        footsteps: Heights after :func:`with_drops` and the nosing cells (NaN unknown) [m].
        ceiling: Free-space upper bounds [m] (inf: none), or None (no change).
        depth: z-bar [m].
        max_drop: Largest drop considered [m].
        reach: Farthest known surface considered [m] (the footprint's diagonal).
        resolution: Cell side [m].
    """
    out = np.ascontiguousarray(support, dtype=np.float32)
    if ceiling is None:
        return out.copy()
    out = deep_drop_fill(out, np.ascontiguousarray(footsteps, dtype=np.float32),
                         np.ascontiguousarray(ceiling, dtype=np.float32), float(depth),
                         float(max_drop), max(1, math.ceil(reach / resolution)))
    # Sunk cells: more than z-bar under every known height within reach (online17).
    out[sunk_cells(footsteps, ceiling, depth, reach, resolution) & np.isnan(out)] = _GAP
    return out
