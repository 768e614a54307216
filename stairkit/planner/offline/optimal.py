"""Optimal reference planner (``--planner optimal``): fewest steps of a lattice, or a proof.

Two lattices (the ``optimal_lattice`` planner key): ``dense`` (the default since
planner23, :mod:`~stairkit.planner.offline.optimal_dense`: every R2 step between the poses
of a 2 cm / 0.1 rad grid, which holds plans where the catalogue's does not, with as few or
fewer steps on every hard and bundled world measured: docs/planner.md) and ``catalogue``
(this module's search, below).

Best-first search (A*) over stances reached by the robot's catalogue from the start, every
candidate tested by R1-R3 with the RRT* kernels, stances merged on quantized poses
(:mod:`~stairkit.planner.offline.optimal_kernel`), guided by the distance field of
:mod:`~stairkit.planner.kernels.distance_field` (an admissible, consistent lower bound on
the steps left). It returns a plan with the minimum number of steps of that lattice, or a
proof that the lattice holds none: the field already shows the goal unreachable, or every
stance the field does not rule out was expanded. Memory is bounded by ``max_states``
stored stances (planner key, default :data:`DEFAULT_MAX_STATES`, about 75 bytes each): the
search then stops with a clear reason instead of exhausting the machine.

:func:`~stairkit.planner.offline.optimal_reference.search_reference` is the readable
Python twin of the compiled loop (same order, same result), used by the tests.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from stairkit.errors import PlannerError
from stairkit.planner.kernels.distance_field import (
    DistanceField,
    block_of,
    build_distance_field,
    double_step,
)
from stairkit.planner.kernels.fine_double import NO_DOUBLE
from stairkit.planner.kernels.fine_field import NO_FINE, FineField
from stairkit.planner.kernels.stance_field import StanceField
from stairkit.planner.offline.budget import IterationChunks
from stairkit.planner.offline.optimal_heuristic import (
    build_bounds,
    lower_bound_reference,
    problem_double,
    problem_fine,
    problem_guides,
)
from stairkit.planner.offline.optimal_kernel import (
    C_CLOSEST,
    C_EXPANSIONS,
    C_FMIN,
    C_FOUND,
    C_REJECT,
    C_STATES,
    C_STATUS,
    COARSE_EXPANSIONS,
    DOUBLE_EXPANSIONS,
    STATUS_EXHAUSTED,
    STATUS_FOUND,
    STATUS_FULL,
    best_first,
    requeue,
    rooted_lattice,
    weight_fraction,
)
from stairkit.planner.problem import PlanningProblem
from stairkit.planner.search import SearchResult, TreeDrawing
from stairkit.robot.params import PlannerParams
from stairkit.world.planner_keys import DEFAULT_MAX_STATES

__all__ = ["optimal_search", "LATTICES", "optimal_lattice", "DEFAULT_MAX_STATES",
           "BYTES_PER_STATE", "REQUIREMENTS",
           "OptimalResult", "problem_field", "run_optimal",
           "heuristic_reference", "max_states", "optimal_weight", "COARSE_EXPANSIONS",
           "FINE_COST_RATIO", "fine_fits", "DOUBLE_EXPANSIONS"]

#: Values of the ``optimal_lattice`` planner key (the first: the default).
LATTICES = ("dense", "catalogue")
#: Memory of one stored stance, its hash slots included (about) [bytes].
BYTES_PER_STATE = 75
#: Names of the rejection counters, in the order of the kernel's ``C_REJECT`` entries.
REQUIREMENTS = ("R1", "R2", "body", "swing")
#: Estimated cost of building the fine field over that of the stance field (:func:`fine_fits`).
FINE_COST_RATIO = 3.0
_F_MAX = 1 << 16
_CHUNK_FIRST = 64


@dataclass(frozen=True)
class OptimalResult:
    """Outcome of :func:`run_optimal`.

    Attributes:
        poses: Footsteps of the plan (initial swing and support first), or None.
        apexes: Swing apex of each step [m].
        steps: Number of steps (-1 without a plan).
        status: ``found``, ``no-plan`` (proof), ``unreachable`` (proof by the field alone),
            ``memory`` (the state bound was hit) or ``stopped`` (budget or expansions).
        reason: One sentence for the user (empty when found).
        expansions: Stances expanded.
        states: Stances stored.
        time_s: Wall time of the search, the field included [s].
        closest_goal_distance: Smallest distance of a support footstep to the goal centre [m].
        closest: The stored stance nearest the goal: (swing, support) poses and support foot.
        rejects: Candidates rejected by each of :data:`REQUIREMENTS`.
        drawing: The stored stances, for plan.png and tree.ply.
        field: The distance field used.
        stance: The stance field used.
        lower_bound: Fewest steps the lattice's plans can have, proven by the search so far:
            the plan's steps when found; when stopped or at the memory bound, the lowest
            f = g + h of the queue (the heuristic is admissible and consistent, so every
            plan of the lattice has at least that many steps); -1 after a proof.
        h0: The heuristic's bound at the start stance (-1: unreachable).
        weight: The ``optimal_weight`` w of the search (1: the fewest steps; w > 1: at most
            w times them).
        fine: The fine field used.
        double: The double-step field used (:mod:`~stairkit.planner.kernels.fine_double`).
    """

    poses: list[np.ndarray] | None
    apexes: list[float]
    steps: int
    status: str
    reason: str
    expansions: int
    states: int
    time_s: float
    closest_goal_distance: float
    closest: tuple[np.ndarray, np.ndarray, int]
    rejects: dict[str, int]
    drawing: TreeDrawing
    field: DistanceField
    stance: StanceField
    lower_bound: int = -1
    h0: int = -1
    weight: float = 1.0
    fine: FineField = NO_FINE
    double: FineField = NO_DOUBLE


def max_states(problem: PlanningProblem) -> int:
    """The ``max_states`` planner key (default :data:`DEFAULT_MAX_STATES`).

    Raises:
        PlannerError: If it is not a positive whole number.
    """
    value = problem.params.extra.get("max_states", DEFAULT_MAX_STATES)
    if (isinstance(value, bool) or not isinstance(value, (int, float)) or value < 1
            or not float(value).is_integer()):
        raise PlannerError(f"planner.max_states: expected a positive integer, got {value!r}")
    return int(value)


def optimal_weight(problem: PlanningProblem) -> tuple[int, int]:
    """The ``optimal_weight`` planner key w as (numerator, denominator) (1, 1: optimal).

    w > 1 is rounded to quarters: the search is weighted A* on the same lattice and
    heuristic, and its plan has at most w times the lattice's fewest steps.

    Raises:
        PlannerError: If it is not a number in [1, 10].
    """
    value = problem.params.extra.get("optimal_weight", 1.0)
    if (isinstance(value, bool) or not isinstance(value, (int, float))
            or not 1.0 <= value <= 10.0):
        raise PlannerError(f"planner.optimal_weight: expected a number in [1, 10], "
                           f"got {value!r}")
    return weight_fraction(float(value))


def optimal_lattice(params: PlannerParams) -> str:
    """The ``optimal_lattice`` planner key of ``params``: ``dense`` (default) or ``catalogue``.

    Raises:
        PlannerError: If it is neither.
    """
    value = params.extra.get("optimal_lattice", LATTICES[0])
    if value not in LATTICES:
        raise PlannerError(f"planner.optimal_lattice: expected one of {', '.join(LATTICES)}, "
                           f"got {value!r}")
    return str(value)


def problem_field(problem: PlanningProblem) -> DistanceField:
    """The distance field of a problem (its map, catalogue, R2 height bounds and goal)."""
    params = problem.params
    return build_distance_field(problem.heights, problem.origin, problem.resolution,
                                float(problem.half_footprint[1]), params.longest_step,
                                double_step(problem.prim_right, problem.prim_left),
                                params.dz_plus, params.dz_minus, problem.goal_center,
                                problem.goal_radius)


def heuristic_reference(field: DistanceField, stance: StanceField, sup: np.ndarray,
                        foot: int, swg: np.ndarray | None, fine: FineField = NO_FINE,
                        double: FineField = NO_DOUBLE) -> int:
    """Lower bound on the steps left from stance (swg, sup); -1: the goal is unreachable.

    The readable twin of the compiled heuristic
    (:func:`~stairkit.planner.offline.optimal_heuristic.lower_bound_reference`).
    """
    return lower_bound_reference(field, stance, sup, foot, swg, fine, double)


def fine_fits(time_left: float, guides_s: float) -> bool:
    """Whether the fine field's build is expected to end within ``time_left`` [s].

    Its cost was 2.7-3.1 times that of the stance field and shortcuts (``guides_s`` [s],
    measured in the same run, hence under the same load) on the hard worlds (5 worlds,
    0.6-4.0 CPU s): :data:`FINE_COST_RATIO` times ``guides_s`` is the estimate.
    """
    return time_left >= FINE_COST_RATIO * guides_s


def run_optimal(problem: PlanningProblem, budget: float | None = None,
                expansions: int | None = None, field: DistanceField | None = None,
                coarse: int = COARSE_EXPANSIONS, double: int = DOUBLE_EXPANSIONS
                ) -> OptimalResult:
    """Search the lattice to the end, or until ``budget`` [s] / ``expansions`` / memory.

    The search starts with the cheap bounds (distance and stance fields), builds the fine
    field only if it has not ended after ``coarse`` expansions and its double-step field
    only if it has not ended after ``double``; the open states are re-keyed with each
    (:func:`~stairkit.planner.offline.optimal_kernel.requeue`), so the plan, the proofs and
    the bound proven hold as for a search with every field from the start (docs/planner.md,
    "Coarse first").

    Args:
        problem: The planning problem (its criterion is ignored: the cost is the steps).
        budget: Optional wall-time bound [s]; None: none.
        expansions: Optional exact expansion count (deterministic).
        field: A distance field already built for this problem.
        coarse: Expansions before the fine field is built (0: from the start). Under a
            wall ``budget`` it is built only if :func:`fine_fits` the time left; otherwise
            the search goes on with the coarse bounds (``--iterations`` runs always build it,
            so they stay deterministic).
        double: Expansions before the double-step field is built (at the earliest with the
            fine field). Not under a wall ``budget``: it costs 7-13 times the fine field,
            and at 10 s the search without it proved the same or higher bounds
            (docs/results.md, planner8).
    """
    start = time.perf_counter()
    field = field if field is not None else problem_field(problem)
    t_guides = time.perf_counter()
    stance, cuts = problem_guides(problem, field)
    t_guides = time.perf_counter() - t_guides
    fine = problem_fine(problem, field, stance, cuts) if coarse <= 0 else NO_FINE
    dbl = (problem_double(problem, field, stance, cuts, fine)
           if coarse <= 0 and double <= 0 else NO_DOUBLE)
    bounds = build_bounds(field, stance, fine, dbl)
    cap = max_states(problem)
    lat = rooted_lattice(cap, _F_MAX, problem.start_swing, problem.start_support,
                         problem.support_foot)
    s0, foot0 = problem.start_support, problem.support_foot
    h0 = heuristic_reference(field, stance, s0, foot0, None, fine, dbl)
    w_num, w_den = optimal_weight(problem)
    if h0 >= 0:
        lat.heads[w_num * h0], lat.next_in_bucket[0] = 0, -1
        lat.counts[C_FMIN] = w_num * h0
        chunks = IterationChunks(None if expansions is not None else budget, expansions,
                                 start, _CHUNK_FIRST)
        unbounded = budget is None and expansions is None
        timed = expansions is None and budget is not None
        terrain, search = problem.terrain(), problem.search
        gx, gy = problem.goal_center
        while lat.counts[C_STATUS] == 0:
            todo = 1 << 30 if unbounded else chunks.next_size()
            if todo <= 0:
                break
            done = int(lat.counts[C_EXPANSIONS])
            if fine is NO_FINE and coarse - done <= 0:
                if timed and not fine_fits(chunks.left(), t_guides):
                    coarse = double = 1 << 62  # the budget ends first: go on coarse
                    continue
                fine = problem_fine(problem, field, stance, cuts)
            elif fine is not NO_FINE and dbl is NO_DOUBLE and double - done <= 0:
                if timed:
                    double = 1 << 62  # not worth its cost within a wall budget: go on
                    continue
                dbl = problem_double(problem, field, stance, cuts, fine)
            else:
                if fine is NO_FINE:
                    todo = min(todo, coarse - done)
                elif dbl is NO_DOUBLE:
                    todo = min(todo, max(double - done, 1))
                t0 = time.perf_counter()
                ran = best_first(todo, terrain, search, problem.prim_right, problem.prim_left,
                                 bounds, cuts, gx, gy, problem.goal_radius, lat, w_num, w_den)
                chunks.record(ran, time.perf_counter() - t0)
                continue
            bounds = build_bounds(field, stance, fine, dbl)
            h0 = heuristic_reference(field, stance, s0, foot0, None, fine, dbl)
            if h0 < 0:
                break  # the fine field proves the start cut off from the goal
            requeue(lat, bounds, w_num, w_den)
    return _result(problem, field, stance, lat, h0, cap, time.perf_counter() - start,
                   (w_num, w_den), fine, dbl)


def _result(problem: PlanningProblem, field: DistanceField, stance: StanceField, lat, h0: int,
            cap: int, elapsed: float, weight: tuple[int, int] = (1, 1),
            fine: FineField = NO_FINE, double: FineField = NO_DOUBLE) -> OptimalResult:
    n = int(lat.counts[C_STATES])
    status_code = int(lat.counts[C_STATUS])
    rejects = {name: int(lat.counts[C_REJECT + i]) for i, name in enumerate(REQUIREMENTS)}
    gx, gy = problem.goal_center
    best = int(lat.counts[C_CLOSEST])
    closest_sup = lat.sup[best].copy()
    closest_swg = (problem.start_swing if lat.parent[best] < 0
                   else lat.sup[lat.parent[best]]).copy()
    closest_d = math.hypot(closest_sup[0] - gx, closest_sup[1] - gy)
    drawing = TreeDrawing(support=lat.sup[:n, :3].copy(), parent=lat.parent[:n].astype(np.int64),
                          foot=lat.foot[:n].astype(np.int8))
    expansions = int(lat.counts[C_EXPANSIONS])
    poses, apexes, steps, reason = None, [], -1, ""
    # Every queued state has f >= counts[C_FMIN] (lowered at each push, raised only past
    # empty buckets), so no plan of the lattice is shorter: the bound proven so far.
    lower = int(lat.counts[C_FMIN]) if h0 >= 0 else -1
    w = weight[0] / weight[1]
    if weight != (1, 1):  # the queue is ordered by g + w h: only the start's bound holds
        lower = h0
    if h0 < 0:
        status = "unreachable"
        reason = ("proof: the distance field shows the goal unreachable from the start "
                  "(no chain of footable cells within one step and the R2 rise of each other)"
                  if _hops_at(field, problem.start_support) < 0 else
                  "proof: the stance field shows the goal unreachable from the start (no "
                  "chain of catalogue steps, with their headings, on ground where a sole of "
                  "that heading fits and within the R2 rise of each other; on 4 cm blocks "
                  "or, for the headings near the start's, on 1 cm cells)")
    elif status_code == STATUS_FOUND:
        status = "found"
        chain = [int(lat.counts[C_FOUND])]
        while lat.parent[chain[-1]] >= 0:
            chain.append(int(lat.parent[chain[-1]]))
        chain.reverse()
        poses = [problem.start_swing.copy()] + [lat.sup[v].copy() for v in chain]
        apexes = [float(lat.apex[v]) for v in chain[1:]]
        steps = len(apexes)
        # Weighted: steps <= w * fewest, so the fewest are at least steps / w.
        lower = steps if weight == (1, 1) else max(h0, math.ceil(steps / w - 1e-9))
    elif status_code == STATUS_EXHAUSTED:
        status = "no-plan"
        reason = (f"proof: the catalogue lattice holds no plan: all {n} stances reachable "
                  f"from the start that the distance field does not rule out were expanded")
        lower = -1
    elif status_code == STATUS_FULL:
        status = "memory"
        reason = (f"memory bound: {n} stances stored (about {n * BYTES_PER_STATE / 1e6:.0f} MB,"
                  f" planner.max_states = {cap}) before the search ended; raise max_states in "
                  f"the world's or the robot's planner block; the lattice's plans have at "
                  f"least {lower} steps (bound at the start: {h0})")
    else:
        status = "stopped"
        reason = (f"stopped after {expansions} expansions, before the search ended; the "
                  f"lattice's plans have at least {lower} steps (bound at the start: {h0})")
    return OptimalResult(poses=poses, apexes=apexes, steps=steps, status=status, reason=reason,
                         expansions=expansions, states=n, time_s=elapsed,
                         closest_goal_distance=closest_d,
                         closest=(closest_swg, closest_sup, int(lat.foot[best])),
                         rejects=rejects, drawing=drawing, field=field, stance=stance,
                         lower_bound=lower, h0=h0, weight=w, fine=fine,
                         double=double)


def _hops_at(field: DistanceField, pose: np.ndarray) -> int:
    return int(field.hops[block_of(field, float(pose[0]), float(pose[1]))])


def optimal_search(problem: PlanningProblem, budget: float | None = None,
                   expansions: int | None = None) -> SearchResult:
    """The ``optimal_lattice`` key's search as the result of all planners.

    :func:`~stairkit.planner.offline.optimal_dense.run_dense` (``dense``) or
    :func:`run_optimal` (``catalogue``), as a :class:`~stairkit.planner.search.SearchResult`.
    """
    if optimal_lattice(problem.params) == "dense":
        from stairkit.planner.offline.optimal_dense import run_dense

        best = run_dense(problem, budget=budget, expansions=expansions)
    else:
        best = run_optimal(problem, budget=budget, expansions=expansions)
    swg, sup, _ = best.closest
    return SearchResult(
        planner="optimal", poses=best.poses, apexes=best.apexes,
        cost=float(best.steps) if best.poses is not None else float("inf"),
        iterations=best.expansions, tree_size=best.states, time_s=best.time_s,
        closest_goal_distance=best.closest_goal_distance, closest_stance=np.stack([swg, sup]),
        rejections=best.rejects, drawing=best.drawing,
        infeasible=best.status in ("no-plan", "unreachable"), reason=best.reason,
        stats={"states": best.states, "lower_bound": best.lower_bound, "h0": best.h0,
               "optimal_weight": best.weight})
