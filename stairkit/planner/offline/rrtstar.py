"""Off-line RRT* footstep planner driver (paper §3.2, Algorithm 1).

:func:`run_rrtstar` roots the tree at the initial stance, calls the compiled loop
:func:`~stairkit.planner.kernels.expand.expand_offline` in chunks until the budget is spent
(wall time) or exactly N iterations ran (deterministic), and retrieves the best plan by
eq. (8) into a :class:`~stairkit.planner.search.SearchResult`.
:func:`warm_up` compiles (or loads from the numba cache) the tree's kernels and those of the
seed search the parameters name on a tiny map, so that compilation never eats into a timed
budget.
"""

from __future__ import annotations

import time

import numpy as np

from stairkit.errors import PlannerError
from stairkit.planner.kernels.adjust import adjust_offsets, footable_within_tolerance
from stairkit.planner.kernels.expand import NO_BRANCH, compile_selection, expand_offline
from stairkit.planner.kernels.guide import NO_GUIDE, FieldGuide, field_guide, tree_level
from stairkit.planner.kernels.guide_field import guide_hops
from stairkit.planner.kernels.params import NO_CELLS, SearchParams, Terrain
from stairkit.planner.kernels.rng import seed_state
from stairkit.planner.kernels.spatial import make_grid_geometry
from stairkit.planner.kernels.tree import GRID_CELL, TreeArrays, allocate_tree, grow_tree
from stairkit.planner.offline.budget import IterationChunks
from stairkit.planner.offline.refine import (
    REFINE_AT,
    REFINE_MIN_S,
    REFINE_SHARE,
    prepare_refinement,
    refine_plan,
    refine_seed,
    refine_tree,
)
from stairkit.planner.offline.seeding import (
    anytime_seed,
    lattice_seed,
    seed_bounds,
    seed_fields,
    seed_options,
    seed_tree,
    stance_seed,
)
from stairkit.planner.offline.stance_arrays import allocate_stances, grow_stances
from stairkit.planner.problem import PlanningProblem, build_problem
from stairkit.planner.search import SearchResult, rejection_counts, tree_branch, tree_drawing
from stairkit.robot.params import PlannerParams

__all__ = [
    "run_rrtstar", "warm_up", "warm_up_fields", "warm_up_selection", "warm_up_seed",
    "seed_search_of", "compile_time", "goal_vertices", "new_tree", "field_options",
    "adjust_options", "keep_subtrees", "problem_guide", "search_inputs",
]

_CHUNK_FIRST = 64  # iterations of the first call of a budgeted run
_WARM: dict[str, float] = {}


_HELD: dict[int, tuple[PlanningProblem, FieldGuide, np.ndarray]] = {}


def adjust_options(problem: PlanningProblem) -> tuple[float, float]:
    """``adjust_shift`` [m] and ``adjust_turn`` [rad] of the planner block (0: none)."""
    extra = problem.params.extra
    return float(extra.get("adjust_shift", 0.0)), float(extra.get("adjust_turn", 0.0))


def keep_subtrees(problem: PlanningProblem) -> bool:
    """``keep_subtrees`` of the planner block; absent: true with field-guided sampling.

    A rewire that would fail a child's swing is then not made, instead of removing the
    child's subtree (footnote 8): the seeded plan's branch is never lost (docs/planner.md).
    The paper preset sets it false.
    """
    extra = problem.params.extra
    return bool(extra.get("keep_subtrees", float(extra.get("field_bias", 0.0)) > 0.0))


def field_options(problem: PlanningProblem) -> tuple[float, float, float]:
    """``field_bias``, ``field_spread``, ``field_k_mu`` of the planner block (0: no guide).

    The guide field bounds the *steps* left, so it aims samples along the fewest-steps
    route; a criterion without a steps term (``height``, ``clearance``, their sums) may
    prefer another route (Fig. 9: the least-height plan goes round the staircase), and
    guiding toward the fewest steps would starve it: the guide is off for such criteria.
    """
    extra = problem.params.extra
    if float(problem.weights[0]) <= 0.0:
        return 0.0, 0.0, 0.0
    return (float(extra.get("field_bias", 0.0)), float(extra.get("field_spread", 0.0)),
            float(extra.get("field_k_mu", 0.0)))


def _build_guide(problem: PlanningProblem, footable: np.ndarray | None = None) -> FieldGuide:
    params, search = problem.params, problem.search
    hops, side = guide_hops(problem.heights, problem.origin, problem.resolution,
                            search.half_width, params.longest_step, params.dz_plus,
                            params.dz_minus, search.z_b, search.r_b, problem.goal_center,
                            problem.goal_radius, footable)
    return field_guide(hops, problem.origin, side)


def _held(problem: PlanningProblem) -> tuple[FieldGuide, np.ndarray]:
    """The field guide and footable cells of a problem, built once (for the last problem)."""
    held = _HELD.get(id(problem))
    if held is None or held[0] is not problem:
        _HELD.clear()
        guided, adjusted = field_options(problem)[0] > 0.0, adjust_options(problem)[0] > 0.0
        cells = (footable_within_tolerance(problem.heights, problem.resolution,
                                           problem.search.half_width)
                 if guided or adjusted else None)
        guide = _build_guide(problem, cells) if guided else NO_GUIDE
        held = (problem, guide, cells if adjusted and cells is not None else NO_CELLS)
        _HELD[id(problem)] = held
    return held[1], held[2]


def problem_guide(problem: PlanningProblem) -> FieldGuide:
    """The field guide of a problem (:data:`NO_GUIDE` when ``field_bias`` is 0)."""
    return _held(problem)[0]


def search_inputs(problem: PlanningProblem, fields: bool = True) -> tuple[Terrain, SearchParams]:
    """The terrain (field guide, footable cells) and the search numbers of an off-line run.

    Args:
        problem: The planning problem.
        fields: Build the field guide and the footable cells the problem asks for (else
            :data:`NO_GUIDE` and :data:`NO_CELLS`, arrays of the same types: what a
            warm-up that only compiles the loop passes).
    """
    bias, spread, k_mu = field_options(problem)
    shift, turn = adjust_options(problem)
    guide, footable = _held(problem) if fields else (NO_GUIDE, NO_CELLS)
    terrain = problem.terrain()._replace(guide=guide, footable=footable)
    return terrain, problem.search._replace(
        field_bias=bias, field_spread=spread, field_k_mu=k_mu,
        adjust=adjust_offsets(shift, turn, problem.resolution),
        keep_subtrees=keep_subtrees(problem))


def _call(inputs: tuple[Terrain, SearchParams], problem: PlanningProblem, tree: TreeArrays,
          rng: np.ndarray, n_iter: int) -> int:
    return int(expand_offline(n_iter, inputs[0], inputs[1], problem.prim_right,
                              problem.prim_left, rng, tree.view(), NO_BRANCH))


def goal_vertices(problem: PlanningProblem, tree: TreeArrays) -> tuple[np.ndarray, np.ndarray]:
    """Alive vertices whose support point lies in the goal disc, and all distances.

    Returns:
        (indices of V_goal, planar distance of every used slot's support to the goal centre).
    """
    n = tree.n
    gx, gy = problem.goal_center
    dist = np.hypot(tree.sup[:n, 0] - gx, tree.sup[:n, 1] - gy)
    dist[tree.alive[:n] == 0] = np.inf
    return np.flatnonzero(dist <= problem.goal_radius), dist


def new_tree(problem: PlanningProblem, capacity: int = 4096) -> TreeArrays:
    """A tree rooted at the problem's initial stance."""
    x0, y0, x1, y1 = problem.extent
    geo = make_grid_geometry(x0, y0, x1, y1, GRID_CELL)
    return allocate_tree(problem.start_swing, problem.start_support, problem.support_foot,
                         geo, capacity)


def run_rrtstar(problem: PlanningProblem, budget: float | None = None,
                iterations: int | None = None, seed: int = 0,
                tree: TreeArrays | None = None) -> SearchResult:
    """Expand the tree for a wall-time ``budget`` [s] or exactly ``iterations``.

    Args:
        problem: The planning problem.
        budget: Wall-time budget [s] (ignored when ``iterations`` is given).
        iterations: Exact number of iterations: the run is then deterministic.
        seed: Random seed.
        tree: A tree to keep expanding (default: a new one rooted at the start stance).

    Raises:
        PlannerError: If neither a positive budget nor a positive iteration count is given.
    """
    if iterations is None and (budget is None or not budget > 0):
        raise PlannerError(f"budget: expected a positive number of seconds, got {budget!r}")
    if iterations is not None and iterations < 0:
        raise PlannerError(f"iterations: expected a non-negative integer, got {iterations}")
    warm_up(problem.params, problem.foot_size)
    fresh = tree is None
    tree = tree if tree is not None else new_tree(problem)
    rng = seed_state(seed)
    # The field guide and footable cells are map preprocessing, built before the budget
    # starts like the distance field's proof (docs/planner.md, "Field-guided sampling").
    inputs = search_inputs(problem)
    seed_expansions, seed_weight, seed_share = seed_options(problem)
    seeding = fresh and seed_expansions > 0 and (iterations is not None or seed_share > 0.0)
    if seeding:
        seed_fields(problem)  # map preprocessing too
        prepare_refinement(problem)
    start, cpu_start = time.perf_counter(), time.process_time()
    if inputs[0].guide.order.shape[0]:
        tree.counts[8] = tree_level(inputs[0].guide, tree.sup[:tree.n], tree.alive[:tree.n],
                                    (*problem.goal_center, problem.goal_radius))
    stats: dict[str, float] = {}
    if seeding:
        # A bounded part of the run on a seed search (docs/planner.md, "Seed search").
        bounds = seed_bounds(seed_expansions, seed_share, budget, iterations)
        lattice, refine = anytime_seed(problem, bounds.seconds, bounds.expansions,
                                       seed_weight, bounds.first_seconds,
                                       bounds.first_expansions)
        stats = {"seed_steps": lattice.steps, "seed_expansions": lattice.expansions,
                 "seed_time_s": lattice.time_s, **refine}
        seeded = lattice.poses
        tube = (refine_seed(problem, seeded, budget, iterations, start, stats, cpu_start)
                if seeded is not None else None)
        inserted = -1
        if tube is not None:  # the shorter plan; the seed's too if a step of it fails
            inserted = stats["tube_inserted"] = seed_tree(tree, inputs[0], inputs[1], tube)
        if seeded is not None and (tube is None or inserted < len(tube) - 2):
            inserted = seed_tree(tree, inputs[0], inputs[1], seeded)
        stats["seed_inserted"] = inserted
        if "tube_h0" in stats:
            stats.setdefault("tube_inserted", -1)
    chunks = IterationChunks(budget, iterations, start, _CHUNK_FIRST, budget_fraction=0.01)
    # else the plan refinement runs once, when the tree holds a plan at or after REFINE_AT
    # of the run; draws no random number
    pending = seeding and "tube_h0" not in stats and "tube_skipped" not in stats
    refine_iter = int(REFINE_AT * iterations) if iterations is not None else 0
    while (todo := chunks.next_size()) > 0:
        if pending and (chunks.done >= refine_iter if iterations is not None else
                        time.perf_counter() - start >= REFINE_AT * float(budget or 0.0)):
            seconds = (None if iterations is not None else
                       min(REFINE_SHARE * float(budget or 0.0), 0.5 * chunks.left()))
            allowed = int(REFINE_SHARE * iterations) if iterations is not None else 1 << 40
            pending = (seconds is None or seconds >= REFINE_MIN_S) and not refine_tree(
                problem, inputs, tree, seconds, allowed, stats)
            if (todo := chunks.next_size()) <= 0:
                break
        elif pending and iterations is not None:
            todo = min(todo, refine_iter - chunks.done)
        t0 = time.perf_counter()
        ran = _call(inputs, problem, tree, rng, todo)
        if ran < todo:
            grow_tree(tree)
        chunks.record(ran, time.perf_counter() - t0)
    done = chunks.done
    elapsed = time.perf_counter() - start
    goal, dist = goal_vertices(problem, tree)
    closest = int(np.argmin(dist)) if dist.size else 0
    poses: list[np.ndarray] | None = None
    apexes: list[float] = []
    cost = float("inf")
    if goal.size:
        poses, apexes, cost = tree_branch(tree, int(goal[np.argmin(tree.cost[goal])]))
    return SearchResult(
        planner="rrtstar", poses=poses, apexes=apexes, cost=cost, iterations=done,
        tree_size=tree.size, time_s=elapsed,
        closest_goal_distance=float(dist[closest]) if dist.size else float("inf"),
        closest_stance=np.stack([tree.swg[closest], tree.sup[closest]]),
        rejections=rejection_counts(tree.counts), drawing=tree_drawing(tree), tree=tree,
        reason="" if goal.size else "no vertex reached the goal disc within the budget",
        stats=stats)


def _warm_problem(params: PlannerParams, foot_size: tuple[float, float]) -> PlanningProblem:
    """The problem the warm-ups compile on: a 0.8 m flat map (only argument types matter)."""
    heights = np.zeros((40, 40), dtype=np.float32)
    return build_problem(heights, (0.0, 0.0), 0.02, np.ones_like(heights),
                         (0.4, 0.525, 0.0, 0.0), (0.4, 0.275, 0.0, 0.0), "right",
                         (0.6, 0.4), 0.1, params, foot_size, "steps+height+clearance")


def seed_search_of(params: PlannerParams) -> str:
    """The seed search ``params`` name (``seed_search``: ``stances``, absent, or ``lattice``)."""
    return "lattice" if params.extra.get("seed_search") == "lattice" else "stances"


def warm_up_seed(params: PlannerParams, foot_size: tuple[float, float],
                 search: str | None = None) -> float:
    """Compile or load one seed search's kernels (its fields and search loop) once.

    Args:
        params: Planner parameters (their types select the compiled signatures).
        foot_size: Sole length and width [m].
        search: ``stances`` or ``lattice`` (default: the one ``params`` name,
            :func:`seed_search_of`). Only that search is compiled: the stance search (the
            default seed) never runs the lattice's loop, whose kernels cost about 5 CPU s
            more on a cold cache.

    Returns:
        The time it took [s] (0 when this process already warmed that search).
    """
    search = search or seed_search_of(params)
    key = f"seed:{search}"
    if key in _WARM:
        return 0.0
    start = time.perf_counter()
    problem = _warm_problem(params, foot_size)
    if search == "lattice":
        lattice_seed(problem, None, 50, 2.0)
    else:
        stance_seed(problem, None, 50, 2.0)
        # the plan refinement's tube search (the dense lattice's fields and loop)
        far = np.array([0.6, 0.4, 0.0, 0.0])
        refine_plan(problem, [problem.start_swing, problem.start_support] + [far] * 8,
                    None, 50, gap=1 << 20)
        # the rehash of a search that grows (it may not grow above)
        grow_stances(allocate_stances(2, problem.start_swing, problem.start_support,
                                      problem.support_foot), 4)
    _WARM[key] = time.perf_counter() - start
    return _WARM[key]


def warm_up_fields(params: PlannerParams, foot_size: tuple[float, float]) -> float:
    """Compile or load the kernels of the field guide and the footable cells once.

    Both are map preprocessing of every off-line search (:func:`search_inputs`), the
    seed searches' included, so they are warmed with the seed search in a process of
    their own (:mod:`stairkit.cli.prewarm`), not with the tree's loop.

    Returns:
        The time it took [s] (0 when this process already warmed them).
    """
    if "fields" in _WARM:
        return 0.0
    start = time.perf_counter()
    problem = _warm_problem(params, foot_size)
    search_inputs(problem)  # what a run builds (with the problem's options)
    _build_guide(problem)  # a guide whatever the options say
    _WARM["fields"] = time.perf_counter() - start
    return _WARM["fields"]


def warm_up_selection(params: PlannerParams, foot_size: tuple[float, float]) -> float:
    """Compile or load the tree loop's vertex-selection kernels, for another process.

    :func:`~stairkit.planner.kernels.expand.compile_selection` on the warm-up's types: the
    seed search's warm-up process runs it first, while the tree's process compiles the
    loop, which then loads these kernels instead of compiling them (the two processes'
    shares of the cold compile even out).

    Returns:
        The time it took [s] (0 when this process already warmed them or the loop).
    """
    if "selection" in _WARM or "rrtstar" in _WARM:
        return 0.0
    start = time.perf_counter()
    problem = _warm_problem(params, foot_size)
    terrain, search = search_inputs(problem, fields=False)
    compile_selection(terrain, search, problem.prim_right, seed_state(0),
                      new_tree(problem, capacity=8).view())
    _WARM["selection"] = time.perf_counter() - start
    return _WARM["selection"]


def warm_up(params: PlannerParams, foot_size: tuple[float, float], seed: bool = True,
            fields: bool = True) -> float:
    """Compile or load the tree's kernels once (on a 0.8 m flat map); return the time [s].

    Args:
        params: Planner parameters (their types select the compiled signatures).
        foot_size: Sole length and width [m].
        seed: Also the kernels of the seed search ``params`` name (:func:`warm_up_seed`);
            without them only the tree's kernels (a process that leaves the seed to
            another one).
        fields: Also the kernels of the field guide and footable cells
            (:func:`warm_up_fields`); the tree's loop is compiled without them (its
            arguments' types are those of :data:`NO_GUIDE` and :data:`NO_CELLS`).

    Later calls return 0 immediately (a seed search or the fields not warmed yet are
    warmed then).
    """
    spent = warm_up_fields(params, foot_size) if fields else 0.0
    if "rrtstar" in _WARM:
        return spent + (warm_up_seed(params, foot_size) if seed else 0.0)
    start = time.perf_counter()
    problem = _warm_problem(params, foot_size)
    tree = new_tree(problem, capacity=8)
    rng = seed_state(0)
    terrain, search = search_inputs(problem, fields=False)
    inputs = (terrain, search._replace(adjust=adjust_offsets(0.04, 0.2, problem.resolution)))
    tree.counts[8] = tree_level(inputs[0].guide, tree.sup[:1], tree.alive[:1])
    for _ in range(3):
        if _call(inputs, problem, tree, rng, 50) < 50:
            grow_tree(tree)
    _WARM["rrtstar"] = time.perf_counter() - start
    if seed:
        warm_up_seed(params, foot_size)
    return spent + time.perf_counter() - start


def compile_time() -> float:
    """Time the warm-ups took in this process [s], seed searches included (0 before any)."""
    return sum(_WARM.values())
