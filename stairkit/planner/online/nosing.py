"""Nosing cells: the unmeasured last cell of a surface before a step down.

The camera hardly ever measures the last cell of a tread before a step down (its nosing):
the central normal of its pixels (2 pixels each side) reaches over the edge onto the lower
tread and the normal test drops its points (docs/online.md, "Measured", eleventh session:
0 and 1.1 points per nosing cell of the second and third step down in an image from the
landing of ``stairs_small``, against 5-7 on the treads). The cell stays unknown between
the tread (known) and the occlusion shadow behind the edge (drop cells,
:mod:`~stairkit.planner.online.shadow`): a one-cell strip of gap cells
(:mod:`~stairkit.planner.online.gaps`) that no footstep of known z may cover. On the
0.30 m treads of ``stairs_small`` it takes the 2 cm that a footprint standing on the
tread before the step down needs: the walk stalled on the landing (physics, seed 0, 1500
iterations), and the same snapshot with those cells at their true height gives a goal plan
(8000 iterations, online14's replay).

The free space decides that cell. Every cell lies below every ray that passed over it
(the free-space *ceiling*, exact: the camera pose is known and a ray is carved only up to
3 sigma + 4 cm short of its hit). Take an unknown cell ``c`` with a known neighbour ``u``
at height h (along x or y) and, on the far side of ``c`` from ``u``, an unknown neighbour
``d`` whose ceiling lies more than ``drop`` below h (``d`` is in the shadow of a step
down). A ray that set ``d``'s ceiling came from ``u``'s side over the edge. If the edge
lay at ``c``'s near side (``c`` itself in the shadow), that ray descended from at most h
at ``c``'s near side to more than ``drop`` below h within ``d``, less than two cells on:
it crossed ``c`` more than ``drop / 2`` below h, and so would ``c``'s ceiling. So when
``c``'s ceiling lies within ``tolerance`` (the map's noise) of h, with ``tolerance`` below
``drop / 2``, the edge does not lie at ``c``'s near side: ``c`` is at most ``tolerance``
above h and not in the shadow, and :func:`with_nosings` reads it at h for the footstep
rule. A cell in front of a riser going *up* (the camera on the lower side) has the
rising ceiling on its far side, not a drop: it is never a nosing cell.

:func:`nosing_fill` is the compiled call (nogil: the planner's worker thread runs it beside
the simulation), :func:`nosing_cells_reference` its readable twin.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["nosing_cells_reference", "nosing_fill", "with_nosings"]

#: The four directions (dy, dx) from the known neighbour ``u`` to the cell ``c``.
_DIRECTIONS = ((0, 1), (0, -1), (1, 0), (-1, 0))


def nosing_cells_reference(heights: np.ndarray, ceiling: np.ndarray | None, tolerance: float,
                           drop: float) -> tuple[np.ndarray, np.ndarray]:
    """(mask, height) of the nosing cells (readable twin of :func:`nosing_fill`).

    Args:
        heights: (ny, nx) heights [m] (NaN unknown, -inf hole), before drop cells are filled.
        ceiling: (ny, nx) free-space upper bounds [m] (inf: none), or None.
        tolerance: The map's noise [m] (the planner's ``swing_tolerance``).
        drop: Least depth of the shadow cell beyond under the known height [m] (z-bar).

    Returns:
        The (ny, nx) mask and the height each nosing cell is read at (NaN elsewhere) [m];
        a cell with two candidate heights more than ``tolerance`` apart is none.
    """
    heights = np.asarray(heights, dtype=np.float64)
    ny, nx = heights.shape
    mask = np.zeros((ny, nx), dtype=bool)
    value = np.full((ny, nx), np.nan)
    if ceiling is None:
        return mask, value
    ceiling = np.asarray(ceiling, dtype=np.float64)
    for y in range(ny):
        for x in range(nx):
            if not (np.isnan(heights[y, x]) and np.isfinite(ceiling[y, x])):
                continue
            found: list[float] = []
            for dy, dx in _DIRECTIONS:
                uy, ux, fy, fx = y - dy, x - dx, y + dy, x + dx
                if not (0 <= uy < ny and 0 <= ux < nx and 0 <= fy < ny and 0 <= fx < nx):
                    continue
                h = heights[uy, ux]
                if not np.isfinite(h) or abs(ceiling[y, x] - h) > tolerance:
                    continue
                if np.isnan(heights[fy, fx]) and ceiling[fy, fx] < h - drop:
                    found.append(float(h))
            if found and max(found) - min(found) <= tolerance:
                mask[y, x] = True
                value[y, x] = max(found)
    return mask, value


@njit(cache=True, nogil=True)
def nosing_fill(heights: np.ndarray, footsteps: np.ndarray, ceiling: np.ndarray,
                tolerance: float, drop: float) -> np.ndarray:
    """``footsteps`` with its still unknown nosing cells at their surface, in one call.

    Args:
        heights: (ny, nx) float32 heights [m] (NaN unknown), before drop cells are filled.
        footsteps: (ny, nx) float32 the footstep rule's map (drop cells filled) [m].
        ceiling: (ny, nx) float32 free-space upper bounds [m] (inf: none).
        tolerance: The map's noise [m].
        drop: Least depth of the shadow cell beyond under the known height [m].

    Returns:
        A copy of ``footsteps`` with the nosing cells that are NaN there at their height.
    """
    ny, nx = heights.shape
    out = footsteps.copy()
    for y in range(ny):
        for x in range(nx):
            c = ceiling[y, x]
            if not (np.isnan(heights[y, x]) and np.isfinite(c) and np.isnan(footsteps[y, x])):
                continue
            low = np.inf
            high = -np.inf
            for k in range(4):
                dy = 1 if k == 2 else (-1 if k == 3 else 0)
                dx = 1 if k == 0 else (-1 if k == 1 else 0)
                uy, ux, fy, fx = y - dy, x - dx, y + dy, x + dx
                if uy < 0 or ux < 0 or fy < 0 or fx < 0:
                    continue
                if uy >= ny or ux >= nx or fy >= ny or fx >= nx:
                    continue
                h = heights[uy, ux]
                if not np.isfinite(h) or abs(c - h) > tolerance:
                    continue
                if np.isnan(heights[fy, fx]) and ceiling[fy, fx] < h - drop:
                    low = min(low, h)
                    high = max(high, h)
            if high >= low and high - low <= tolerance:
                out[y, x] = np.float32(high)
    return out


def with_nosings(heights: np.ndarray, footsteps: np.ndarray, ceiling: np.ndarray | None,
                 tolerance: float, drop: float) -> np.ndarray:
    """``footsteps`` (float32) with the nosing cells still unknown there read at their surface.

    Args:
        heights: (ny, nx) heights [m] (NaN unknown), before drop cells are filled.
        footsteps: (ny, nx) the footstep rule's map (drop cells filled) [m].
        ceiling: (ny, nx) free-space upper bounds [m], or None (no cell is a nosing).
        tolerance: The map's noise [m] (module docstring; below ``drop / 2``).
        drop: Least depth of the shadow cell beyond under the known height [m].
    """
    out = np.ascontiguousarray(footsteps, dtype=np.float32)
    if ceiling is None:
        return out.copy()
    return nosing_fill(np.ascontiguousarray(heights, dtype=np.float32), out,
                       np.ascontiguousarray(ceiling, dtype=np.float32), float(tolerance),
                       float(drop))
