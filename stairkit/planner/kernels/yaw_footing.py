"""Where a footstep with a heading in a yaw bin can stand: R1 relaxed per bin and cell.

R1 asks every cell overlapping the enlarged sole (half length ``l``, half width ``w``) to
have the footstep's height, the height of the cell holding its centre. For each yaw bin
(:mod:`~stairkit.planner.kernels.yaw_bins`), :func:`bin_cell_offsets` lists cells that
every sole of the bin centred anywhere in a cell overlaps:

* a *point* bin (one yaw): the cells overlapping the sole centred on the cell's centre,
  shrunk on each side by the cell's extent along the sole's axes,
  ``res / 2 (|cos yaw| + |sin yaw|)`` (those soles all contain it);
* a *gap* bin (an arc of yaws within ``delta`` of its middle): the cells of the points
  ``(t, u)`` (in the frame of the cell's centre turned by the middle yaw) with
  ``|t| + |u| sin(delta) + e < l`` and ``|t| sin(delta) + |u| + e < w``, ``e = res / sqrt(2)``,
  sampled every half cell: each lies strictly inside every such sole.

A cell passes a bin when all its listed cells have its height (:func:`yaw_footable`).
This is a necessary condition of R1, so it only removes footsteps that R1 rejects; a
block holds a footstep of the bin when one of its cells passes (together with the disc
test of :func:`~stairkit.planner.kernels.distance_field.footable_cells`).
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.jit import entry_kernel
from stairkit.planner.kernels.yaw_bins import YawBins, bin_arc

__all__ = ["bin_cell_offsets", "yaw_footable", "yaw_footable_reference", "block_walk"]


def bin_cell_offsets(bins: YawBins, res: float, half_length: float,
                     half_width: float) -> list[np.ndarray]:
    """Per bin, the cell offsets (di, dj) whose height must equal the centre cell's.

    Args:
        bins: The yaw bins.
        res: Cell side [m].
        half_length: Half length of the enlarged footprint [m].
        half_width: Half width of the enlarged footprint [m].

    Returns:
        One (m, 2) int64 array per bin.
    """
    e = res / math.sqrt(2.0) + 1e-9
    out = []
    for b in range(bins.n_bins):
        start, length = bin_arc(bins, b)
        if length == 0.0:
            out.append(_point_offsets(start, res, half_length, half_width))
            continue
        delta = 0.5 * length
        yaw = start + delta
        sd = math.sin(min(delta, 0.5 * math.pi))
        ts = np.arange(-half_length, half_length + 1e-12, 0.5 * res)
        us = np.arange(-half_width, half_width + 1e-12, 0.5 * res)
        t, u = np.meshgrid(ts, us, indexing="ij")
        keep = ((np.abs(t) + np.abs(u) * sd + e < half_length)
                & (np.abs(t) * sd + np.abs(u) + e < half_width))
        c, s = math.cos(yaw), math.sin(yaw)
        px, py = c * t[keep] - s * u[keep], s * t[keep] + c * u[keep]
        cells = np.stack([np.floor(0.5 + py / res), np.floor(0.5 + px / res)], axis=1)
        out.append(np.unique(cells.astype(np.int64), axis=0).reshape(-1, 2))
    return out


def _point_offsets(yaw: float, res: float, half_length: float, half_width: float
                   ) -> np.ndarray:
    """Cells overlapping every sole of yaw ``yaw`` centred in the cell (0, 0).

    Those soles share the sole centred on the cell's centre shrunk by
    ``res / 2 (|cos yaw| + |sin yaw|)`` on each side (the cell's extent along the sole's
    axes); a cell overlapping it (separating axes, as :func:`~stairkit.planner.kernels.
    grid_cells.rect_scan`) is overlapped by each of them.
    """
    c, s = math.cos(yaw), math.sin(yaw)
    shrink = 0.5 * res * (abs(c) + abs(s)) + 1e-9
    lh, wh = half_length - shrink, half_width - shrink
    if lh <= 0.0 or wh <= 0.0:
        return np.zeros((1, 2), dtype=np.int64)  # the centre cell alone
    half = 0.5 * res
    n = int(math.ceil((math.hypot(lh, wh) + res) / res))
    di, dj = np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1), indexing="ij")
    dx, dy = dj * res, di * res  # cell centres from the sole's centre
    ext_x = lh * abs(c) + wh * abs(s) + half
    ext_y = lh * abs(s) + wh * abs(c) + half
    lim_u = lh + half * (abs(c) + abs(s))
    lim_v = wh + half * (abs(c) + abs(s))
    keep = ((np.abs(dx) < ext_x) & (np.abs(dy) < ext_y) & (np.abs(dx * c + dy * s) < lim_u)
            & (np.abs(-dx * s + dy * c) < lim_v))
    return np.stack([di[keep], dj[keep]], axis=1).astype(np.int64)


@entry_kernel
def _same_height(heights: np.ndarray, iy: int, ix: int, offsets: np.ndarray, lo: int,
                 hi: int) -> bool:
    ny, nx = heights.shape
    z = heights[iy, ix]
    for r in range(lo, hi):
        jy = iy + offsets[r, 0]
        jx = ix + offsets[r, 1]
        if jy < 0 or jy >= ny or jx < 0 or jx >= nx or heights[jy, jx] != z:
            return False
    return True


@entry_kernel
def _yaw_footable_kernel(heights: np.ndarray, footable: np.ndarray, offsets: np.ndarray,
                         starts: np.ndarray, hull: np.ndarray) -> np.ndarray:
    nb = starts.shape[0] - 1
    ny, nx = heights.shape
    out = np.zeros((nb, ny, nx), dtype=np.bool_)
    for iy in range(ny):
        for ix in range(nx):
            if not footable[iy, ix]:
                continue
            # np.int64(0), not a literal 0: one compiled signature serves both calls
            if _same_height(heights, iy, ix, hull, np.int64(0), hull.shape[0]):
                out[:, iy, ix] = True  # flat around the cell: every bin passes
                continue
            for b in range(nb):
                out[b, iy, ix] = _same_height(heights, iy, ix, offsets, starts[b],
                                              starts[b + 1])
    return out


def yaw_footable(heights: np.ndarray, footable: np.ndarray,
                 offsets: list[np.ndarray]) -> np.ndarray:
    """(nbins, ny, nx) bool: footable cells that pass each bin's test (module docstring).

    A cell whose every offset of every bin has its height passes them all at once.

    Args:
        heights: Elevation map (ny, nx) [m].
        footable: (ny, nx) bool cells passing the disc test.
        offsets: :func:`bin_cell_offsets`.
    """
    starts = np.zeros(len(offsets) + 1, dtype=np.int64)
    starts[1:] = np.cumsum([len(o) for o in offsets])
    flat = np.concatenate(offsets).astype(np.int64).reshape(-1, 2)
    hull = np.unique(flat, axis=0)
    return _yaw_footable_kernel(np.ascontiguousarray(heights), footable, flat, starts, hull)


def yaw_footable_reference(heights: np.ndarray, footable: np.ndarray,
                           offsets: list[np.ndarray]) -> np.ndarray:
    """Numpy twin of :func:`yaw_footable` (shifted copies of the map)."""
    ny, nx = heights.shape
    out = []
    for cells in offsets:
        ok = footable.copy()
        for di, dj in cells:
            shifted = np.full((ny, nx), np.nan)
            ys, xs = slice(max(di, 0), ny + min(di, 0)), slice(max(dj, 0), nx + min(dj, 0))
            yd, xd = slice(max(-di, 0), ny + min(-di, 0)), slice(max(-dj, 0), nx + min(-dj, 0))
            shifted[yd, xd] = heights[ys, xs]
            ok &= shifted == heights
        out.append(ok)
    return np.stack(out)


def block_walk(cells: np.ndarray, k: int) -> np.ndarray:
    """(nbins, bny, bnx) bool: the ``k x k`` block holds a cell passing the bin."""
    nb, ny, nx = cells.shape
    bny, bnx = -(-ny // k), -(-nx // k)
    pad = np.zeros((nb, bny * k, bnx * k), dtype=np.bool_)
    pad[:, :ny, :nx] = cells
    return np.asarray(pad.reshape(nb, bny, k, bnx, k).any(axis=(2, 4)))
