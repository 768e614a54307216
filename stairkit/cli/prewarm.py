"""Cold kernel cache: compile the kernel groups a command will use in parallel processes.

numba compiles one kernel at a time in a process (its compiler holds a lock), and on a cold
cache the kernels of ``stairkit simulate`` take tens of CPU seconds: the RRT* tree's, the
lattice seed's and the IS-MPC's. As soon as a command knows which groups it will run,
:func:`start` launches one ``python -m stairkit.cli.prewarm GROUP ROBOT`` process for each
group whose cache is cold. Each fills numba's on-disk cache (written atomically, file by
file) while the command goes on building its maps. Before a stage compiles, the command
calls :func:`wait` for the groups it needs. Its own warm-up then loads the kernels from
the cache. A process that fails only costs the time it took: the command then compiles
what is still missing itself. :func:`stop` kills the processes still running when the
command ends early.

With one CPU the processes would only compete with the command, so nothing is started.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

__all__ = ["GROUPS", "cold_groups", "group_kernels", "main", "start", "stop", "wait",
           "warm_group"]

#: The kernel groups, each compiled by one process: the RRT* loop, tree edits and branch
#: insertion; the seed searches' fields, lattice and stance searches; the IS-MPC tick.
GROUPS = ("tree", "lattice", "gait")

#: Running warm-up processes of this command, by group.
_RUNNING: dict[str, subprocess.Popen[bytes]] = {}


def group_kernels(group: str) -> list[Any]:
    """The numba dispatchers whose cache says whether ``group`` is cold (entry kernels)."""
    if group == "tree":
        from stairkit.planner.kernels.expand import expand_offline, insert_branch

        return [expand_offline, insert_branch]
    if group == "lattice":
        from stairkit.planner.kernels.stance_field import stance_bfs
        from stairkit.planner.offline.optimal_kernel import best_first
        from stairkit.planner.offline.stance_search import stance_search

        return [best_first, stance_bfs, stance_search]
    if group == "gait":
        from stairkit.gait.mpc_fast import KERNELS

        return list(KERNELS)
    raise ValueError(f"unknown kernel group {group!r}; expected one of {', '.join(GROUPS)}")


def cold_groups(groups: Sequence[str]) -> list[str]:
    """The groups among ``groups`` with a kernel that has no compiled cache yet."""
    from stairkit.progress import cold_kernels

    return [g for g in groups if cold_kernels(group_kernels(g))]


def warm_group(group: str, robot_folder: str | Path) -> None:
    """Compile (or load) the kernels of ``group`` for the robot at ``robot_folder``."""
    if group == "gait":
        from stairkit.gait import mpc_fast

        mpc_fast.warm_up()
        return
    from stairkit.planner.offline.rrtstar import warm_up, warm_up_lattice
    from stairkit.robot import load_robot

    robot = load_robot(robot_folder)
    if group == "tree":
        warm_up(robot.planner, robot.foot_size, lattice=False)
    elif group == "lattice":
        warm_up_lattice(robot.planner, robot.foot_size)
    else:
        raise ValueError(f"unknown kernel group {group!r}; expected one of {', '.join(GROUPS)}")


def start(groups: Sequence[str], robot_folder: str | Path) -> list[str]:
    """Start a warm-up process for each cold group of ``groups``; return those started.

    Nothing is started on a single CPU, for a group already running, or when the
    environment sets ``STAIRKIT_PREWARM=0``.
    """
    if (os.cpu_count() or 1) < 2 or os.environ.get("STAIRKIT_PREWARM", "1") == "0":
        return []
    started = []
    for group in cold_groups([g for g in groups if g not in _RUNNING]):
        _RUNNING[group] = subprocess.Popen(
            [sys.executable, "-m", "stairkit.cli.prewarm", group, str(robot_folder)],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        started.append(group)
    return started


def wait(groups: Sequence[str]) -> float:
    """Wait for the warm-up processes of ``groups`` to finish; return the wait [s].

    A failed process is not an error: the caller's warm-up compiles what it left.
    """
    begin = time.perf_counter()
    for group in groups:
        proc = _RUNNING.pop(group, None)
        if proc is not None:
            proc.wait()
    return time.perf_counter() - begin


def stop() -> None:
    """Kill the warm-up processes still running (the command ends before it needs them).

    A killed process leaves no partial cache entry: numba writes each file to a temporary
    name and renames it.
    """
    for proc in _RUNNING.values():
        if proc.poll() is None:
            proc.kill()
    for proc in _RUNNING.values():
        proc.wait()
    _RUNNING.clear()


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m stairkit.cli.prewarm GROUP ROBOT_FOLDER``: warm one group; exit code."""
    args = list(sys.argv[1:] if argv is None else argv)
    if len(args) != 2 or args[0] not in GROUPS:
        print(f"usage: python -m stairkit.cli.prewarm {{{','.join(GROUPS)}}} ROBOT_FOLDER",
              file=sys.stderr)
        return 2
    warm_group(args[0], args[1])
    return 0


if __name__ == "__main__":
    sys.exit(main())
