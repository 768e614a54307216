"""The A* and optimal planners' kernels are compiled (or loaded) before their budget starts."""

from __future__ import annotations

import dataclasses
import subprocess
import sys
from pathlib import Path

from stairkit.planner.offline.warm_searches import search_kernels, warm_problem, warm_up_search
from stairkit.robot import load_robot

ROOT = Path(__file__).resolve().parents[2]

#: In a fresh process (no kernel loaded yet), warm each search and list what is loaded.
_PROBE = """
import dataclasses
from stairkit.robot import load_robot
from stairkit.planner.offline.warm_searches import search_kernels, warm_up_search
robot = load_robot("hrp4")
catalogue = dataclasses.replace(robot.planner, extra={**robot.planner.extra,
                                                      "optimal_lattice": "catalogue"})
for planner, params in (("astar", robot.planner), ("optimal", catalogue)):
    kernels = search_kernels(planner, params)
    assert kernels and not any(k.signatures for k in kernels), planner
    warm_up_search(planner, params, robot.foot_size)
    print(planner, " ".join(f"{k.__name__}={len(k.signatures)}" for k in kernels))
"""


def test_every_kernel_a_budgeted_search_builds_late_is_loaded_by_the_warm_up() -> None:
    """The catalogue lattice builds its fine field and re-queues after thousands of
    expansions; the warm-up gets there after one, so a cold cache costs no budget (a fresh
    process: nothing is loaded before; the dense lattice's warm-up is checked in-process,
    its compile being the longest)."""
    run = subprocess.run([sys.executable, "-c", _PROBE], capture_output=True, text=True,
                         cwd=ROOT, timeout=900)
    assert run.returncode == 0, run.stderr
    lines = run.stdout.split("\n")
    assert lines[0] == "astar successors=1"
    assert lines[1] == "optimal best_first=1 requeue=1 fine_bfs=1"


def test_the_dense_lattice_search_is_warmed_too() -> None:
    robot = load_robot("hrp4")
    params = dataclasses.replace(robot.planner, extra={**robot.planner.extra,
                                                       "optimal_lattice": "dense"})
    warm_up_search("optimal", params, robot.foot_size)
    (kernel,) = search_kernels("optimal", params)
    assert kernel.__name__ == "_best_first" and kernel.signatures


def test_a_warm_up_runs_once_per_process_and_its_map_needs_several_steps() -> None:
    robot = load_robot("hrp4")
    params = dataclasses.replace(robot.planner, extra={**robot.planner.extra,
                                                       "optimal_lattice": "catalogue"})
    warm_up_search("optimal", params, robot.foot_size)
    assert warm_up_search("optimal", params, robot.foot_size) == 0.0
    assert warm_up_search("rrtstar", params, robot.foot_size) == 0.0  # warmed elsewhere
    problem = warm_problem(params, robot.foot_size)
    ahead = problem.goal_center[0] - problem.start_support[0] - problem.goal_radius
    assert ahead > 3 * problem.params.longest_step  # the search cannot end at once
