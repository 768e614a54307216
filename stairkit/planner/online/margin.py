"""The body margin of the on-line planner: known cells grown for the swing and body tests.

R3's body cylinder B (radius r_b around the stance midpoint) does not contain the walking
robot: its thighs and arms reach up to 0.34 m from the midpoint of its soles (measured,
docs/online.md, "Body cylinder"). On-line, the swing and body tests therefore read a map in
which every cell is raised to the highest known *obstacle* cell (a known cell more than
:data:`RISE` above the lowest known cell near it) within ``body_margin`` of it
(:func:`dilate_known`): against known obstacles B has radius r_b + body_margin, and the
swing keeps the same distance. Unknown cells are not grown (they already count as
obstacles, or at their free-space ceiling): a robot next to ground it has not seen yet is
not pushed back further than the paper's r_b, so it can still come close enough to see it.
"""

from __future__ import annotations

import numpy as np

__all__ = ["OBSTACLE_RADIUS", "RISE", "dilate_known", "margin_offsets", "obstacle_cells"]


def margin_offsets(margin: float, resolution: float) -> list[tuple[int, int]]:
    """Cell offsets (dy, dx) within ``margin`` [m] of a cell centre (the centre included)."""
    reach = float(margin) / float(resolution) + 1e-9
    n = int(np.floor(reach))
    return [(dy, dx) for dy in range(-n, n + 1) for dx in range(-n, n + 1)
            if dy * dy + dx * dx <= reach * reach]


#: A known cell is grown only when it stands this much above the lowest known cell
#: within the margin [m]: walls and crates, not the floor's noise (growing the floor by
#: its local maximum ate the swing tolerance and every swing met the noise at landing) nor
#: an 8 cm riser.
RISE = 0.15


def _shifted(values: np.ndarray, offsets: list[tuple[int, int]], reduce: np.ufunc) -> np.ndarray:
    """``reduce`` of ``values`` over the cells at ``offsets`` of each cell."""
    out = values.copy()
    ny, nx = values.shape
    for dy, dx in offsets:
        if dy == 0 and dx == 0:
            continue
        ys, yd = slice(max(dy, 0), ny + min(dy, 0)), slice(max(-dy, 0), ny + min(-dy, 0))
        xs, xd = slice(max(dx, 0), nx + min(dx, 0)), slice(max(-dx, 0), nx + min(-dx, 0))
        reduce(out[yd, xd], values[ys, xs], out=out[yd, xd])
    return out


def dilate_known(heights: np.ndarray, margin: float, resolution: float) -> np.ndarray:
    """The highest obstacle cell within ``margin`` [m] of each cell (-inf: none).

    An obstacle cell is a known cell standing more than :data:`RISE` above the lowest
    known cell within ``margin`` of it.

    Args:
        heights: (ny, nx) heights [m] (NaN unknown, -inf hole).
        margin: Radius of the disc of cells [m] (0: nothing is grown).
        resolution: Cell side [m].

    Returns:
        (ny, nx) float32 array; NaN cells contribute nothing.
    """
    offsets = margin_offsets(margin, resolution)
    known = np.where(np.isnan(heights), -np.inf, heights).astype(np.float32)
    if len(offsets) <= 1:
        return np.full_like(known, -np.inf)
    floor = _shifted(np.where(np.isfinite(known), known, np.inf).astype(np.float32), offsets,
                     np.minimum)
    tall = np.where(known > floor + np.float32(RISE), known, np.float32(-np.inf))
    return _shifted(tall.astype(np.float32), offsets, np.maximum)


#: Neighbourhood of :func:`obstacle_cells` [m].
OBSTACLE_RADIUS = 0.1


def obstacle_cells(heights: np.ndarray, resolution: float,
                   radius: float = OBSTACLE_RADIUS) -> np.ndarray:
    """(ny, nx) mask of the obstacle cells: walls and crates, not lowered by the tolerance.

    An obstacle cell is a known cell more than :data:`RISE` above the lowest known cell
    within ``radius`` [m].
    The on-line swing and body tests lower known cells by ``swing_tolerance`` (map noise
    at a landing); lowered, a crate exactly z_b high passed the body test inside B
    (measured: ``online_event``, a 0.3 m crate, B's floor 0.3 m above the footsteps).
    """
    known = np.where(np.isnan(heights), np.inf, heights).astype(np.float32)
    low = _shifted(known, margin_offsets(radius, resolution), np.minimum)
    with np.errstate(invalid="ignore"):
        return np.isfinite(heights) & (heights > low + np.float32(RISE))
