"""Plan refinement: searches of the dense lattice in a tube around a plan.

Once an off-line RRT* run with field-guided sampling holds a plan (the first seed
search's, else the tree's), part of its effort goes to :func:`refine_plan`: the optimal
planner's dense lattice (:mod:`~stairkit.planner.offline.optimal_dense`, R2-dense steps on
a 2 cm / 0.1 rad grid with the loop's footstep adjustment, the dense stance field on the
lattice's points as heuristic) searched on the tube around the plan
(:mod:`~stairkit.planner.offline.tube`: the map walled outside ``radius`` of the polyline
through its footsteps), so a tube plan is a plan of the world too; RRT* inserts it as a
branch (:func:`~stairkit.planner.offline.seeding.seed_tree`: every step re-tested by its
own kernels on the real map) and keeps the better one by its criterion.

The tube's lattice is built once and searched with decreasing weights w of the queue
order g + w h (:data:`REFINE_WEIGHTS`), each search bounded by the shortest plan so far: a
weighted A* finds a plan of at most w times the tube's fewest steps in few expansions; the
A* (w = 1) stops as soon as the largest f it popped (a lower bound on the tube's plans) is
at least the plan's steps (no shorter plan in the tube) or on a plan, which is then the
tube's fewest steps (the heuristic is admissible). Docs: docs/planner.md, "Plan
refinement".
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from stairkit.planner.kernels.dense_field_edges import grid_yaws, offset_table
from stairkit.planner.kernels.distance_field import BLOCK_SIDE
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.tree import TreeArrays
from stairkit.planner.offline.budget import LOOP_SHARE, IterationChunks, cpu_rate
from stairkit.planner.offline.dense_cache import allocate_cache
from stairkit.planner.offline.optimal_dense import (
    DenseLattice,
    allocate_dense,
    dense_lattice,
    root_bound,
)
from stairkit.planner.offline.optimal_dense_kernel import (
    D_FMAX,
    POS_QUANTUM,
    YAW_QUANTUM,
    dense_best_first,
)
from stairkit.planner.offline.stance_arrays import EXHAUSTED, FOUND, FULL, S_EXPANSIONS, S_STATUS
from stairkit.planner.offline.tube import tube_problem
from stairkit.planner.problem import PlanningProblem

__all__ = ["REFINE_AT", "REFINE_SHARE", "REFINE_MIN_S", "REFINE_RADII", "REFINE_RADIUS",
           "REFINE_GAP", "REFINE_POINTS", "REFINE_WEIGHTS", "REFINE_SHORTENED_SEED",
           "REFINE_UNREFINED_SEED", "REFINE_SEED_EXPANSIONS", "REFINE_FIELDS_FREE",
           "REFINE_STATES", "Refinement", "Tube", "prepare_refinement", "tube_lattice",
           "tube_search", "refine_plan", "refine_stats", "refine_seed", "refine_tree"]

#: Share of the budget (seconds, or an ``--iterations`` run's iterations) RRT* runs before
#: the refinement, when its tree holds a plan by then (else as soon as it does).
REFINE_AT = 0.3
#: Share of the budget the refinement may use (of the seconds, or one expansion per
#: iteration of an ``--iterations`` run), at most half the time left.
REFINE_SHARE = 0.35
#: Radii of the tubes around the plan's footsteps, searched in turn while each search
#: ends within the share [m] (0.3 m then 0.6 m measured, not kept: docs/planner.md).
REFINE_RADII = (0.6,)
#: Default radius of :func:`refine_plan` [m].
REFINE_RADIUS = 0.6
#: Least time a budgeted run's refinement must have [s]: a tube's fields are built
#: before the search's clock can stop it (0.3-0.9 s on the hard worlds, hi-prio, load 5-7;
#: more on the bundled corridor, where a refinement at 1 s overran the budget by 0.65 s),
#: so shorter budgets (1 s: 0.35 s) are not refined.
REFINE_MIN_S = 1.0
#: Largest gap between the shortest plan's steps and the tube's bound at the start worth the
#: A* (weight 1): where the bound is looser it cannot end within the budget (planner15,
#: docs/planner.md). The weighted searches run whatever the gap.
REFINE_GAP = 5
#: The tube's dense stance field on the lattice's points (the optimal planner's bound),
#: not on 4 cm blocks (rrt19, benchmarks/refine_diag.py, docs/planner.md).
REFINE_POINTS = True
#: Weights of the tube's searches, in turn (each bounded by the shortest plan so far; the
#: last, 1, is the A*; rrt19, refine_diag.py, docs/planner.md "Plan refinement").
REFINE_WEIGHTS = (2.0, 1.2, 1.0)
#: Refine a seed plan that the second seed search (w = 2) already shortened (False: the
#: tube is skipped then, ``stats["tube_skipped"]`` 1, its share left to RRT*'s rewiring).
#: Measured and kept on (rrt20: corridor_135 28 -> 29-31; docs/planner.md).
REFINE_SHORTENED_SEED = True
#: Refine a seed plan after a second seed search that ran and found none (False: skipped,
#: ``stats["tube_skipped"]`` 3). Measured and kept on (rrt21: stairs_yaw_1p1 19 -> 21-23).
REFINE_UNREFINED_SEED = True
#: Most expansions of the tube's rounds after the seeds, all together (rrt21; planner.md).
REFINE_SEED_EXPANSIONS = 1 << 40
#: Whether the tube's searches after the seeds get their seconds once its fields are built
#: (in what the budget has left; rrt23: dead_end's fields took 1.1-1.8 s of its 1.75 s).
REFINE_FIELDS_FREE = True
#: Most stances the tube search stores (its memory: about 110 bytes each).
REFINE_STATES = 1_000_000
_CHUNK_FIRST = 16


@dataclass(frozen=True)
class Refinement:
    """Outcome of :func:`refine_plan`.

    Attributes:
        poses: Footsteps of the tube's plan (initial swing and support first), or None when
            the tube holds no plan shorter than the given one (or none was found in time).
        steps: Its steps (-1: none).
        expansions: Stances expanded.
        time_s: Wall time, the tube's fields included [s].
        proved: True when the search ended: ``poses`` is the tube's fewest-steps plan, or
            the tube holds none with fewer steps than the given plan.
        cells: Cells of the tube.
        h0: The dense lattice's bound at the start in the tube (-1: none).
        fields_s: Wall time of building the tube's problem and fields [s].
        rounds: Searches run (one per weight tried).
        weight: Weight of the search that found ``poses`` (0: none).
    """

    poses: list[np.ndarray] | None
    steps: int
    expansions: int
    time_s: float
    proved: bool
    cells: int
    h0: int = -1
    fields_s: float = 0.0
    rounds: int = 0
    weight: float = 0.0


def prepare_refinement(problem: PlanningProblem) -> None:
    """Build what a tube's fields share for the problem's robot (its block-offset table).

    Map preprocessing: called before a budget starts, so that the first run of a process
    (or the first with other R2 bounds) does not spend its budget on it (1.6 CPU s).
    """
    res = problem.resolution
    side = max(int(round(BLOCK_SIDE / res)), 1) * res
    offset_table(grid_yaws(YAW_QUANTUM), np.asarray(problem.search.r2, dtype=np.float64),
                 side)


def _chain(arr) -> list[int]:
    chain = [int(arr.counts[3])]
    while arr.parent[chain[-1]] >= 0:
        chain.append(int(arr.parent[chain[-1]]))
    chain.reverse()
    return chain


class Tube(NamedTuple):
    """The dense lattice of a tube around a plan, built once for its searches.

    Attributes:
        problem: The tube's problem (:func:`tube_problem`).
        lattice: Its dense lattice (:func:`~stairkit.planner.offline.optimal_dense.
            dense_lattice`).
        cells: Cells of the tube.
        h0: The lattice's bound at the start (-1: the tube holds no plan).
        fields_s: Wall time of building the problem and the lattice [s].
    """

    problem: PlanningProblem
    lattice: DenseLattice
    cells: int
    h0: int
    fields_s: float


def tube_lattice(problem: PlanningProblem, poses: list[np.ndarray], radius: float,
                 points: bool = REFINE_POINTS) -> Tube:
    """The tube around ``poses`` (:func:`tube_problem`), its dense lattice and start bound."""
    start = time.perf_counter()
    tube, cells = tube_problem(problem, poses, radius, REFINE_STATES)
    lat = dense_lattice(tube, points=points)
    return Tube(tube, lat, cells, root_bound(lat, tube), time.perf_counter() - start)


def tube_search(tube: Tube, bound: int, budget: float | None, expansions: int,
                weight: float = 1.0) -> tuple[list[np.ndarray] | None, int, str]:
    """One search of a tube's lattice for a plan of fewer than ``bound`` steps.

    Args:
        tube: The tube (:func:`tube_lattice`).
        bound: Steps of the plan to beat.
        budget: Wall-time bound [s] (None: ``expansions`` only, deterministic).
        expansions: Expansion bound.
        weight: w of the queue order g + w h: 1, the A* (the tube's fewest steps; it also
            stops once the lowest f reaches ``bound``: no shorter plan in the tube); above
            1, the weighted A* (a plan of at most w times the tube's fewest steps, found in
            fewer expansions).

    Returns:
        (the plan found, initial swing and support first, whatever its steps, or None;
        the expansions; ``found``, ``proved`` (the tube holds no plan of fewer than
        ``bound`` steps: the A*'s bound reached it, or the queue ran empty) or
        ``stopped`` (the bounds or the memory were spent first)).
    """
    t, lat = tube.problem, tube.lattice
    arr = allocate_dense(REFINE_STATES, t.start_swing, t.start_support, t.support_foot)
    arr.heap_key[0] = weight * float(tube.h0)
    cache = allocate_cache(max(lat.prim_right.shape[0], lat.prim_left.shape[0]), POS_QUANTUM,
                           YAW_QUANTUM)
    chunks = IterationChunks(budget, None if budget is not None else expansions,
                             time.perf_counter(), _CHUNK_FIRST)
    while arr.counts[S_STATUS] not in (FOUND, EXHAUSTED, FULL):
        todo = min(chunks.next_size(), expansions - int(arr.counts[S_EXPANSIONS]))
        if todo <= 0:
            break
        t0 = time.perf_counter()
        ran = dense_best_first(todo, lat.terrain, lat.search, lat.prim_right, lat.prim_left,
                               lat.bounds, lat.dense, lat.cuts, weight, arr, cache)
        chunks.record(ran, time.perf_counter() - t0)
        if weight == 1.0 and arr.counts[S_STATUS] != FOUND and arr.counts[D_FMAX] >= bound:
            return None, int(arr.counts[S_EXPANSIONS]), "proved"
    done, status = int(arr.counts[S_EXPANSIONS]), int(arr.counts[S_STATUS])
    if status == FOUND:
        return [t.start_swing.copy()] + [arr.sup[v].copy() for v in _chain(arr)], done, "found"
    return None, done, "proved" if status == EXHAUSTED else "stopped"


def refine_plan(problem: PlanningProblem, poses: list[np.ndarray], budget: float | None,
                expansions: int, radius: float = REFINE_RADIUS, gap: int = REFINE_GAP,
                points: bool = REFINE_POINTS,
                weights: tuple[float, ...] = REFINE_WEIGHTS,
                cap: float | None = None) -> Refinement:
    """The shortest plan the tube around ``poses`` gives within the bounds, if shorter.

    The tube's lattice is built once; its searches (:func:`tube_search`) run in turn at
    each of ``weights`` (decreasing), each bounded by the shortest plan so far, until one
    proves it or the bounds are spent; a weighted search that finds nothing shorter ends
    them (a lower weight would not end sooner); one whose plan is not shorter hands on to
    the next weight.

    Args:
        problem: The planning problem.
        poses: The current plan's footsteps (initial swing and support first).
        budget: Wall-time bound [s], the tube's fields included unless ``cap`` is given
            (None: ``expansions`` only, deterministic).
        expansions: Expansion bound (of all the searches).
        radius: Tube radius [m].
        gap: The A* (weight 1) is not run when the shortest plan's steps exceed the
            tube's bound at the start by more (it would not end within the bounds).
        points: The dense stance field on the lattice's points (tighter: the optimal
            planner's bound) instead of on 4 cm blocks.
        weights: The searches' weights w, in turn.
        cap: Wall-time bound of it all, the fields included [s]; ``budget`` then bounds
            the searches from the end of the fields' build.
    """
    start = time.perf_counter()
    best: list[np.ndarray] | None = None
    bound = len(poses) - 2  # a plan must have fewer steps than this to be kept
    tube = tube_lattice(problem, poses, radius, points)
    h0, done, rounds, proved, weight_found = tube.h0, 0, 0, False, 0.0
    if h0 < 0 or h0 >= bound:
        proved = True
    for weight in weights:
        if proved or (weight == 1.0 and bound - h0 > gap):
            break
        spent = time.perf_counter() - start
        left = (None if budget is None else budget - spent if cap is None
                else min(budget - (spent - tube.fields_s), cap - spent))
        if (left is not None and left <= 0.0) or expansions - done <= 0:
            break
        found, ran, status = tube_search(tube, bound, left, expansions - done, weight)
        done, rounds = done + ran, rounds + 1
        if status == "stopped":
            break
        if found is not None and len(found) - 2 < bound:
            best, bound, weight_found = found, len(found) - 2, weight
        # the A*'s plan is the tube's fewest steps; an empty queue holds none shorter
        proved = weight == 1.0 or status == "proved" or bound <= h0
    return Refinement(best, -1 if best is None else bound, done,
                      time.perf_counter() - start, proved, tube.cells, h0, tube.fields_s,
                      rounds, weight_found)


def refine_stats(found: Refinement, from_steps: int, radius: float = REFINE_RADIUS
                 ) -> dict[str, float]:
    """The run statistics' ``tube_*`` numbers of one :func:`refine_plan`."""
    return {"tube_h0": found.h0, "tube_cells": found.cells, "tube_proved": float(found.proved),
            "tube_radius": radius, "tube_weight": found.weight, "tube_steps": found.steps,
            "tube_from_steps": from_steps, "tube_time_s": found.time_s,
            "tube_expansions": found.expansions, "tube_fields_s": found.fields_s,
            "tube_rounds": found.rounds}


def refine_seed(problem: PlanningProblem, poses: list[np.ndarray], budget: float | None,
                iterations: int | None, start: float, stats: dict[str, float],
                cpu_start: float | None = None) -> list[np.ndarray] | None:
    """The plan refinement's plan when shorter than the seed's, else None (docs/planner.md).

    Not run (``stats["tube_skipped"]`` 1) when the seed's plan is the second search's
    and shorter than the first's, unless :data:`REFINE_SHORTENED_SEED`, nor (3) after a
    second search that ran and found none, unless :data:`REFINE_UNREFINED_SEED`. Else the
    tube around the seed's plan (:func:`refine_plan`, at most
    :data:`REFINE_SEED_EXPANSIONS` expansions) gets :data:`REFINE_SHARE` of the
    run (of the seconds, ending by 1 - :data:`~.budget.LOOP_SHARE` of the budget, from the
    end of its fields' build with :data:`REFINE_FIELDS_FREE`, and not run when they would give
    it less than :data:`REFINE_MIN_S` of CPU at the rate the process got so far,
    :func:`~stairkit.planner.offline.budget.cpu_rate`: ``stats["tube_skipped"]`` 2; or of
    an ``--iterations`` run's iterations, one expansion each); ``stats`` gets its ``tube_*``
    numbers when it runs.

    Args:
        problem: The planning problem.
        poses: The seed's plan (initial swing and support first).
        budget: The run's wall-time budget [s] (used when ``iterations`` is None).
        iterations: The run's exact iteration count, or None.
        start: ``time.perf_counter()`` at the start of the budget [s].
        stats: The run's statistics, updated (``cpu_rate`` of a budgeted run too).
        cpu_start: ``time.process_time()`` at the start of the budget [s] (None: the
            process is taken to get a whole core).
    """
    if REFINE_SHARE <= 0.0:
        return None
    w2 = stats.get("refine_steps", -1)  # the w = 2 search's plan (-1: none or not run)
    skip = (1.0 if not REFINE_SHORTENED_SEED and 0 <= w2 < stats.get("seed_first_steps", -1)
            else 3.0 if not REFINE_UNREFINED_SEED and w2 < 0 < stats.get("refine_expansions", 0)
            else 0.0)
    if skip:  # the w = 2 search shortened the plan (1) or ran and found none (3): RRT*'s time
        stats["tube_skipped"] = skip
        return None
    end = (1.0 - LOOP_SHARE) * float(budget or 0.0)  # the rest of a budget is RRT*'s loop's
    if iterations is not None:
        seconds, allowed = None, int(REFINE_SHARE * iterations)
    else:
        seconds = min(REFINE_SHARE * float(budget or 0.0), end - (time.perf_counter() - start))
        allowed = 1 << 40
        if seconds < REFINE_MIN_S:
            return None
        rate = 1.0 if cpu_start is None else cpu_rate(start, cpu_start)
        stats["cpu_rate"] = rate
        if seconds * rate < REFINE_MIN_S:
            stats["tube_skipped"] = 2.0  # the tube's fields alone would take its time
            return None
    cap = (end - (time.perf_counter() - start)
           if seconds is not None and REFINE_FIELDS_FREE else None)
    found = refine_plan(problem, poses, seconds, min(allowed, REFINE_SEED_EXPANSIONS), cap=cap)
    stats.update(refine_stats(found, len(poses) - 2))
    return found.poses


def refine_tree(problem: PlanningProblem, inputs: tuple[Terrain, SearchParams],
                tree: TreeArrays, seconds: float | None, expansions: int,
                stats: dict[str, float]) -> bool:
    """Search the tubes around the tree's plan; insert each shorter plan as a branch.

    The tubes of :data:`REFINE_RADII` in turn, each around the tree's plan at that time
    (its goal vertex of least cost), while the searches end within the bounds; a plan found
    is inserted by :func:`~stairkit.planner.offline.seeding.seed_tree` (every step tested
    by the loop's kernels). Draws no random number.

    Args:
        problem: The planning problem.
        inputs: The run's terrain and search numbers (the loop's).
        tree: The RRT* tree, edited in place.
        seconds: Wall-time bound of all the searches [s] (None: ``expansions`` only).
        expansions: Expansion bound of all the searches.
        stats: The run's statistics, updated with the ``tube_*`` numbers.

    Returns:
        False when the tree holds no plan yet (nothing was done), else True.
    """
    from stairkit.planner.offline.rrtstar import goal_vertices
    from stairkit.planner.offline.seeding import seed_tree
    from stairkit.planner.search import tree_branch

    goal, _ = goal_vertices(problem, tree)
    if not goal.size:
        return False
    t0 = time.perf_counter()
    first = -1
    totals = {"tube_expansions": 0.0, "tube_fields_s": 0.0, "tube_rounds": 0.0}
    for radius in REFINE_RADII:
        goal, _ = goal_vertices(problem, tree)
        poses, _, _ = tree_branch(tree, int(goal[np.argmin(tree.cost[goal])]))
        first = len(poses) - 2 if first < 0 else first
        left = None if seconds is None else seconds - (time.perf_counter() - t0)
        todo = expansions - int(totals["tube_expansions"])
        if (left is not None and left <= 0.0) or todo <= 0:
            break
        found = refine_plan(problem, poses, left, todo, radius)
        totals["tube_expansions"] += found.expansions
        totals["tube_fields_s"] += found.fields_s
        totals["tube_rounds"] += found.rounds
        stats.update({"tube_h0": found.h0, "tube_cells": found.cells,
                      "tube_proved": float(found.proved), "tube_radius": radius,
                      "tube_weight": found.weight})
        if found.poses is not None:
            stats["tube_steps"] = found.steps
            stats["tube_inserted"] = seed_tree(tree, inputs[0], inputs[1], found.poses)
        if not found.proved:
            break
    stats.setdefault("tube_steps", -1)
    stats.setdefault("tube_inserted", -1)
    stats.update({"tube_from_steps": first, "tube_time_s": time.perf_counter() - t0,
                  **totals})
    return True
