"""Public entry points: :func:`plan_footsteps` (arrays in, plan out) and :func:`plan_world`.

``plan_world`` applies the defaults in the contract's order: explicit option, then the
world's ``planner`` block, then the robot file. Every planner returns a
:class:`~stairkit.planner.search.SearchResult`, which :func:`solve_problem` turns into a
:class:`~stairkit.planner.outcome.PlanOutcome` the same way for all of them.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, fields, replace
from typing import Any, NamedTuple

import numpy as np

from stairkit.errors import InputError, PlannerError
from stairkit.maps.clearance import ClearanceMap
from stairkit.maps.elevation import ElevationMap
from stairkit.planner.checker import map_arrays
from stairkit.planner.kernels.r2_field import R2Reach
from stairkit.planner.offline.explain import r2_proof, stance_reason, unreachable_reason
from stairkit.planner.offline.presets import apply_catalogue, apply_preset
from stairkit.planner.outcome import PlanOutcome, build_plan
from stairkit.planner.problem import PlanningProblem, build_problem
from stairkit.planner.search import SearchResult
from stairkit.robot.params import PlannerParams, Robot
from stairkit.world import World
from stairkit.world.planner_keys import MAX_APEX_COUNT

__all__ = ["PLANNERS", "PlanOptions", "Proof", "SEARCHES", "plan_footsteps", "plan_world",
           "prove_problem", "resolve_options", "solve_problem", "world_params", "world_problem"]

#: A search: (problem, budget [s] or None, exact iteration count or None, seed) -> result.
Search = Callable[[PlanningProblem, float | None, int | None, int], SearchResult]



def _rrtstar(problem: PlanningProblem, budget: float | None, iterations: int | None,
             seed: int) -> SearchResult:
    from stairkit.planner.offline.rrtstar import run_rrtstar

    return run_rrtstar(problem, budget=budget, iterations=iterations, seed=seed)


def _astar(problem: PlanningProblem, budget: float | None, iterations: int | None,
           seed: int) -> SearchResult:
    from stairkit.planner.offline.astar import run_astar

    return run_astar(problem, budget=budget, expansions=iterations)


def _optimal(problem: PlanningProblem, budget: float | None, iterations: int | None,
             seed: int) -> SearchResult:
    from stairkit.planner.offline.optimal import optimal_search

    return optimal_search(problem, budget=budget, expansions=iterations)


#: The searches behind ``--planner``, by name (each planner's modules are imported when it
#: runs: a world the R2 field proves unreachable loads none of them).
SEARCHES: dict[str, Search] = {"rrtstar": _rrtstar, "astar": _astar, "optimal": _optimal}
#: Planner names accepted by ``--planner``.
PLANNERS = tuple(SEARCHES)


@dataclass(frozen=True)
class PlanOptions:
    """How to plan a world; None fields come from the world's planner block, then the robot.

    Attributes:
        criterion: Optimality criterion (``steps``, ``height``, ``clearance`` or a sum).
        budget: Wall-time budget [s].
        iterations: Exact iteration count (deterministic; overrides the budget).
        seed: Random seed.
        planner: One of :data:`PLANNERS`.
        preset: ``default`` or ``paper`` (None: the world's ``preset``, then the robot
            file's; :mod:`stairkit.planner.offline.presets`).
    """

    criterion: str | None = None
    budget: float | None = None
    iterations: int | None = None
    seed: int | None = None
    planner: str = "rrtstar"
    preset: str | None = None


def solve_problem(problem: PlanningProblem, budget: float | None = None,
                  iterations: int | None = None, seed: int = 0,
                  timing: tuple[float, ...] = (0.6, 0.4, 1.0), planner: str = "rrtstar",
                  meta: dict[str, Any] | None = None) -> PlanOutcome:
    """Solve a built problem with one of :data:`SEARCHES`.

    Args:
        problem: See :func:`~stairkit.planner.problem.build_problem`.
        budget: Wall-time budget [s] (used when ``iterations`` is None).
        iterations: Exact iteration (RRT*) or expansion (A*) count: deterministic.
        seed: Random seed (RRT* only).
        timing: (T_ss, T_ds, T_first) of the gait [s], for the footstep times (see
            :func:`~stairkit.planner.outcome.build_plan`).
        planner: One of :data:`PLANNERS`.
        meta: ``world``, ``world_sha256``, ``robot`` written into the plan.

    Raises:
        PlannerError: On an unknown planner name or a bad budget.
    """
    if planner not in SEARCHES:
        raise PlannerError(f"planner {planner!r}: expected one of {', '.join(PLANNERS)}")
    proof = prove_problem(problem, planner, seed)
    if proof is not None:
        # Proof that no plan of any planner exists: nothing is compiled, the budget is not
        # spent (docs/planner.md, "Failures explained").
        return proof.outcome
    meta = dict(meta or {})
    meta["planner"] = {"name": planner,
                       "criterion": "steps" if planner == "optimal" else problem.criterion,
                       "budget_s": None if iterations is not None else budget, "seed": seed,
                       "preset": str(problem.params.extra.get("preset", "default"))}
    if iterations is not None:
        meta["planner"]["max_iterations"] = iterations
    if planner == "optimal":  # 1: the fewest steps; w > 1: at most w times them
        from stairkit.planner.offline.optimal import optimal_weight

        w_num, w_den = optimal_weight(problem)
        meta["planner"]["optimal_weight"] = w_num / w_den
    compile_s = 0.0
    if planner == "rrtstar":  # A* and the optimal planner compile their own kernels
        from stairkit.planner.offline.rrtstar import compile_time, warm_up

        t0 = time.perf_counter()
        first_compile = compile_time() == 0.0
        warm_up(problem.params, problem.foot_size)
        compile_s = time.perf_counter() - t0 if first_compile else 0.0
    found = SEARCHES[planner](problem, budget, iterations, seed)
    return _outcome(problem, found, planner, seed, compile_s, timing, meta)


class Proof(NamedTuple):
    """A goal the R2 reachability field proves unreachable (:func:`prove_problem`).

    Attributes:
        outcome: The outcome :func:`solve_problem` returns (no plan, 0 iterations, the
            reason).
        reach: The field (its ``reached`` cells: where footsteps can get at all).
    """

    outcome: PlanOutcome
    reach: R2Reach


def prove_problem(problem: PlanningProblem, planner: str = "rrtstar", seed: int = 0
                  ) -> Proof | None:
    """The R2 reachability field's proof that no planner reaches the goal, if it has one.

    The first thing :func:`solve_problem` does, before any kernel of a planner is compiled
    or imported; ``stairkit plan`` calls it before building the clearance map.

    Args:
        problem: See :func:`~stairkit.planner.problem.build_problem` (the clearance map
            plays no part).
        planner: The planner named in the outcome.
        seed: The seed named in the outcome.

    Returns:
        The proof, or None when the field reaches the goal (or stops at its cap).
    """
    reach = r2_proof(problem)
    if not reach.proved:
        return None
    found = _unreachable(problem, planner, unreachable_reason(problem, reach))
    return Proof(_outcome(problem, found, planner, seed, 0.0, (0.6, 0.4, 1.0), {},
                          across=False), reach)


def _outcome(problem: PlanningProblem, found: SearchResult, planner: str, seed: int,
             compile_s: float, timing: tuple[float, ...], meta: dict[str, Any],
             across: bool = True) -> PlanOutcome:
    """The outcome of a search: the plan (footstep times from ``timing``) or the reason.

    ``across``: the reason names the ground across a hole from the closest stance
    (:func:`~stairkit.planner.offline.explain.stance_reason`).
    """
    if not found.success:
        found = replace(found, reason="; ".join(
            r for r in (found.reason, stance_reason(problem, found.closest_stance[0],
                                                    found.closest_stance[1],
                                                    _stance_foot(found), across)) if r))
    result: dict[str, Any] = {
        "success": found.success, "cost": found.cost if found.success else None,
        "iterations": int(found.iterations), "tree_size": int(found.tree_size),
        "time_s": float(found.time_s), "steps": len(found.apexes),
        "closest_goal_distance": float(found.closest_goal_distance),
        "compile_s": float(compile_s),
    }
    plan = None
    if found.poses is not None:
        plan = build_plan(problem, found.poses, 1 - problem.support_foot, found.apexes, timing,
                          meta, result)
    return PlanOutcome(
        success=plan is not None, plan=plan, cost=float(found.cost),
        iterations=int(found.iterations), tree_size=int(found.tree_size),
        closest_goal_distance=float(found.closest_goal_distance), time_s=float(found.time_s),
        compile_s=float(compile_s), tree=found.drawing, planner=planner,
        criterion="steps" if planner == "optimal" else problem.criterion, seed=seed,
        search_tree=found.tree, search=found, reason=found.reason,
    )


def _unreachable(problem: PlanningProblem, planner: str, reason: str) -> SearchResult:
    """The result of a search not run because the R2 field proves the goal unreachable."""
    from stairkit.planner.search import TreeDrawing

    sup = problem.start_support
    drawing = TreeDrawing(support=sup[None, :3].copy(), parent=np.array([-1]),
                          foot=np.array([problem.support_foot], dtype=np.int8))
    gx, gy = problem.goal_center
    return SearchResult(planner=planner, poses=None, apexes=[], cost=float("inf"),
                        iterations=0, tree_size=1, time_s=0.0,
                        closest_goal_distance=float(np.hypot(sup[0] - gx, sup[1] - gy)),
                        closest_stance=np.stack([problem.start_swing, sup]),
                        rejections={}, drawing=drawing, infeasible=True, reason=reason)


def _stance_foot(found: SearchResult) -> int:
    """Support foot of ``found.closest_stance`` (looked up in the drawing; 0 left, 1 right)."""
    support = found.closest_stance[1][:3]
    d = np.abs(found.drawing.support - support).sum(axis=1)
    return int(found.drawing.foot[int(np.argmin(d))]) if len(d) else 0


def _clearance_array(clearance: ClearanceMap | np.ndarray | None) -> np.ndarray | None:
    if clearance is None:
        return None
    if isinstance(clearance, ClearanceMap):
        return np.asarray(clearance.clearance, dtype=np.float32)
    return np.asarray(clearance, dtype=np.float32)


def plan_footsteps(emap: Any, clearance: ClearanceMap | np.ndarray | None,
                   start_swing: tuple[float, float, float, float],
                   start_support: tuple[float, float, float, float], support_foot: str,
                   goal_center: tuple[float, float], goal_radius: float,
                   params: PlannerParams, criterion: str = "steps",
                   budget: float | None = None, iterations: int | None = None, seed: int = 0,
                   timing: tuple[float, ...] = (0.6, 0.4, 1.0), *,
                   foot_size: tuple[float, float], planner: str = "rrtstar",
                   meta: dict[str, Any] | None = None) -> PlanOutcome:
    """Plan footsteps from an initial stance to a goal disc.

    Args:
        emap: ElevationMap (``.heights``, ``.origin``, ``.resolution``) or a tuple of those.
        clearance: ClearanceMap, a plain array, or None (no l3).
        start_swing: Initial swing footstep (x, y, z, yaw) [m, rad].
        start_support: Initial support footstep (x, y, z, yaw).
        support_foot: ``left`` or ``right``: the foot of ``start_support``.
        goal_center: Goal disc centre (x, y) [m].
        goal_radius: Goal disc radius [m].
        params: Robot planner parameters.
        criterion: ``steps``, ``height``, ``clearance`` or a weighted sum.
        budget: Wall-time budget [s] (default ``params.budget`` when iterations is None).
        iterations: Exact iteration count (deterministic run).
        seed: Random seed.
        timing: (T_ss, T_ds, T_first) of the gait [s].
        foot_size: Sole (length, width) [m].
        planner: One of :data:`PLANNERS`.
        meta: ``world``, ``world_sha256``, ``robot`` written into the plan.
    """
    heights, x0, y0, res = map_arrays(emap)
    problem = build_problem(heights, (x0, y0), res, _clearance_array(clearance), start_swing,
                            start_support, support_foot, goal_center, goal_radius, params,
                            foot_size, criterion)
    if iterations is None and budget is None and planner != "optimal":
        budget = params.budget
    return solve_problem(problem, budget=budget, iterations=iterations, seed=seed,
                         timing=timing, planner=planner, meta=meta)


def world_params(params: PlannerParams, extra: dict[str, Any]) -> PlannerParams:
    """The robot's planner parameters with a world's overrides applied.

    The one source of the effective parameters (``plan``, ``check``, ``simulate``). Keys
    naming a :class:`PlannerParams` field (``r_b``, ``k_mu``, ``sampling``, ...) replace
    it; ``iterations`` is a budget, not a parameter, and is left out; ``primitives``
    (``{x, y, theta}``) replaces the catalogue; other keys of the planner key table go to
    ``params.extra``. Values were validated by the world loader.
    """
    names = {f.name for f in fields(PlannerParams)}
    replaced: dict[str, Any] = {k: v for k, v in extra.items() if k in names}
    others = {k: v for k, v in extra.items()
              if k not in names and k not in ("iterations", "primitives")}
    params = apply_catalogue(params, extra.get("primitives"))
    if not replaced and not others:
        return params
    out = replace(params, extra={**params.extra, **others}, **replaced)
    if out.h_min > out.h_max or (out.h_max - out.h_min) / out.dh + 1 > MAX_APEX_COUNT:
        raise InputError(f"planner: expected h_min <= h_max and at most {MAX_APEX_COUNT} apex "
                         f"heights after the world's overrides, got h_min = {out.h_min:g}, "
                         f"h_max = {out.h_max:g}, dh = {out.dh:g}")
    return out


def resolve_options(world: World, params: PlannerParams, options: PlanOptions) -> PlanOptions:
    """``options`` with every None filled from the world's planner block, then the robot.

    A world's ``iterations`` key counts as a budget: it applies when neither a budget nor
    an iteration count was given.
    """
    block = world.planner
    criterion = options.criterion or block.criterion or params.criterion
    budget, iterations = options.budget, options.iterations
    if options.planner == "optimal":
        pass  # runs to a proof or its memory bound unless a budget or iterations is given
    elif budget is None and iterations is None:
        world_iterations = block.extra.get("iterations")
        if world_iterations is not None:
            iterations = int(world_iterations)
        else:
            budget = block.budget or params.budget
    seed = options.seed
    if seed is None:
        seed = block.seed if block.seed is not None else params.seed
    return replace(options, criterion=criterion, budget=budget, iterations=iterations,
                   seed=int(seed))


def _pose3(emap: ElevationMap, pose: tuple[float, float, float]) -> tuple[float, ...]:
    heights, x0, y0, res = map_arrays(emap)
    ix, iy = int(np.floor((pose[0] - x0) / res)), int(np.floor((pose[1] - y0) / res))
    if not (0 <= iy < heights.shape[0] and 0 <= ix < heights.shape[1]):
        raise PlannerError(f"start footstep ({pose[0]:.3f}, {pose[1]:.3f}) is outside the map")
    return (float(pose[0]), float(pose[1]), float(heights[iy, ix]), float(pose[2]))


def world_problem(world: World, robot: Robot, emap: ElevationMap,
                  clearance: ClearanceMap | None, options: PlanOptions | None = None,
                  ) -> tuple[PlanningProblem, PlanOptions]:
    """The problem :func:`plan_world` solves, and its options with every None filled.

    Args:
        world: The world (start stance, goal, planner block).
        robot: Its robot.
        emap: Its elevation map.
        clearance: Its clearance map (None: no l3).
        options: Criterion, budget or iteration count, seed, planner and preset.
    """
    chosen_preset = options.preset if options is not None else None
    params = apply_preset(world_params(robot.planner, world.planner.extra), chosen_preset)
    chosen = resolve_options(world, params, options or PlanOptions())
    start = world.start
    support = start.support
    swing_pose = _pose3(emap, start.right if support == "left" else start.left)
    support_pose = _pose3(emap, start.left if support == "left" else start.right)
    heights, x0, y0, res = map_arrays(emap)
    problem = build_problem(heights, (x0, y0), res, _clearance_array(clearance), swing_pose,
                            support_pose, support, world.goal.center,
                            float(world.goal.radius), params, robot.foot_size,
                            chosen.criterion or params.criterion)
    return problem, chosen


def plan_world(world: World, robot: Robot, emap: ElevationMap,
               clearance: ClearanceMap | None, options: PlanOptions | None = None,
               ) -> PlanOutcome:
    """Plan in a loaded world; each None option comes from the world, then the robot.

    Args:
        world: The world (start stance, goal, planner block).
        robot: Its robot.
        emap: Its elevation map.
        clearance: Its clearance map (None: no l3).
        options: Criterion, budget or iteration count, seed and planner.
    """
    problem, chosen = world_problem(world, robot, emap, clearance, options)
    timing = (robot.gait.single_support, robot.gait.double_support, robot.gait.first_lift)
    meta = {"world": world.name, "world_sha256": world.sha256, "robot": robot.name}
    return solve_problem(problem, budget=chosen.budget, iterations=chosen.iterations,
                         seed=int(chosen.seed or 0), timing=timing, planner=chosen.planner,
                         meta=meta)
