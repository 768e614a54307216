"""Compile or load the kernels of weighted A* and the optimal planner before their clock.

RRT* compiles its kernels before its budget starts (:func:`~stairkit.planner.offline.
rrtstar.warm_up`); the other two searches compiled theirs inside it. On a cold kernel cache
(the first run after an install or an edit of a kernel package) the optimal planner's fine
field and its re-queue are compiled only when the search first builds them, after
thousands of expansions and after :func:`~stairkit.planner.offline.optimal.fine_fits` has
judged that the field fits the time left: a ``--budget 30`` run then took 40 s, and
75 s from a Python session under load (integrator, fifteenth session). The budget is the
user's planning time, so the command warms the planner that runs first, in its
``compile`` stage, as it does for RRT*.

Each warm-up runs the search on a small flat map (only the argument types matter to
numba) far enough for every lazily built part that a budgeted run may build.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from stairkit.planner.problem import PlanningProblem, build_problem
from stairkit.robot.params import PlannerParams

__all__ = ["WARM_EXPANSIONS", "search_kernels", "warm_up_search"]

#: Expansions of a warm-up search (the fine field is built after the first).
WARM_EXPANSIONS = 40

#: Searches already warmed in this process, by (planner, lattice).
_WARM: set[tuple[str, str]] = set()


def warm_problem(params: PlannerParams, foot_size: tuple[float, float]) -> PlanningProblem:
    """A 2.0 x 0.8 m flat map with the goal 1.3 m ahead of the start (several steps).

    Args:
        params: Planner parameters (their types select the compiled signatures).
        foot_size: Sole length and width [m].
    """
    heights = np.zeros((40, 100), dtype=np.float32)
    return build_problem(heights, (0.0, 0.0), 0.02, np.ones_like(heights),
                         (0.3, 0.525, 0.0, 0.0), (0.3, 0.275, 0.0, 0.0), "right",
                         (1.6, 0.4), 0.1, params, foot_size, "steps")


def search_kernels(planner: str, params: PlannerParams) -> list[Any]:
    """The numba dispatchers whose cache says whether ``planner``'s search is cold.

    Args:
        planner: ``astar`` or ``optimal`` (others: none).
        params: Planner parameters (``optimal_lattice`` picks the optimal planner's lattice).
    """
    if planner == "astar":
        from stairkit.planner.offline.astar import successors

        return [successors]
    if planner != "optimal":
        return []
    from stairkit.planner.kernels.fine_field import fine_bfs
    from stairkit.planner.offline.optimal import optimal_lattice
    from stairkit.planner.offline.optimal_kernel import best_first, requeue

    if optimal_lattice(params) == "dense":
        from stairkit.planner.offline import optimal_dense_kernel

        return [optimal_dense_kernel._best_first]  # its loop (dense_best_first wraps it)
    return [best_first, requeue, fine_bfs]


def warm_up_search(planner: str, params: PlannerParams,
                   foot_size: tuple[float, float]) -> float:
    """Compile or load ``planner``'s kernels once per process.

    Args:
        planner: ``astar`` or ``optimal`` (others: nothing to do).
        params: Planner parameters of the run (``optimal_lattice`` included).
        foot_size: Sole length and width [m].

    Returns:
        The time it took [s] (0 when already warm in this process, or nothing to warm).
    """
    if planner not in ("astar", "optimal"):
        return 0.0
    from stairkit.planner.offline.optimal import optimal_lattice

    key = (planner, optimal_lattice(params) if planner == "optimal" else "")
    if key in _WARM:
        return 0.0
    start = time.perf_counter()
    problem = warm_problem(params, foot_size)
    if planner == "astar":
        from stairkit.planner.offline.astar import run_astar

        run_astar(problem, expansions=WARM_EXPANSIONS)
    elif key[1] == "dense":
        from stairkit.planner.offline.optimal_dense import run_dense

        run_dense(problem, expansions=WARM_EXPANSIONS)
    else:
        from stairkit.planner.offline.optimal import run_optimal

        # the fine field and the re-queue after one expansion; no double-step field (a
        # budgeted run never builds it; an --iterations run has no clock to overrun)
        run_optimal(problem, expansions=WARM_EXPANSIONS, coarse=1, double=1 << 62)
    _WARM.add(key)
    return time.perf_counter() - start
