"""Kalman-style fusion of per-cell height measurements (paper §4.2, elevation mapping).

Each cell of the on-line map holds a height estimate ``h`` [m] and its variance ``P``
[m^2] (``inf``: unknown). One depth image gives, for some cells, a measurement ``z`` with
variance ``R`` (from the camera's range-dependent noise model). :func:`fuse_cells` applies,
cell by cell, the rule of elevation mapping for legged robots (Fankhauser et al. 2014):

* the cell is unknown, or was a hole: ``h = z``, ``P = R``;
* the measurement agrees with the estimate (Mahalanobis distance
  ``|z - h| / sqrt(P + R) <= gate``): the scalar Kalman update
  ``K = P / (P + R)``, ``h += K (z - h)``, ``P = (1 - K) P + q`` (``q``: a small process
  noise, so a cell never becomes certain beyond what the terrain can change by);
* the measurement is *higher* than the gate: something now stands there (an obstacle
  appeared or moved in); the cell is reset to the measurement (``h = z``, ``P = R``): a
  conservative choice, an obstacle is mapped at its first sight;
* the measurement is *lower* than the gate: an outlier (an occluded edge, a foot of an
  obstacle seen past its top); the cell keeps its estimate, and only after
  ``outlier_count`` lower outliers in a row (evidence that the surface went away) is it
  reset to the measurement. Free-space carving (:mod:`~stairkit.maps.free_space`)
  forgets removed surfaces faster where rays pass below them.

:func:`fuse_cells_reference` is the readable numpy twin (same results, tested).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["fuse_cells", "fuse_cells_reference"]


@njit(cache=True, nogil=True)
def fuse_cells(heights: np.ndarray, variance: np.ndarray, misses: np.ndarray,
               cells: np.ndarray, z: np.ndarray, r: np.ndarray, gate: float, q: float,
               outlier_count: int) -> int:
    """Fuse measurements ``z`` (variance ``r``) into the flat cells ``cells`` (in place).

    Args:
        heights: Flat float32 estimates [m] (NaN unknown, -inf hole).
        variance: Flat float32 variances [m^2] (``inf`` unknown).
        misses: Flat int32 lower-outlier counters.
        cells: (K,) int64 flat cell indices, each at most once.
        z: (K,) measured heights [m].
        r: (K,) measurement variances [m^2].
        gate: Mahalanobis gate (number of standard deviations).
        q: Process variance added at each update [m^2].
        outlier_count: Lower outliers in a row that replace the estimate.

    Returns:
        The number of measurements rejected as outliers (estimate kept).
    """
    rejected = 0
    for k in range(cells.shape[0]):
        c = cells[k]
        h = heights[c]
        p = variance[c]
        if not math.isfinite(h) or not math.isfinite(p):
            heights[c] = z[k]
            variance[c] = r[k]
            misses[c] = 0
            continue
        s = p + r[k]
        d = z[k] - h
        if d * d <= gate * gate * s:
            gain = p / s
            heights[c] = h + gain * d
            variance[c] = (1.0 - gain) * p + q
            misses[c] = 0
        elif d > 0.0 or misses[c] + 1 >= outlier_count:
            heights[c] = z[k]
            variance[c] = r[k]
            misses[c] = 0
        else:
            misses[c] += 1
            rejected += 1
    return rejected


def fuse_cells_reference(heights: np.ndarray, variance: np.ndarray, misses: np.ndarray,
                         cells: np.ndarray, z: np.ndarray, r: np.ndarray, gate: float,
                         q: float, outlier_count: int) -> int:
    """Numpy twin of :func:`fuse_cells`: the four cases as masks over all cells at once."""
    h = heights[cells].astype(np.float64)
    p = variance[cells].astype(np.float64)
    z = np.asarray(z, dtype=np.float64)
    r = np.asarray(r, dtype=np.float64)
    fresh = ~np.isfinite(h) | ~np.isfinite(p)
    with np.errstate(invalid="ignore"):
        s = p + r
        d = z - h
        agree = ~fresh & (d * d <= gate * gate * s)
    higher = ~fresh & ~agree & (d > 0.0)
    lower = ~fresh & ~agree & ~higher
    replaced_low = lower & (misses[cells] + 1 >= outlier_count)
    reset = fresh | higher | replaced_low
    with np.errstate(invalid="ignore"):
        gain = np.where(agree, p / np.where(agree, s, 1.0), 0.0)
        new_h = np.where(reset, z, np.where(agree, h + gain * d, h))
        new_p = np.where(reset, r, np.where(agree, (1.0 - gain) * p + q, p))
    kept = lower & ~replaced_low
    heights[cells] = new_h.astype(heights.dtype)
    variance[cells] = new_p.astype(variance.dtype)
    misses[cells] = np.where(kept, misses[cells] + 1, 0)
    return int(kept.sum())
