"""R2's height bounds on-line: a footstep's z is an estimate from noisy map cells.

Off-line the map is exact and R2's ``dz-``/``dz+`` (eqs. (1)-(3)) are compared with the
footsteps' heights as they are. On-line a footstep's z is the mean of its fused cells, off
by micrometres to millimetres, so a riser exactly as high as the bound is climbed or not by
the noise. :func:`noisy_r2` widens the two height bounds by :data:`R2_HEIGHT_NOISE` for the
on-line planner; the landing checks on the true map keep the robot's bounds.
"""

from __future__ import annotations

import numpy as np

__all__ = ["R2_HEIGHT_NOISE", "noisy_r2"]

#: Added to R2's height bounds dz-, dz+ on-line [m]. On ``worlds/hard/building_stairs.yaml``
#: (hrp4-long, dz bounds 0.16 m, risers 0.16 m; physics, seed 0, 1500 iterations, online18)
#: the tree's tread heights were 0.159963-0.160009 and 0.319952-0.320001 m, and the climbs
#: onto the third tread broke the bound by 11 and 35 micrometres (dz 0.160011, 0.160035 m).
R2_HEIGHT_NOISE = 0.001


def noisy_r2(bounds: np.ndarray) -> np.ndarray:
    """R2's packed bounds (dx-, dx+, dy-, dy+, dz-, dz+, dtheta-, dtheta+, ell), dz widened.

    Args:
        bounds: (9,) the robot's bounds [m, rad].

    Returns:
        A float64 copy with ``dz-`` and ``dz+`` larger by :data:`R2_HEIGHT_NOISE`.
    """
    out = np.array(bounds, dtype=np.float64)
    out[4:6] += R2_HEIGHT_NOISE
    return out
