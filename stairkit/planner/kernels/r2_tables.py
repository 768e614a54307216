"""The tables of the R2 reachability field for one robot and map resolution (cached).

:class:`R2Geometry` gathers the footing tables (:mod:`~stairkit.planner.kernels.
sole_cells`) and the step tables (:mod:`~stairkit.planner.kernels.r2_steps`) that the
field's kernels (:mod:`~stairkit.planner.kernels.r2_footing`, :mod:`~stairkit.planner.
kernels.r2_field`) read; :func:`r2_geometry` builds them once per robot and resolution
(about 0.15 CPU s) and keeps them in the keyed kernel cache (:func:`stairkit.kernel_cache.
data_folder`, dropped when the planner's code changes), so that a later command reads them
in milliseconds: ``stairkit plan``'s early proof is a second's work.
"""

from __future__ import annotations

import hashlib
import os
from functools import lru_cache
from typing import Any, NamedTuple

import numpy as np

from stairkit.kernel_cache import data_folder
from stairkit.planner.kernels.r2_steps import (
    N_POINTS,
    cell_offsets,
    step_boxes,
    turn_images,
    uniform_bins,
)
from stairkit.planner.kernels.sole_cells import farthest_first, sub_cell_offsets

__all__ = ["SUB_CELLS", "R2Geometry", "r2_geometry"]

#: Sub-cells per cell side of the footing test [count].
SUB_CELLS = 4
_TOL = 1e-9  # R2's bound tolerance (BOUND_TOL)


class R2Geometry(NamedTuple):
    """The robot's tables of the field, for one map resolution (:func:`r2_geometry`).

    Attributes:
        cell_off: (K, 2) int64 map-cell offsets (di, dj) of each bin for a centre anywhere
            in the cell (:func:`sub_cell_offsets`).
        cell_start: (nbins + 1,) int64 their starts per bin.
        sub_off: (L, 2) int64 the offsets each (bin, sub-cell) adds.
        sub_start: (nbins * m * m + 1,) int64 their starts.
        hull: (H, 2) int64 the union of all offsets (the free test).
        core: (C, 2) int64 the offsets every bin's cell test holds (failing it: no bin fits).
        m: Sub-cells per cell side.
        obb: (nbins, S, 4) float64 per bin and sample: cos, sin of the yaw, margin [m],
            1 for a sample in use (0: padding).
        box: (4,) float64 step box: forward centre, lateral centre (of |dy|), forward
            half extent, lateral half extent [m].
        off: (D, 2) int64 cell offsets (di, dj) of every bin, bin by bin.
        off_start: (nbins + 1,) int64 start of each bin's offsets in ``off``.
        all_off: (E, 2) int64 the union of ``off``.
        hold: (D,) int64 the bins whose offsets hold each ``all_off`` row, row by row.
        hold_start: (E + 1,) int64 their starts.
        img: (I,) int64 the bins a footstep placed from a support of each bin can have
            (:func:`turn_images`), bin by bin.
        img_start: (nbins + 1,) int64 their starts.
        res: Cell side [m].
    """

    cell_off: np.ndarray
    cell_start: np.ndarray
    sub_off: np.ndarray
    sub_start: np.ndarray
    hull: np.ndarray
    core: np.ndarray
    m: int
    obb: np.ndarray
    box: np.ndarray
    off: np.ndarray
    off_start: np.ndarray
    all_off: np.ndarray
    hold: np.ndarray
    hold_start: np.ndarray
    img: np.ndarray
    img_start: np.ndarray
    res: float


@lru_cache(maxsize=8)
def _geometry(res: float, half_length: float, half_width: float, r2: tuple[float, ...],
              n_points: int, m: int) -> R2Geometry:
    folder = data_folder("r2_tables")
    if folder is None:
        return _build(res, half_length, half_width, r2, n_points, m)
    key = repr((res, half_length, half_width, r2, n_points, m)).encode()
    path = folder / f"{hashlib.blake2b(key, digest_size=12).hexdigest()}.npz"
    try:
        with np.load(path) as data:
            if bytes(data["key"]) == key:
                values: dict[str, Any] = {name: np.ascontiguousarray(data[name])
                                          for name in R2Geometry._fields}
                values.update(m=int(data["m"]), res=float(data["res"]))
                return R2Geometry(**values)
    except (OSError, KeyError, ValueError):
        pass  # absent or unreadable: built and written again
    geo = _build(res, half_length, half_width, r2, n_points, m)
    tmp = path.with_name(f"{path.stem}.{os.getpid()}.tmp.npz")
    try:
        np.savez(tmp, key=np.frombuffer(key, dtype=np.uint8), **geo._asdict())
        os.replace(tmp, path)  # atomic: a reader sees the whole file or none
    except OSError:
        tmp.unlink(missing_ok=True)
    return geo


def _build(res: float, half_length: float, half_width: float, r2: tuple[float, ...],
           n_points: int, m: int) -> R2Geometry:
    bins = uniform_bins(n_points)
    cell_off, cell_start, sub_off, sub_start = sub_cell_offsets(bins, res, m, half_length,
                                                                half_width)
    obb, box = step_boxes(bins, np.array(r2))
    off, off_start, all_off, hold, hold_start = cell_offsets(obb, box, res)
    img, img_start = turn_images(bins, max(r2[6], r2[7]) + _TOL)
    span = 1 << 20

    def keys_of(rows: np.ndarray) -> np.ndarray:
        return (rows[:, 0] + span // 2) * span + rows[:, 1] + span // 2

    def rows_of(keys: np.ndarray) -> np.ndarray:
        return np.stack([keys // span - span // 2, keys % span - span // 2],
                        axis=1).astype(np.int64)

    hull = rows_of(np.unique(keys_of(np.concatenate([cell_off, sub_off]))))
    core = keys_of(cell_off[cell_start[0]:cell_start[1]])
    for b in range(1, bins.n_bins):
        core = np.intersect1d(core, keys_of(cell_off[cell_start[b]:cell_start[b + 1]]))
    return R2Geometry(cell_off=cell_off, cell_start=cell_start, sub_off=sub_off,
                      sub_start=sub_start, hull=hull, core=farthest_first(rows_of(core)),
                      m=m, obb=obb, box=box, off=off, off_start=off_start, all_off=all_off,
                      hold=hold, hold_start=hold_start, img=img, img_start=img_start,
                      res=float(res))


def r2_geometry(res: float, half_length: float, half_width: float, r2: np.ndarray,
                n_points: int = N_POINTS, m: int = SUB_CELLS) -> R2Geometry:
    """The field's tables for a map resolution, an enlarged sole and the R2 bounds (cached).

    Args:
        res: Cell side [m].
        half_length: Half length of the enlarged footprint [m].
        half_width: Half width of the enlarged footprint [m].
        r2: R2 bounds (dx-, dx+, dy-, dy+, dz-, dz+, dtheta-, dtheta+, ell).
        n_points: Point bins.
        m: Sub-cells per cell side.
    """
    return _geometry(float(res), float(half_length), float(half_width),
                     tuple(float(v) for v in r2), int(n_points), int(m))
