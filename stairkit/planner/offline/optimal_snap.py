"""A lower bound on the steps of every checker-valid plan of a problem (planner19).

The dense lattice's optimum (:mod:`~stairkit.planner.offline.optimal_dense`) is the fewest
steps of plans whose footsteps lie on its 2 cm / 0.1 rad grid; plans off the grid (RRT*'s)
can be shorter. :func:`continuous_bound` is the snapped-plan field's bound at the start
(:mod:`~stairkit.planner.kernels.dense_field_snap`): no plan ``stairkit check`` accepts
has fewer steps (with ``yaw_error`` half the yaw quantum, the default), or none whose
footstep yaws lie within ``yaw_error`` of the 0.1 rad grid (a smaller ``yaw_error``: a
tighter bound of a smaller class, e.g. plans whose turns are the catalogue's).
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.dense_field_snap import build_snap_field, snap_root_bound
from stairkit.planner.offline.optimal_dense_kernel import POS_QUANTUM, YAW_QUANTUM
from stairkit.planner.problem import PlanningProblem

__all__ = ["NO_BOUND", "continuous_bound"]

#: :func:`continuous_bound` where the field cannot be built (points off the cell corners).
NO_BOUND = 0


def continuous_bound(problem: PlanningProblem, yaw_error: float | None = None) -> int:
    """Fewest steps at least of every checker-valid plan of ``problem``; -1: none exists.

    Args:
        problem: The planning problem (its goal disc widened back by its goal margin: the
            checker's disc).
        yaw_error: Largest yaw error of a snapped footstep [rad]; None: half the lattice's
            yaw quantum (every plan).

    Returns:
        The bound (0 when the start support is in the goal disc, or :data:`NO_BOUND`
        where the snapped-plan field cannot be built), or -1: a proof that no plan exists.
    """
    err = 0.5 * YAW_QUANTUM if yaw_error is None else float(yaw_error)
    params = problem.params
    r2 = np.array([params.dx_minus, params.dx_plus, params.dy_minus, params.dy_plus,
                   params.dz_minus, params.dz_plus, params.dtheta_minus, params.dtheta_plus,
                   params.ell], dtype=np.float64)
    radius = float(problem.goal_radius + problem.goal_margin)
    sup = np.asarray(problem.start_support, dtype=np.float64)
    gx, gy = problem.goal_center
    if math.hypot(sup[0] - gx, sup[1] - gy) <= radius:
        return 0
    hl, hw = (float(v) for v in problem.half_footprint)
    field = build_snap_field(problem.heights, problem.origin, problem.resolution, POS_QUANTUM,
                             YAW_QUANTUM, r2, (hl, hw), problem.goal_center, radius, err,
                             body=(float(params.r_b), float(params.z_b)))
    if field is None:
        return NO_BOUND
    return snap_root_bound(field, r2, problem.heights, problem.origin, problem.resolution,
                           POS_QUANTUM, err, (hl, hw), int(problem.support_foot), sup)
