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

It also holds the **swing-free supports** (planner16): a support expanded from some
stance without any step rejected by its swing has every successor any other swing foot
could give it (R1, R2, the body and the bound do not depend on the swing foot; the
successors' keys hold the support, not the swing): a later stance of that support with as
many steps or more is dominated and the A* skips it
(:func:`~stairkit.planner.offline.optimal_dense_kernel.dense_best_first`). Open addressing
over the same support key, at most half full (a support not recorded is only not pruned).

With lazy edges (the body and the swing tested when a stance is popped) no expansion knows
whether its steps' swings hold, so the same table **defers** instead (:func:`defer_stance`,
planner19): a stance popped whose support was already expanded by another stance with as
few steps or fewer waits in the support's list; when a swing from that support fails
(:func:`wake_support`) the support is marked unsafe and its waiting stances go back to the
queue. Exact: until then, every successor a waiting stance could have is stored (pending)
with as few steps by the expanded stance (the body, R1, R2 and the bound do not depend on
the swing foot), and it is only the failure of such a step's swing that can leave one of
them unreached, at which point the stances that could supply it are expanded. Since
planner21 a stance is deferred as soon as that holds (:func:`defer_dominated`): when it is
stored, or when popped before its own step's body and swing are tested (a stance whose
step fails would only have been dropped; woken, it is tested when popped again).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from stairkit.planner.kernels.grid_cells import height_at_point, wrap_angle
from stairkit.planner.kernels.params import Terrain

__all__ = ["CACHE_SLOTS", "FREE_SLOTS", "SuccessorCache", "allocate_cache", "support_row",
           "store_landing", "stored_landing", "support_key", "free_steps", "record_free",
           "defer_dominated", "defer_step", "next_deferred", "defer_stance", "wake_support",
           "UNKNOWN", "LANDS", "REJECTED", "UNSAFE", "H_UNKNOWN"]

#: Supports held at once (about 13 bytes per step each: 20 MB for 95 steps).
CACHE_SLOTS = 1 << 14
#: Slots of the swing-free table (it records at most half as many supports; 12 bytes each).
FREE_SLOTS = 1 << 21
#: Entry states.
UNKNOWN, LANDS, REJECTED = 0, 1, 2
#: ``hval`` of a step whose bound is not known yet.
H_UNKNOWN = -2
#: ``free_head`` of a support a swing from which has failed: nothing is deferred on it.
UNSAFE = -2


class SuccessorCache(NamedTuple):
    """Landings per (support slot, step).

    Attributes:
        keys: (slots,) packed grid key of the support held plus one (0: empty).
        status: (slots, steps) int8 :data:`UNKNOWN`, :data:`LANDS` or :data:`REJECTED`.
        grid: (slots, steps, 3) int32 the landing's grid x, y and yaw indices.
        hval: (slots, steps) int16 the bound of the stance a step stores (its support the
            step's snapped landing, its swing the support: a function of the support and
            the step alone), :data:`H_UNKNOWN` until computed, -1: the goal unreachable
            (planner20; read only where the landing is the snapped step itself).
        quantum: (2,) the lattice's position and yaw quanta [m, rad].
        free_keys: (free slots,) support key plus one of each swing-free support (0: empty).
        free_g: (free slots,) the fewest steps at which it was expanded swing-free.
        free_count: (1,) supports recorded.
        free_state: (free slots,) the stance that recorded it (lazy: the one expanded).
        free_head: (free slots,) the first stance deferred on it (-1: none, or
            :data:`UNSAFE`).
        link: (capacity,) the next stance deferred on the same support (-1: the last).
            A list entry is a stance (>= 0) or a deferred step (:func:`defer_step`: entry
            ``j`` as ``-3 - j``; :func:`next_deferred` walks both).
        step_parent: (deferred,) the stance whose expansion gave deferred step ``j``.
        step_grid: (deferred, 3) int32 its landing's grid x, y and yaw indices.
        step_link: (deferred,) the next entry of the same support's list.
        step_count: (1,) deferred steps stored.
    """

    keys: np.ndarray
    status: np.ndarray
    grid: np.ndarray
    hval: np.ndarray
    quantum: np.ndarray
    free_keys: np.ndarray
    free_g: np.ndarray
    free_count: np.ndarray
    free_state: np.ndarray
    free_head: np.ndarray
    link: np.ndarray
    step_parent: np.ndarray
    step_grid: np.ndarray
    step_link: np.ndarray
    step_count: np.ndarray


def allocate_cache(steps: int, pos_quantum: float, yaw_quantum: float,
                   slots: int = CACHE_SLOTS, free_slots: int = FREE_SLOTS,
                   capacity: int = 1, deferred: int = 0) -> SuccessorCache:
    """An empty cache for ``steps`` steps per support (``slots``, ``free_slots``: powers of two).

    ``capacity``: the search's states (the lazy search's deferred lists link them);
    ``deferred``: the deferred steps it can hold (:func:`defer_step`, 20 bytes each).
    """
    return SuccessorCache(keys=np.zeros(slots, np.int64),
                          status=np.zeros((slots, steps), np.int8),
                          grid=np.zeros((slots, steps, 3), np.int32),
                          hval=np.full((slots, steps), H_UNKNOWN, np.int16),
                          quantum=np.array([pos_quantum, yaw_quantum]),
                          free_keys=np.zeros(free_slots, np.int64),
                          free_g=np.zeros(free_slots, np.int32),
                          free_count=np.zeros(1, np.int64),
                          free_state=np.zeros(free_slots, np.int32),
                          free_head=np.full(free_slots, -1, np.int32),
                          link=np.full(max(int(capacity), 1), -1, np.int32),
                          step_parent=np.zeros(deferred, np.int32),
                          step_grid=np.zeros((deferred, 3), np.int32),
                          step_link=np.zeros(deferred, np.int32),
                          step_count=np.zeros(1, np.int64))


@njit(cache=True)
def support_key(cache: SuccessorCache, sv: np.ndarray, foot: int) -> np.int64:
    """Packed grid key of support footstep ``sv`` of ``foot``."""
    q, qa = cache.quantum[0], cache.quantum[1]
    return (((np.int64(round(sv[0] / q)) + (1 << 20)) << 22
             | (np.int64(round(sv[1] / q)) + (1 << 20))) << 8
            | (np.int64(round(wrap_angle(sv[3]) / qa)) + 64)) << 1 | np.int64(foot)


@njit(cache=True)
def _free_slot(cache: SuccessorCache, key: np.int64) -> int:
    mask = np.int64(cache.free_keys.shape[0] - 1)
    h = key * np.int64(-7046029254386353131)
    h ^= h >> np.int64(29)
    i = h & mask
    while cache.free_keys[i] != 0 and cache.free_keys[i] != key + 1:
        i = (i + np.int64(1)) & mask
    return int(i)


@njit(cache=True)
def free_steps(cache: SuccessorCache, sv: np.ndarray, foot: int) -> int:
    """Fewest steps at which support ``sv`` of ``foot`` was expanded swing-free; -1: never."""
    i = _free_slot(cache, support_key(cache, sv, foot))
    return int(cache.free_g[i]) if cache.free_keys[i] != 0 else -1


@njit(cache=True)
def record_free(cache: SuccessorCache, sv: np.ndarray, foot: int, g: int) -> None:
    """Record that support ``sv`` of ``foot`` was expanded at ``g`` steps, no swing rejected.

    A new support is recorded only while the table is less than half full.
    """
    key = support_key(cache, sv, foot)
    i = _free_slot(cache, key)
    if cache.free_keys[i] != 0:
        cache.free_g[i] = min(cache.free_g[i], g)
    elif 2 * (cache.free_count[0] + 1) <= cache.free_keys.shape[0]:
        cache.free_keys[i] = key + 1
        cache.free_g[i] = g
        cache.free_count[0] += 1


@njit(cache=True)
def defer_dominated(cache: SuccessorCache, sv: np.ndarray, foot: int, g: int, v: int) -> bool:
    """Defer stance ``v`` (support ``sv`` of ``foot``, ``g`` steps) if it is dominated.

    True (``v`` joins the support's list) when another stance of that support was
    expanded with at most ``g`` steps and the support is not unsafe; nothing is recorded
    otherwise. Whether ``v``'s own step holds (body, swing) does not matter (planner21):
    until it is woken, a deferred stance's successors are stored by the expanded one; when
    woken it is queued again and its step tested when popped.
    """
    i = _free_slot(cache, support_key(cache, sv, foot))
    if (cache.free_keys[i] != 0 and cache.free_head[i] != UNSAFE and cache.free_state[i] != v
            and cache.free_g[i] <= g):
        cache.link[v] = cache.free_head[i]
        cache.free_head[i] = v
        return True
    return False


@njit(cache=True)
def defer_step(cache: SuccessorCache, sv: np.ndarray, foot: int, g: int, parent: int) -> bool:
    """Defer the step to support ``sv`` of ``foot`` (``g`` steps) without storing a stance.

    As :func:`defer_dominated` for a stance not stored yet (planner21): when another
    stance expanded that support with at most ``g`` steps and it is not unsafe, only the
    stance ``parent`` the step was taken from and the landing's grid indices are kept (20
    bytes, against about 110 for a stored stance and its queue entry); the stance is made
    when the support is woken. False (nothing kept) otherwise or when the table is full.
    """
    i = _free_slot(cache, support_key(cache, sv, foot))
    j = cache.step_count[0]
    if (cache.free_keys[i] == 0 or cache.free_head[i] == UNSAFE or cache.free_g[i] > g
            or j >= cache.step_parent.shape[0]):
        return False
    q, qa = cache.quantum[0], cache.quantum[1]
    cache.step_parent[j] = parent
    cache.step_grid[j, 0] = round(sv[0] / q)
    cache.step_grid[j, 1] = round(sv[1] / q)
    cache.step_grid[j, 2] = round(wrap_angle(sv[3]) / qa)
    cache.step_link[j] = cache.free_head[i]
    cache.free_head[i] = -3 - j
    cache.step_count[0] = j + 1
    return True


@njit(cache=True)
def next_deferred(cache: SuccessorCache, u: int) -> int:
    """The entry after ``u`` in its support's deferred list (-1: none)."""
    return int(cache.link[u]) if u >= 0 else int(cache.step_link[-3 - u])


@njit(cache=True)
def defer_stance(cache: SuccessorCache, sv: np.ndarray, foot: int, g: int, v: int) -> bool:
    """Lazy dominance: is stance ``v`` (support ``sv`` of ``foot``, ``g`` steps) deferred?

    True as :func:`defer_dominated`; else ``v`` is recorded as the support's expanded
    stance if it is the first or has fewer steps.
    """
    if defer_dominated(cache, sv, foot, g, v):
        return True
    key = support_key(cache, sv, foot)
    i = _free_slot(cache, key)
    if cache.free_keys[i] != 0:
        if cache.free_head[i] == UNSAFE:
            return False
        if g < cache.free_g[i]:
            cache.free_g[i] = g
            cache.free_state[i] = v
        return False
    if 2 * (cache.free_count[0] + 1) <= cache.free_keys.shape[0]:
        cache.free_keys[i] = key + 1
        cache.free_g[i] = g
        cache.free_state[i] = v
        cache.free_head[i] = -1
        cache.free_count[0] += 1
    return False


@njit(cache=True)
def wake_support(cache: SuccessorCache, sv: np.ndarray, foot: int) -> int:
    """Mark support ``sv`` of ``foot`` unsafe; its first deferred entry, or -1.

    The list goes on by :func:`next_deferred`.
    """
    i = _free_slot(cache, support_key(cache, sv, foot))
    if cache.free_keys[i] == 0:
        return -1
    head = cache.free_head[i]
    cache.free_head[i] = UNSAFE
    return int(head) if head != UNSAFE else -1


@njit(cache=True)
def support_row(cache: SuccessorCache, sv: np.ndarray, foot: int) -> int:
    """The slot of support ``sv`` of ``foot`` (emptied if it held another support)."""
    key = support_key(cache, sv, foot)
    h = key * np.int64(-7046029254386353131)
    h ^= h >> np.int64(29)
    row = int(h & np.int64(cache.keys.shape[0] - 1))
    if cache.keys[row] != key + 1:
        cache.keys[row] = key + 1
        cache.status[row, :] = UNKNOWN
        cache.hval[row, :] = H_UNKNOWN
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
