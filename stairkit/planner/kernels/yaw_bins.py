"""Yaw bins of the stance field: the headings the catalogue reaches, and the arcs between.

A plan's support yaws are the start yaw plus sums of catalogue turns. The bins are
*points*, the distinct yaws (wrapped, merged within :data:`TOL`) reached from a
reference yaw by at most :data:`MAX_POINTS` of the shortest sums of turns (breadth
first over the distinct turns), and the open *gaps* between consecutive points, which
hold every other yaw. Point ``i`` (in increasing wrapped yaw) is bin ``2 i``, the gap after
it bin ``2 i + 1``. A turn sends a point onto one bin (the bin of its turned yaw), and a
gap onto every bin its turned arc meets (:func:`arc_image`), so every yaw of a bin lands in
one of its images: the stance field stays a lower bound. For the robot's catalogue (turns
0 and +-0.4 rad) the points are the yaws of up to 16 turns either way, more than a
full turn, and a plan that turns less than that counts its turns exactly.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from stairkit.planner.kernels.grid_cells import wrap_angle
from stairkit.planner.kernels.jit import entry_kernel

__all__ = ["TOL", "MAX_POINTS", "YawBins", "yaw_bins", "bin_arc", "bin_of",
           "bin_of_reference", "arc_image", "image_table"]

#: Yaws closer than this are one point [rad] (float rounding of sums of turns).
TOL = 1e-9
#: Most point bins.
MAX_POINTS = 33
_TWO_PI = 2.0 * math.pi


class YawBins(NamedTuple):
    """The bins of one problem.

    Attributes:
        points: (n,) sorted wrapped yaws of the point bins [rad], in [-pi, pi).
        n_bins: Number of bins, ``2 n``.
    """

    points: np.ndarray
    n_bins: int


def yaw_bins(turns: np.ndarray, ref: float) -> YawBins:
    """Bins for a catalogue with yaw changes ``turns`` [rad] from reference yaw ``ref``."""
    distinct = sorted({round(float(t), 12) for t in turns})
    found = [float(wrap_angle(ref))]
    frontier = list(found)
    while frontier and len(found) < MAX_POINTS:
        nxt = []
        for y in frontier:
            for t in distinct:
                z = float(wrap_angle(y + t))
                if all(abs(wrap_angle(z - p)) > TOL for p in found) and len(found) < MAX_POINTS:
                    found.append(z)
                    nxt.append(z)
        frontier = nxt
    points = np.array(sorted(found), dtype=np.float64)
    return YawBins(points=points, n_bins=2 * len(points))


def bin_arc(bins: YawBins, b: int) -> tuple[float, float]:
    """Arc of bin ``b``: (start, length) [rad]; a point has length 0."""
    n = bins.points.shape[0]
    i = b // 2
    if b % 2 == 0:
        return float(bins.points[i]), 0.0
    nxt = float(bins.points[(i + 1) % n])
    length = (nxt - float(bins.points[i])) % _TWO_PI
    return float(bins.points[i]), length if n > 1 else _TWO_PI


@entry_kernel
def bin_of(points: np.ndarray, yaw: float) -> int:
    """Bin index of a yaw [rad] (see the module docstring)."""
    n = points.shape[0]
    y = wrap_angle(yaw)
    i = np.searchsorted(points, y)  # points[i - 1] < y <= points[i]
    lo = (i - 1) % n
    hi = i % n
    if abs(wrap_angle(y - points[hi])) <= TOL:
        return 2 * hi
    if abs(wrap_angle(y - points[lo])) <= TOL:
        return 2 * lo
    return 2 * lo + 1


def bin_of_reference(bins: YawBins, yaw: float) -> int:
    """Python twin of :func:`bin_of`: the nearest point within TOL, else the gap holding it."""
    y = (yaw + math.pi) % _TWO_PI - math.pi
    near = [i for i, p in enumerate(bins.points)
            if abs((y - p + math.pi) % _TWO_PI - math.pi) <= TOL]
    if near:
        return 2 * near[0]
    n = len(bins.points)
    for i in range(n):
        start, length = bin_arc(bins, 2 * i + 1)
        if (y - start) % _TWO_PI < length:
            return 2 * i + 1
    raise AssertionError("the gaps cover the circle")


def arc_image(bins: YawBins, b: int, turn: float) -> list[int]:
    """Bins met by bin ``b`` turned by ``turn`` [rad]: every yaw of it lands in one of them."""
    start, length = bin_arc(bins, b)
    if length == 0.0:
        return [int(bin_of(bins.points, start + turn))]
    a = start + turn
    out = []
    for j in range(bins.n_bins):
        s, ln = bin_arc(bins, j)
        if ln == 0.0:  # a point strictly inside the open arc
            if TOL < (s - a) % _TWO_PI < length - TOL:
                out.append(j)
        elif ((s - a) % _TWO_PI < length - TOL) or ((a - s) % _TWO_PI < ln - TOL):
            out.append(j)
    return out


def image_table(bins: YawBins, turns: np.ndarray) -> np.ndarray:
    """(n_bins, n, m) int64: :func:`arc_image` of every bin and turn, padded with -1."""
    distinct, which = np.unique(np.asarray(turns, dtype=np.float64), return_inverse=True)
    images = [[arc_image(bins, b, float(t)) for t in distinct] for b in range(bins.n_bins)]
    m = max(len(i) for row in images for i in row)
    out = np.full((bins.n_bins, len(distinct), m), -1, dtype=np.int64)
    for b, row in enumerate(images):
        for j, image in enumerate(row):
            out[b, j, :len(image)] = image
    return out[:, which.reshape(-1)]
