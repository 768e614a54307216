"""Swing clearance of the on-line plans: the apex margin over what a swing clears.

The on-line swing test reads known cells lowered by ``swing_tolerance`` (map noise, 5 mm:
with exact equality the last samples of a swing, 0.2 mm above its landing, collide with
the noise of the landing's own cells), so the lowest apex it returns may pass a riser's
true edge by less than that: measured on Corridor (physics, 1500 iterations, adjustment
0.06), 4-5 swings per walk 2-5 mm under an edge on the true map (R3 at landing).
:func:`with_apex_margin` raises the apex of every planned step that clears something
(it changes level, or the swing test needed more than the lowest apex) by
``online.apex_margin``, at most up to the catalogue's highest. A higher apex raises
every interior sample of the swing (``z(s) = base(s) + (h + |dz| / 2) bump(s)``, bump >= 0),
so the step still satisfies R3 on the map.
"""

from __future__ import annotations

import numpy as np

__all__ = ["with_apex_margin"]


def with_apex_margin(poses: np.ndarray, apexes: np.ndarray | list[float], h_min: float,
                     h_max: float, margin: float, tolerance: float) -> np.ndarray:
    """The apexes of a plan with ``margin`` added where a swing clears something.

    Args:
        poses: (n, 4) footsteps of the plan; swing i goes from ``poses[i]`` to
            ``poses[i + 2]`` [m, rad].
        apexes: (n - 2,) apexes of the swing test [m].
        h_min: Lowest apex of the catalogue's range [m].
        h_max: Highest apex [m].
        margin: Added apex [m] (0: the apexes unchanged).
        tolerance: z-bar: a swing whose ends differ by more changes level [m].

    Returns:
        (n - 2,) float64 apexes [m]; never below the given ones.
    """
    out = np.array(apexes, dtype=np.float64)
    if margin <= 0.0:
        return out
    for i, h in enumerate(out.tolist()):
        climbs = abs(float(poses[i + 2][2]) - float(poses[i][2])) > tolerance
        if climbs or h > h_min + 1e-9:
            out[i] = min(h + margin, max(h, h_max))
    return out
