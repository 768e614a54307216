"""Cold kernel cache: compile the kernel groups a command will use in parallel processes.

numba compiles one kernel at a time in a process (its compiler holds a lock), and on a cold
cache the kernels of ``stairkit simulate`` take tens of CPU seconds: the RRT* tree's, the
seed search's and the IS-MPC's. As soon as a command knows which groups it will run,
:func:`start` launches ``python -m stairkit.cli.prewarm GROUP[,GROUP...] ROBOT`` processes
for the groups whose cache is cold, at most one per CPU. Each fills numba's on-disk cache
(written atomically, file by file) while the command goes on building its maps. Before a
stage compiles, the command calls :func:`wait` for the groups it needs. Its own warm-up
then loads the kernels from the cache. A process that fails only costs the time it took:
the command then compiles what is still missing itself. :func:`stop` kills the processes
still running when the command ends early.

Only the seed search the world's planner block names is compiled (:data:`SEED` resolves to
``stances`` or ``lattice``, :func:`resolve`), and the physics' contact kernel only for a
walk in physics. The groups run in :data:`GROUPS` order: the tree's loop (the longest
group) first, then the seed search with the maps' fields (the field guide and footable
cells, which every off-line search builds), then the IS-MPC and the contact kernel, which
a command needs only once it has planned. With fewer CPUs than cold groups, the groups
after the first are run one after the other by the last process (:func:`batches`): with
two CPUs the seed search, then the IS-MPC compile in the second process while the first
compiles the tree; the IS-MPC compiles while the command plans. The R2 reachability
field of every planner's early proof has no kernel (numpy): a command whose proof comes
first looks at the cache, and starts these processes, only after it. A process reports
each group done on its standard output, so a command waits for its groups, not for the
process.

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

__all__ = ["GROUPS", "SEED", "batches", "cold_groups", "group_kernels", "main", "processes",
           "resolve", "start", "stop", "wait", "warm_group"]

#: The kernel groups: the RRT* loop (tree edits and branch insertion included); the stance
#: search seed (the default) or the lattice seed, each with the maps' fields; the IS-MPC
#: tick; the physics' contact forces. A process runs its groups in this order: those the
#: plan needs first.
GROUPS = ("tree", "stances", "lattice", "gait", "contacts")

#: A command's placeholder for the seed search's group (``stances`` or ``lattice``).
SEED = "seed"

#: Running warm-up processes of this command, by group (a process may run several).
_RUNNING: dict[str, subprocess.Popen[bytes]] = {}
#: Groups whose process reported them done.
_DONE: set[str] = set()
#: What a warm-up process prints when a group is done (then the group's name).
_DONE_LINE = "done "


def group_kernels(group: str) -> list[Any]:
    """The numba dispatchers whose cache says whether ``group`` is cold (entry kernels)."""
    if group == "tree":
        from stairkit.planner.kernels.expand import expand_offline

        return [expand_offline]  # the branch insertion of the seed runs in it too
    if group in ("stances", "lattice"):
        from stairkit.planner.kernels.distance_field import footable_kernel, hop_search
        from stairkit.planner.kernels.stance_field import stance_bfs

        fields = [footable_kernel, hop_search, stance_bfs]
        if group == "stances":
            from stairkit.planner.offline.stance_search import stance_search

            return [*fields, stance_search]
        from stairkit.planner.offline.optimal_kernel import best_first

        return [*fields, best_first]
    if group == "gait":
        from stairkit.gait.mpc_fast import KERNELS

        return list(KERNELS)
    if group == "contacts":
        from stairkit.sim import contacts

        return list(contacts.KERNELS)
    raise ValueError(f"unknown kernel group {group!r}; expected one of {', '.join(GROUPS)}")


def resolve(groups: Sequence[str], world: Any, robot: Any) -> list[str]:
    """``groups`` with :data:`SEED` replaced by the seed search of ``world`` and ``robot``.

    Args:
        groups: Group names, :data:`SEED` among them or not.
        world: The loaded world (its planner block may name ``seed_search``).
        robot: The loaded robot (its planner parameters).
    """
    if SEED not in groups:
        return list(groups)
    from stairkit.planner.api import world_params
    from stairkit.planner.offline.rrtstar import seed_search_of

    seed = seed_search_of(world_params(robot.planner, world.planner.extra))
    return [seed if g == SEED else g for g in groups]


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
    if group == "contacts":
        from stairkit.sim import contacts

        contacts.warm_up()
        return
    if group not in GROUPS:
        raise ValueError(f"unknown kernel group {group!r}; expected one of {', '.join(GROUPS)}")
    from stairkit.robot import load_robot

    robot = load_robot(robot_folder)
    from stairkit.planner.offline import rrtstar

    if group == "tree":
        rrtstar.warm_up(robot.planner, robot.foot_size, seed=False, fields=False)
    else:
        # first the tree loop's selection kernels (:func:`rrtstar.warm_up_selection`),
        # which the tree's process then loads, then the fields and the search
        rrtstar.warm_up_selection(robot.planner, robot.foot_size)
        rrtstar.warm_up_fields(robot.planner, robot.foot_size)
        rrtstar.warm_up_seed(robot.planner, robot.foot_size, group)


def batches(groups: Sequence[str], slots: int) -> list[list[str]]:
    """The groups of each process: at most ``slots`` processes, each running in order.

    The first groups (in :data:`GROUPS` order) get a process each; the last process runs
    the rest one after the other (with two CPUs: the tree alone, then the seed search,
    the IS-MPC and the contact kernel).
    """
    ordered = sorted(dict.fromkeys(groups),
                     key=lambda g: GROUPS.index(g) if g in GROUPS else len(GROUPS))
    if not ordered or slots < 1:
        return []
    alone = min(slots, len(ordered)) - 1
    return [[g] for g in ordered[:alone]] + [ordered[alone:]]


def start(groups: Sequence[str], robot_folder: str | Path) -> list[str]:
    """Start warm-up processes for the cold groups of ``groups``; return the groups started.

    At most one process per CPU (:func:`batches`). Nothing is started on a single CPU, for
    a group already running, or when the environment sets ``STAIRKIT_PREWARM=0``.
    """
    cpus = os.cpu_count() or 1
    if cpus < 2 or os.environ.get("STAIRKIT_PREWARM", "1") == "0":
        return []
    started = []
    for batch in batches(cold_groups([g for g in groups if g not in _RUNNING]), cpus):
        proc = subprocess.Popen(
            [sys.executable, "-m", "stairkit.cli.prewarm", ",".join(batch), str(robot_folder)],
            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
        for group in batch:
            _RUNNING[group] = proc
        started += batch
    return started


def processes() -> int:
    """How many warm-up processes of this command are running or not yet waited for."""
    return len({id(p) for p in _RUNNING.values()})


def wait(groups: Sequence[str]) -> float:
    """Wait until the warm-up processes of ``groups`` report them done; return the wait [s].

    A process that ends without reporting a group (it failed) is not an error: the
    caller's warm-up compiles what it left.
    """
    begin = time.perf_counter()
    for group in groups:
        proc = _RUNNING.pop(group, None)
        while proc is not None and group not in _DONE:
            line = proc.stdout.readline() if proc.stdout is not None else b""
            if not line:  # the process ended
                proc.wait()
                break
            text = line.decode(errors="replace").strip()
            if text.startswith(_DONE_LINE):
                _DONE.add(text[len(_DONE_LINE):])
        if proc is not None and proc not in _RUNNING.values():
            proc.wait()  # its last group: it exits now (reaped, its CPU time counted)
            if proc.stdout is not None:
                proc.stdout.close()
    return time.perf_counter() - begin


def stop() -> None:
    """Kill the warm-up processes still running (the command ends before it needs them).

    A killed process leaves no partial cache entry: numba writes each file to a temporary
    name and renames it.
    """
    procs = list({id(p): p for p in _RUNNING.values()}.values())
    for proc in procs:
        if proc.poll() is None:
            proc.kill()
    for proc in procs:
        proc.wait()
        if proc.stdout is not None:
            proc.stdout.close()
    _RUNNING.clear()
    _DONE.clear()


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m stairkit.cli.prewarm GROUP[,GROUP...] ROBOT_FOLDER``: warm them; exit code."""
    args = list(sys.argv[1:] if argv is None else argv)
    groups = args[0].split(",") if args else []
    if len(args) != 2 or not groups or any(g not in GROUPS for g in groups):
        print(f"usage: python -m stairkit.cli.prewarm {{{','.join(GROUPS)}}}[,...] ROBOT_FOLDER",
              file=sys.stderr)
        return 2
    for group in groups:
        warm_group(group, args[1])
        print(f"{_DONE_LINE}{group}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
