"""Checking several worlds: in this process (``jobs=1``) or as Ray tasks (``-j N``).

With ``jobs > 1`` every world is a Ray task (one CPU each) on a local Ray instance of
``jobs`` CPUs, started for the run and shut down after it, or on the cluster at
``address``; the same engine as ``stairkit campaign``. Each task checks one whole world
(its stages share the world's maps and plans), so worlds, not expectations, are the
unit of parallelism. Reports come back in the order of the worlds; each is passed to
``on_report`` as it arrives. When the Ray node does not start (it waits 30 s for its
raylet, which an overloaded machine can miss) the worlds are checked one by one, with a
warning on stderr: the results are the same, only slower.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from stairkit.errors import StairkitError
from stairkit.testing.records import RunOptions, WorldReport
from stairkit.testing.runner import check_world

__all__ = ["check_worlds"]


def _package_root() -> str:
    """The folder holding the ``stairkit`` package (put on the Ray workers' path)."""
    return str(Path(__file__).resolve().parents[2])


def _ray_check(path: str, options: RunOptions) -> WorldReport | StairkitError:
    """One world in a Ray worker.

    A stairkit error comes back as a value (its message and exit code intact, not
    wrapped in Ray's traceback).
    """
    try:
        return check_world(Path(path), options)
    except StairkitError as exc:
        return exc


def check_worlds(paths: list[Path], options: RunOptions, jobs: int = 1,
                 on_report: Callable[[WorldReport], None] | None = None,
                 address: str | None = None) -> list[WorldReport]:
    """Check every world; return the reports in the order of ``paths``.

    Args:
        paths: World files (validated already).
        options: Run options shared by every world.
        jobs: Worlds checked at once (1: in this process, in order).
        on_report: Called with each report as soon as it is done.
        address: A Ray cluster to use instead of a local one.

    Raises:
        StairkitError: What :func:`check_world` raises (the first, in world order).
    """
    if jobs <= 1 or len(paths) <= 1:
        reports = []
        for path in paths:
            report = check_world(path, options)
            if on_report is not None:
                on_report(report)
            reports.append(report)
        return reports
    import ray

    started = not ray.is_initialized()
    if started:
        env = {"PYTHONPATH": os.pathsep.join(
            p for p in (_package_root(), os.environ.get("PYTHONPATH", "")) if p)}
        try:
            ray.init(address=address, num_cpus=None if address else jobs,
                     include_dashboard=False, log_to_driver=False,
                     runtime_env={"env_vars": env}, configure_logging=False)
        except Exception as exc:  # Ray raises bare Exceptions when its node does not start
            ray.shutdown()
            first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            print(f"stairkit test -j {jobs}: Ray did not start ({first}); checking the "
                  "worlds one by one", file=sys.stderr)
            return check_worlds(paths, options, 1, on_report)
    try:
        task: Any = ray.remote(num_cpus=1)(_ray_check)
        pending = {task.remote(str(p), options): i for i, p in enumerate(paths)}
        done: dict[int, WorldReport] = {}
        waiting = list(pending)
        while waiting:
            ready, waiting = ray.wait(waiting, num_returns=1)
            index = pending[ready[0]]
            result = ray.get(ready[0])
            if isinstance(result, StairkitError):
                raise result
            done[index] = result
            if on_report is not None:
                on_report(result)
        return [done[i] for i in range(len(paths))]
    finally:
        if started:
            ray.shutdown()
