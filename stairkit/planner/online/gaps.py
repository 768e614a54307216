"""Gap cells: unknown cells between known surfaces of different heights.

The known-cell rule of §4.3 gives a footstep a known z when more than n-bar (90 %) of its
enlarged footprint's cells are known, all within z-bar of z; the unknown tenth counts as
support at z. Next to a level change that is where the map is least sure: the unknown
cells between the last cells seen on a tread and the first seen on the next one (an
occlusion shadow the free space does not bound, a strip at the foot of a wall) hold the
edge somewhere, and a footprint whose unknown sliver reaches over it breaks R1 on the true
map. Measured (physics, seed 0, 1500 iterations, adjustment 0.06, main b985fda): both R1
violations of Corridor were footsteps on a tread with their z known and 3-4 unknown cells
of their footprint beyond the tread's edge, the lower tread seen 4 cells farther on.

A *gap cell* is an unknown cell from which, through unknown cells only, known heights
(holes, ``-inf``, included) that differ by more than ``tolerance`` (z-bar) are reached
within ``reach`` (Chebyshev distance, one cell per 3 x 3 step): it lies between two
levels, and might be at either. :func:`with_gaps` marks them ``+inf`` in the map the
footstep rule reads (:func:`~stairkit.planner.kernels.known_cells.footstep_height`): such
a cell counts as unknown for the ratio, and a footstep whose z would be known but whose
footprint covers one has no known z (``Z_GAP``): the footstep adjustment slides it off the
gap, and one it cannot slide off is a frontier child (unspecified z, never walked), so that
the robot goes closer and looks (until 2026-12-25, online14, it broke R1, and the one-cell
strip of gap cells at a nosing the camera hardly ever measures blocked the steps down of
``stairs_small`` without making a frontier). A footstep whose z is unspecified (a frontier
child) is unchanged: the unknown ground is still explored. Unknown cells surrounded by one
level only (a patch the camera missed on the floor) still count as support, as in the
paper.

:func:`gap_fill` is the compiled call (nogil: the planner's worker thread runs it beside
the simulation), :func:`gap_cells_reference` its readable twin.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["GAP", "gap_cells_reference", "gap_fill", "gap_steps", "with_gaps"]

#: Map value of a gap cell in the footstep rule's map.
GAP = np.float32(np.inf)


def gap_steps(reach: float, resolution: float) -> int:
    """Relaxation rounds (cells) for a reach of ``reach`` [m] on cells of ``resolution`` [m]."""
    return max(1, math.ceil(reach / resolution))


def gap_cells_reference(heights: np.ndarray, tolerance: float, steps: int) -> np.ndarray:
    """(ny, nx) mask of the gap cells (readable twin of :func:`gap_fill`).

    Args:
        heights: (ny, nx) heights [m] (NaN unknown, -inf hole).
        tolerance: z-bar [m].
        steps: Reach in cells.
    """
    heights = np.asarray(heights, dtype=np.float64)
    unknown = np.isnan(heights)
    low = np.where(unknown, np.inf, heights)
    high = np.where(unknown, -np.inf, heights)
    ny, nx = heights.shape
    for _ in range(steps):
        # Synchronous: each round reads the last one's bounds of the 3 x 3 neighbours.
        pad_low = np.pad(low, 1, mode="constant", constant_values=np.inf)
        pad_high = np.pad(high, 1, mode="constant", constant_values=-np.inf)
        near_low = np.min([pad_low[a:a + ny, b:b + nx] for a in range(3) for b in range(3)],
                          axis=0)
        near_high = np.max([pad_high[a:a + ny, b:b + nx] for a in range(3) for b in range(3)],
                           axis=0)
        new_low = np.where(unknown, np.minimum(low, near_low), low)
        new_high = np.where(unknown, np.maximum(high, near_high), high)
        if np.array_equal(new_low, low) and np.array_equal(new_high, high):
            break
        low, high = new_low, new_high
    with np.errstate(invalid="ignore"):
        spread = high - low
    return unknown & (spread > tolerance)


@njit(cache=True, nogil=True)
def gap_fill(heights: np.ndarray, tolerance: float, steps: int) -> np.ndarray:
    """``heights`` with its gap cells at :data:`GAP` (``+inf``), in one compiled call.

    Args:
        heights: (ny, nx) float32 heights [m] (NaN unknown, -inf hole).
        tolerance: z-bar [m].
        steps: Reach in cells.

    Returns:
        (ny, nx) float32 copy of ``heights``, gap cells ``+inf``.
    """
    ny, nx = heights.shape
    low = np.empty((ny, nx), dtype=np.float64)
    high = np.empty((ny, nx), dtype=np.float64)
    for y in range(ny):
        for x in range(nx):
            h = heights[y, x]
            low[y, x] = np.inf if np.isnan(h) else h
            high[y, x] = -np.inf if np.isnan(h) else h
    for _ in range(steps):
        old_low = low.copy()
        old_high = high.copy()
        grew = False
        for y in range(ny):
            for x in range(nx):
                if not np.isnan(heights[y, x]):
                    continue
                lo = old_low[y, x]
                hi = old_high[y, x]
                for v in range(max(y - 1, 0), min(y + 2, ny)):
                    for u in range(max(x - 1, 0), min(x + 2, nx)):
                        lo = min(lo, old_low[v, u])
                        hi = max(hi, old_high[v, u])
                if lo < low[y, x] or hi > high[y, x]:
                    low[y, x] = lo
                    high[y, x] = hi
                    grew = True
        if not grew:
            break
    out = heights.copy()
    for y in range(ny):
        for x in range(nx):
            if np.isnan(heights[y, x]) and high[y, x] - low[y, x] > tolerance:
                out[y, x] = np.float32(np.inf)
    return out


def with_gaps(heights: np.ndarray, tolerance: float, reach: float,
              resolution: float) -> np.ndarray:
    """``heights`` (float32) with the gap cells at ``+inf``, for the footstep rule (module).

    Args:
        heights: (ny, nx) heights as the footstep rule reads them [m] (NaN unknown,
            -inf hole; drop cells already at their lower surface).
        tolerance: z-bar [m].
        reach: Farthest known surface considered [m].
        resolution: Cell side [m].
    """
    out = np.ascontiguousarray(heights, dtype=np.float32)
    return gap_fill(out, float(tolerance), gap_steps(reach, resolution))
