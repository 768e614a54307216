"""Sunk cells: unseen cells certainly lower than every footstep that could cover them.

A footstep's z on the on-line map is the mean of the known heights under its enlarged
footprint (:mod:`stairkit.planner.kernels.known_cells`), and up to a tenth of its cells
may stay unknown. All of those known cells lie within the footprint's diagonal (``reach``)
of any cell it covers. So an unknown cell whose free-space ceiling (an upper bound of its
height, :mod:`stairkit.maps.free_space`) lies more than z-bar under the *lowest* known
height within ``reach`` is more than z-bar under the z of every footstep of known z that
could cover it: such a footstep breaks R1 on the true map, whether the cell is ever
measured or not. :func:`sunk_cells` marks those cells; the footstep rule reads them as gap
cells (:func:`~stairkit.planner.online.shadow.with_deep_drops`), so a footstep covering one
has no known z (``Z_GAP``).

This extends the deep drop cells (:mod:`~stairkit.planner.online.shadow`), which are found
only within R2's Delta_z of the edge they are reached from: the far side of a pit seen
from its edge (ceilings 0.2-0.5 m under a 0.45 m terrace) was no drop cell, and the
known-cell rule's tenth let footprints of known z on the terrace reach over it. Measured
(``descend_bridge``, kinematic, seed 0, 1500 iterations, main 51d7502): 48 of 200
landings broke R1 at the terrace's southern edge, each footprint over the pit with up to
10 unknown cells and none wrong (docs/online.md, "2026-12-25 (online17)"). A floor cell
beside a wall whose top is known is not sunk (the floor within reach is lower than its
ceiling).

:func:`sunk_cells` uses a square minimum filter (a superset of the disc of ``reach``:
fewer cells are marked); :func:`sunk_cells_reference` is its twin, written out per cell.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage

__all__ = ["sunk_cells", "sunk_cells_reference"]


def _window(reach: float, resolution: float) -> int:
    """Half side [cells] of the square holding every cell centre within ``reach``."""
    return int(math.ceil(reach / resolution)) + 1


def sunk_cells(footsteps: np.ndarray, ceiling: np.ndarray, depth: float, reach: float,
               resolution: float) -> np.ndarray:
    """(ny, nx) bool: unknown cells more than ``depth`` under every known height in reach.

    A cell is marked when its ceiling lies more than ``depth`` under the lowest known
    height within ``reach`` (at least one known there).

    Args:
        footsteps: (ny, nx) heights of the footstep rule (NaN unknown, ``-inf`` holes) [m].
        ceiling: (ny, nx) free-space upper bounds (``inf``: none) [m].
        depth: z-bar [m].
        reach: The enlarged footprint's diagonal [m].
        resolution: Cell side [m].
    """
    footsteps = np.asarray(footsteps, dtype=np.float32)
    ceiling = np.asarray(ceiling, dtype=np.float32)
    surface = np.where(np.isfinite(footsteps), footsteps, np.float32(np.inf))
    low = ndimage.minimum_filter(surface, size=2 * _window(reach, resolution) + 1,
                                 mode="constant", cval=np.inf)
    return (np.isnan(footsteps) & np.isfinite(ceiling) & np.isfinite(low)
            & (ceiling < low - np.float32(depth)))


def sunk_cells_reference(footsteps: np.ndarray, ceiling: np.ndarray, depth: float,
                         reach: float, resolution: float) -> np.ndarray:
    """Readable twin of :func:`sunk_cells` (a loop over the cells)."""
    footsteps = np.asarray(footsteps, dtype=np.float32)
    ceiling = np.asarray(ceiling, dtype=np.float32)
    half = _window(reach, resolution)
    ny, nx = footsteps.shape
    out = np.zeros((ny, nx), dtype=bool)
    for y in range(ny):
        for x in range(nx):
            if not (np.isnan(footsteps[y, x]) and np.isfinite(ceiling[y, x])):
                continue
            block = footsteps[max(0, y - half):y + half + 1, max(0, x - half):x + half + 1]
            known = block[np.isfinite(block)]
            out[y, x] = known.size > 0 and ceiling[y, x] < known.min() - np.float32(depth)
    return out
