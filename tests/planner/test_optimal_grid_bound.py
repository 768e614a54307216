"""The dense A*'s bound before R1 (planner20): the integer table equals the heuristic.

With the grid steps, the A*'s partial expansion reads each step's bound before R1
(``optimal_dense_kernel``), through the landings as integer grid offsets and the distance
field's terms at the lattice's points (``optimal_dense_keys.grid_bound``) instead of
``apply_primitive``, ``snap_pose`` and ``dense_bound``. The values must be those of
``dense_bound`` at every step of every lattice support, and the search the same search.
"""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.planner.kernels.requirements import apply_primitive
from stairkit.planner.offline.optimal_dense import dense_lattice, run_dense
from stairkit.planner.offline.optimal_dense_keys import (
    NO_POINT_BOUND,
    OFF_POINTS,
    POS_QUANTUM,
    YAW_QUANTUM,
    dense_bound,
    grid_bound,
    snap_pose,
    swing_odd,
)
from stairkit.planner.offline.optimal_dense_reference import dense_search_reference
from tests.planner.maps import flat, problem, with_band

#: A step up, holes and a wall: fields with -1, rises, bodies and several distances.
_HEIGHTS = with_band(with_band(with_band(flat(2.4, 1.6), 1.2, 2.4, 0.12), 0.7, 0.76,
                               -np.inf, 0.0, 0.9), 1.6, 1.64, 1.0, 1.0, 1.6)
_GOAL = (2.0, 0.5)


def _lattice():
    pb = problem(_HEIGHTS, _GOAL, radius=0.15, start_x=0.3, start_y=0.8)
    return pb, dense_lattice(pb, points=True, all_steps=True, lazy=True)


def test_the_table_bound_is_the_heuristic_at_every_step_of_random_supports() -> None:
    pb, lat = _lattice()
    t, table = lat.terrain, lat.point_table
    rng = np.random.default_rng(3)
    compared, finite = 0, 0
    for _ in range(12):
        foot = int(rng.integers(2))
        gx = int(rng.integers(0, round(2.4 / POS_QUANTUM)))
        gy = int(rng.integers(0, round(1.6 / POS_QUANTUM)))
        ga = int(rng.integers(-31, 32))
        sv = np.array([gx * POS_QUANTUM, gy * POS_QUANTUM, 0.0, ga * YAW_QUANTUM])
        prims = lat.prim_right if foot == 1 else lat.prim_left
        starts = lat.starts_right if foot == 1 else lat.starts_left
        land = table.land_right if foot == 1 else table.land_left
        a = ga + (starts.shape[0] - 2) // 2
        odd = swing_odd(lat.bounds, sv)
        for k in range(int(starts[a]), int(starts[a + 1])):
            ax, ay, _, ayaw = apply_primitive(t.heights, t.x0, t.y0, t.res, sv[0], sv[1],
                                              sv[3], prims[k, 0], prims[k, 1], prims[k, 2])
            qx, qy, _, qa = snap_pose(t.heights, t.x0, t.y0, t.res, ax, ay, ayaw)
            lx, ly, la = gx + int(land[k, 0]), gy + int(land[k, 1]), int(land[k, 2])
            assert (lx * POS_QUANTUM, ly * POS_QUANTUM, la * YAW_QUANTUM) == (qx, qy, qa)
            fast = grid_bound(table, lat.dense, lx, ly, la, 1 - foot, odd)
            assert fast != OFF_POINTS
            assert fast == dense_bound(lat.bounds, lat.dense, qx, qy, qa, 1 - foot, sv)
            compared += 1
            finite += fast > 0
    assert compared > 5000 and finite > 1000


@pytest.mark.parametrize("goal", [_GOAL, (1.0, 1.3)], ids=["across", "near"])
def test_the_search_with_the_table_is_the_search_without_it(goal) -> None:
    pb = problem(_HEIGHTS, goal, radius=0.15, start_x=0.3, start_y=0.8)
    lat = dense_lattice(pb, points=True, all_steps=True, lazy=True)
    plain = lat._replace(point_table=NO_POINT_BOUND)
    a, b = run_dense(pb, lattice=lat), run_dense(pb, lattice=plain)
    assert a.status == b.status == "found"
    assert (a.steps, a.expansions, a.states) == (b.steps, b.expansions, b.states)
    assert np.array_equal(np.array(a.poses), np.array(b.poses))
    # the readable twin (bounds by dense_bound_reference, tested after R1) agrees too
    assert dense_search_reference(pb, lat)[:2] == (a.steps, a.expansions)
