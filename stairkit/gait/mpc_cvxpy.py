"""The IS-MPC QP of §3.3.5 written in cvxpy, as it reads in the paper.

Decision variables: the ZMP positions ``p_z^{k+i}``, i = 1..C (``p_z^k`` is fixed by the
previous input); the ZMP velocities ``u_i = (p_z^{k+i+1} - p_z^{k+i}) / delta`` are the
input of model (10), constant over delta. Everything that changes from tick to tick is a
cvxpy :class:`~cvxpy.Parameter`, so the problem is canonicalized once (DPP). cvxpy is
imported when a problem is built (seconds of imports that the fast path never needs).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from stairkit.gait.schedule import MpcSchedule, TickData

if TYPE_CHECKING:
    import cvxpy as cp

__all__ = ["CvxpyMpc", "build_mpc", "solve_mpc", "stability_rhs", "SOLVER_OPTIONS"]

#: Clarabel settings: tolerances tighter than its defaults (1e-8), without which the two
#: solve paths differ by up to 7e-6 m/s where box constraints are active; with these they
#: agree to about 1e-9 (at the cost of one or two more interior-point iterations).
SOLVER_OPTIONS: dict[str, float] = {
    "tol_gap_abs": 1e-11, "tol_gap_rel": 1e-11, "tol_feas": 1e-11, "tol_ktratio": 1e-9,
}


@dataclass(frozen=True)
class CvxpyMpc:
    """The parametrized QP and its parameters.

    Attributes:
        problem: The cvxpy problem.
        zmp_next: Variable (C, 3), the decision variables p_z^{k+1} .. p_z^{k+C} [m].
        zmp_vel: Expression (C, 3), the inputs ``u_i = (p_z^{k+i+1} - p_z^{k+i}) / delta``
            [m/s].
        zmp: Expression (C + 1, 3), the ZMP positions p_z^{k+i}, i = 0..C [m].
        zmp_now: Parameter (3,), the current ZMP p_z^k [m].
        box_center: Parameter (C, 3), p_mc at samples k+1..k+C [m].
        box_center_in_box_frame: Parameter (C, 2), ``R^T p_mc`` (x and y rows) [m].
        box_cos: Parameter (C,), cos(theta_mc) at the same samples.
        box_sin: Parameter (C,), sin(theta_mc).
        stability_rhs: Parameter (3,), right side of (14): p_u^k - c~^k - g/eta^2 [m].
    """

    problem: cp.Problem
    zmp_next: cp.Variable
    zmp_vel: cp.Expression
    zmp: cp.Expression
    zmp_now: cp.Parameter
    box_center: cp.Parameter
    box_center_in_box_frame: cp.Parameter
    box_cos: cp.Parameter
    box_sin: cp.Parameter
    stability_rhs: cp.Parameter


def build_mpc(schedule: MpcSchedule) -> CvxpyMpc:
    """Build the QP of §3.3.5 for one tick, with parameters for the data that changes.

    Cost: ``sum_i ||u_i||^2 + beta ||p_z^{k+i+1} - p_mc^{k+i+1}||^2`` (the ZMP of sample k is
    fixed by the previous input, so the position terms and (19) run over samples k+1..k+C).
    Constraints: (14) (one row per axis), (16) ``|u_i| <= v_max`` and (19) in the box frame.
    """
    import cvxpy as cp

    c, delta = schedule.horizon, schedule.delta
    half = schedule.box_size / 2.0
    p_next = cp.Variable((c, 3), name="zmp")              # p_z^{k+1} .. p_z^{k+C}
    p_now = cp.Parameter(3, name="zmp_now")                # p_z^k, fixed by the last input
    center = cp.Parameter((c, 3), name="box_center")
    cos = cp.Parameter(c, name="box_cos")
    sin = cp.Parameter(c, name="box_sin")
    rhs = cp.Parameter(3, name="stability_rhs")
    center_box = cp.Parameter((c, 2), name="box_center_in_box_frame")  # R^T p_mc, x and y
    p = cp.vstack([cp.reshape(p_now, (1, 3), order="C"), p_next])  # p_z^k .. p_z^{k+C}
    u = (p[1:] - p[:-1]) / delta                           # model (10): input held over delta
    # (19) in the box frame: R^T (p_z - p_mc) = R^T p_z - R^T p_mc (x and y rows), and z.
    box_x = cp.multiply(cos, p_next[:, 0]) + cp.multiply(sin, p_next[:, 1]) - center_box[:, 0]
    box_y = -cp.multiply(sin, p_next[:, 0]) + cp.multiply(cos, p_next[:, 1]) - center_box[:, 1]
    box_z = p_next[:, 2] - center[:, 2]
    constraints = [
        schedule.stability_row @ p == rhs,                     # stability constraint (14)
        u <= schedule.v_max, u >= -schedule.v_max,             # ZMP velocity constraint (16)
        box_x <= half[0], box_x >= -half[0],                   # ZMP position constraint (19)
        box_y <= half[1], box_y >= -half[1],
        box_z <= half[2], box_z >= -half[2],
    ]
    cost = cp.sum_squares(u) + schedule.beta * cp.sum_squares(p_next - center)
    problem = cp.Problem(cp.Minimize(cost), constraints)
    return CvxpyMpc(problem, p_next, u, p, p_now, center, center_box, cos, sin, rhs)


def stability_rhs(schedule: MpcSchedule, data: TickData, com: np.ndarray,
                  com_vel: np.ndarray) -> np.ndarray:
    """Right side of (14): ``p_u^k - c~^k - g/eta^2`` with ``p_u = c + c_dot / eta`` [m]."""
    model = schedule.model
    p_u = com + com_vel / model.eta
    return p_u - data.tail - model.gravity_vector / model.eta**2


def solve_mpc(mpc: CvxpyMpc, schedule: MpcSchedule, k: int, com: np.ndarray,
              com_vel: np.ndarray, zmp: np.ndarray) -> np.ndarray:
    """Set the parameters of tick ``k`` and solve with Clarabel.

    Args:
        mpc: The problem of :func:`build_mpc`.
        schedule: The sampled plan.
        k: Tick index.
        com: (3,) CoM position [m].
        com_vel: (3,) CoM velocity [m/s].
        zmp: (3,) ZMP position [m].

    Returns:
        (C, 3) optimal ZMP velocities [m/s]; the first row is applied.

    Raises:
        GaitError: If the QP is infeasible or the solver fails (step and time named).
    """
    import cvxpy as cp

    data = schedule.tick(k)
    mpc.zmp_now.value = np.asarray(zmp, dtype=np.float64)
    mpc.box_center.value = data.box_center
    cos, sin = np.cos(data.box_yaw), np.sin(data.box_yaw)
    mpc.box_cos.value = cos
    mpc.box_sin.value = sin
    mpc.box_center_in_box_frame.value = np.column_stack([
        cos * data.box_center[:, 0] + sin * data.box_center[:, 1],
        -sin * data.box_center[:, 0] + cos * data.box_center[:, 1],
    ])
    mpc.stability_rhs.value = stability_rhs(schedule, data, com, com_vel)
    try:
        mpc.problem.solve(solver=cp.CLARABEL, warm_start=True, **SOLVER_OPTIONS)
    except cp.error.SolverError as exc:
        raise schedule.gait_error(k, f"Clarabel failed: {exc}") from exc
    if mpc.problem.status not in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE) or mpc.zmp_vel.value is None:
        raise schedule.gait_error(k, f"QP {mpc.problem.status}")
    return np.asarray(mpc.zmp_vel.value, dtype=np.float64)
