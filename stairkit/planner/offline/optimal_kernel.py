"""Compiled best-first search over the catalogue lattice (the optimal planner's loop).

A state is a stance: the support footstep (x, y, z, yaw), its foot, and the primitive that
placed it, which fixes where the swing foot stands relative to it. States whose support
poses agree to :data:`POS_QUANTUM` and :data:`YAW_QUANTUM` and whose primitive and foot are
equal are one lattice state (an open-addressing hash table over packed integer keys). Every
edge costs one step; the heuristic (:func:`~stairkit.planner.offline.optimal_heuristic.
lower_bound`) never overestimates the steps left, and
a stance is queued again whenever a shorter path to it is found, so the first support
footstep popped inside the goal disc ends a plan with the fewest steps of the lattice.
Within one f the last node pushed is popped first (deeper nodes first). A run is resumable:
every bit of state lives in
:class:`LatticeArrays`, so the driver can cut a search into chunks of expansions, and
:func:`requeue` re-keys the open states with a tighter heuristic between two chunks (the
driver searches with the cheap bounds first and adds the fine field only if that did not
end the search).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from stairkit.planner.kernels.grid_cells import wrap_angle
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.requirements import apply_primitive
from stairkit.planner.offline.optimal_checks import Shortcuts, is_calm, step_check
from stairkit.planner.offline.optimal_heuristic import Bounds, lower_bound

__all__ = [
    "POS_QUANTUM", "YAW_QUANTUM", "COARSE_EXPANSIONS", "DOUBLE_EXPANSIONS", "ROOT_PRIM",
    "CALM_PRIM",
    "STATUS_RUNNING", "STATUS_FOUND",
    "STATUS_EXHAUSTED", "STATUS_FULL", "C_STATES", "C_EXPANSIONS", "C_FMIN", "C_FOUND",
    "C_STATUS", "C_CLOSEST", "C_REJECT", "LatticeArrays", "allocate_lattice", "rooted_lattice",
    "weight_fraction", "state_key", "hash_slot", "best_first", "requeue",
]

#: Stances closer than this in x and y are merged [m].
POS_QUANTUM = 0.01
#: ... and in yaw [rad].
YAW_QUANTUM = 0.02
#: Expansions with the distance and stance fields alone before the driver builds the fine
#: field: the worlds those bounds solve quickly keep their time (docs/planner.md, "Coarse
#: first").
COARSE_EXPANSIONS = 6000
#: Expansions before the driver builds the double-step field (at the earliest with the
#: fine field): it costs about ten times the fine field, so only searches that the fine
#: field did not end soon pay for it.
DOUBLE_EXPANSIONS = 30000
#: Primitive code of the root stance (the start swing foot is not a catalogue offset).
ROOT_PRIM = 255
#: Primitive code of a stance whose support is calm (every swing from it is free, whatever
#: the swing foot: :mod:`~stairkit.planner.offline.optimal_checks`): one state per support.
CALM_PRIM = 254
STATUS_RUNNING, STATUS_FOUND, STATUS_EXHAUSTED, STATUS_FULL = 0, 1, 2, 3
# Entries of LatticeArrays.counts.
C_STATES, C_EXPANSIONS, C_FMIN, C_FOUND, C_STATUS, C_CLOSEST = 0, 1, 2, 3, 4, 5
C_REJECT = 6  # four entries: candidates rejected by R1, R2, the body cylinder, the swing
_EMPTY = np.int64(0)


class LatticeArrays(NamedTuple):
    """Every array of one search (capacity ``n`` states, ``2^b`` hash slots).

    Attributes:
        sup: (n, 4) support footstep (x, y, z, yaw) of each state [m, rad].
        foot: (n,) its foot (0 left, 1 right).
        parent: (n,) parent state (-1: the root).
        prim: (n,) index of the primitive that placed the support (:data:`ROOT_PRIM`,
            :data:`CALM_PRIM`): the key's.
        g: (n,) steps from the start.
        apex: (n,) swing apex of the step into the state [m].
        next_in_bucket: (n,) next state of the same f bucket (-1: none).
        keys: (2^b,) packed lattice key plus one (0: empty slot).
        slot_state: (2^b,) best state of the key.
        heads: (f_max,) last state pushed with each f (-1: empty bucket).
        counts: int64 counters (``C_*``).
        start_swing: (4,) the initial swing footstep (the root's swing foot).
    """

    sup: np.ndarray
    foot: np.ndarray
    parent: np.ndarray
    prim: np.ndarray
    g: np.ndarray
    apex: np.ndarray
    next_in_bucket: np.ndarray
    keys: np.ndarray
    slot_state: np.ndarray
    heads: np.ndarray
    counts: np.ndarray
    start_swing: np.ndarray


def allocate_lattice(capacity: int, f_max: int, start_swing: np.ndarray) -> LatticeArrays:
    """Arrays for at most ``capacity`` states (zero-filled, so untouched pages cost nothing)."""
    slots = 1
    while slots < 2 * capacity:
        slots *= 2
    return LatticeArrays(
        sup=np.zeros((capacity, 4)), foot=np.zeros(capacity, np.int8),
        parent=np.zeros(capacity, np.int32), prim=np.zeros(capacity, np.int16),
        g=np.zeros(capacity, np.int32), apex=np.zeros(capacity, np.float32),
        next_in_bucket=np.zeros(capacity, np.int32), keys=np.zeros(slots, np.int64),
        slot_state=np.zeros(slots, np.int32), heads=np.full(f_max, -1, np.int32),
        counts=np.zeros(C_REJECT + 4, np.int64),
        start_swing=np.asarray(start_swing, dtype=np.float64).copy(),
    )


def rooted_lattice(capacity: int, f_max: int, start_swing: np.ndarray,
                   start_support: np.ndarray, support_foot: int) -> LatticeArrays:
    """:func:`allocate_lattice` holding the start stance as state 0 (keyed, not queued).

    Args:
        capacity: Most states stored.
        f_max: Buckets of the queue (f values 0 .. f_max - 1).
        start_swing: (4,) start footstep of the swing foot [m, m, m, rad].
        start_support: (4,) start footstep of the support foot.
        support_foot: 0 (left) or 1 (right).
    """
    lat = allocate_lattice(capacity, f_max, start_swing)
    lat.sup[0] = start_support
    lat.foot[0] = support_foot
    lat.parent[0] = -1
    lat.prim[0] = ROOT_PRIM
    s0 = start_support
    key = state_key(s0[0], s0[1], s0[3], support_foot, ROOT_PRIM)
    slot = hash_slot(lat.keys, key)
    lat.keys[slot], lat.slot_state[slot] = key + 1, 0
    lat.counts[C_STATES] = 1
    return lat


def weight_fraction(weight: float) -> tuple[int, int]:
    """The queue weight w >= 1 rounded to quarters, as (numerator, denominator)."""
    quarters = max(int(round(4.0 * float(weight))), 4)
    return (1, 1) if quarters == 4 else (quarters, 4)


@njit(cache=True)
def state_key(x: float, y: float, yaw: float, foot: int, prim: int) -> np.int64:
    """Packed lattice key: 20 bits each of quantized x and y, 10 of yaw, foot, primitive."""
    qx = np.int64(round(x / POS_QUANTUM)) + (1 << 19)
    qy = np.int64(round(y / POS_QUANTUM)) + (1 << 19)
    qa = np.int64(round(wrap_angle(yaw) / YAW_QUANTUM)) + (1 << 9)
    return (((((qx << 20) | qy) << 10 | qa) << 1 | np.int64(foot)) << 8) | np.int64(prim)


@njit(cache=True)
def hash_slot(keys: np.ndarray, key: np.int64) -> np.int64:
    """Slot holding ``key`` or the empty slot where it goes (linear probing)."""
    mask = np.int64(keys.shape[0] - 1)
    h = key * np.int64(-7046029254386353131)  # the golden-ratio multiplier, wrapping
    h ^= h >> np.int64(32)
    i = h & mask
    while keys[i] != _EMPTY and keys[i] != key + 1:
        i = (i + np.int64(1)) & mask
    return i


@njit(cache=True)
def _push(lat: LatticeArrays, s: int, f: int) -> None:
    lat.next_in_bucket[s] = lat.heads[f]
    lat.heads[f] = s
    if f < lat.counts[C_FMIN]:
        lat.counts[C_FMIN] = f


@njit(cache=True)
def best_first(n_expand: int, terrain: Terrain, params: SearchParams,
               prim_right: np.ndarray, prim_left: np.ndarray, bounds: Bounds, cuts: Shortcuts,
               goal_x: float, goal_y: float, goal_r: float, lat: LatticeArrays,
               w_num: int = 1, w_den: int = 1) -> int:
    """Run at most ``n_expand`` expansions; return how many ran.

    The root must be state 0, pushed (see :func:`~stairkit.planner.offline.optimal.search`).
    Sets ``counts[C_STATUS]``: found (``counts[C_FOUND]`` the goal state), exhausted (the
    lattice holds no plan), full (capacity reached before the end), or still running.
    States are queued by ``w_den g + w_num h``: 1, 1 is A* (f = g + h, the fewest steps);
    ``w_num / w_den = w > 1`` is weighted A*, whose plan has at most w times the fewest
    steps (the heuristic is admissible); ``counts[C_FMIN]`` then holds that priority.
    """
    heights, x0, y0, res = terrain.heights, terrain.x0, terrain.y0, terrain.res
    f_max = lat.heads.shape[0]
    cap = lat.sup.shape[0]
    done = 0
    while done < n_expand:
        f = lat.counts[C_FMIN]
        while f < f_max and lat.heads[f] < 0:
            f += 1
        if f >= f_max:
            lat.counts[C_STATUS] = STATUS_EXHAUSTED
            return done
        lat.counts[C_FMIN] = f
        v = lat.heads[f]
        lat.heads[f] = lat.next_in_bucket[v]
        sv = lat.sup[v]
        key = state_key(sv[0], sv[1], sv[3], lat.foot[v], lat.prim[v])
        if lat.slot_state[hash_slot(lat.keys, key)] != v:
            continue  # a cheaper state of the same key replaced it
        if math.hypot(sv[0] - goal_x, sv[1] - goal_y) <= goal_r:
            lat.counts[C_FOUND] = v
            lat.counts[C_STATUS] = STATUS_FOUND
            return done
        done += 1
        lat.counts[C_EXPANSIONS] += 1
        swg = lat.start_swing if lat.parent[v] < 0 else lat.sup[lat.parent[v]]
        foot = lat.foot[v]
        prims = prim_right if foot == 1 else prim_left
        g_new = lat.g[v] + 1
        for p in range(prims.shape[0]):
            x, y, z, yaw = apply_primitive(heights, x0, y0, res, sv[0], sv[1], sv[3],
                                           prims[p, 0], prims[p, 1], prims[p, 2])
            h = lower_bound(bounds, x, y, yaw, 1 - foot, sv[0], sv[1], sv[3], True)
            if h < 0:
                continue  # the goal is unreachable from there, whatever follows
            code = CALM_PRIM if is_calm(cuts, terrain, x, y) else p
            key = state_key(x, y, yaw, 1 - foot, code)
            slot = hash_slot(lat.keys, key)
            if lat.keys[slot] != _EMPTY and lat.g[lat.slot_state[slot]] <= g_new:
                continue
            apex = step_check(cuts, terrain, params, swg, sv, foot, x, y, z, yaw)
            if apex < 0.0:
                lat.counts[C_REJECT + int(-apex) % 4] += 1  # R1 0, R2 1, body 2, swing 3
                continue
            n = lat.counts[C_STATES]
            if n >= cap:
                lat.counts[C_STATUS] = STATUS_FULL
                return done
            lat.sup[n, 0], lat.sup[n, 1], lat.sup[n, 2], lat.sup[n, 3] = x, y, z, yaw
            lat.foot[n] = 1 - foot
            lat.parent[n] = v
            lat.prim[n] = code
            lat.g[n] = g_new
            lat.apex[n] = apex
            lat.keys[slot] = key + 1
            lat.slot_state[slot] = n
            lat.counts[C_STATES] = n + 1
            best = lat.counts[C_CLOSEST]
            if math.hypot(x - goal_x, y - goal_y) < math.hypot(lat.sup[best, 0] - goal_x,
                                                              lat.sup[best, 1] - goal_y):
                lat.counts[C_CLOSEST] = n
            key_f = w_den * g_new + w_num * h
            if key_f >= f_max:
                lat.counts[C_STATUS] = STATUS_FULL
                return done
            _push(lat, n, key_f)
    return done


@njit(cache=True)
def requeue(lat: LatticeArrays, bounds: Bounds, w_num: int = 1, w_den: int = 1) -> int:
    """Re-key every open state with the heuristic of ``bounds``; return how many stay queued.

    The open states (those in a bucket whose key still points at them) are taken out of the
    queue and pushed again in increasing state order with ``w_den g + w_num h`` of the new
    bounds; those the new bounds show cut off from the goal (h = -1) are dropped. With
    bounds that are admissible and consistent (and at least the old ones, as the driver's
    are: the same terms plus the fine field), the search stays an A* whose popped states
    are re-opened whenever a shorter path reaches them, so the plan found still has the
    fewest steps and ``counts[C_FMIN]`` still bounds them from below. Sets
    ``counts[C_FMIN]`` to the lowest key pushed (``heads.shape[0]``: queue empty, the next
    :func:`best_first` call reports exhaustion) and ``counts[C_STATUS]`` to full if a key
    exceeds the buckets.
    """
    f_max = lat.heads.shape[0]
    n = lat.counts[C_STATES]
    queued = np.zeros(n, np.bool_)
    for f in range(min(lat.counts[C_FMIN], f_max), f_max):
        v = lat.heads[f]
        while v >= 0:
            queued[v] = True
            v = lat.next_in_bucket[v]
        lat.heads[f] = -1
    lat.counts[C_FMIN] = f_max
    kept = 0
    for v in range(n):
        if not queued[v]:
            continue
        sv = lat.sup[v]
        key = state_key(sv[0], sv[1], sv[3], lat.foot[v], lat.prim[v])
        if lat.slot_state[hash_slot(lat.keys, key)] != v:
            continue  # stale: a cheaper state of the same key replaced it
        placed = lat.parent[v] >= 0
        swg = lat.sup[lat.parent[v]] if placed else lat.start_swing
        h = lower_bound(bounds, sv[0], sv[1], sv[3], lat.foot[v], swg[0], swg[1], swg[3],
                        placed)
        if h < 0:
            continue
        key_f = w_den * lat.g[v] + w_num * h
        if key_f >= f_max:
            lat.counts[C_STATUS] = STATUS_FULL
            return kept
        _push(lat, v, key_f)
        kept += 1
    return kept
