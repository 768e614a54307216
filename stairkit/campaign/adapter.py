"""The one place where a campaign calls the planner: a run in, a result row out.

Workers keep each world they have prepared (world, robot, elevation and clearance maps)
and call :func:`plan_run` per run; the planner API's arguments are assembled here only,
so a change of that API touches this module alone.
"""

from __future__ import annotations

import math
import os
import platform
import socket
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from stairkit import __version__
from stairkit.campaign.grid import RunSpec

__all__ = ["PreparedWorld", "code_version", "machine", "plan_run", "prepare", "warm_up"]


@dataclass(frozen=True)
class PreparedWorld:
    """A loaded world with its robot and maps (built once per worker)."""

    world: Any
    robot: Any
    emap: Any
    clearance: Any


def prepare(path: str | Path) -> PreparedWorld:
    """Load a world and its robot and rasterize its maps (as ``stairkit plan`` does)."""
    from stairkit.maps import compute_clearance, rasterize
    from stairkit.robot import load_robot
    from stairkit.world import load_world

    path = Path(path)
    world = load_world(path)
    robot = load_robot(world.robot, relative_to=path.resolve().parent)
    emap = rasterize(world)
    clearance = compute_clearance(emap, robot.planner.clearance_threshold)
    return PreparedWorld(world, robot, emap, clearance)


def _plan(prepared: PreparedWorld, criterion: str, budget_s: float | None,
          iterations: int | None, seed: int, planner: str, preset: str) -> Any:
    """The planner call: :func:`stairkit.planner.plan_world` with explicit options.

    The planner API takes its options either as keywords or as one ``PlanOptions``
    record (the planner package's layout of issue 10); both are handled here only.
    """
    from stairkit import planner as api

    values: dict[str, Any] = {"criterion": criterion, "budget": budget_s, "iterations": iterations,
              "seed": seed, "planner": planner, "preset": preset}
    options_type = getattr(api, "PlanOptions", None)
    if options_type is None:
        return api.plan_world(prepared.world, prepared.robot, prepared.emap,
                              prepared.clearance, **values)
    return api.plan_world(prepared.world, prepared.robot, prepared.emap, prepared.clearance,
                          options_type(**values))


def warm_up(prepared: PreparedWorld, planner: str = "rrtstar") -> float:
    """Compile or load ``planner``'s kernels before a timed run; returns seconds.

    RRT*: a one-iteration plan. Weighted A* and the optimal planner:
    :func:`~stairkit.planner.offline.warm_searches.warm_up_search` with the world's planner
    parameters (the optimal planner's lattice among them), once per process and lattice.
    """
    t0 = time.perf_counter()
    if planner == "rrtstar":
        _plan(prepared, "steps", None, 1, 0, "rrtstar", "default")
    else:
        from stairkit.planner.api import world_params
        from stairkit.planner.offline.warm_searches import warm_up_search

        warm_up_search(planner, world_params(prepared.robot.planner,
                                             prepared.world.planner.extra),
                       prepared.robot.foot_size)
    return time.perf_counter() - t0


def code_version() -> dict[str, Any]:
    """Which stairkit ran: its version, and the git commit of its checkout when it has one.

    ``commit`` is None for an installed wheel (or without git); ``dirty`` says whether the
    checkout's tracked files differed from that commit. Recorded with each run, not in its
    identity: rows of two code versions of the same run are told apart, not re-run.
    """
    root = Path(__file__).resolve().parents[2]
    found: dict[str, Any] = {"version": __version__, "commit": None, "dirty": None}
    if not (root / ".git").exists():
        return found
    try:
        head = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], check=True,
                              capture_output=True, text=True, timeout=10).stdout.strip()
        status = subprocess.run(["git", "-C", str(root), "status", "--porcelain",
                                 "--untracked-files=no"], check=True, capture_output=True,
                                text=True, timeout=10).stdout
    except (OSError, subprocess.SubprocessError):
        return found
    return {**found, "commit": head or None, "dirty": bool(status.strip())}


def machine() -> dict[str, Any]:
    """Where a run executed: host name, CPU count, platform."""
    return {"host": socket.gethostname(), "cpus": os.cpu_count(),
            "platform": platform.platform(), "python": platform.python_version()}


def plan_run(prepared: PreparedWorld, run: RunSpec) -> dict[str, Any]:
    """Plan one run and return its result fields (contract §2 ``runs.jsonl``).

    Planner errors other than "no plan within the budget" propagate: they are bugs or bad
    campaign values, not results.
    """
    started = time.time()
    outcome = _plan(prepared, run.criterion, run.budget_s, run.max_iterations, run.seed,
                    run.planner, run.preset)
    cost = float(outcome.cost) if outcome.success and math.isfinite(outcome.cost) else None
    return {
        "success": bool(outcome.success), "cost": cost,
        "steps": outcome.plan.n_steps if outcome.plan is not None else None,
        "iterations": int(outcome.iterations), "tree_size": int(outcome.tree_size),
        "time_s": float(outcome.time_s), "compile_s": float(outcome.compile_s),
        "closest_goal_distance": float(outcome.closest_goal_distance),
        "started": started, "finished": time.time(),
    }
