"""Seeding RRT* with a search plan: a bounded weighted best-first search before the loop.

Before its first iteration, an off-line RRT* run with field-guided sampling spends a bounded
part of its effort on a weighted best-first search (queue order g + w h with the optimal
planner's heuristic fields), at most ``seed_expansions`` expansions and at most
``seed_share`` of the budget: of its seconds, or of an ``--iterations`` run's iterations
(one expansion for one iteration; deterministic), whichever comes first (the fields are map
preprocessing, built before the budget like the guide). ``seed_search`` picks the search:
``stances`` (default, :mod:`~stairkit.planner.offline.stance_search`: the catalogue plus a
grid over R2's admissible steps, a candidate failing R1 shifted onto one patch, states
merged on quantized support footsteps) or ``lattice`` (the optimal planner's catalogue
lattice, :mod:`~stairkit.planner.offline.optimal`; a plan of at most w times the lattice's
fewest steps). A plan found is inserted into the
tree as a branch below the root (:func:`~stairkit.planner.kernels.expand.insert_branch`:
every step tested by R1, R2, the body cylinder and the swing, added, rewired like a loop
iteration's), so the tree holds a goal stance from the start and the rest of the budget is
RRT*'s choose-parent and rewire improving it (the guide is off while a goal stance is held,
:mod:`~stairkit.planner.kernels.guide`). When the search finds nothing within its share,
RRT* runs as without it (the search draws no random number: the loop's stream is the same).

The paper preset never seeds (``field_bias: 0``: no guide, no seed), so its tree is the
paper's bit for bit; nor does a criterion without a steps term (the lattice plan is a
fewest-steps plan).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from stairkit.planner.kernels.adjust import adjust_offsets
from stairkit.planner.kernels.dense_field import NO_DENSE_FIELD, DenseField
from stairkit.planner.kernels.expand import insert_branch
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.tree import TreeArrays, grow_tree
from stairkit.planner.offline import seed_dense as dense_rules
from stairkit.planner.offline.budget import IterationChunks
from stairkit.planner.offline.optimal_checks import Shortcuts
from stairkit.planner.offline.optimal_heuristic import Bounds, build_bounds, problem_guides
from stairkit.planner.offline.optimal_kernel import (
    C_EXPANSIONS,
    C_FMIN,
    C_FOUND,
    C_STATUS,
    STATUS_FOUND,
    STATUS_RUNNING,
    best_first,
    rooted_lattice,
    weight_fraction,
)
from stairkit.planner.offline.seed_bounds import (
    DEFAULT_SEED_EXPANSIONS,
    DEFAULT_SEED_SHARE,
    DEFAULT_SEED_WEIGHT,
    SEED_FIRST_SHARE,
    SEED_REFINE_RATIO,
    SEED_SEARCHES,
    SeedBounds,
    seed_bounds,
    seed_options,
    seed_search,
)
from stairkit.planner.offline.stance_search import (
    FOUND,
    FULL,
    RUNNING,
    S_EXPANSIONS,
    S_STATUS,
    StanceArrays,
    allocate_stances,
    dense_primitives,
    grow_stances,
    requeue,
    search_chain,
    stance_search,
)
from stairkit.planner.problem import PlanningProblem

__all__ = ["DEFAULT_SEED_EXPANSIONS", "DEFAULT_SEED_SHARE", "DEFAULT_SEED_WEIGHT",
           "SEED_FIRST_SHARE", "SEED_REFINE_WEIGHT", "SEED_SEARCHES", "SEED_ADJUST_SHIFT",
           "Seed", "SeedBounds", "SeedFields", "anytime_seed", "seed_bounds", "find_seed",
           "lattice_seed", "seed_fields",
           "seed_options", "seed_search", "seed_tree", "stance_seed"]

#: Weight of the second, refining search that runs in what is left of the share once the
#: first (``seed_weight``) holds a plan, when ``seed_weight`` is larger (planner11: on
#: three_flights, 3 seeds at 25 000 iterations, w = 6 gave 39-41 steps, w = 2 26).
#: (planner12: no bound of its own beyond the share's seconds and expansions: a bound of
#: 4 times the first's expansions stopped it before its plan on 6 of the 13 hard worlds
#: where it runs; at fixed expansions, w = 2 needs 0.5-21 times w = 6's, three_flights 6.5.)
SEED_REFINE_WEIGHT = 2.0
#: Largest shift of the stance search's footstep adjustment [m] (no turns): the robot
#: file's 0.06 m and 0.2 rad cost 2-4 times the CPU for no more worlds solved (planner7).
SEED_ADJUST_SHIFT = 0.02
_F_MAX = 1 << 16
_CHUNK_FIRST = 64
#: States the stance search's arrays first hold (they double when full).
_STANCES_FIRST = 1 << 16


@dataclass(frozen=True)
class Seed:
    """Outcome of :func:`lattice_seed`.

    Attributes:
        poses: Footsteps of the lattice plan (initial swing and support first), or None.
        steps: Its steps (-1: none found).
        expansions: Lattice stances expanded.
        time_s: Wall time of the search, fields included [s].
        inserted: Footsteps added to the tree (:func:`seed_tree`; -1: not inserted).
        field_s: Wall time of building the dense stance field in the search (0: none) [s].
    """

    poses: list[np.ndarray] | None
    steps: int
    expansions: int
    time_s: float
    inserted: int = -1
    field_s: float = 0.0


class SeedFields(NamedTuple):
    """The optimal planner's fields of one problem, built once before the budget starts.

    Attributes:
        bounds: The heuristic's fields (distance field and stance field).
        cuts: The step test's per-cell shortcuts.
        h0: The heuristic at the start stance (-1: the fields prove the goal unreachable).
        time_s: Wall time of building them [s].
    """

    bounds: Bounds
    cuts: Shortcuts
    h0: int
    time_s: float


_FIELDS: dict[int, tuple[PlanningProblem, SeedFields]] = {}


def seed_fields(problem: PlanningProblem) -> SeedFields:
    """The fields of :func:`lattice_seed` for ``problem`` (kept for the last problem).

    Map preprocessing, like the field guide: built before a budget starts.
    """
    from stairkit.planner.offline.optimal import heuristic_reference, problem_field

    held = _FIELDS.get(id(problem))
    if held is not None and held[0] is problem:
        return held[1]
    _FIELDS.clear()
    start = time.perf_counter()
    field = problem_field(problem)
    stance, cuts = problem_guides(problem, field)
    h0 = heuristic_reference(field, stance, problem.start_support, problem.support_foot, None)
    fields = SeedFields(build_bounds(field, stance), cuts, int(h0),
                        time.perf_counter() - start)
    _FIELDS[id(problem)] = (problem, fields)
    return fields


def _prologue(problem: PlanningProblem, expansions: int
              ) -> tuple[SeedFields, float, Seed | None]:
    """What both searches start with: the fields and the search's start time [s].

    The third value is the empty seed to return when there is nothing to search (no
    expansion allowed, or the fields prove the goal unreachable), else None.
    """
    fields = seed_fields(problem)
    start = time.perf_counter()
    nothing = Seed(None, -1, 0, 0.0) if fields.h0 < 0 or expansions <= 0 else None
    return fields, start, nothing


def lattice_seed(problem: PlanningProblem, budget: float | None, expansions: int,
                 weight: float) -> Seed:
    """Weighted best-first search of the lattice for ``budget`` [s] or ``expansions``.

    The optimal planner's compiled loop (:func:`~stairkit.planner.offline.optimal_kernel.
    best_first`) over :func:`seed_fields`, queued by g + w h (w rounded to quarters), with
    at most ``expansions`` stored stances' worth of memory.

    Args:
        problem: The planning problem.
        budget: Wall-time bound of the search [s] (None: ``expansions`` only, deterministic).
        expansions: Expansion bound.
        weight: The weight w of the queue order g + w h.
    """
    fields, start, nothing = _prologue(problem, expansions)
    if nothing is not None:
        return nothing
    w_num, w_den = weight_fraction(weight)
    lat = rooted_lattice(24 * expansions + 64, _F_MAX, problem.start_swing,
                         problem.start_support, problem.support_foot)
    f0 = w_num * fields.h0
    if f0 >= _F_MAX:
        return Seed(None, -1, 0, time.perf_counter() - start)
    lat.heads[f0], lat.next_in_bucket[0] = 0, -1
    lat.counts[C_FMIN] = f0
    chunks = IterationChunks(budget, None if budget is not None else expansions, start,
                             _CHUNK_FIRST)
    terrain, search = problem.terrain(), problem.search
    gx, gy = problem.goal_center
    while lat.counts[C_STATUS] == STATUS_RUNNING and lat.counts[C_EXPANSIONS] < expansions:
        todo = min(chunks.next_size(), expansions - int(lat.counts[C_EXPANSIONS]))
        if todo <= 0:
            break
        t0 = time.perf_counter()
        ran = best_first(todo, terrain, search, problem.prim_right, problem.prim_left,
                         fields.bounds, fields.cuts, gx, gy, problem.goal_radius, lat,
                         w_num, w_den)
        chunks.record(ran, time.perf_counter() - t0)
    done = int(lat.counts[C_EXPANSIONS])
    if lat.counts[C_STATUS] != STATUS_FOUND:
        return Seed(None, -1, done, time.perf_counter() - start)
    chain = [int(lat.counts[C_FOUND])]
    while lat.parent[chain[-1]] >= 0:
        chain.append(int(lat.parent[chain[-1]]))
    chain.reverse()
    poses = [problem.start_swing.copy()] + [lat.sup[v].copy() for v in chain]
    return Seed(poses, len(chain) - 1, done, time.perf_counter() - start)


def seed_tree(tree: TreeArrays, terrain: Terrain, search: SearchParams,
              poses: list[np.ndarray]) -> int:
    """Insert a plan's footsteps after the start stance as a branch of a fresh tree.

    Returns:
        How many footsteps were added (each tested like a loop iteration's candidate; the
        branch stops at the first that fails).
    """
    chain = np.ascontiguousarray(np.asarray(poses[2:], dtype=np.float64).reshape(-1, 4))
    while tree.cost.shape[0] - tree.n < chain.shape[0] + 1:
        grow_tree(tree)
    return int(insert_branch(chain, terrain, search, tree.view()))


_DENSE: dict[int, tuple[PlanningProblem, tuple[Any, Any, np.ndarray, np.ndarray]]] = {}


def _stance_inputs(problem: PlanningProblem) -> tuple[Any, Any, np.ndarray, np.ndarray]:
    """Terrain, search numbers and the two dense step sets of a problem (kept for the last)."""
    from stairkit.planner.offline.rrtstar import adjust_options, search_inputs

    held = _DENSE.get(id(problem))
    if held is not None and held[0] is problem:
        return held[1]
    _DENSE.clear()
    terrain, search = search_inputs(problem)
    shift = min(adjust_options(problem)[0], SEED_ADJUST_SHIFT)
    search = search._replace(adjust=adjust_offsets(shift, 0.0, problem.resolution))
    r2 = np.asarray(search.r2)
    inputs = (terrain, search, dense_primitives(problem.prim_right, r2, True),
              dense_primitives(problem.prim_left, r2, False))
    _DENSE[id(problem)] = (problem, inputs)
    return inputs


def stance_seed(problem: PlanningProblem, budget: float | None, expansions: int,
                weight: float, dense: bool = True) -> Seed:
    """Best-first search over stances with R2-dense steps, for ``budget`` [s] or ``expansions``.

    :mod:`~stairkit.planner.offline.stance_search`.

    The catalogue plus a grid over R2's admissible steps, a candidate failing R1 adjusted by
    shifts of at most :data:`SEED_ADJUST_SHIFT` (none with ``adjust_shift: 0``), every step
    tested by RRT*'s kernels; queue order g + w h over :func:`seed_fields`, and, with
    ``dense``, the dense stance field where it is held or once the search has run
    :data:`~stairkit.planner.offline.seed_dense.SEED_DENSE_AFTER` expansions without a plan
    (:mod:`~stairkit.planner.offline.seed_dense`: built within the search's budget when it
    fits, the search then starting again from the root with it, or going on re-keyed with
    ``SEED_DENSE_REQUEUE``; when it does not fit, the search goes on without it).

    Args:
        problem: The planning problem.
        budget: Wall-time bound of the search [s] (None: ``expansions`` only, deterministic).
        expansions: Expansion bound.
        weight: The weight w of the queue order g + w h.
        dense: Whether the bound may read the dense stance field (False: the distance and
            stance fields only, main's search before rrt22).
    """
    inputs = _stance_inputs(problem)
    fields, start, nothing = _prologue(problem, expansions)
    if nothing is not None:
        return nothing
    chunks = IterationChunks(budget, None if budget is not None else expansions, start,
                             _CHUNK_FIRST)
    held = dense_rules.held_dense(problem) if dense else None
    slow = dense and dense_rules.SEED_DENSE_FIELD and held is None  # read at the call
    bound = held or NO_DENSE_FIELD
    arr = _stances(inputs, fields.bounds, bound, weight,
                   min(expansions, dense_rules.SEED_DENSE_AFTER) if slow else expansions,
                   chunks, _root_stances(problem, inputs, expansions))
    before, field_s = 0, 0.0
    if (slow and arr.counts[S_STATUS] in (RUNNING, FULL)
            and int(arr.counts[S_EXPANSIONS]) < expansions):
        left = None if budget is None else budget - (time.perf_counter() - start)
        if left is None or left > 0.0:
            if dense_rules.dense_fits(left, fields.time_s):
                t0 = time.perf_counter()
                bound = dense_rules.seed_dense(problem)
                field_s = time.perf_counter() - t0
                if dense_rules.SEED_DENSE_REQUEUE:  # the open states re-keyed (rrt23)
                    requeue(fields.bounds, bound, float(weight), arr)
                else:  # from the root again with the field (rrt22)
                    before = int(arr.counts[S_EXPANSIONS])
                    arr = _root_stances(problem, inputs, expansions - before)
            # a field that does not fit: the search goes on with the bound it had
            arr = _stances(inputs, fields.bounds, bound, weight, expansions - before, chunks,
                           arr)
    poses = search_chain(arr) if arr.counts[S_STATUS] == FOUND else None
    steps = len(poses) - 2 if poses is not None else -1
    return Seed(poses, steps, before + int(arr.counts[S_EXPANSIONS]),
                time.perf_counter() - start, field_s=field_s)


def _root_stances(problem: PlanningProblem, inputs: tuple[Any, Any, np.ndarray, np.ndarray],
                  expansions: int) -> StanceArrays:
    """A stance search's arrays for ``expansions`` (they grow), the root queued."""
    return allocate_stances(min(10 * expansions, _STANCES_FIRST)
                            + 2 * max(inputs[2].shape[0], inputs[3].shape[0]),
                            problem.start_swing, problem.start_support, problem.support_foot)


def _stances(inputs: tuple[Any, Any, np.ndarray, np.ndarray], bounds: Bounds,
             dense: DenseField, weight: float, expansions: int, chunks: IterationChunks,
             arr: StanceArrays) -> StanceArrays:
    """Run the stance search ``arr`` on to ``expansions`` in all, in ``chunks``' budget.

    Returns the search's arrays (new ones when they grew).
    """
    terrain, search, dense_right, dense_left = inputs
    while arr.counts[S_STATUS] in (RUNNING, FULL) and arr.counts[S_EXPANSIONS] < expansions:
        if arr.counts[S_STATUS] == FULL:  # room for every state an expansion may add
            arr = grow_stances(arr, 2 * arr.sup.shape[0])
        todo = min(chunks.next_size(), expansions - int(arr.counts[S_EXPANSIONS]))
        if todo <= 0:
            break
        t0 = time.perf_counter()
        ran = stance_search(todo, terrain, search, dense_right, dense_left, bounds, dense,
                            float(weight), arr)
        chunks.record(ran, time.perf_counter() - t0)
    return arr


def find_seed(problem: PlanningProblem, budget: float | None, expansions: int,
              weight: float, dense: bool = True) -> Seed:
    """The seed search ``seed_search`` names: :func:`stance_seed` or :func:`lattice_seed`.

    ``dense`` is passed on to :func:`stance_seed`.
    """
    if seed_search(problem) == "lattice":
        return lattice_seed(problem, budget, expansions, weight)
    return stance_seed(problem, budget, expansions, weight, dense)


def anytime_seed(problem: PlanningProblem, budget: float | None, expansions: int,
                 weight: float, first_budget: float | None = None,
                 first_expansions: int | None = None) -> tuple[Seed, dict[str, float]]:
    """:func:`find_seed` at ``weight``, then at :data:`SEED_REFINE_WEIGHT` in what is left.

    The first search finds a plan fast (a large w), within ``first_budget`` [s] and
    ``first_expansions`` (absent: ``budget`` and ``expansions``; :func:`first_bounds`:
    while it holds no plan it may go on past the share); once it holds one and ``weight``
    is larger than :data:`SEED_REFINE_WEIGHT`, a second search with that weight gets the
    rest of the share's bounds (``budget`` [s] less the first's time, less its dense
    field's build with ``SEED_DENSE_CREDIT``; ``expansions`` less its expansions, at most
    ``SEED_REFINE_RATIO`` times them; nothing when the first used them up) and its plan
    replaces the first's when it has fewer steps. Neither draws a random number; with
    ``budget`` None both are deterministic.

    Returns:
        The seed to insert (the shorter plan; the first when the second finds none), and
        ``seed_first_steps`` (the first search's steps, -1: none), ``seed_field_s`` (its
        dense field's build [s], 0: not built), ``refine_steps`` (-1: none found or not
        run), ``refine_expansions``, ``refine_time_s`` of the second search.
    """
    first = find_seed(problem, budget if first_budget is None else first_budget,
                      expansions if first_expansions is None else first_expansions, weight)
    stats = {"seed_first_steps": first.steps, "seed_field_s": first.field_s,
             "refine_steps": -1, "refine_expansions": 0, "refine_time_s": 0.0}
    left = min(expansions - first.expansions, int(SEED_REFINE_RATIO * first.expansions))
    credit = first.field_s if dense_rules.SEED_DENSE_CREDIT else 0.0  # rrt23: off
    time_left = None if budget is None else budget - (first.time_s - credit)
    if (first.poses is None or weight <= SEED_REFINE_WEIGHT or left <= 0
            or (time_left is not None and time_left <= 0.0)):
        return first, stats
    # the stance field only (rrt22): the dense field bounds lattice plans, and shorter
    # off-lattice plans lie where it rates stances farther (docs/planner.md, "Seed search")
    second = find_seed(problem, time_left, left, SEED_REFINE_WEIGHT, dense=False)
    stats.update({"refine_steps": second.steps, "refine_expansions": second.expansions,
                  "refine_time_s": second.time_s})
    if second.poses is not None and second.steps < first.steps:
        return Seed(second.poses, second.steps, first.expansions + second.expansions,
                    first.time_s + second.time_s), stats
    return Seed(first.poses, first.steps, first.expansions + second.expansions,
                first.time_s + second.time_s), stats
