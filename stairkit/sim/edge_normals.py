"""Normals of the depth pixels at the near side of an occluding edge (a nosing seen from above).

The camera keeps a point when its surface normal is near vertical
(:func:`stairkit.sim.rgbd._normal_z`, central differences ``2 step`` pixels wide). At the
top edge of a step down the far neighbours of the last pixels of the upper tread lie on
the lower tread, beyond the occlusion shadow: their normal is tilted and the points are
dropped. Those pixels are the whole of the tread's last 2 cm cell from 1.5 m and more
away (a pixel covers 7-8 mm of tread there), so the nosing cell of every descending
tread was never measured: a strip of *gap cells* (:mod:`stairkit.planner.online.gaps`)
between the two levels that no footstep of known z may cover and that makes no
frontier either (measured on ``stairs_small``, eleventh session: 0 and 1.1 points per
nosing cell in an image from the landing, the on-line walk stalled above the descent
with the tree blocked by the strip).

An *occluding edge* along an image axis is where the depth ``d`` jumps away: the far
neighbour's depth exceeds the pixel's by more than :data:`EDGE_JUMP` plus
:data:`EDGE_SIGMAS` noise sigmas and by :data:`EDGE_RATIO` times the step to the near
neighbour, which is itself nearer (the depth grows smoothly towards the edge on the
pixel's own surface). The pixel then lies on the occluding (near) surface, and its
normal is taken from the near side on that axis (and from the side of the smaller
difference on the other axis). Nothing else changes: a riser's or a wall's face seen
from the front has no such jump within it, and at a convex top edge seen from the front
both neighbours are farther without a jump (static scans over ``stairs_small`` at gaze
1, 2, 3 m: no known cell wrong by more than 2 cm, as without the rule).
"""

from __future__ import annotations

import numpy as np

__all__ = ["EDGE_JUMP", "EDGE_RATIO", "EDGE_SIGMAS", "occluding_edge_normal_z"]

#: Least depth jump beyond an occluding edge besides the noise [m].
EDGE_JUMP = 0.02
#: Noise sigmas of the pixel's depth added to :data:`EDGE_JUMP`.
EDGE_SIGMAS = 5.0
#: The jump beyond exceeds the near side's depth step this many times.
EDGE_RATIO = 3.0


def _steps(values: np.ndarray, axis: int, b: int) -> tuple[np.ndarray, np.ndarray]:
    """(forward, backward) differences ``v[i + b] - v[i]`` and ``v[i] - v[i - b]`` (NaN off)."""
    fwd = np.full(values.shape, np.nan)
    bwd = np.full(values.shape, np.nan)
    n = values.shape[axis]
    head = [slice(None)] * values.ndim
    tail = [slice(None)] * values.ndim
    head[axis], tail[axis] = slice(0, n - b), slice(b, n)
    diff = values[tuple(tail)] - values[tuple(head)]
    fwd[tuple(head)] = diff
    bwd[tuple(tail)] = diff
    return fwd, bwd


def occluding_edge_normal_z(points: np.ndarray, depth: np.ndarray, sigma: np.ndarray,
                            step: int = 2) -> np.ndarray:
    """(H, W) ``|n_z|`` of the pixels at the near side of an occluding edge (NaN elsewhere).

    Args:
        points: (H, W, 3) world points of the depth image [m] (NaN: no return).
        depth: (H, W) depth image [m] (NaN: no return).
        sigma: (H, W) depth noise standard deviation of each pixel [m].
        step: Half the central normal's baseline [pixels]: the one-sided baseline is
            ``2 step`` (the same span).
    """
    b = 2 * step
    points = np.asarray(points, dtype=np.float64)
    depth = np.asarray(depth, dtype=np.float64)
    jump = EDGE_JUMP + EDGE_SIGMAS * np.asarray(sigma, dtype=np.float64)
    edge = np.zeros(depth.shape, dtype=bool)
    tangents = []
    for axis in (1, 0):  # image u (columns), then v (rows)
        p_fwd, p_bwd = _steps(points, axis, b)
        d_fwd, d_bwd = _steps(depth, axis, b)
        with np.errstate(invalid="ignore"):
            # The forward neighbour jumps away, the backward one is nearer: use backward.
            back = (d_fwd > jump) & (d_fwd > EDGE_RATIO * np.abs(d_bwd)) & (d_bwd > 0)
            # The backward neighbour jumps away (it is farther), the forward one nearer.
            ahead = (-d_bwd > jump) & (-d_bwd > EDGE_RATIO * np.abs(d_fwd)) & (d_fwd < 0)
            smaller_back = ~(np.linalg.norm(p_fwd, axis=-1) <= np.linalg.norm(p_bwd, axis=-1))
        near = np.where(back[..., None], p_bwd, np.where(ahead[..., None], p_fwd, np.nan))
        smooth = np.where(smaller_back[..., None], p_bwd, p_fwd)
        occluding = back | ahead
        edge |= occluding
        tangents.append(np.where(occluding[..., None], near, smooth))
    normal = np.cross(tangents[0], tangents[1])
    norm = np.linalg.norm(normal, axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        nz = np.where(edge & (norm > 0), np.abs(normal[..., 2]) / norm, np.nan)
    return nz
