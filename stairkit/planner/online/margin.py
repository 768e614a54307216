"""The body margin of the on-line planner: known cells grown for the swing and body tests.

R3's body cylinder B (radius r_b around the stance midpoint) does not contain the walking
robot: its thighs and arms reach up to 0.34 m from the midpoint of its soles (measured,
docs/online.md, "Body cylinder"). On-line, the swing and body tests therefore read a map in
which every *known* cell is raised to the highest known cell within ``body_margin`` of it
(:func:`dilate_known`): against known obstacles B has radius r_b + body_margin, and the
swing keeps the same distance. Unknown cells are not grown (they already count as
obstacles, or at their free-space ceiling): a robot next to ground it has not seen yet is
not pushed back further than the paper's r_b, so it can still come close enough to see it.
"""

from __future__ import annotations

import numpy as np

__all__ = ["dilate_known", "margin_offsets"]


def margin_offsets(margin: float, resolution: float) -> list[tuple[int, int]]:
    """Cell offsets (dy, dx) within ``margin`` [m] of a cell centre (the centre included)."""
    reach = float(margin) / float(resolution) + 1e-9
    n = int(np.floor(reach))
    return [(dy, dx) for dy in range(-n, n + 1) for dx in range(-n, n + 1)
            if dy * dy + dx * dx <= reach * reach]


def dilate_known(heights: np.ndarray, margin: float, resolution: float) -> np.ndarray:
    """The highest known height within ``margin`` [m] of each cell (-inf: none).

    Args:
        heights: (ny, nx) heights [m] (NaN unknown, -inf hole).
        margin: Radius of the disc of cells [m] (0: the known heights themselves).
        resolution: Cell side [m].

    Returns:
        (ny, nx) float32 array; NaN cells contribute nothing.
    """
    known = np.where(np.isnan(heights), -np.inf, heights).astype(np.float32)
    out = known.copy()
    ny, nx = known.shape
    for dy, dx in margin_offsets(margin, resolution):
        if dy == 0 and dx == 0:
            continue
        ys, yd = slice(max(dy, 0), ny + min(dy, 0)), slice(max(-dy, 0), ny + min(-dy, 0))
        xs, xd = slice(max(dx, 0), nx + min(dx, 0)), slice(max(-dx, 0), nx + min(-dx, 0))
        np.maximum(out[yd, xd], known[ys, xs], out=out[yd, xd])
    return out
