"""Public entry points: :func:`plan_footsteps` (arrays in, plan out) and :func:`plan_world`.

``plan_world`` applies the defaults in the contract's order: explicit argument, then the
world's ``planner`` block, then the robot file.
"""

from __future__ import annotations

import time
from dataclasses import fields, replace
from typing import Any

import numpy as np

from stairkit.errors import PlannerError
from stairkit.planner.astar import run_astar
from stairkit.planner.checker import map_arrays
from stairkit.planner.offline.explain import stance_reason, start_block_hops, unreachable_reason
from stairkit.planner.offline.optimal import problem_field, run_optimal
from stairkit.planner.offline.presets import apply_catalogue, apply_preset
from stairkit.planner.outcome import PlanOutcome, TreeDrawing, build_plan, tree_drawing
from stairkit.planner.problem import PlanningProblem, build_problem
from stairkit.planner.rrtstar import compile_time, run_rrtstar, warm_up
from stairkit.planner.tree import branch_to_root
from stairkit.robot.params import PlannerParams

__all__ = ["PLANNERS", "plan_footsteps", "plan_world", "solve_problem", "world_params"]

#: Planner names accepted by ``--planner``.
PLANNERS = ("rrtstar", "astar", "optimal")


def _clearance_array(clearance: Any) -> np.ndarray | None:
    if clearance is None:
        return None
    return np.asarray(getattr(clearance, "clearance", clearance), dtype=np.float32)


def solve_problem(problem: PlanningProblem, budget: float | None = None,
                  iterations: int | None = None, seed: int = 0,
                  timing: tuple[float, ...] = (0.6, 0.4, 1.0), planner: str = "rrtstar",
                  meta: dict[str, Any] | None = None) -> PlanOutcome:
    """Solve a built problem with RRT* (paper §3.2) or the weighted A* of §5.

    Args:
        problem: See :func:`~stairkit.planner.problem.build_problem`.
        budget: Wall-time budget [s] (used when ``iterations`` is None).
        iterations: Exact iteration (RRT*) or expansion (A*) count: deterministic.
        seed: Random seed (RRT* only).
        timing: (T_ss, T_ds, T_first) of the gait [s], for the footstep times (see
            :func:`~stairkit.planner.outcome.build_plan`).
        planner: ``rrtstar``, ``astar`` or ``optimal``.
        meta: ``world``, ``world_sha256``, ``robot`` written into the plan.

    Raises:
        PlannerError: On an unknown planner name or a bad budget.
    """
    if planner not in PLANNERS:
        raise PlannerError(f"planner {planner!r}: expected one of {', '.join(PLANNERS)}")
    meta = dict(meta or {})
    meta["planner"] = {"name": planner, "criterion": problem.criterion,
                       "budget_s": None if iterations is not None else budget, "seed": seed,
                       "preset": str(problem.params.extra.get("preset", "default"))}
    if iterations is not None:
        meta["planner"]["max_iterations"] = iterations
    t0 = time.perf_counter()
    first_compile = compile_time() == 0.0
    warm_up(problem.params, problem.foot_size)
    compile_s = time.perf_counter() - t0 if first_compile else 0.0
    field = problem_field(problem)
    stance: tuple[np.ndarray, np.ndarray, int] | None = None
    reason = ""
    if start_block_hops(field, problem) < 0:
        # Proof that no plan exists: do not spend the budget (docs/planner.md).
        reason = unreachable_reason(problem, field)
        stance = (problem.start_swing.copy(), problem.start_support.copy(),
                  problem.support_foot)
        poses, apexes, cost, iters, size, elapsed = None, [], float("inf"), 0, 1, 0.0
        closest = float(np.hypot(*(problem.start_support[:2] - np.array(problem.goal_center))))
        drawing = TreeDrawing(support=problem.start_support[None, :3].copy(),
                              parent=np.array([-1]), foot=np.array([problem.support_foot],
                                                                   dtype=np.int8))
        raw_tree = None
    elif planner == "optimal":
        meta["planner"]["criterion"] = "steps"
        best = run_optimal(problem, budget=budget, expansions=iterations, field=field)
        poses, apexes = best.poses, best.apexes
        cost = float(best.steps) if best.poses is not None else float("inf")
        iters, size, elapsed = best.expansions, best.states, best.time_s
        closest, drawing, raw_tree = best.closest_goal_distance, best.drawing, None
        reason, stance = best.reason, best.closest
    elif planner == "astar":
        found = run_astar(problem, budget=budget, expansions=iterations)
        poses, apexes, cost = found.poses, found.apexes, found.cost
        iters, size, elapsed, closest = (found.expansions, found.generated, found.time_s,
                                         found.closest_goal_distance)
        drawing, raw_tree, stance = found.drawing, None, found.closest_stance
    else:
        search = run_rrtstar(problem, budget=budget, iterations=iterations, seed=seed)
        tree = search.tree
        iters, size, elapsed = search.iterations, tree.size, search.time_s
        closest, drawing, raw_tree = search.closest_goal_distance, tree_drawing(tree), tree
        poses, apexes, cost = None, [], float("inf")
        if search.best >= 0:
            branch = branch_to_root(tree.parent, search.best)
            poses = [tree.swg[0].copy()] + [tree.sup[v].copy() for v in branch]
            apexes = [float(tree.apex[v]) for v in branch[1:]]
            cost = float(tree.cost[search.best])
        else:
            stance = _closest_vertex(problem, tree)
    if poses is None and stance is not None:
        reason = "; ".join(r for r in (reason, stance_reason(problem, *stance)) if r)
    result: dict[str, Any] = {
        "success": poses is not None, "cost": cost if poses is not None else None,
        "iterations": int(iters), "tree_size": int(size), "time_s": float(elapsed),
        "steps": len(apexes), "closest_goal_distance": float(closest),
        "compile_s": float(compile_s),
    }
    plan = None
    if poses is not None:
        first_foot = 1 - problem.support_foot
        plan = build_plan(problem, poses, first_foot, apexes, timing, meta, result)
    return PlanOutcome(
        success=plan is not None, plan=plan, cost=cost, iterations=int(iters),
        tree_size=int(size), closest_goal_distance=float(closest), time_s=float(elapsed),
        compile_s=float(compile_s), tree=drawing,
        planner=planner, criterion=problem.criterion if planner != "optimal" else "steps",
        seed=seed, search_tree=raw_tree, reason=reason,
    )


def _closest_vertex(problem: PlanningProblem, tree: Any) -> tuple[np.ndarray, np.ndarray, int]:
    """Stance (swing, support, support foot) of the alive vertex nearest the goal centre."""
    n = tree.n
    dist = np.hypot(tree.sup[:n, 0] - problem.goal_center[0],
                    tree.sup[:n, 1] - problem.goal_center[1])
    dist[tree.alive[:n] == 0] = np.inf
    v = int(np.argmin(dist))
    return tree.swg[v].copy(), tree.sup[v].copy(), int(tree.sup_foot[v])


def plan_footsteps(emap: Any, clearance: Any, start_swing: tuple[float, float, float, float],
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
        clearance: ClearanceMap (``.clearance``), a plain array, or None (no l3).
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
        planner: ``rrtstar``, ``astar`` or ``optimal``.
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
    """The robot's planner parameters with a world's numeric overrides applied.

    Keys naming a :class:`PlannerParams` number (``r_b``, ``k_mu``, ...) replace it;
    ``iterations`` is a budget, not a parameter, and is left out; ``primitives``
    (``{x, y, theta}``) replaces the catalogue; other keys go to ``params.extra``.
    """
    numbers = {f.name for f in fields(PlannerParams) if f.type in ("float", float)}
    replaced: dict[str, Any] = {k: float(v) for k, v in extra.items() if k in numbers}
    others = {k: v for k, v in extra.items()
              if k not in numbers and k not in ("iterations", "primitives")}
    params = apply_catalogue(params, extra.get("primitives"))
    if not replaced and not others:
        return params
    return replace(params, extra={**params.extra, **others}, **replaced)


def _pose3(emap: Any, pose: tuple[float, float, float]) -> tuple[float, float, float, float]:
    heights, x0, y0, res = map_arrays(emap)
    ix, iy = int(np.floor((pose[0] - x0) / res)), int(np.floor((pose[1] - y0) / res))
    if not (0 <= iy < heights.shape[0] and 0 <= ix < heights.shape[1]):
        raise PlannerError(f"start footstep ({pose[0]:.3f}, {pose[1]:.3f}) is outside the map")
    return (float(pose[0]), float(pose[1]), float(heights[iy, ix]), float(pose[2]))


def plan_world(world: Any, robot: Any, emap: Any, clearance: Any, criterion: str | None = None,
               budget: float | None = None, iterations: int | None = None,
               seed: int | None = None, planner: str = "rrtstar",
               preset: str | None = None) -> PlanOutcome:
    """Plan in a loaded world; each None argument comes from the world, then the robot.

    Args:
        world: A :class:`stairkit.world.World` (``start``, ``goal``, ``planner``, ``name``,
            ``sha256``).
        robot: A :class:`stairkit.robot.Robot`.
        emap: Its elevation map.
        clearance: Its clearance map.
        criterion: Optimality criterion.
        budget: Wall-time budget [s].
        iterations: Exact iteration count (deterministic; overrides the budget).
        seed: Random seed.
        planner: ``rrtstar``, ``astar`` or ``optimal``.
        preset: ``default`` or ``paper`` (``--preset``; None: the world's ``preset``, then
            the robot file's; see :mod:`stairkit.planner.offline.presets`).
    """
    overrides = getattr(world, "planner", None)
    params = world_params(robot.planner, getattr(overrides, "extra", None) or {})
    params = apply_preset(params, preset)
    if criterion is None:
        criterion = getattr(overrides, "criterion", None) or params.criterion
    if planner == "optimal":
        pass  # runs to a proof or its memory bound unless --budget / --iterations say else
    elif budget is None and iterations is None:
        world_iterations = (getattr(overrides, "extra", None) or {}).get("iterations")
        if world_iterations is not None:
            iterations = int(world_iterations)
        else:
            budget = getattr(overrides, "budget", None) or params.budget
    if seed is None:
        world_seed = getattr(overrides, "seed", None)
        seed = world_seed if world_seed is not None else params.seed
    start = world.start
    support = start.support
    swing_name = "right" if support == "left" else "left"
    swing_pose = _pose3(emap, getattr(start, swing_name))
    support_pose = _pose3(emap, getattr(start, support))
    meta = {"world": world.name, "world_sha256": world.sha256, "robot": robot.name}
    return plan_footsteps(
        emap, clearance, swing_pose, support_pose, support, tuple(world.goal.center),
        float(world.goal.radius), params, criterion, budget, iterations, int(seed),
        (robot.gait.single_support, robot.gait.double_support, robot.gait.first_lift),
        foot_size=robot.foot_size,
        planner=planner, meta=meta,
    )
