"""The stance search's second bound: the dense stance field, built when the search is slow.

The stance search (:mod:`~stairkit.planner.offline.stance_search`) orders its queue by the
catalogue's stance field, whose relaxed catalogue steps on coarse blocks climb a flight of
0.30 m treads facing straight up it; R2 does not (the 0.24 m longest forward step, the
enlarged sole fitting a tread in a window of 1-3 cm), so on stairs the search expands
thousands of stances facing up the flight before the turned ones that climb
(stairs_sideways: 13 000 of 13 868 expansions). The dense stance field on the dense
lattice's points (:func:`~stairkit.planner.kernels.dense_field_points.build_point_field`,
the optimal planner's bound: R2-dense steps per (foot, yaw point, 2 cm point), the body
rule) knows which headings climb. It costs 0.3-4 CPU s over a whole map (the more, the
larger the map), 1-3 times the other seed fields, so it is built only once the search
without it has run :data:`SEED_DENSE_AFTER` expansions without a plan (the bundled worlds'
searches end in 16-181, the stair worlds' take 1 100-14 000), inside the search's budget,
and when it is expected to fit in what is left (:func:`dense_fits`; else the search goes
on without it). Docs: docs/planner.md, "Seed search".
"""

from __future__ import annotations

import numpy as np

from stairkit.planner.kernels.dense_field import NO_DENSE_FIELD, DenseField
from stairkit.planner.kernels.dense_field_points import build_point_field
from stairkit.planner.offline.optimal import problem_field
from stairkit.planner.offline.optimal_dense_keys import POS_QUANTUM, YAW_QUANTUM
from stairkit.planner.problem import PlanningProblem

__all__ = ["SEED_DENSE_FIELD", "SEED_DENSE_AFTER", "SEED_DENSE_REQUEUE", "SEED_DENSE_CREDIT",
           "SEED_DENSE_COST", "dense_fits", "held_dense", "seed_dense"]

#: Whether the stance search builds the dense field when it is slow (False: main's search
#: before rrt22, its bound the distance and stance fields only).
SEED_DENSE_FIELD = True
#: Expansions of the search without the dense field after which it is built and the
#: search restarted with it (rrt22: the first searches of the hard worlds took 13-8 765
#: expansions with it, 11-13 868 without; the bundled worlds' 16-181 never reach it).
SEED_DENSE_AFTER = 1000
#: Whether the search, once the field is built, goes on with its open states re-keyed by
#: it (:func:`~stairkit.planner.offline.stance_search.requeue`; closed states and keys
#: kept) instead of starting again from the root. rrt23, first search, w = 6,
#: ``benchmarks/seed_first.py``: longer plans on 10 of the 11 slow worlds (three_flights
#: 31 -> 41, stairs_sideways 18 -> 22, winder 28 -> 38; stairs_yaw_1p1 21 both), more
#: expansions on 8 of them (three_flights 1 577 -> 1 723): the states the weaker bound
#: reached deep along the wrong headings stay first in the queue. Off.
SEED_DENSE_REQUEUE = False
#: Whether the w = 2 search's seconds leave out the first search's build of the field
#: (:attr:`~stairkit.planner.offline.seeding.Seed.field_s`). rrt23, 5 s, 20 seeds: on
#: three_flights 31 steps on 6 -> 0-3 seeds, but on stairs_yaw_1p1, whose w = 2 search
#: finds nothing, the tube then lost its time: 19, 19, 19 (main, seeds 0-2) -> 19-21
#: (best of 3 20: 1.11 of the optimum). Off.
SEED_DENSE_CREDIT = False
#: The dense field's build is expected to take at most this many times the seed fields'
#: (:attr:`~stairkit.planner.offline.seeding.SeedFields.time_s`; rrt22, 20 hard worlds:
#: 1.1-3.3 times).
SEED_DENSE_COST = 4.0

_HELD: dict[int, tuple[PlanningProblem, DenseField]] = {}


def dense_fits(time_left: float | None, fields_s: float) -> bool:
    """Whether the dense field is expected to be built within ``time_left`` [s].

    Args:
        time_left: Seconds left to the search (None: an ``--iterations`` run, always).
        fields_s: Wall time the seed fields took to build, under the same load [s].
    """
    return time_left is None or time_left > SEED_DENSE_COST * fields_s


def held_dense(problem: PlanningProblem) -> DenseField | None:
    """The dense field already built for ``problem``, or None."""
    held = _HELD.get(id(problem))
    return held[1] if held is not None and held[0] is problem else None


def seed_dense(problem: PlanningProblem) -> DenseField:
    """The dense stance field on the points of ``problem``'s map (kept for the last problem).

    :data:`~stairkit.planner.kernels.dense_field.NO_DENSE_FIELD` (no bound) when
    :data:`SEED_DENSE_FIELD` is off.
    """
    if not SEED_DENSE_FIELD:
        return NO_DENSE_FIELD
    held = held_dense(problem)
    if held is not None:
        return held
    _HELD.clear()
    params = problem.params
    hl, hw = problem.half_footprint
    dense = build_point_field(problem.heights, problem_field(problem).footable, problem.origin,
                              problem.resolution, POS_QUANTUM, YAW_QUANTUM,
                              np.asarray(problem.search.r2, dtype=np.float64),
                              (float(hl), float(hw)), problem.goal_center, problem.goal_radius,
                              body=(float(params.r_b), float(params.z_b)))
    _HELD[id(problem)] = (problem, dense)
    return dense
