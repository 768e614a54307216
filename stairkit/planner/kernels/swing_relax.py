"""Conservative swing test of a move between two fine cells (the double-step field's).

A double step of the double-step field (:mod:`~stairkit.planner.kernels.fine_double`)
moves one foot from a fine cell to another; both ends are known only to their cells. The
edge is dropped only if, at some sample of the swing, every sole centred where that sample
can lie (a square of one fine cell) overlaps a cell at least as high as the swing at its
highest apex ``h_max``: so no swing that Procedure 2 accepts is dropped.
:func:`swing_blocked` is the kernel, :func:`swing_blocked_reference` its readable twin.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from stairkit.planner.kernels.grid_cells import (
    rect_height_range,
    rect_height_range_reference,
    wrap_angle,
)
from stairkit.planner.kernels.jit import inner_kernel
from stairkit.planner.kernels.swing import SWING_SAMPLES, swing_timing

__all__ = ["SwingRelax", "swing_relax", "NO_SWING_TEST", "swing_blocked",
           "swing_blocked_reference"]


class SwingRelax(NamedTuple):
    """What the conservative swing test of a double step reads.

    Attributes:
        heights: (ny, nx) heights the swing test reads (the map's) [m].
        x0: Map corner x [m] (the fine cells' too).
        y0: Map corner y [m].
        res: Map cell side [m].
        side: Fine cell side [m].
        half_length: Half length of the enlarged sole [m].
        half_width: Half width [m].
        h_top: Highest apex tried by Procedure 2, its tolerance included [m].
        sweep_top: (ny, nx) at least the highest cell a sole centred within half a cell of
            each cell's centre overlaps, at any yaw
            (:class:`~stairkit.planner.offline.optimal_checks.Shortcuts`) [m].
        timing: (m, 3) horizontal progress, vertical progress and apex bump of each
            interior sample (:func:`~stairkit.planner.kernels.swing.swing_timing`).
        enabled: False: no edge is dropped by the swing.
    """

    heights: np.ndarray
    x0: float
    y0: float
    res: float
    side: float
    half_length: float
    half_width: float
    h_top: float
    sweep_top: np.ndarray
    timing: np.ndarray
    enabled: bool


def swing_relax(heights: np.ndarray, origin: tuple[float, float], res: float, side: float,
                half_footprint: tuple[float, float], h_max: float, sweep_top: np.ndarray,
                n_samples: int = SWING_SAMPLES) -> SwingRelax:
    """The :class:`SwingRelax` of a map (``h_max`` [m]: the largest swing apex)."""
    timing = np.array([swing_timing((i + 1) / (n_samples - 1)) for i in range(n_samples - 2)],
                      dtype=np.float64).reshape(-1, 3)
    return SwingRelax(heights=np.ascontiguousarray(heights, dtype=np.float64),
                      x0=float(origin[0]), y0=float(origin[1]), res=float(res),
                      side=float(side), half_length=float(half_footprint[0]),
                      half_width=float(half_footprint[1]), h_top=float(h_max) + 2e-9,
                      sweep_top=np.ascontiguousarray(sweep_top, dtype=np.float64),
                      timing=timing, enabled=True)


#: A swing test that drops nothing.
NO_SWING_TEST = SwingRelax(heights=np.zeros((1, 1)), x0=0.0, y0=0.0, res=1.0, side=1.0,
                           half_length=0.0, half_width=0.0, h_top=0.0,
                           sweep_top=np.zeros((1, 1)), timing=np.zeros((0, 3)), enabled=False)


@inner_kernel
def swing_blocked(sw: SwingRelax, ax: float, ay: float, az: float, ayaw: float, bx: float,
                  by: float, bz: float, byaw: float) -> bool:
    """Whether every swing from a footstep in one fine cell to one in another collides.

    Args:
        sw: The map and swing data.
        ax: Centre x of the lift-off cell [m].
        ay: Centre y [m].
        az: Its height [m].
        ayaw: Lift-off yaw [rad].
        bx: Centre x of the touch-down cell [m].
        by: Centre y [m].
        bz: Its height [m].
        byaw: Touch-down yaw [rad].

    Returns:
        True if at some interior sample every sole centred in the square (of one fine cell)
        where that sample lies overlaps a cell not lower than the swing at apex ``h_top``.
    """
    if not sw.enabled:
        return False
    low = min(az, bz)
    half_rise = 0.5 * abs(bz - az)
    dyaw = wrap_angle(byaw - ayaw)
    ny, nx = sw.sweep_top.shape
    for i in range(sw.timing.shape[0]):
        hor = sw.timing[i, 0]
        px = ax + (bx - ax) * hor
        py = ay + (by - ay) * hor
        ix = int(math.floor((px - sw.x0) / sw.res))
        iy = int(math.floor((py - sw.y0) / sw.res))
        if 0 <= ix < nx and 0 <= iy < ny and sw.sweep_top[iy, ix] <= low:
            continue  # no cell under any sole there rises above the lower end
        z = az + (bz - az) * sw.timing[i, 1] + (sw.h_top + half_rise) * sw.timing[i, 2]
        yaw = ayaw + dyaw * hor
        shrink = 0.5 * sw.side * (abs(math.cos(yaw)) + abs(math.sin(yaw))) + 1e-9
        if sw.half_length <= shrink or sw.half_width <= shrink:
            continue
        _, top = rect_height_range(sw.heights, sw.x0, sw.y0, sw.res, px, py, yaw,
                                   sw.half_length - shrink, sw.half_width - shrink)
        if not top < z:
            return True
    return False


def swing_blocked_reference(sw: SwingRelax, a: tuple[float, float, float, float],
                            b: tuple[float, float, float, float]) -> bool:
    """Readable twin of :func:`swing_blocked` (a, b: (centre x, centre y, height, yaw))."""
    if not sw.enabled:
        return False
    (ax, ay, az, ayaw), (bx, by, bz, byaw) = a, b
    for hor, vert, bump in sw.timing:
        px, py = ax + (bx - ax) * hor, ay + (by - ay) * hor
        yaw = ayaw + wrap_angle(byaw - ayaw) * hor
        shrink = 0.5 * sw.side * (abs(math.cos(yaw)) + abs(math.sin(yaw))) + 1e-9
        if min(sw.half_length, sw.half_width) <= shrink:
            continue
        z = az + (bz - az) * vert + (sw.h_top + 0.5 * abs(bz - az)) * bump
        _, top = rect_height_range_reference(sw.heights, sw.x0, sw.y0, sw.res, px, py, yaw,
                                             sw.half_length - shrink, sw.half_width - shrink)
        if not top < z:
            return True
    return False
