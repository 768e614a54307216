"""Waking the stances deferred on a support of the dense lattice's lazy A* (planner21).

The lazy A* (:mod:`~stairkit.planner.offline.optimal_dense_kernel`) defers a stance, or
only the step that would store it (a *deferred step*,
:func:`~stairkit.planner.offline.dense_cache.defer_step`), while another stance of the
same support has been expanded with as few steps; when a swing from that support fails,
the support is unsafe and :func:`wake_deferred` queues its list again, making each
deferred step a pending stance first (the order of the list; the twin,
:func:`~stairkit.planner.offline.optimal_dense_reference.dense_search_reference`, makes
them at the same moment, so the same state indices).
"""

from __future__ import annotations

from numba import njit

from stairkit.planner.kernels.dense_field import DenseField
from stairkit.planner.kernels.grid_cells import height_at_point
from stairkit.planner.kernels.params import Terrain
from stairkit.planner.offline.dense_cache import SuccessorCache, next_deferred, wake_support
from stairkit.planner.offline.optimal_dense_keys import dense_bound
from stairkit.planner.offline.optimal_heuristic import Bounds
from stairkit.planner.offline.stance_arrays import S_STATES, StanceArrays, heap_push

__all__ = ["PENDING", "wake_deferred"]

#: :data:`StanceArrays.apex` of a stored stance whose step's body and swing are untested.
PENDING = -1.0


@njit(cache=True)
def wake_deferred(arr: StanceArrays, cache: SuccessorCache, terrain: Terrain, bounds: Bounds,
                  dense: DenseField, p: int, lost_at: int) -> bool:
    """Queue again every entry deferred on the support of state ``p`` (now unsafe).

    A deferred step (:func:`~stairkit.planner.offline.dense_cache.defer_step`) is made a
    stance first, pending, in the order of the list. False when the arrays could not hold
    them all: the least f of those left out is kept in ``counts[lost_at]`` (plus one), a
    bound the search's may not exceed.
    """
    u = wake_support(cache, arr.sup[p], int(arr.foot[p]))
    fits = True
    while u != -1:
        nxt = next_deferred(cache, u)
        if u < 0:  # a deferred step: its stance is made now
            j = -3 - u
            q = int(cache.step_parent[j])
            x = cache.step_grid[j, 0] * cache.quantum[0]
            y = cache.step_grid[j, 1] * cache.quantum[0]
            yaw = cache.step_grid[j, 2] * cache.quantum[1]
            foot = 1 - int(arr.foot[q])
            g = arr.g[q] + 1
            h = dense_bound(bounds, dense, x, y, yaw, foot, arr.sup[q])
            n = arr.counts[S_STATES]
            if n >= arr.sup.shape[0]:
                lost = arr.counts[lost_at]
                arr.counts[lost_at] = g + h + 1 if lost == 0 else min(lost, g + h + 1)
                fits = False
                u = nxt
                continue
            arr.sup[n, 0], arr.sup[n, 1], arr.sup[n, 3] = x, y, yaw
            arr.sup[n, 2] = height_at_point(terrain.heights, terrain.x0, terrain.y0,
                                            terrain.res, x, y)
            arr.foot[n] = foot
            arr.parent[n] = q
            arr.g[n] = g
            arr.apex[n] = PENDING
            arr.counts[S_STATES] = n + 1
            heap_push(arr, g + h - 1e-3 * g, n)
        else:
            q = arr.parent[u]
            swg = arr.start_swing if q < 0 else arr.sup[q]
            su = arr.sup[u]
            h = dense_bound(bounds, dense, su[0], su[1], su[3], int(arr.foot[u]), swg)
            heap_push(arr, arr.g[u] + h - 1e-3 * arr.g[u], u)
        u = nxt
    return fits
