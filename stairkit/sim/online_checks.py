"""Every executed footstep of an on-line walk checked on the true map at its landing.

The planner only ever sees the reconstructed map. :func:`check_landing` takes the step
just walked, from the footstep the swing foot left to the one it landed on, and checks
R1-R3 (the reference validator :func:`~stairkit.planner.checker.check_plan`) on the true
map of the world *at the landing time* (events applied): the footsteps' z are the true
heights at their centres and the swing is resampled between them with the planned apex,
so a footstep mapped a little off (within z-bar) is judged by where the foot really is;
the difference is reported as the footstep's height error.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from stairkit.maps.elevation import ElevationMap
from stairkit.planner.checker import check_plan
from stairkit.planner.footsteps import FootstepPlan
from stairkit.planner.kernels.requirements import height_at_point_reference
from stairkit.planner.outcome import build_plan
from stairkit.planner.problem import PlanningProblem

__all__ = ["LandingCheck", "check_landing", "step_ok_on_map"]


@dataclass(frozen=True)
class LandingCheck:
    """R1-R3 of one executed step on the true map.

    Attributes:
        index: Index of the landed footstep among the executed ones.
        time: Simulated landing time [s].
        ok: Whether R1-R3 hold.
        requirement: The violated requirement (``R1``, ``R2``, ``R3``) or None.
        message: The validator's line.
        height_error: |planned z - true height at the footstep centre| [m].
    """

    index: int
    time: float
    ok: bool
    requirement: str | None
    message: str
    height_error: float


def _plan_on_truth(problem: PlanningProblem, poses: np.ndarray, first_foot: int,
                   apex: float, heights: np.ndarray, origin: np.ndarray,
                   resolution: float) -> tuple[FootstepPlan, float]:
    """The three footsteps with true z, and the landed footstep's height error [m]."""
    true = poses.copy()
    for i in range(len(true)):
        true[i, 2] = height_at_point_reference(heights, float(origin[0]), float(origin[1]),
                                               resolution, float(true[i, 0]),
                                               float(true[i, 1]))
    error = float(abs(poses[-1, 2] - true[-1, 2]))
    if not np.isfinite(true).all():
        true[~np.isfinite(true[:, 2]), 2] = poses[~np.isfinite(true[:, 2]), 2]
        error = float("inf")
    plan = build_plan(problem, list(true), first_foot, [apex], (1.0, 0.0), {}, {})
    return plan, error


def check_landing(problem: PlanningProblem, truth: Any, poses: np.ndarray,
                  first_foot: int, apex: float, index: int, time: float) -> LandingCheck:
    """Check the step from ``poses[0]`` to ``poses[2]`` (support ``poses[1]``) on ``truth``.

    Args:
        problem: The planner's problem (robot numbers, swing engine).
        truth: True elevation map at the landing time (``heights``, ``origin``,
            ``resolution``).
        poses: (3, 4) footsteps: swing start, support, landing [m, rad].
        first_foot: Foot of ``poses[0]`` (0 left, 1 right).
        apex: Swing apex height of the step [m].
        index: Index of the landed footstep among the executed ones.
        time: Landing time [s].
    """
    heights = np.asarray(truth.heights, dtype=np.float32)
    plan, error = _plan_on_truth(problem, np.asarray(poses, dtype=np.float64), first_foot,
                                 apex, heights, np.asarray(truth.origin), truth.resolution)
    land = plan.footsteps[-1]
    report = check_plan(plan, truth, problem.params, (land.x, land.y), 1.0,
                        problem.foot_size)
    return LandingCheck(index=index, time=time, ok=report.ok,
                        requirement=report.requirement, message=report.message,
                        height_error=error)


#: Height given to unknown cells when a step is checked on the robot's own map [m]:
#: an unseen cell is an obstacle.
_UNSEEN = 100.0


def step_ok_on_map(problem: PlanningProblem, snapshot: Any, poses: np.ndarray,
                   first_foot: int, apex: float, tolerance: float) -> bool:
    """Whether the step ``poses[0] -> poses[2]`` satisfies R1-R3 on the robot's map.

    For a step the walk adds itself (the step that stops the robot): unknown cells count
    as obstacles, unless a free-space ray passed within ``tolerance`` above the support
    footstep's z (the ceiling of cells the robot's own legs hide); known cells within
    ``tolerance`` (the on-line z-bar [m]) of that z, and the footsteps, count at that z
    (map noise).
    """
    heights = np.asarray(snapshot.heights, dtype=np.float32)
    z = np.float32(poses[1][2])
    ceiling = getattr(snapshot, "ceiling", None)
    known = np.where(np.isnan(heights), np.float32(_UNSEEN), heights)
    if ceiling is not None:
        under = np.isnan(heights) & (np.asarray(ceiling) <= z + tolerance)
        known[under] = z
    known = np.where(np.abs(known - z) <= tolerance, z, known).astype(np.float32)
    poses = np.array(poses, dtype=np.float64)
    level = np.abs(poses[:, 2] - z) <= tolerance
    poses[level, 2] = float(z)
    emap = ElevationMap(known, np.asarray(snapshot.origin), float(snapshot.resolution))
    plan = build_plan(problem, list(np.asarray(poses, dtype=np.float64)), first_foot, [apex],
                      (1.0, 0.0), {}, {})
    land = plan.footsteps[-1]
    return check_plan(plan, emap, problem.params, (land.x, land.y), 1.0,
                      problem.foot_size).ok
