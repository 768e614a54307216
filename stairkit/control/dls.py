"""The weighted damped least-squares step of the kinematic controller (normal equations)."""

from __future__ import annotations

import numpy as np
from scipy.linalg.lapack import dposv as _dposv

__all__ = ["dls_step"]


def dls_step(rows: np.ndarray, rhs: np.ndarray, hessian: np.ndarray, damping: float,
             v_index: np.ndarray, posture_w: np.ndarray, posture_rhs: np.ndarray
             ) -> np.ndarray:
    """Minimize ``|rows dv - rhs|^2 + damping |dv|^2 + sum_j w_j (dv_j - r_j / w_j)^2``.

    The same step as :func:`stairkit.robot.kinematics.solve_dls` of the stacked tasks
    (rows and right sides already scaled by the square roots of their weights), with the
    posture task on the diagonal of the actuated velocities.

    Args:
        rows: (m, nv) stacked, scaled task Jacobians.
        rhs: (m,) stacked, scaled task errors.
        hessian: (nv, nv) buffer, overwritten.
        damping: Levenberg-Marquardt damping.
        v_index: (n,) velocity indices of the actuated joints.
        posture_w: (n,) posture weights of those joints.
        posture_rhs: (n,) posture task right sides (weight times error).

    Returns:
        (nv,) the step; NaN if the system is not positive definite.
    """
    np.matmul(rows.T, rows, out=hessian)
    diag = hessian.reshape(-1)[:: hessian.shape[0] + 1]
    diag += damping
    diag[v_index] += posture_w
    gradient = rows.T @ rhs
    gradient[v_index] += posture_rhs
    # Symmetric positive definite (damped): Cholesky, LAPACK called directly (the wrappers
    # of numpy.linalg.solve cost more than the 30 x 30 solve itself).
    _, dv, info = _dposv(hessian, gradient, lower=0, overwrite_a=1, overwrite_b=1)
    if info != 0:
        return np.full(hessian.shape[0], np.nan)
    return dv
