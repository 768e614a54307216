"""Per-support cache of the dense lattice's landings (R1 and the footstep adjustment).

The stances of one support footstep differ only in the swing foot, and
:func:`~stairkit.planner.offline.optimal_dense_kernel.dense_successor` (the snapped
landing, R1 there, else the adjustment and R1 again) is a function of the support, its
foot and the step alone. The dense A* expands a support once per swing that reached it
(3 times on average at 8 000 expansions of corridor_yaw); this cache keeps, per support,
each step's landing (its grid indices) or its rejection, so the repeated R1 tests are
skipped. Direct-mapped by the support's grid key: a slot holding another support is
overwritten (the key is checked), so results are those of the uncached search, bit for
bit. The root (off the grid in general) is not cached.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from stairkit.planner.kernels.grid_cells import height_at_point, wrap_angle
from stairkit.planner.kernels.params import Terrain

__all__ = ["CACHE_SLOTS", "SuccessorCache", "allocate_cache", "support_row", "store_landing",
           "stored_landing", "UNKNOWN", "LANDS", "REJECTED"]

#: Supports held at once (about 13 bytes per step each: 20 MB for 95 steps).
CACHE_SLOTS = 1 << 14
#: Entry states.
UNKNOWN, LANDS, REJECTED = 0, 1, 2


class SuccessorCache(NamedTuple):
    """Landings per (support slot, step).

    Attributes:
        keys: (slots,) packed grid key of the support held plus one (0: empty).
        status: (slots, steps) int8 :data:`UNKNOWN`, :data:`LANDS` or :data:`REJECTED`.
        grid: (slots, steps, 3) int32 the landing's grid x, y and yaw indices.
        quantum: (2,) the lattice's position and yaw quanta [m, rad].
    """

    keys: np.ndarray
    status: np.ndarray
    grid: np.ndarray
    quantum: np.ndarray


def allocate_cache(steps: int, pos_quantum: float, yaw_quantum: float,
                   slots: int = CACHE_SLOTS) -> SuccessorCache:
    """An empty cache for ``steps`` steps per support (``slots`` a power of two)."""
    return SuccessorCache(keys=np.zeros(slots, np.int64),
                          status=np.zeros((slots, steps), np.int8),
                          grid=np.zeros((slots, steps, 3), np.int32),
                          quantum=np.array([pos_quantum, yaw_quantum]))


@njit(cache=True)
def support_row(cache: SuccessorCache, sv: np.ndarray, foot: int) -> int:
    """The slot of support ``sv`` of ``foot`` (emptied if it held another support)."""
    q, qa = cache.quantum[0], cache.quantum[1]
    key = (((np.int64(round(sv[0] / q)) + (1 << 20)) << 22
            | (np.int64(round(sv[1] / q)) + (1 << 20))) << 8
           | (np.int64(round(wrap_angle(sv[3]) / qa)) + 64)) << 1 | np.int64(foot)
    h = key * np.int64(-7046029254386353131)
    h ^= h >> np.int64(29)
    row = int(h & np.int64(cache.keys.shape[0] - 1))
    if cache.keys[row] != key + 1:
        cache.keys[row] = key + 1
        cache.status[row, :] = UNKNOWN
    return row


@njit(cache=True)
def store_landing(cache: SuccessorCache, row: int, k: int, ok: bool, x: float, y: float,
                  yaw: float) -> None:
    """Keep the landing (x, y, yaw) on the grid of step ``k`` in ``row``, or its rejection."""
    if not ok:
        cache.status[row, k] = REJECTED
        return
    q, qa = cache.quantum[0], cache.quantum[1]
    cache.status[row, k] = LANDS
    cache.grid[row, k, 0] = round(x / q)
    cache.grid[row, k, 1] = round(y / q)
    cache.grid[row, k, 2] = round(yaw / qa)


@njit(cache=True)
def stored_landing(cache: SuccessorCache, row: int, k: int, terrain: Terrain
                   ) -> tuple[bool, float, float, float, float]:
    """The landing of step ``k`` held in ``row`` as (ok, x, y, z, yaw) (its status known).

    The grid indices times the quanta give the snapped pose bit for bit (the lattice's
    ``snap_pose`` multiplies the same integers), z the map's height there as it does.
    """
    if cache.status[row, k] == REJECTED:
        return False, math.nan, math.nan, -np.inf, math.nan
    q, qa = cache.quantum[0], cache.quantum[1]
    x = cache.grid[row, k, 0] * q
    y = cache.grid[row, k, 1] * q
    yaw = cache.grid[row, k, 2] * qa
    return True, x, y, height_at_point(terrain.heights, terrain.x0, terrain.y0, terrain.res,
                                       x, y), yaw
