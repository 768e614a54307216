"""Swing foot trajectory engine of R3 (i) (paper §3.2.3, Procedure 2).

The swing from footstep ``a`` to footstep ``b`` is a polynomial in the normalized time
``s`` in [0, 1] of the single support phase, deformed by its apex height ``h``:

* horizontal: ``p_xy(s) = a_xy + (b_xy - a_xy) * S7(s)`` and ``yaw(s) = a_yaw + wrap(b_yaw -
  a_yaw) * S7(s)``, with the septic smoothstep ``S7 = 35 s^4 - 84 s^5 + 70 s^6 - 20 s^7``
  (zero velocity, acceleration and jerk at lift-off and touchdown);
* vertical: ``z(s) = a_z + (b_z - a_z) * S5(s) + (h + |b_z - a_z| / 2) * 16 s^2 (1 - s)^2``,
  with the quintic smoothstep ``S5 = 10 s^3 - 15 s^4 + 6 s^5``, so that
  ``z(1/2) = max(a_z, b_z) + h``.

The horizontal motion lags the vertical one (S7 starts slower than the bump), which lets
the foot rise before it crosses a step edge near the toe. A swing is collision-free when,
at every interior sample ``s_i = i / (n - 1)``, every map cell overlapping the foot's
(enlarged) sole rectangle at ``(p_xy(s_i), yaw(s_i))`` is strictly lower than ``z(s_i)``.
The engine tries ``h = h_min + k * dh`` for k = 0, 1, ... while ``h <= h_max``.
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.grid_cells import (
    rect_height_range,
    rect_height_range_reference,
    wrap_angle,
)
from stairkit.planner.kernels.jit import entry_kernel, inner_kernel

__all__ = [
    "SWING_SAMPLES",
    "NO_SWING",
    "swing_timing",
    "swing_points",
    "swing_min_apex",
    "swing_min_apex_reference",
]

#: Samples of a swing, both ends included: used by the collision test and written to files.
SWING_SAMPLES = 41
#: Returned by the engine when no apex in [h_min, h_max] gives a collision-free swing.
NO_SWING = -1.0
_APEX_TOL = 1e-9


@entry_kernel
def swing_timing(s: float) -> tuple[float, float, float]:
    """Normalized profiles at time ``s`` in [0, 1].

    Returns:
        (S7(s), S5(s), 16 s^2 (1-s)^2): horizontal progress, vertical progress, apex bump.
    """
    s2 = s * s
    s3 = s2 * s
    s4 = s3 * s
    horizontal = s4 * (35.0 - 84.0 * s + 70.0 * s2 - 20.0 * s3)
    vertical = s3 * (10.0 - 15.0 * s + 6.0 * s2)
    bump = 16.0 * s2 * (1.0 - s) * (1.0 - s)
    return horizontal, vertical, bump


def swing_points(a: np.ndarray, b: np.ndarray, apex: float,
                 n: int = SWING_SAMPLES) -> tuple[np.ndarray, np.ndarray]:
    """Sample the swing from footstep ``a`` to ``b`` at ``n`` equally spaced times.

    Args:
        a: Lift-off footstep (x, y, z, yaw).
        b: Touchdown footstep (x, y, z, yaw).
        apex: Apex height h [m].
        n: Number of samples, both ends included.

    Returns:
        (points (n, 3) [m], yaws (n,) [rad]).
    """
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    points = np.empty((n, 3))
    yaws = np.empty(n)
    # the kernels' Python functions, the same arithmetic: no numba for a proof's reason
    dyaw = wrap_angle.py_func(b[3] - a[3])
    lift = apex + 0.5 * abs(b[2] - a[2])
    for i in range(n):
        horizontal, vertical, bump = swing_timing.py_func(i / (n - 1))
        points[i, 0] = a[0] + (b[0] - a[0]) * horizontal
        points[i, 1] = a[1] + (b[1] - a[1]) * horizontal
        points[i, 2] = a[2] + (b[2] - a[2]) * vertical + lift * bump
        yaws[i] = a[3] + dyaw * horizontal
    return points, yaws


@inner_kernel
def _sweep_max_height(heights: np.ndarray, x0: float, y0: float, res: float, ax: float,
                      ay: float, bx: float, by: float, half_length: float,
                      half_width: float) -> float:
    """Highest cell whose centre lies in the box holding every sole position from a to b.

    The box contains every cell that a sole rectangle centred on segment ab overlaps, at any
    yaw (its half extent is the sole's half diagonal plus half a cell). Cells outside the
    grid are holes; a NaN cell gives ``+inf``.
    """
    ext = math.sqrt(half_length * half_length + half_width * half_width) + 0.5 * res
    ix_lo = max(int(math.floor((min(ax, bx) - ext - x0) / res)), 0)
    ix_hi = min(int(math.floor((max(ax, bx) + ext - x0) / res)), heights.shape[1] - 1)
    iy_lo = max(int(math.floor((min(ay, by) - ext - y0) / res)), 0)
    iy_hi = min(int(math.floor((max(ay, by) + ext - y0) / res)), heights.shape[0] - 1)
    highest = -np.inf
    for iy in range(iy_lo, iy_hi + 1):
        for ix in range(ix_lo, ix_hi + 1):
            h = heights[iy, ix]
            if math.isnan(h):
                return np.inf
            if h > highest:
                highest = h
    return highest


@inner_kernel
def swing_min_apex(heights: np.ndarray, x0: float, y0: float, res: float, ax: float,
                   ay: float, az: float, ayaw: float, bx: float, by: float, bz: float,
                   byaw: float, half_length: float, half_width: float, h_min: float,
                   h_max: float, dh: float, n_samples: int) -> float:
    """Smallest apex h in {h_min + k dh} <= h_max giving a collision-free swing.

    The terrain under the sole is read once per sample; each candidate h is then tested
    against those heights, exactly as the loop of Procedure 2. Shortcut with the same
    result: when no cell of the box swept by the sole (any yaw) is higher than the lower
    end, z(s) exceeds every cell for every h, so h_min is returned at once.

    Returns:
        The apex h [m], or :data:`NO_SWING`.
    """
    if _sweep_max_height(heights, x0, y0, res, ax, ay, bx, by, half_length,
                         half_width) <= min(az, bz):
        return h_min
    dyaw = wrap_angle(byaw - ayaw)
    m = n_samples - 2
    base = np.empty(m)
    bump = np.empty(m)
    top = np.empty(m)
    for i in range(m):
        horizontal, vertical, b = swing_timing((i + 1) / (n_samples - 1))
        _, top[i] = rect_height_range(heights, x0, y0, res, ax + (bx - ax) * horizontal,
                                      ay + (by - ay) * horizontal, ayaw + dyaw * horizontal,
                                      half_length, half_width)
        base[i] = az + (bz - az) * vertical
        bump[i] = b
    half_rise = 0.5 * abs(bz - az)
    k = 0
    while True:
        h = h_min + k * dh
        if h > h_max + _APEX_TOL:
            return NO_SWING
        free = True
        for i in range(m):
            if not (top[i] < base[i] + (h + half_rise) * bump[i]):
                free = False
                break
        if free:
            return h
        k += 1


def swing_min_apex_reference(heights: np.ndarray, x0: float, y0: float, res: float,
                             a: np.ndarray, b: np.ndarray, half_length: float,
                             half_width: float, h_min: float, h_max: float, dh: float,
                             n_samples: int = SWING_SAMPLES) -> float:
    """Numpy twin of :func:`swing_min_apex`: Procedure 2 written literally.

    For each growing h, the whole trajectory is deformed and every interior sample's
    footprint is tested against the map.
    """
    k = 0
    while h_min + k * dh <= h_max + _APEX_TOL:
        h = h_min + k * dh
        points, yaws = swing_points(a, b, h, n_samples)
        free = True
        for (px, py, pz), pyaw in zip(points[1:-1], yaws[1:-1]):
            _, top = rect_height_range_reference(heights, x0, y0, res, px, py, pyaw,
                                                 half_length, half_width)
            if not top < pz:
                free = False
                break
        if free:
            return h
        k += 1
    return NO_SWING
