"""The dense A*'s swing-free supports: dominated stances are skipped, the optimum is kept."""

from __future__ import annotations

import dataclasses

import numpy as np

from stairkit.planner.offline.dense_cache import allocate_cache
from stairkit.planner.offline.optimal_dense import (
    allocate_dense,
    dense_bound_reference,
    dense_lattice,
)
from stairkit.planner.offline.optimal_dense_kernel import (
    D_DOMINATED,
    POS_QUANTUM,
    YAW_QUANTUM,
    dense_best_first,
)
from stairkit.planner.offline.stance_arrays import FOUND, S_EXPANSIONS, S_FOUND, S_STATUS
from tests.planner.maps import flat, problem
from tests.planner.test_optimal_dense import GRID, SMALL


def _bar() -> np.ndarray:
    # a 0.27 m bar from y = 1.0 to 1.4 m across the way to the goal: below the body's base,
    # above every swing apex, so the feet go round its end and many swings near it fail
    heights = flat(3.0, 2.4)
    heights[50:70, 72:74] = 0.27
    return heights


def _kernel(pb, lat, free_slots: int) -> tuple[int, int, int]:
    """(steps or -1, expansions, dominated) of the compiled A* with that swing-free table."""
    arr = allocate_dense(200_000, pb.start_swing, pb.start_support, pb.support_foot)
    arr.heap_key[0] = float(dense_bound_reference(lat, pb.start_support, pb.support_foot,
                                                  None))
    cache = allocate_cache(max(lat.prim_right.shape[0], lat.prim_left.shape[0]), POS_QUANTUM,
                           YAW_QUANTUM, free_slots=free_slots)
    dense_best_first(1 << 30, lat.terrain, lat.search, lat.prim_right, lat.prim_left,
                     lat.bounds, lat.dense, lat.cuts, 1.0, arr, cache)
    steps = int(arr.g[arr.counts[S_FOUND]]) if arr.counts[S_STATUS] == FOUND else -1
    return steps, int(arr.counts[S_EXPANSIONS]), int(arr.counts[D_DOMINATED])


def test_dominated_stances_are_skipped_and_the_fewest_steps_kept() -> None:
    pb = dataclasses.replace(
        problem(_bar(), (1.8, 1.2), radius=0.15, start_x=1.0, start_y=1.2),
        params=SMALL, prim_right=np.ascontiguousarray(SMALL.primitives_right_support),
        prim_left=np.ascontiguousarray(SMALL.primitives_left_support))
    lat = dense_lattice(pb, GRID)
    pruned = _kernel(pb, lat, free_slots=1 << 16)
    plain = _kernel(pb, lat, free_slots=1)  # a table that records nothing: no pruning
    assert plain[2] == 0 and pruned[2] > 0
    assert pruned[0] == plain[0] > 0
    assert pruned[1] < plain[1]
