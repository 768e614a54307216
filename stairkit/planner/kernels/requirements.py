"""Footstep feasibility requirements R1, R2 and the body volume of R3 (paper §3.2.1).

A footstep pose is ``(x, y, z, yaw)`` of the sole centre [m, m, m, rad]. Feet are
coded ``0`` (left) and ``1`` (right). Each numba kernel has a numpy twin
(``*_reference``) that tests compare against and :mod:`stairkit.planner.checker` uses.

R2 mirror convention: bounds are written for a left foot placed from a right support
foot, exactly as eqs. (1)-(3); for a right foot placed from a left support, the lateral
offset and the yaw change are mirrored (negated) before the same bounds apply, so that
``dy_minus``/``dtheta_minus`` always mean "inward" and ``*_plus`` "outward".
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.body_volume import (
    stance_heading,
    stance_heading_reference,
    volume_max_height,
    volume_max_height_reference,
)
from stairkit.planner.kernels.grid_cells import (
    height_at_point,
    rect_all_at,
    rect_height_range_reference,
    wrap_angle,
)
from stairkit.planner.kernels.jit import entry_kernel, inner_kernel

__all__ = [
    "LEFT",
    "RIGHT",
    "BOUND_TOL",
    "R2Bounds",
    "r1_footstep_ok",
    "r1_footstep_ok_reference",
    "r2_stance_ok",
    "r2_stance_ok_reference",
    "r2_violation_reference",
    "body_clear",
    "body_clear_reference",
    "apply_primitive",
    "apply_primitive_reference",
    "height_at_point_reference",
]

LEFT = 0
RIGHT = 1
#: Tolerance on the R2 bounds of eqs. (1) and (3) [m or rad].
BOUND_TOL = 1e-9
#: Tolerance on height equality (R1) and on the height bound of eq. (2): the elevation map
#: is float32, whose spacing near 1 m is 6e-8 m [m].
HEIGHT_TOL = 1e-6

#: R2 bounds as an array, in this order [m, m, m, m, m, m, rad, rad, m].
R2Bounds = tuple[float, float, float, float, float, float, float, float, float]


@inner_kernel
def r1_footstep_ok(heights: np.ndarray, x0: float, y0: float, res: float, x: float,
                   y: float, z: float, yaw: float, half_length: float,
                   half_width: float) -> bool:
    """R1: every cell overlapping the (enlarged) footprint has height ``z``.

    Args:
        heights: Elevation map (ny, nx) [m].
        x0: Grid corner x [m].
        y0: Grid corner y [m].
        res: Cell side [m].
        x: Sole centre x [m].
        y: Sole centre y [m].
        z: Footstep height [m] (the map height at the centre).
        yaw: Sole yaw [rad].
        half_length: Half length of the enlarged footprint [m].
        half_width: Half width of the enlarged footprint [m].
    """
    if not math.isfinite(z):
        return False
    return rect_all_at(heights, x0, y0, res, x, y, yaw, half_length, half_width, z,
                       HEIGHT_TOL)


def r1_footstep_ok_reference(heights: np.ndarray, x0: float, y0: float, res: float,
                             x: float, y: float, z: float, yaw: float, half_length: float,
                             half_width: float) -> bool:
    """Numpy twin of :func:`r1_footstep_ok`."""
    if not math.isfinite(z):
        return False
    lowest, highest = rect_height_range_reference(heights, x0, y0, res, x, y, yaw,
                                                  half_length, half_width)
    return abs(lowest - z) <= HEIGHT_TOL and abs(highest - z) <= HEIGHT_TOL


@inner_kernel
def r2_stance_ok(prev_foot: int, px: float, py: float, pz: float, pyaw: float,
                 x: float, y: float, z: float, yaw: float, bounds: np.ndarray) -> bool:
    """R2, eqs. (1)-(3): footstep (x, y, z, yaw) is admissible after ``prev`` of the other foot.

    Args:
        prev_foot: Foot of the previous footstep (0 left, 1 right).
        px: Previous footstep x [m].
        py: Previous footstep y [m].
        pz: Previous footstep z [m].
        pyaw: Previous footstep yaw [rad].
        x: New footstep x [m].
        y: New footstep y [m].
        z: New footstep z [m].
        yaw: New footstep yaw [rad].
        bounds: (dx-, dx+, dy-, dy+, dz-, dz+, dtheta-, dtheta+, ell).
    """
    c = math.cos(pyaw)
    s = math.sin(pyaw)
    ex = x - px
    ey = y - py
    lx = c * ex + s * ey
    ly = -s * ex + c * ey
    dtheta = wrap_angle(yaw - pyaw)
    if prev_foot == LEFT:
        ly = -ly
        dtheta = -dtheta
    ly -= bounds[8]
    dz = z - pz
    return (
        -bounds[0] - BOUND_TOL <= lx <= bounds[1] + BOUND_TOL
        and -bounds[2] - BOUND_TOL <= ly <= bounds[3] + BOUND_TOL
        and -bounds[4] - HEIGHT_TOL <= dz <= bounds[5] + HEIGHT_TOL
        and -bounds[6] - BOUND_TOL <= dtheta <= bounds[7] + BOUND_TOL
    )


def r2_violation_reference(prev_foot: int, prev: np.ndarray, new: np.ndarray,
                           bounds: np.ndarray) -> str | None:
    """Which R2 bound footstep ``new`` violates after ``prev``, or None.

    Args:
        prev_foot: Foot of ``prev`` (0 left, 1 right).
        prev: Previous footstep (x, y, z, yaw).
        new: New footstep (x, y, z, yaw) of the other foot.
        bounds: As in :func:`r2_stance_ok`.

    Returns:
        A short description such as ``"eq. (1) longitudinal 0.300 > 0.240"``, or None.
    """
    dx_m, dx_p, dy_m, dy_p, dz_m, dz_p, dt_m, dt_p, ell = (float(b) for b in bounds)
    rot_prev = np.array([[math.cos(prev[3]), -math.sin(prev[3])],
                         [math.sin(prev[3]), math.cos(prev[3])]])
    local = rot_prev.T @ (np.asarray(new[:2]) - np.asarray(prev[:2]))
    mirror = -1.0 if prev_foot == LEFT else 1.0
    lateral = mirror * local[1] - ell
    dtheta = mirror * ((new[3] - prev[3] + math.pi) % (2 * math.pi) - math.pi)
    checks = [
        ("eq. (1) longitudinal", local[0], dx_m, dx_p),
        ("eq. (1) lateral", lateral, dy_m, dy_p),
        ("eq. (2) height", new[2] - prev[2], dz_m, dz_p),
        ("eq. (3) yaw", dtheta, dt_m, dt_p),
    ]
    for name, value, lower, upper in checks:
        # Heights come from a float32 map: 0.16 m is stored as 0.16000000238 m.
        tol = HEIGHT_TOL if name.startswith("eq. (2)") else BOUND_TOL
        if value < -lower - tol:
            return f"{name} {value:.3f} < {-lower:.3f}"
        if value > upper + tol:
            return f"{name} {value:.3f} > {upper:.3f}"
    return None


def r2_stance_ok_reference(prev_foot: int, prev: np.ndarray, new: np.ndarray,
                           bounds: np.ndarray) -> bool:
    """Numpy twin of :func:`r2_stance_ok` (poses as arrays)."""
    return r2_violation_reference(prev_foot, prev, new, bounds) is None


@inner_kernel
def body_clear(heights: np.ndarray, x0: float, y0: float, res: float, ax: float, ay: float,
               az: float, ayaw: float, bx: float, by: float, bz: float, byaw: float,
               z_b: float, r_b: float, ahead: float, behind: float) -> bool:
    """R3 (ii): the body volume of the stance (a, b) is collision-free.

    The volume (:mod:`~stairkit.planner.kernels.body_volume`) is the paper's body cylinder
    B (radius ``r_b`` around the midpoint of the two footsteps) stretched ``ahead`` and
    ``behind`` the midpoint along the stance heading (the mean yaw of the two soles); its
    base is ``z_b`` above the footsteps' mean height, and every cell overlapping its
    ground projection must be lower. ``ahead = behind = 0`` is the paper's B.

    Args:
        heights: Elevation map (ny, nx) [m].
        x0: Grid corner x [m].
        y0: Grid corner y [m].
        res: Cell side [m].
        ax: Footstep a x [m].
        ay: Footstep a y [m].
        az: Footstep a z [m].
        ayaw: Footstep a yaw [rad].
        bx: Footstep b x [m].
        by: Footstep b y [m].
        bz: Footstep b z [m].
        byaw: Footstep b yaw [rad].
        z_b: Height of the volume's base above the footsteps' mean [m].
        r_b: Radius of B [m].
        ahead: Length of the volume's axis ahead of the midpoint [m].
        behind: Length of the volume's axis behind the midpoint [m].
    """
    top = volume_max_height(heights, x0, y0, res, 0.5 * (ax + bx), 0.5 * (ay + by),
                            stance_heading(ayaw, byaw), r_b, ahead, behind)
    return top < 0.5 * (az + bz) + z_b


def body_clear_reference(heights: np.ndarray, x0: float, y0: float, res: float,
                         a: np.ndarray, b: np.ndarray, z_b: float, r_b: float,
                         ahead: float, behind: float) -> bool:
    """Numpy twin of :func:`body_clear` (footsteps as (x, y, z, yaw) arrays)."""
    mid = 0.5 * (np.asarray(a[:3], dtype=float) + np.asarray(b[:3], dtype=float))
    heading = stance_heading_reference(float(a[3]), float(b[3]))
    top = volume_max_height_reference(heights, x0, y0, res, mid[0], mid[1], heading, r_b,
                                      ahead, behind)
    return bool(top < mid[2] + z_b)


@entry_kernel
def apply_primitive(heights: np.ndarray, x0: float, y0: float, res: float, sx: float,
                    sy: float, syaw: float, dx: float, dy: float,
                    dtheta: float) -> tuple[float, float, float, float]:
    """Place a footstep by a catalogue displacement in the support sole frame.

    Returns:
        (x, y, z, yaw) of the new footstep; z is the map height at its centre.
    """
    c = math.cos(syaw)
    s = math.sin(syaw)
    x = sx + c * dx - s * dy
    y = sy + s * dx + c * dy
    z = height_at_point(heights, x0, y0, res, x, y)
    return x, y, z, wrap_angle(syaw + dtheta)


def apply_primitive_reference(heights: np.ndarray, x0: float, y0: float, res: float,
                              sx: float, sy: float, syaw: float, dx: float, dy: float,
                              dtheta: float) -> tuple[float, float, float, float]:
    """Python twin of :func:`apply_primitive` (no numba: the explanation of a proof)."""
    c = math.cos(syaw)
    s = math.sin(syaw)
    x = sx + c * dx - s * dy
    y = sy + s * dx + c * dy
    z = height_at_point_reference(heights, x0, y0, res, x, y)
    return x, y, z, (syaw + dtheta + math.pi) % (2.0 * math.pi) - math.pi


def height_at_point_reference(heights: np.ndarray, x0: float, y0: float, res: float,
                              x: float, y: float) -> float:
    """Numpy twin of :func:`~stairkit.planner.kernels.grid_cells.height_at_point`."""
    ix, iy = math.floor((x - x0) / res), math.floor((y - y0) / res)
    if 0 <= iy < heights.shape[0] and 0 <= ix < heights.shape[1]:
        return float(heights[iy, ix])
    return -math.inf
