"""Frontier children that can never become a foothold (V_fron, §4.3).

A child of unspecified z puts its parent in V_fron: the robot walks there and looks, so
that the unknown ground under the child gets mapped. Some of that ground can be mapped
(or stay unmapped) only in ways under which the child is still no foothold, and then the
frontier attracts the robot for ever. The free space says so: a cell's *ceiling* (the
lowest free ray over it, :mod:`stairkit.maps.free_space`) is an upper bound of its height.

For one child, let ``u`` be each footprint cell's upper bound (a known cell's height; an
unknown or gap cell's ceiling, ``+inf`` without one; ``-inf`` a hole or off the map). A
z at which the child is a foothold of R1 and R2 (the known-cell rule of
:mod:`stairkit.planner.kernels.known_cells` on any map the camera could still measure)
must satisfy, with z-bar the R1 tolerance and n-bar the known ratio:

* ``z_parent - Delta_z^- <= z <= z_parent + Delta_z^+`` (R2 after the parent's support);
* ``|h - z| <= z-bar`` for every known cell (R1);
* ``u - z >= -z-bar`` for every gap cell and hole (``+inf`` or ``-inf`` in R1's support
  map: a gap cell makes the footprint's z unknown until it is measured, so it must be
  measurable within z-bar of z);
* ``u - z >= -z-bar`` for more than n-bar of all cells (the known share, each within
  z-bar of z: the rest may stay unknown).

:func:`possible_footholds` keeps the children for which such a z exists. Two cases it
removes, measured on ``descend_bridge`` (docs/online.md, "2026-12-25 (online17)"): a child
over a pit beside a 0.45 m terrace, its cells' ceilings 0.1-0.4 m under the terrace (the
rays over the pit to the far floor: no foothold within R2's 0.16 m of its parent), and a
child straddling the terrace's edge, its known cells at 0.45 m and its deep drop cells
(:func:`~stairkit.planner.online.shadow.with_deep_drops`) more than z-bar below
(the shadow of a real step down gives the same: the footprint over the edge is never a
foothold). A child on the unseen lower tread beyond a step down of at most Delta_z^-
keeps its frontier: its cells' ceilings lie above that tread. Cells with no free-space
bound never remove a child.

:func:`possible_footholds` is numpy over the children (a few hundred per invocation);
:func:`foothold_possible_reference` is the same rule for one footprint, written out.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

__all__ = ["FootholdMaps", "foothold_possible_reference", "possible_footholds",
           "upper_bounds"]


def upper_bounds(support: np.ndarray, ceiling: np.ndarray | None) -> np.ndarray:
    """(ny, nx) float32 upper bound of each cell's height [m].

    Args:
        support: R1's support map (NaN unknown, ``+inf`` gap, ``-inf`` hole or edge) [m].
        ceiling: Free-space upper bounds (``inf``: none), or None (no bound anywhere) [m].

    Returns:
        The known heights; an unknown or gap cell's ceiling (``+inf`` without one);
        ``-inf`` for holes and edge cells.
    """
    support = np.asarray(support, dtype=np.float32)
    open_cells = np.isnan(support) | np.isposinf(support)
    bound = (np.full(support.shape, np.inf, dtype=np.float32) if ceiling is None
             else np.asarray(ceiling, dtype=np.float32))
    return np.where(open_cells, bound, support).astype(np.float32)


def possible_footholds(cells: np.ndarray, parent_z: np.ndarray, support: np.ndarray,
                       bounds: np.ndarray, r2_dz: tuple[float, float], z_bar: float,
                       n_bar: float) -> np.ndarray:
    """(k,) whether each child's footprint can still be a foothold (module docstring).

    Args:
        cells: (k, P) flat indices of each child's footprint samples (-1: off the map).
        parent_z: (k,) z of each child's parent support [m].
        support: (ny, nx) R1's support map (NaN unknown, ``+inf`` gap, ``-inf`` hole) [m].
        bounds: (ny, nx) :func:`upper_bounds` of the same map [m].
        r2_dz: R2's (Delta_z^-, Delta_z^+), both positive [m].
        z_bar: R1 tolerance [m].
        n_bar: Known ratio: more than this share of the cells must be known.
    """
    cells = np.asarray(cells, dtype=np.int64)
    k, p = cells.shape if cells.ndim == 2 else (0, 0)
    if k == 0 or p == 0:
        return np.ones(k, dtype=bool)
    inside = cells >= 0
    flat = np.where(inside, cells, 0)
    value = np.where(inside, np.asarray(support, dtype=np.float32).reshape(-1)[flat], -np.inf)
    upper = np.where(inside, np.asarray(bounds, dtype=np.float32).reshape(-1)[flat], -np.inf)
    upper = upper.astype(np.float64)
    known = np.isfinite(value)
    strict = np.isinf(value)  # gap cells, holes, edges and cells off the map
    parent = np.asarray(parent_z, dtype=np.float64).reshape(-1)
    high = parent + float(r2_dz[1])
    low = parent - float(r2_dz[0])
    high = np.minimum(high, np.where(known, value, np.inf).min(axis=1) + z_bar)
    low = np.maximum(low, np.where(known, value, -np.inf).max(axis=1) - z_bar)
    high = np.minimum(high, np.where(strict, upper, np.inf).min(axis=1) + z_bar)
    # More than n-bar of the cells known within z-bar of z: the count-th largest bound.
    count = min(p, int(math.floor(n_bar * p)) + 1)
    kth = -np.partition(-upper, count - 1, axis=1)[:, count - 1]
    high = np.minimum(high, kth + z_bar)
    return low <= high


class FootholdMaps(NamedTuple):
    """One invocation's maps and numbers for :func:`possible_footholds`.

    Attributes:
        support: (ny, nx) R1's support map (NaN unknown, ``+inf`` gap, ``-inf`` hole) [m].
        bounds: (ny, nx) :func:`upper_bounds` of it [m].
        r2_dz: R2's (Delta_z^-, Delta_z^+) [m].
        z_bar: R1 tolerance [m].
        n_bar: Known ratio.
    """

    support: np.ndarray
    bounds: np.ndarray
    r2_dz: tuple[float, float]
    z_bar: float
    n_bar: float

    @classmethod
    def build(cls, support: np.ndarray, ceiling: np.ndarray | None,
              r2_dz: tuple[float, float], z_bar: float, n_bar: float) -> FootholdMaps:
        """The maps of ``support`` and its free-space ``ceiling`` (None: no bound)."""
        support = np.asarray(support, dtype=np.float32)
        return cls(support, upper_bounds(support, ceiling), (float(r2_dz[0]), float(r2_dz[1])),
                   float(z_bar), float(n_bar))

    def possible(self, cells: np.ndarray, parent_z: np.ndarray) -> np.ndarray:
        """:func:`possible_footholds` of footprint ``cells`` with parents at ``parent_z``."""
        return possible_footholds(cells, parent_z, self.support, self.bounds, self.r2_dz,
                                  self.z_bar, self.n_bar)


def foothold_possible_reference(values: np.ndarray, upper: np.ndarray, parent_z: float,
                                r2_dz: tuple[float, float], z_bar: float,
                                n_bar: float) -> bool:
    """Readable twin of :func:`possible_footholds` for one footprint.

    Args:
        values: (P,) the footprint cells in R1's support map (NaN unknown, ``±inf``) [m].
        upper: (P,) their upper bounds (:func:`upper_bounds`) [m].
        parent_z: z of the child's parent support [m].
        r2_dz: R2's (Delta_z^-, Delta_z^+) [m].
        z_bar: R1 tolerance [m].
        n_bar: Known ratio.
    """
    values = np.asarray(values, dtype=np.float64)
    upper = np.asarray(upper, dtype=np.float64)
    known = values[np.isfinite(values)]
    low, high = parent_z - r2_dz[0], parent_z + r2_dz[1]
    if known.size:
        low, high = max(low, float(known.max()) - z_bar), min(high, float(known.min()) + z_bar)
    for z_cell, u in zip(values, upper):
        if math.isinf(z_cell):
            high = min(high, float(u) + z_bar)
    # Try the highest candidate z: every rule bounds z from above except R2's floor and
    # the known cells' (both in ``low``); the share rule is monotone in z.
    if low > high:
        return False
    needed = math.floor(n_bar * len(values)) + 1
    reachable = int(np.count_nonzero(upper - low >= -z_bar))
    return reachable >= min(needed, len(values))
