"""The state of a stance search: its arrays, the stance keys, the hash table and the heap.

:func:`~stairkit.planner.offline.stance_search.stance_search` keeps every bit of its state
in one :class:`StanceArrays` (resumable in chunks); this module allocates it, packs the
stance keys it merges states on (support foot, x and y to :data:`POS_QUANTUM`, yaw to
:data:`YAW_QUANTUM`), finds a key's slot in the open-addressing table, keeps the binary
heap, grows the arrays when a search stops full (:func:`grow_stances`) and reads the plan
of a search that found one (:func:`search_chain`).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from stairkit.planner.kernels.grid_cells import wrap_angle

__all__ = ["POS_QUANTUM", "YAW_QUANTUM", "S_STATES", "S_HEAP", "S_EXPANSIONS", "S_FOUND",
           "S_STATUS", "S_REJECT", "RUNNING", "FOUND", "EXHAUSTED", "FULL", "StanceArrays",
           "allocate_stances", "new_stance_arrays", "grow_stances", "stance_key", "key_slot",
           "heap_push", "heap_pop", "search_chain"]

#: Stances whose support footsteps agree to this in x and y are one state [m].
POS_QUANTUM = 0.02
#: ... and to this in yaw [rad].
YAW_QUANTUM = 0.1
# Entries of StanceArrays.counts.
S_STATES, S_HEAP, S_EXPANSIONS, S_FOUND, S_STATUS = 0, 1, 2, 3, 4
S_REJECT = 5  # four entries: candidates rejected by R1, R2, the body cylinder, the swing
RUNNING, FOUND, EXHAUSTED, FULL = 0, 1, 2, 3


class StanceArrays(NamedTuple):
    """Every array of one search (capacity ``n`` states, ``2^b`` hash slots).

    Attributes:
        sup: (n, 4) support footstep (x, y, z, yaw) of each state [m, rad].
        foot: (n,) its foot (0 left, 1 right).
        parent: (n,) parent state (-1: the root, state 0).
        g: (n,) steps from the root.
        apex: (n,) swing apex of the step that placed it [m].
        heap_key: (n,) priorities of the queue (a binary heap).
        heap_state: (n,) their states.
        keys: (2^b,) packed stance keys plus one (0: empty slot).
        slot_state: (2^b,) the state holding each key.
        start_swing: (4,) the root's swing footstep.
        counts: (9,) int64, see the ``S_*`` indices.
    """

    sup: np.ndarray
    foot: np.ndarray
    parent: np.ndarray
    g: np.ndarray
    apex: np.ndarray
    heap_key: np.ndarray
    heap_state: np.ndarray
    keys: np.ndarray
    slot_state: np.ndarray
    start_swing: np.ndarray
    counts: np.ndarray


def allocate_stances(capacity: int, start_swing: np.ndarray, start_support: np.ndarray,
                     support_foot: int) -> StanceArrays:
    """Arrays for ``capacity`` states, the root (state 0) stored and queued."""
    sup = np.asarray(start_support, dtype=np.float64)
    return new_stance_arrays(capacity, start_swing, sup, support_foot,
                             stance_key(sup[0], sup[1], sup[3], support_foot),
                             slots_per_state=4, n_counts=S_REJECT + 4)


def new_stance_arrays(capacity: int, start_swing: np.ndarray, start_support: np.ndarray,
                      support_foot: int, root_key: np.int64, slots_per_state: int,
                      n_counts: int) -> StanceArrays:
    """Arrays for ``capacity`` states, the root (state 0) stored under ``root_key``, queued.

    Args:
        capacity: States the arrays hold (at least 2).
        start_swing: Initial swing footstep (x, y, z, yaw).
        start_support: Initial support footstep (x, y, z, yaw), the root's.
        support_foot: Foot of the initial support (0 left, 1 right).
        root_key: The root's key in the search's own packing.
        slots_per_state: Hash slots per state (rounded up to a power of two).
        n_counts: Length of ``counts`` (the search's own counters after the shared ones).
    """
    capacity = max(int(capacity), 2)
    slots = 1 << max(int(slots_per_state * capacity - 1).bit_length(), 4)
    arrays = StanceArrays(
        sup=np.zeros((capacity, 4)), foot=np.zeros(capacity, np.int8),
        parent=np.full(capacity, -1, np.int32), g=np.zeros(capacity, np.int32),
        apex=np.zeros(capacity), heap_key=np.zeros(capacity),
        heap_state=np.zeros(capacity, np.int32), keys=np.zeros(slots, np.int64),
        slot_state=np.zeros(slots, np.int32),
        start_swing=np.asarray(start_swing, dtype=np.float64).copy(),
        counts=np.zeros(n_counts, np.int64))
    arrays.sup[0] = np.asarray(start_support, dtype=np.float64)
    arrays.foot[0] = support_foot
    arrays.keys[key_slot(arrays.keys, root_key)] = root_key + 1
    arrays.counts[S_STATES] = 1
    arrays.counts[S_HEAP] = 1
    return arrays


@njit(cache=True)
def stance_key(x: float, y: float, yaw: float, foot: int | np.int64) -> np.int64:
    """Packed key: 20 bits each of quantized x and y, 10 of yaw, the foot."""
    qx = np.int64(round(x / POS_QUANTUM)) + (1 << 19)
    qy = np.int64(round(y / POS_QUANTUM)) + (1 << 19)
    qa = np.int64(round(wrap_angle(yaw) / YAW_QUANTUM)) + (1 << 9)
    return ((((qx << 20) | qy) << 10 | qa) << 1) | np.int64(foot)


@njit(cache=True)
def key_slot(keys: np.ndarray, key: np.int64) -> np.int64:
    """Slot of ``key`` in the open-addressing table ``keys``: where it is, or the empty one."""
    mask = np.int64(keys.shape[0] - 1)
    h = key * np.int64(-7046029254386353131)  # the golden-ratio multiplier, wrapping
    h ^= h >> np.int64(32)
    i = h & mask
    while keys[i] != 0 and keys[i] != key + 1:
        i = (i + np.int64(1)) & mask
    return i


@njit(cache=True)
def heap_push(arr: StanceArrays, key: float, state: int) -> None:
    """Queue ``state`` with priority ``key`` (ties: the lower state first)."""
    i = arr.counts[S_HEAP]
    arr.heap_key[i] = key
    arr.heap_state[i] = state
    arr.counts[S_HEAP] = i + 1
    while i > 0:
        p = (i - 1) >> 1
        if arr.heap_key[p] < arr.heap_key[i] or (arr.heap_key[p] == arr.heap_key[i]
                                                 and arr.heap_state[p] < arr.heap_state[i]):
            break
        arr.heap_key[p], arr.heap_key[i] = arr.heap_key[i], arr.heap_key[p]
        arr.heap_state[p], arr.heap_state[i] = arr.heap_state[i], arr.heap_state[p]
        i = p


@njit(cache=True)
def heap_pop(arr: StanceArrays) -> int:
    """Remove and return the state of the lowest priority (the heap must not be empty)."""
    hk, hs = arr.heap_key, arr.heap_state
    top = hs[0]
    n = arr.counts[S_HEAP] - 1
    arr.counts[S_HEAP] = n
    hk[0], hs[0] = hk[n], hs[n]
    i = 0
    while True:
        c = 2 * i + 1
        if c >= n:
            break
        if c + 1 < n and (hk[c + 1] < hk[c] or (hk[c + 1] == hk[c] and hs[c + 1] < hs[c])):
            c += 1
        if hk[i] < hk[c] or (hk[i] == hk[c] and hs[i] < hs[c]):
            break
        hk[c], hk[i] = hk[i], hk[c]
        hs[c], hs[i] = hs[i], hs[c]
        i = c
    return top


@njit(cache=True)
def _rehash(arr: StanceArrays) -> None:
    """Fill an empty hash table with the key of every state (the latest of a key wins).

    A key's state is only ever replaced by a later, cheaper one, so the last state
    holding a key is the one the table held.
    """
    for n in range(arr.counts[S_STATES]):
        # the foot as int64, as the search passes it: one compiled signature of stance_key
        key = stance_key(arr.sup[n, 0], arr.sup[n, 1], arr.sup[n, 3], np.int64(arr.foot[n]))
        slot = key_slot(arr.keys, key)
        arr.keys[slot] = key + 1
        arr.slot_state[slot] = n


def grow_stances(arr: StanceArrays, capacity: int) -> StanceArrays:
    """The search's arrays with room for ``capacity`` states, every state and key kept.

    A search stopped as full (:data:`FULL`) is set running again; the next
    :func:`stance_search` call continues it exactly where it stopped.
    """
    n = int(arr.counts[S_STATES])
    capacity = max(int(capacity), n + 1)
    grown = allocate_stances(capacity, arr.start_swing, arr.sup[0], int(arr.foot[0]))
    grown.keys[:] = 0
    for name in ("sup", "foot", "parent", "g", "apex"):
        getattr(grown, name)[:n] = getattr(arr, name)[:n]
    heap = int(arr.counts[S_HEAP])
    grown.heap_key[:heap] = arr.heap_key[:heap]
    grown.heap_state[:heap] = arr.heap_state[:heap]
    grown.counts[:] = arr.counts
    if grown.counts[S_STATUS] == FULL:
        grown.counts[S_STATUS] = RUNNING
    _rehash(grown)
    return grown


def search_chain(arr: StanceArrays) -> list[np.ndarray] | None:
    """The footsteps of a found search (initial swing and support first), or None."""
    if arr.counts[S_STATUS] != FOUND:
        return None
    chain = [int(arr.counts[S_FOUND])]
    while arr.parent[chain[-1]] >= 0:
        chain.append(int(arr.parent[chain[-1]]))
    chain.reverse()
    return [arr.start_swing.copy()] + [arr.sup[v].copy() for v in chain]
