"""The body rule of the stance field on the lattice's points: R3's volume, not a shrunk disc.

The block fields' body rule (:mod:`~stairkit.planner.kernels.body_field`) must hold for
every midpoint of two blocks, so it reads the disc of ``r_b`` shrunk by half a block's and
half a cell's diagonal (2.8 cm on the 2 cm points) and only R3's disc B. On the lattice's
points (:mod:`~stairkit.planner.kernels.dense_field_points`) a step joins two lattice points
P and Q and its midpoint ``m = (P + Q) / 2`` is a point of the **half grid** (spacing
``q / 2``, index ``i + j``), known exactly; the support's yaw ``a`` is a yaw point, and the
stance heading (:func:`~stairkit.planner.kernels.body_volume.stance_heading`, the mean yaw
of the two soles) lies within ``w`` = half R2's largest turn (its tolerance included) of
``a``, whatever the landing's yaw. So every step of a support of yaw a at P to Q has R3's
volume V (the points within ``r_b`` of the axis from ``m - behind h`` to ``m + ahead h``)
holding

1. the disc of ``r_b`` around m (B itself, read exactly: the cells whose closest point is
   nearer than ``r_b`` less :data:`MARGIN`, as :func:`~stairkit.planner.kernels.
   grid_cells.disc_max_height` reads them), and
2. for each sample ``t`` of the axis (:func:`axis_samples`: at most :data:`SPACING` apart
   in ``[-behind, ahead]``, 0 left out), the disc of radius ``r_b - 2 |t| sin(w / 2) - e -
   MARGIN`` around the half-grid point ``c'`` nearest ``m + t u(a)`` (``u(a)`` the unit
   vector of yaw a; ``e`` the largest distance from ``m + t u(a)`` to ``c'`` over the yaw
   points): a point within that radius of ``c'`` lies within ``r_b`` of ``m + t u(theta)``
   for every heading theta within w of a, a point of V's axis.

A step whose footsteps' mean height plus ``z_b`` is at most the highest cell one of these
discs overlaps fails R3 from every such pose: the field may drop the edge and stay a lower
bound of the lattice's steps. The rule depends on the support's yaw, not the landing's, so
:func:`~stairkit.planner.kernels.dense_field.dense_bfs`'s turn states (each reached once,
from its first landing yaw) still see every edge they must. Each disc's highest cell is
computed once per half-grid point (:func:`half_grid_disc_max`), where the points are the
map's cell corners (2 cm cells, the map corner on the grid: every hard world; elsewhere
:func:`point_body_rule` returns None and the block rule stays); NaN cells count as +inf,
cells off the map as nothing, as in R3. :func:`axis_clear` is the edge test (twin
:func:`axis_clear_reference`); it first reads the disc of ``r_b + max(ahead, behind)``
around m, which holds every sample's disc: on open ground one lookup clears the step.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from scipy import ndimage

from stairkit.planner.kernels.jit import inner_kernel

__all__ = ["MARGIN", "SPACING", "AxisRule", "no_axis_rule", "axis_samples",
           "half_grid_disc_max", "half_grid_disc_max_reference", "point_body_rule",
           "axis_clear", "axis_clear_reference"]

#: Every disc of the rule is shrunk by this for the rounding of a midpoint [m].
MARGIN = 1e-6

#: Largest spacing of the axis samples [m].
SPACING = 0.05


class AxisRule(NamedTuple):
    """The axis discs' highest cells and where each yaw point reads them.

    Attributes:
        top: (K, 2 ny, 2 nx) highest cell of sample k's disc around each half-grid point
            [m] (index ``i + j`` of two points; -inf: nothing known).
        shift: (npts, K, 2) half-grid offset (rows, columns) of sample k's centre from the
            midpoint for a support of yaw point a.
        outer: (2 ny, 2 nx) highest cell of the disc of ``r_b + max(ahead, behind)``
            around each half-grid point, which holds every sample's disc [m]: below the
            body's base, no sample need be read (the open ground's one lookup).
    """

    top: np.ndarray
    shift: np.ndarray
    outer: np.ndarray


def no_axis_rule(npts: int) -> AxisRule:
    """An :class:`AxisRule` with no samples (the block fields': only the midpoint rule)."""
    return AxisRule(top=np.full((0, 1, 1), -np.inf),
                    shift=np.zeros((npts, 0, 2), dtype=np.int64), outer=np.full((1, 1), -np.inf))


def axis_samples(r_b: float, ahead: float, behind: float, turn: float, q: float,
                 yaws: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Radii of the axis samples and their half-grid offsets per yaw point (module docstring).

    Args:
        r_b: Radius of R3's disc B [m].
        ahead: V's axis ahead of the midpoint [m].
        behind: V's axis behind it [m].
        turn: Largest |heading - support yaw| of a step [rad] (half R2's turn and more).
        q: The lattice's position quantum [m] (the half grid's spacing is q / 2).
        yaws: The yaw points [rad].

    Returns:
        (K,) radii [m] (only samples whose radius is positive) and (npts, K, 2) int64
        offsets (rows, columns) in half-grid steps.
    """
    n_ahead, n_behind = math.ceil(ahead / SPACING), math.ceil(behind / SPACING)
    ts = [ahead * k / n_ahead for k in range(1, n_ahead + 1)]
    ts += [-behind * k / n_behind for k in range(1, n_behind + 1)]
    h = 0.5 * q
    radii, shifts = [], []
    for t in ts:
        vx, vy = t * np.cos(yaws), t * np.sin(yaws)
        dj, di = np.rint(vx / h), np.rint(vy / h)
        err = float(np.max(np.hypot(vx - dj * h, vy - di * h)))
        rho = r_b - 2.0 * abs(t) * math.sin(0.5 * turn) - err - MARGIN
        if rho > 0.0:
            radii.append(rho)
            shifts.append(np.stack([di, dj], axis=1).astype(np.int64))
    if not radii:
        return np.zeros(0), np.zeros((len(yaws), 0, 2), dtype=np.int64)
    return np.array(radii), np.ascontiguousarray(np.stack(shifts, axis=1))


def _overlap_rows(u: float, v: float, radius: float) -> dict[int, tuple[int, int]]:
    """Per row offset, the column interval of cells (unit side) a disc at (u, v) overlaps.

    The centre (u, v) lies in cell (0, 0) (``0 <= u, v < 1``, in cells); a cell overlaps
    when its closest point is nearer than ``radius`` (in cells).
    """
    n = int(math.ceil(radius)) + 1
    rows: dict[int, tuple[int, int]] = {}
    for di in range(-n, n + 1):
        gy = max(abs(di + 0.5 - v) - 0.5, 0.0)
        cols = [dj for dj in range(-n, n + 1)
                if gy * gy + max(abs(dj + 0.5 - u) - 0.5, 0.0) ** 2 < radius * radius]
        if cols:
            rows[di] = (min(cols), max(cols))
    return rows


def _rows_max(high: np.ndarray, rows: dict[int, tuple[int, int]]) -> np.ndarray:
    """Per cell (iy, ix), the largest ``high[iy + di, ix + dj]`` over the rows' intervals.

    Cells off ``high`` count as -inf.
    """
    ny, nx = high.shape
    n = max([abs(d) for d in rows] + [abs(c) for lo_hi in rows.values() for c in lo_hi])
    pad = np.full((ny + 2 * n, nx + 2 * n), -np.inf)
    pad[n:n + ny, n:n + nx] = high
    out = np.full((ny, nx), -np.inf)
    runs: dict[int, np.ndarray] = {}
    for di, (lo, hi) in rows.items():
        width = hi - lo + 1
        if width not in runs:  # runs[w][:, x] = max(pad[:, x - w // 2 .. x - w // 2 + w - 1])
            runs[width] = ndimage.maximum_filter1d(pad, size=width, axis=1, mode="constant",
                                                   cval=-np.inf)
        c0 = n + lo + width // 2
        np.maximum(out, runs[width][n + di:n + di + ny, c0:c0 + nx], out=out)
    return out


def half_grid_disc_max(high: np.ndarray, base: tuple[int, int], shape: tuple[int, int],
                       radius: float) -> np.ndarray:
    """Highest cell a disc of ``radius`` cells overlaps, at every half-grid point.

    Args:
        high: (ny, nx) map with NaN as +inf [m]; cells off it count as nothing.
        base: Map cell (row, column) whose lower-left corner is half-grid point (0, 0).
        shape: The half grid's shape (rows, columns); point (I, J) lies at that corner plus
            (J, I) half cells; every point must lie on the map or its edge.
        radius: Disc radius in cells.

    Returns:
        (rows, columns) float64 heights; -inf where the disc overlaps no cell of the map.
    """
    ny, nx = high.shape
    ext = np.full((ny + 2, nx + 2), -np.inf)  # a centre on the map's far edge: cell ny, nx
    ext[1:-1, 1:-1] = high
    out = np.full(shape, -np.inf)
    ii, jj = np.arange(shape[0]), np.arange(shape[1])
    for pv in range(2):
        for pu in range(2):
            top = _rows_max(ext, _overlap_rows(0.5 * pu, 0.5 * pv, radius))
            cy = 1 + base[0] + ii[pv::2] // 2
            cx = 1 + base[1] + jj[pu::2] // 2
            out[pv::2, pu::2] = top[cy[:, None], cx[None, :]]
    return out


def _scan(high: np.ndarray, y: float, x: float, radius: float) -> float:
    """Highest cell (unit cells, cell (r, c) spans [c, c + 1] x [r, r + 1]) a disc overlaps."""
    best = -math.inf
    ny, nx = high.shape
    for r in range(ny):
        gy = max(abs(r + 0.5 - y) - 0.5, 0.0)
        for c in range(nx):
            gx = max(abs(c + 0.5 - x) - 0.5, 0.0)
            if gx * gx + gy * gy < radius * radius:
                best = max(best, float(high[r, c]))
    return best


def half_grid_disc_max_reference(high: np.ndarray, base: tuple[int, int],
                                 shape: tuple[int, int], radius: float) -> np.ndarray:
    """Readable twin of :func:`half_grid_disc_max`: every point by the direct scan."""
    out = np.full(shape, -np.inf)
    for i in range(shape[0]):
        for j in range(shape[1]):
            out[i, j] = _scan(high, base[0] + 0.5 * i, base[1] + 0.5 * j, radius)
    return out


def point_body_rule(heights: np.ndarray, origin: tuple[float, float], res: float, q: float,
                    corner: tuple[float, float], shape: tuple[int, int], yaws: np.ndarray,
                    r_b: float, ahead: float, behind: float, turn: float
                    ) -> tuple[np.ndarray, AxisRule] | None:
    """The midpoint disc's and the axis discs' highest cells over the half grid of the points.

    Args:
        heights: (ny, nx) map R3 reads [m] (NaN: unknown).
        origin: Map corner (x, y) [m].
        res: Map cell side [m].
        q: The lattice's position quantum [m].
        corner: Position (x, y) of lattice point (0, 0) [m].
        shape: The half grid's shape (2 ny_q, 2 nx_q) (index ``i + j`` of two points).
        yaws: The yaw points [rad].
        r_b: Radius of B [m].
        ahead: V's axis ahead of the midpoint [m] (0: B only).
        behind: V's axis behind it [m].
        turn: Largest |heading - support yaw| of a step [rad].

    Returns:
        ``mid_top`` (the midpoint's disc of ``r_b``, read as
        :func:`~stairkit.planner.kernels.stance_field.block_step_ok` reads it) and the
        :class:`AxisRule`; None where the points are not the map's cell corners.
    """
    x0, y0 = origin
    bx, by = (corner[0] - x0) / res, (corner[1] - y0) / res
    if (abs(res - q) > 1e-12 or abs(bx - round(bx)) > 1e-9 or abs(by - round(by)) > 1e-9):
        return None
    base = (int(round(by)), int(round(bx)))
    high = np.where(np.isnan(heights), np.inf, np.asarray(heights, dtype=np.float64))
    mid_top = half_grid_disc_max(high, base, shape, (r_b - MARGIN) / res)
    radii, shift = axis_samples(r_b, ahead, behind, turn, q, yaws)
    if not len(radii):
        return mid_top, no_axis_rule(len(yaws))
    top = np.stack([half_grid_disc_max(high, base, shape, rho / res) for rho in radii])
    outer = half_grid_disc_max(high, base, shape, (r_b + max(ahead, behind)) / res)
    return mid_top, AxisRule(top=np.ascontiguousarray(top), shift=shift, outer=outer)


@inner_kernel
def axis_clear(rule: AxisRule, a: int, my: int, mx: int, base: float) -> bool:
    """Whether no axis disc of a support of yaw point ``a`` overlaps a cell at ``base`` or higher.

    Args:
        rule: The :class:`AxisRule`.
        a: The support's yaw point.
        my: Half-grid row of the midpoint (``i + j``).
        mx: Half-grid column.
        base: The body's base: the footsteps' mean height plus ``z_b`` (and a margin) [m].
    """
    if rule.top.shape[0] == 0 or rule.outer[my, mx] < base:
        return True
    ny, nx = rule.top.shape[1], rule.top.shape[2]
    for k in range(rule.top.shape[0]):
        iy = my + rule.shift[a, k, 0]
        ix = mx + rule.shift[a, k, 1]
        if 0 <= iy < ny and 0 <= ix < nx and rule.top[k, iy, ix] >= base:
            return False
    return True


def axis_clear_reference(rule: AxisRule, a: int, my: int, mx: int, base: float) -> bool:
    """Python twin of :func:`axis_clear`."""
    if rule.top.shape[0] == 0 or rule.outer[my, mx] < base:
        return True
    for k in range(rule.top.shape[0]):
        iy, ix = my + int(rule.shift[a, k, 0]), mx + int(rule.shift[a, k, 1])
        if 0 <= iy < rule.top.shape[1] and 0 <= ix < rule.top.shape[2]:
            if rule.top[k, iy, ix] >= base:
                return False
    return True
