"""Every executed footstep of an on-line walk checked on the true map at its landing.

The planner only ever sees the reconstructed map. :func:`check_landing` takes the step
just walked, from the footstep the swing foot left to the one it landed on, and checks
R1-R3 (the reference validator :func:`~stairkit.planner.checker.check_plan`) on the true
map of the world *at the landing time* (events applied): the footsteps' z are the true
heights at their centres and the swing is resampled between them with the planned apex,
so a footstep mapped a little off (within z-bar) is judged by where the foot really is;
the difference is reported as the footstep's height error. The height error under the
whole footprint is measured cell by cell (:func:`footprint_errors`): the planned z against
the true height of every cell R1's enlarged footprint covers at the landing, and, with the
robot's map at the landing, how many of those cells it had known and wrong (more than 2 cm
off) or unknown.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from stairkit.maps.elevation import ElevationMap
from stairkit.planner.checker import check_plan
from stairkit.planner.footsteps import FootstepPlan
from stairkit.planner.kernels.known_cells import (
    Z_GAP,
    Z_KNOWN,
    Z_UNKNOWN,
    Z_VIOLATED,
    footstep_height,
)
from stairkit.planner.kernels.online_body import split_body_clear_reference
from stairkit.planner.kernels.requirements import height_at_point_reference
from stairkit.planner.online.edges import tread_depth, with_edges
from stairkit.planner.online.faces import trusted_faces
from stairkit.planner.online.gaps import with_gaps
from stairkit.planner.online.margin import dilate_known
from stairkit.planner.online.nosing import with_nosings
from stairkit.planner.online.shadow import with_deep_drops, with_drops
from stairkit.planner.online.stance_ground import sole_cells
from stairkit.planner.outcome import build_plan
from stairkit.planner.problem import PlanningProblem

__all__ = ["SOLE_TOLERANCE", "LandingCheck", "check_landing", "footprint_errors",
           "step_failure_on_map", "step_ok_on_map", "true_heights"]

#: A cell under a landed footprint is wrong when its height is this far from the footstep's
#: planned z (true map) or from the true map (robot's map) [m]: the map error's tolerance.
SOLE_TOLERANCE = 0.02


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
        footprint_errors: True height minus planned z of every cell under R1's enlarged
            footprint of the landed footstep (the sole and ``footprint_margin``), in
            row-major order [m] (``-inf``: a hole).
        map_wrong: Cells of that footprint the robot's map had known and more than
            :data:`SOLE_TOLERANCE` from the true map at the landing (-1: not given).
        map_unknown: Cells of that footprint unknown in the robot's map at the landing
            (-1: not given).
    """

    index: int
    time: float
    ok: bool
    requirement: str | None
    message: str
    height_error: float
    footprint_errors: tuple[float, ...] = ()
    map_wrong: int = -1
    map_unknown: int = -1

    @property
    def sole_error(self) -> float:
        """Largest |true height - planned z| under the landed footprint [m] (0: none)."""
        return max((abs(e) for e in self.footprint_errors), default=0.0)

    @property
    def sole_cells_wrong(self) -> int:
        """Cells under the landed footprint more than :data:`SOLE_TOLERANCE` off z."""
        return sum(not abs(e) <= SOLE_TOLERANCE for e in self.footprint_errors)


def true_heights(truth: Any, poses: np.ndarray) -> np.ndarray:
    """(n,) the true map's height at the centre of each footstep (x, y, z, yaw) [m].

    Non-finite where a centre is over a hole (``-inf``) or off the map.

    Args:
        truth: True elevation map (``heights``, ``origin``, ``resolution``).
        poses: (n, 4) footsteps [m, rad].
    """
    heights = np.asarray(truth.heights, dtype=np.float32)
    origin = np.asarray(truth.origin, dtype=np.float64)
    poses = np.asarray(poses, dtype=np.float64).reshape(-1, 4)
    return np.array([height_at_point_reference(heights, float(origin[0]), float(origin[1]),
                                               float(truth.resolution), float(x), float(y))
                     for x, y in poses[:, :2]], dtype=np.float64)


def _plan_on_truth(problem: PlanningProblem, poses: np.ndarray, first_foot: int,
                   apex: float, truth: Any) -> tuple[FootstepPlan, float]:
    """The three footsteps with true z, and the landed footstep's height error [m]."""
    true = poses.copy()
    true[:, 2] = true_heights(truth, poses)
    error = float(abs(poses[-1, 2] - true[-1, 2]))
    if not np.isfinite(true).all():
        true[~np.isfinite(true[:, 2]), 2] = poses[~np.isfinite(true[:, 2]), 2]
        error = float("inf")
    plan = build_plan(problem, list(true), first_foot, [apex], (1.0, 0.0), {}, {})
    return plan, error


def footprint_errors(truth: Any, pose: np.ndarray, foot_size: tuple[float, float],
                     margin: float, robot_map: np.ndarray | None = None
                     ) -> tuple[tuple[float, ...], int, int]:
    """The height error under a landed footprint, cell by cell.

    Args:
        truth: True elevation map at the landing (``heights``, ``origin``, ``resolution``).
        pose: The landed footstep as planned (x, y, z, yaw) [m, rad].
        foot_size: Sole (length, width) [m].
        margin: R1's footprint margin [m] (0: the sole).
        robot_map: (ny, nx) the robot's map heights at the landing (NaN unknown), or None.

    Returns:
        (true height - planned z per cell under the footprint [m], cells the robot's map had
        known and wrong by more than :data:`SOLE_TOLERANCE`, cells it had unknown); the
        two counts are -1 without ``robot_map``.
    """
    heights = np.asarray(truth.heights, dtype=np.float64)
    under = sole_cells(heights.shape, np.asarray(truth.origin, dtype=np.float64),
                       float(truth.resolution), np.asarray(pose, dtype=np.float64),
                       foot_size, margin)
    true = heights[under]
    with np.errstate(invalid="ignore"):
        errors = tuple(float(e) for e in true - float(pose[2]))
    if robot_map is None:
        return errors, -1, -1
    mapped = np.asarray(robot_map, dtype=np.float64)[under]
    known = ~np.isnan(mapped)
    with np.errstate(invalid="ignore"):
        off = np.abs(mapped - true)
    wrong = known & ~(off <= SOLE_TOLERANCE) & ~(np.isinf(mapped) & np.isinf(true))
    return errors, int(wrong.sum()), int((~known).sum())


def check_landing(problem: PlanningProblem, truth: Any, poses: np.ndarray,
                  first_foot: int, apex: float, index: int, time: float,
                  robot_map: np.ndarray | None = None) -> LandingCheck:
    """Check the step from ``poses[0]`` to ``poses[2]`` (support ``poses[1]``) on ``truth``.

    Each executed footstep is judged once, at its landing: R1 of ``poses[2]``, R2 of it
    against ``poses[1]``, R3 of the swing and of the new stance; the cells under the
    soles of ``poses[0]`` and ``poses[1]`` (outside the landed footprint) count at their
    soles' heights (those footsteps' R1 was judged when they landed).

    Args:
        problem: The planner's problem (robot numbers, swing engine).
        truth: True elevation map at the landing time (``heights``, ``origin``,
            ``resolution``).
        poses: (3, 4) footsteps: swing start, support, landing [m, rad].
        first_foot: Foot of ``poses[0]`` (0 left, 1 right).
        apex: Swing apex height of the step [m].
        index: Index of the landed footstep among the executed ones.
        time: Landing time [s].
        robot_map: The robot's map heights at the landing (NaN unknown): counts its
            wrong and unknown cells under the landed footprint (:func:`footprint_errors`).
    """
    heights = np.asarray(truth.heights, dtype=np.float32)
    origin = np.asarray(truth.origin, dtype=np.float64)
    plan, error = _plan_on_truth(problem, np.asarray(poses, dtype=np.float64), first_foot,
                                 apex, truth)
    # The two footsteps the robot stood on were judged at their own landings: here their
    # ground is where their soles are, so a violation is reported once, by the landing
    # that made it (the landed footstep's R1, its R2 and the step's R3 are judged here).
    margin = float(problem.params.footprint_margin)
    true = plan.poses()
    landed = sole_cells(heights.shape, origin, truth.resolution, true[-1], problem.foot_size,
                        margin)
    judged = heights.copy()
    for pose in true[:-1]:
        under = sole_cells(heights.shape, origin, truth.resolution, pose, problem.foot_size,
                           margin) & ~landed
        judged[under] = np.float32(pose[2])
    land = plan.footsteps[-1]
    report = check_plan(plan, (judged, origin, truth.resolution), problem.params,
                        (land.x, land.y), 1.0, problem.foot_size)
    errors, wrong, unknown = footprint_errors(truth, np.asarray(poses, dtype=np.float64)[-1],
                                              problem.foot_size, margin, robot_map)
    return LandingCheck(index=index, time=time, ok=report.ok,
                        requirement=report.requirement, message=report.message,
                        height_error=error, footprint_errors=errors, map_wrong=wrong,
                        map_unknown=unknown)


#: Height given to unknown cells when a step is checked on the robot's own map [m]:
#: an unseen cell is an obstacle.
_UNSEEN = 100.0


def step_ok_on_map(problem: PlanningProblem, snapshot: Any, poses: np.ndarray,
                   first_foot: int, apex: float, tolerance: float,
                   body_margin: float = 0.0, known_ratio: float | None = None,
                   edge_cells: int = 0, volume_unknown_free: bool = False,
                   drop_noise: float | None = None) -> bool:
    """Whether the step ``poses[0] -> poses[2]`` satisfies R1-R3 on the robot's map.

    :func:`step_failure_on_map` is None (same arguments; it says which test fails).
    """
    return step_failure_on_map(problem, snapshot, poses, first_foot, apex, tolerance,
                               body_margin, known_ratio, edge_cells,
                               volume_unknown_free, drop_noise) is None


def step_failure_on_map(problem: PlanningProblem, snapshot: Any, poses: np.ndarray,
                        first_foot: int, apex: float, tolerance: float,
                        body_margin: float = 0.0,
                        known_ratio: float | None = None,
                        edge_cells: int = 0,
                        volume_unknown_free: bool = False,
                        drop_noise: float | None = None,
                        other_levels: bool = False) -> str | None:
    """Which requirement the step ``poses[0] -> poses[2]`` fails on the robot's map, or None.

    For a step the walk adds itself (the step that stops the robot), on the planner's
    terms: an unknown cell counts at its free-space ceiling (a ray passed above it: its
    height is at most that), an unknown cell no ray passed over as an obstacle; known
    cells within ``tolerance`` (the on-line z-bar [m]) of the support footstep's z, and
    the footsteps, count at that z (map noise); unknown cells under the soles the robot
    stands on (``poses[0]``, ``poses[1]``) count at their sole's z (it stands there).
    With ``known_ratio`` (n-bar) the landing's unknown cells count at its z when the
    planner's known-cell rule gives it a known z (at least that fraction of its cells known,
    all within ``tolerance``), and its footprint may not cover the edge cells of
    ``edge_cells`` (:mod:`~stairkit.planner.online.edges`). R3's body is tested as the
    planner tests it: with ``volume_unknown_free``
    (:mod:`~stairkit.planner.kernels.online_body`) the cylinder B with unknown cells as
    above and the body volume beyond B with unknown cells free, else the whole volume
    with unknown cells as above. The new
    stance's body is also checked against known cells grown by ``body_margin`` [m] as the
    on-line planner grows them (:func:`~stairkit.planner.online.margin.dilate_known`).
    Cells with a face bound (``snapshot.faces``: walls seen from the side) count at least
    at that bound. Drop cells (:mod:`~stairkit.planner.online.shadow`) are found with the
    margin ``drop_noise`` (the map's noise, the planner's ``swing_tolerance`` [m]; None:
    ``tolerance``), as the planner finds them, and so are nosing cells
    (:mod:`~stairkit.planner.online.nosing`, the shadow beyond deeper than ``tolerance``).
    With ``other_levels`` known cells within ``tolerance`` of a footstep on another level
    than the support's count at that footstep's z (the stall's diagnosis,
    :mod:`~stairkit.sim.online.stall`; without it a step between levels fails R1 on the
    map's noise).

    Returns:
        None if the step passes; else one line naming the test it fails: ``known z``
        (the landing's known-cell rule), the validator's ``R1``/``R2``/``R3`` line, the
        body volume's ``R3`` line, or ``body margin`` (the grown body volume).
    """
    ceiling = getattr(snapshot, "ceiling", None)
    half = (0.5 * problem.foot_size[0] + problem.params.footprint_margin,
            0.5 * problem.foot_size[1] + problem.params.footprint_margin)
    # Unseen cells behind a step down at their ceiling, as the planner reads them.
    noise = float(tolerance if drop_noise is None else drop_noise)
    raw = np.asarray(snapshot.heights, dtype=np.float32)
    heights = with_drops(raw, ceiling, noise, float(problem.params.clearance_threshold),
                         2.0 * math.hypot(*half), float(snapshot.resolution))
    # The unseen last cell before such a shadow at its surface (planner.online.nosing).
    heights = with_nosings(raw, heights, ceiling, noise, float(tolerance))
    z = np.float32(poses[1][2])
    known = np.where(np.isnan(heights), np.float32(_UNSEEN), heights)
    if ceiling is not None:
        bound = np.asarray(ceiling, dtype=np.float32)
        under = np.isnan(heights) & np.isfinite(bound)
        known[under] = np.minimum(bound[under], np.float32(_UNSEEN))
    faces = getattr(snapshot, "faces", None)
    if faces is not None:
        # Cells seen by their steep faces are at least as high as their face points
        # (on a known cell only a wall's or crate's: planner.online.faces).
        faces = trusted_faces(faces, heights)
        known = np.fmax(known, faces)
    known = np.where(np.abs(known - z) <= tolerance, z, known).astype(np.float32)
    poses = np.array(poses, dtype=np.float64)
    origin, res = np.asarray(snapshot.origin, dtype=np.float64), float(snapshot.resolution)
    margin = float(problem.params.footprint_margin)
    for pose in poses[:2]:  # the robot stands on these soles: their ground is where they are
        under = sole_cells(known.shape, origin, res, pose, problem.foot_size, margin)
        under &= np.isnan(heights)
        known[under] = np.float32(pose[2]) if abs(pose[2] - z) > tolerance else z
        heights = np.where(under, np.float32(pose[2]), heights).astype(np.float32)
    if known_ratio is not None:
        # The landing's z and R1 by the planner's known-cell rule (n-bar, z-bar): its
        # unknown cells then count at that z.
        land = poses[2]
        # Unknown cells between two levels support no known z (planner.online.gaps).
        support = with_gaps(heights, float(tolerance), 2.0 * math.hypot(*half), res)
        # Nor the known cells at the top of a level change (planner.online.edges).
        support = with_edges(support, heights, float(tolerance), int(edge_cells),
                             tread_depth(problem.search, res, int(edge_cells)))
        # Nor drop cells no lower surface explains (planner.online.shadow).
        support = with_deep_drops(support, heights, ceiling, float(tolerance),
                                  float(problem.params.clearance_threshold),
                                  2.0 * math.hypot(*half), res)
        zk, status = footstep_height(support, float(origin[0]), float(origin[1]), res,
                                     float(land[0]), float(land[1]), float(land[3]),
                                     0.5 * problem.foot_size[0] + margin,
                                     0.5 * problem.foot_size[1] + margin, float(known_ratio),
                                     float(tolerance), float(z))
        if status != Z_KNOWN or abs(zk - land[2]) > tolerance:
            what = {Z_UNKNOWN: "unknown (fewer than n-bar of its cells known)",
                    Z_VIOLATED: "violated (known cells differ by more than z-bar)",
                    Z_GAP: "unknown (its footprint covers a gap cell)"}
            return (f"known z: {what.get(int(status), f'{float(zk):.3f} m')} for a landing "
                    f"at {float(land[2]):.3f} m")
        under = sole_cells(known.shape, origin, res, land, problem.foot_size, margin)
        known[under & np.isnan(heights)] = np.float32(land[2])
    level = np.abs(poses[:, 2] - z) <= tolerance
    poses[level, 2] = float(z)
    if other_levels:
        # Known cells within z-bar of a footstep on another level count at its z, as those
        # of the support's level count at the support's: the footstep's z is its cells'
        # estimate (the known-cell rule above), not each noisy cell's (R1 at 1e-6 m failed
        # every step between levels: online18's branch 2478640; building_stairs' stall
        # read "R1" for every step between treads, online20). Off for the stopping step
        # (on, online20's walks changed: descend_bridge no longer reached).
        for other in poses[~level, 2]:
            near = (np.abs(known - np.float32(other)) <= tolerance) & (known != z)
            known = np.where(near, np.float32(other), known).astype(np.float32)
    emap = ElevationMap(known, np.asarray(snapshot.origin), float(snapshot.resolution))
    plan = build_plan(problem, list(np.asarray(poses, dtype=np.float64)), first_foot, [apex],
                      (1.0, 0.0), {}, {})
    land = plan.footsteps[-1]
    # R3's body as the on-line planner tests it (planner.kernels.online_body): the
    # cylinder B with unknown cells as obstacles (the validator, body keys 0), the volume
    # beyond B with unknown cells free.
    params = problem.params
    cylinder = replace(params, body_ahead=0.0, body_behind=0.0)
    report = check_plan(plan, emap, cylinder if volume_unknown_free else params,
                        (land.x, land.y), 1.0, problem.foot_size)
    if not report.ok:
        return f"{report.requirement}: {report.message}"
    seen = np.where(np.isnan(heights), np.float32(np.nan), known)
    if faces is not None:
        seen = np.fmax(seen, np.asarray(faces, dtype=np.float32))
    free = (np.where(np.isnan(seen), np.float32(-np.inf), seen).astype(np.float32)
            if volume_unknown_free else known)
    body = (float(params.z_b), float(params.r_b), float(params.body_ahead),
            float(params.body_behind))
    x0, y0 = float(origin[0]), float(origin[1])
    if not split_body_clear_reference(known, free, x0, y0, res, poses[1], poses[2], *body):
        return ("R3: the body volume beyond the cylinder collides with a known cell of the "
                "robot's map")
    if body_margin <= 0.0:
        return None
    # The new stance's body against known cells grown as the on-line planner grows them
    # (the stance the robot stands in now is where it is: not checked again).
    grown = dilate_known(seen.astype(np.float32), body_margin, res)
    if split_body_clear_reference(np.maximum(known, grown), np.maximum(free, grown), x0, y0,
                                  res, poses[1], poses[2], *body):
        return None
    return f"body margin: the body volume grown by {body_margin:.3f} m hits a known cell"
