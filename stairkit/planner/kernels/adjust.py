"""Local footstep adjustment: a candidate that fails R1 slides onto one patch, within R2.

The catalogue places a footstep by a fixed displacement of the support sole; on 0.30 m
treads, 0.44 m stones or a 0.40 m beam the enlarged sole fits one patch only in a window
of a few centimetres, so most catalogue candidates straddle an edge and fail R1. When an
off-line candidate fails R1, the expansion tries the displacements of
:func:`adjust_offsets` in the candidate's sole frame (shifts along and across the sole,
small turns), smallest first, and keeps the first pose that satisfies R1 and R2 after the
support: the footstep a planner with a continuous catalogue would have placed there
(docs/planner.md, "Footstep adjustment"). The pose is still checked by R2-R3 like every
candidate; no random number is drawn, so runs stay deterministic. No offsets (the paper
preset, ``adjust_shift: 0``): candidates are the catalogue's only.

:func:`adjust_footstep` is compiled; :func:`adjust_footstep_reference` is its twin.
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.distance_field import disc_offsets, footable_kernel
from stairkit.planner.kernels.grid_cells import height_at_point, wrap_angle
from stairkit.planner.kernels.jit import inner_kernel
from stairkit.planner.kernels.known_cells import (
    Z_KNOWN,
    footstep_height,
    footstep_height_reference,
)
from stairkit.planner.kernels.requirements import (
    HEIGHT_TOL,
    height_at_point_reference,
    r1_footstep_ok,
    r1_footstep_ok_reference,
    r2_stance_ok,
    r2_stance_ok_reference,
)

__all__ = ["NO_OFFSETS", "adjust_offsets", "adjust_footstep", "adjust_footstep_reference",
           "adjust_known_footstep", "adjust_known_footstep_reference",
           "footable_within_tolerance", "sole_may_fit"]

#: No adjustment: (0, 3).
NO_OFFSETS = np.zeros((0, 3), dtype=np.float64)


def adjust_offsets(shift: float, turn: float, step: float) -> np.ndarray:
    """Sole-frame displacements (dx, dy, dyaw) tried on a candidate, smallest first.

    Args:
        shift: Largest shift along and across the sole [m] (0: no adjustment).
        turn: Largest turn [rad]; turns of ``turn / 2`` and ``turn`` are tried.
        step: Spacing of the shifts [m] (the map cell).

    Returns:
        (m, 3) rows, the zero displacement left out, ordered by ``|dx| + |dy|`` in steps
        plus the turn in half-``turn`` units (ties: a fixed order).
    """
    if shift <= 0.0 or step <= 0.0:
        return NO_OFFSETS.copy()
    n = int(math.floor(shift / step + 1e-9))
    shifts = step * np.arange(-n, n + 1)
    turns = [0.0] if turn <= 0.0 else [0.0, -0.5 * turn, 0.5 * turn, -turn, turn]
    rows = [(dx, dy, dt) for dt in turns for dx in shifts for dy in shifts
            if (dx, dy, dt) != (0.0, 0.0, 0.0)]
    unit = 0.5 * turn if turn > 0.0 else 1.0
    rank = [round((abs(dx) + abs(dy)) / step) + round(abs(dt) / unit) for dx, dy, dt in rows]
    order = np.argsort(np.asarray(rank), kind="stable")
    return np.asarray(rows, dtype=np.float64)[order].reshape(-1, 3)


def footable_within_tolerance(heights: np.ndarray, res: float, half_width: float) -> np.ndarray:
    """Cells a footstep satisfying R1 can be centred in, with R1's height tolerance.

    Like :func:`~stairkit.planner.kernels.distance_field.footable_cells` (a cell whose
    offset from the centre's cell is ``(di, dj)`` overlaps the disc of radius ``half_width``
    around the centre when ``res * hypot(di, dj) < half_width``), but with R1's tolerance:
    R1 puts every such cell within ``HEIGHT_TOL`` of the footstep's z, so within
    ``2 HEIGHT_TOL`` of the centre cell's height, which is what a footable cell asks
    (float32 heights; the same compiled scan,
    :func:`~stairkit.planner.kernels.distance_field.footable_kernel`).
    """
    return footable_kernel(np.ascontiguousarray(heights, dtype=np.float32),
                           disc_offsets(res, half_width), 2.0 * HEIGHT_TOL)


@inner_kernel
def _footable_at(footable: np.ndarray, heights: np.ndarray, x0: float, y0: float, res: float,
                 x: float, y: float, z: float) -> bool:
    ix = int(math.floor((x - x0) / res))
    iy = int(math.floor((y - y0) / res))
    if ix < 0 or iy < 0 or iy >= footable.shape[0] or ix >= footable.shape[1]:
        return False
    return footable[iy, ix] and abs(heights[iy, ix] - z) <= HEIGHT_TOL


@inner_kernel
def sole_may_fit(footable: np.ndarray, heights: np.ndarray, x0: float, y0: float, res: float,
                 x: float, y: float, z: float, yaw: float, half_length: float,
                 half_width: float) -> bool:
    """Quick necessary test of R1 at height ``z`` (three look-ups; no map: True).

    The enlarged sole holds the discs of radius ``half_width`` around its centre and around
    the two points ``half_length - half_width`` from it along its axis; a footstep satisfying
    R1 has each of those points in a footable cell of height ``z``
    (:func:`footable_within_tolerance`) whose height is within ``HEIGHT_TOL`` of ``z``.
    """
    if footable.shape[0] != heights.shape[0] or footable.shape[1] != heights.shape[1]:
        return True
    if not _footable_at(footable, heights, x0, y0, res, x, y, z):
        return False
    reach = half_length - half_width
    ex = reach * math.cos(yaw)
    ey = reach * math.sin(yaw)
    return (_footable_at(footable, heights, x0, y0, res, x + ex, y + ey, z)
            and _footable_at(footable, heights, x0, y0, res, x - ex, y - ey, z))


@inner_kernel
def adjust_footstep(heights: np.ndarray, footable: np.ndarray, x0: float, y0: float,
                    res: float, offsets: np.ndarray, half_length: float, half_width: float,
                    r2: np.ndarray, support_foot: int, sup: np.ndarray, cx: float,
                    cy: float, cyaw: float) -> tuple[bool, float, float, float, float]:
    """The first displacement of ``offsets`` putting the candidate on one patch within R2.

    Args:
        heights: Elevation map (ny, nx) [m].
        footable: (ny, nx) bool: the cells a footstep satisfying R1 can be centred in
            (:func:`footable_within_tolerance`), for the quick rejection
            :func:`sole_may_fit` before R1; (0, 0): none.
        x0: Grid corner x [m].
        y0: Grid corner y [m].
        res: Cell side [m].
        offsets: (m, 3) sole-frame displacements (:func:`adjust_offsets`).
        half_length: Half length of the enlarged footprint [m].
        half_width: Half width of the enlarged footprint [m].
        r2: R2 bounds (dx-, dx+, dy-, dy+, dz-, dz+, dtheta-, dtheta+, ell).
        support_foot: Foot of the support footstep (0 left, 1 right).
        sup: Support footstep (x, y, z, yaw).
        cx: Candidate x [m].
        cy: Candidate y [m].
        cyaw: Candidate yaw [rad].

    Returns:
        (found, x, y, z, yaw) of the adjusted footstep (the candidate when not found).
    """
    c = math.cos(cyaw)
    s = math.sin(cyaw)
    for k in range(offsets.shape[0]):
        x = cx + c * offsets[k, 0] - s * offsets[k, 1]
        y = cy + s * offsets[k, 0] + c * offsets[k, 1]
        z = height_at_point(heights, x0, y0, res, x, y)
        if not math.isfinite(z):
            continue
        yaw = wrap_angle(cyaw + offsets[k, 2])
        if not sole_may_fit(footable, heights, x0, y0, res, x, y, z, yaw, half_length,
                            half_width):
            continue
        if not r2_stance_ok(support_foot, sup[0], sup[1], sup[2], sup[3], x, y, z, yaw, r2):
            continue
        if r1_footstep_ok(heights, x0, y0, res, x, y, z, yaw, half_length, half_width):
            return True, x, y, z, yaw
    return False, cx, cy, math.nan, cyaw


def adjust_footstep_reference(heights: np.ndarray, origin: tuple[float, float], res: float,
                              offsets: np.ndarray, half: tuple[float, float],
                              r2: np.ndarray, support_foot: int, sup: np.ndarray,
                              cand: tuple[float, float, float]
                              ) -> tuple[float, float, float, float] | None:
    """Python twin of :func:`adjust_footstep`: the adjusted (x, y, z, yaw), or None."""
    cx, cy, cyaw = cand
    for dx, dy, dt in offsets:
        x = cx + math.cos(cyaw) * dx - math.sin(cyaw) * dy
        y = cy + math.sin(cyaw) * dx + math.cos(cyaw) * dy
        yaw = (cyaw + dt + math.pi) % (2.0 * math.pi) - math.pi
        z = height_at_point_reference(heights, origin[0], origin[1], res, x, y)
        if not math.isfinite(z):
            continue
        pose = np.array([x, y, z, yaw])
        if not r2_stance_ok_reference(support_foot, np.asarray(sup, float), pose, r2):
            continue
        if r1_footstep_ok_reference(heights, origin[0], origin[1], res, x, y, z, yaw, *half):
            return x, y, z, yaw
    return None


@inner_kernel
def adjust_known_footstep(heights: np.ndarray, x0: float, y0: float, res: float,
                          offsets: np.ndarray, half_length: float, half_width: float,
                          n_bar: float, z_bar: float, r2: np.ndarray, support_foot: int,
                          sup: np.ndarray, cx: float, cy: float,
                          cyaw: float) -> tuple[bool, float, float, float, float]:
    """On-line counterpart of :func:`adjust_footstep` (known-cell R1).

    The first displacement of ``offsets`` whose footstep has a known z satisfying R1 by
    the known-cell rule (:func:`~stairkit.planner.kernels.known_cells.footstep_height`,
    n-bar ``n_bar``, z-bar ``z_bar``) and R2 after ``sup``.

    Returns:
        (found, x, y, z, yaw) of the adjusted footstep (the candidate when not found).
    """
    c = math.cos(cyaw)
    s = math.sin(cyaw)
    for k in range(offsets.shape[0]):
        x = cx + c * offsets[k, 0] - s * offsets[k, 1]
        y = cy + s * offsets[k, 0] + c * offsets[k, 1]
        yaw = wrap_angle(cyaw + offsets[k, 2])
        z, status = footstep_height(heights, x0, y0, res, x, y, yaw, half_length, half_width,
                                    n_bar, z_bar, sup[2])
        if status != Z_KNOWN:
            continue
        if r2_stance_ok(support_foot, sup[0], sup[1], sup[2], sup[3], x, y, z, yaw, r2):
            return True, x, y, z, yaw
    return False, cx, cy, math.nan, cyaw


def adjust_known_footstep_reference(heights: np.ndarray, origin: tuple[float, float],
                                    res: float, offsets: np.ndarray, half: tuple[float, float],
                                    rule: tuple[float, float], r2: np.ndarray,
                                    support_foot: int, sup: np.ndarray,
                                    cand: tuple[float, float, float]
                                    ) -> tuple[float, float, float, float] | None:
    """Python twin of :func:`adjust_known_footstep` (``rule``: (n-bar, z-bar))."""
    cx, cy, cyaw = cand
    for dx, dy, dt in offsets:
        x = cx + math.cos(cyaw) * dx - math.sin(cyaw) * dy
        y = cy + math.sin(cyaw) * dx + math.cos(cyaw) * dy
        yaw = (cyaw + dt + math.pi) % (2.0 * math.pi) - math.pi
        z, status = footstep_height_reference(heights, origin[0], origin[1], res, x, y, yaw,
                                              half[0], half[1], rule[0], rule[1],
                                              float(sup[2]))
        if status != Z_KNOWN:
            continue
        pose = np.array([x, y, z, yaw])
        if r2_stance_ok_reference(support_foot, np.asarray(sup, float), pose, r2):
            return x, y, z, yaw
    return None
