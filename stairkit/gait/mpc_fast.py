"""Fast path of the IS-MPC QP: the same problem as :mod:`stairkit.gait.mpc_cvxpy`, condensed.

The lifted ZMP positions are eliminated (``p_z^{k+i} = p_z^k + delta sum_{l<i} u_l``), which
leaves the ZMP velocities as the only variables. Then the Hessian ``H = I + beta delta^2
L^T L`` is the same for every axis and every tick, the stability rows never change, and z
is decoupled from x and y. Everything constant is factored once in :class:`FastMpc`; a
tick computes the unconstrained minimizer (one matrix-vector product per axis) and runs
the dual active-set kernel of :mod:`stairkit.gait.active_set` on the (x, y) group and on
z. Few constraints are active at a time, so a tick costs a few small Schur solves.
"""

from __future__ import annotations

import numba
import numpy as np

from stairkit.gait.active_set import STATUS_INFEASIBLE, STATUS_OPTIMAL, solve_group
from stairkit.gait.mpc_cvxpy import stability_rhs
from stairkit.gait.schedule import MpcSchedule
from stairkit.planner.kernels.jit import ENTRY_OPTIONS

__all__ = ["FastMpc", "KERNELS", "condensed_matrices", "warm_up"]

#: Feasibility tolerance of the kernel [m, m/s].
TOLERANCE = 1e-10


#: :func:`condensed_matrices` by (horizon, delta, beta, stability row): a walk's gait and
#: its closed-loop IS-MPC (and every walk of a robot) share them.
_CONDENSED: dict[tuple[int, float, float, bytes], dict[str, np.ndarray]] = {}


def condensed_matrices(schedule: MpcSchedule) -> dict[str, np.ndarray]:
    """The constant arrays of the condensed QP (one axis), computed once per parameters.

    The arrays are shared between callers: read them, do not write them.

    Returns:
        ``L`` (C, C) cumulative-sum matrix (row i gives sample i + 1), ``H``, ``Hinv``,
        ``G = delta Hinv L^T``, ``M = delta L G``, the stability row ``a = delta L^T r_{1:}``
        in u, ``a0 = sum(r)`` (coefficient of the current ZMP), ``h_a = Hinv a``,
        ``g_a = G^T a`` and ``a_h_a = a^T Hinv a`` (0-d array).
    """
    c, delta, beta = schedule.horizon, schedule.delta, schedule.beta
    row = np.asarray(schedule.stability_row, dtype=np.float64)
    key = (int(c), float(delta), float(beta), row.tobytes())
    cached = _CONDENSED.get(key)
    if cached is None:
        cached = _CONDENSED[key] = _condensed(c, delta, beta, row)
    return cached


def _condensed(c: int, delta: float, beta: float, row: np.ndarray) -> dict[str, np.ndarray]:
    lower = np.tril(np.ones((c, c)))
    hess = np.eye(c) + beta * delta**2 * lower.T @ lower
    hinv = np.linalg.inv(hess)
    hinv = 0.5 * (hinv + hinv.T)
    g = delta * hinv @ lower.T
    m = delta * lower @ g
    a = delta * lower.T @ row[1:]
    h_a = hinv @ a
    return {"L": lower, "H": hess, "Hinv": hinv, "G": np.ascontiguousarray(g),
            "M": np.ascontiguousarray(0.5 * (m + m.T)), "a": a, "a0": np.array(row.sum()),
            "h_a": h_a, "g_a": g.T @ a, "a_h_a": np.array(float(a @ h_a))}


@numba.njit(**ENTRY_OPTIONS)
def _solve_tick(hinv: np.ndarray, g: np.ndarray, m: np.ndarray, a: np.ndarray,
                h_a: np.ndarray, g_a: np.ndarray, a_h_a: float, a0: float, beta: float,
                zmp: np.ndarray, rhs: np.ndarray, center: np.ndarray, yaw: np.ndarray,
                half: np.ndarray, v_max: float, delta: float, tol: float,
                max_iter: int) -> tuple[np.ndarray, int, int]:
    """One tick: unconstrained minimizers, then the (x, y) group and the z group."""
    c = center.shape[0]
    u_free = np.empty((3, c))
    for k in range(3):  # beta * g @ (center[:, k] - zmp[k]), written out (no BLAS binding)
        for i in range(c):
            total = 0.0
            for j in range(c):
                total += g[i, j] * (center[j, k] - zmp[k])
            u_free[k, i] = beta * total
    b_eq = rhs - a0 * zmp
    dirs = np.empty((c, 2, 2))
    for i in range(c):  # element by element: a slice assigned from an array compiles numba's
        cos, sin = np.cos(yaw[i]), np.sin(yaw[i])  # shape-mismatch message (seconds cold)
        dirs[i, 0, 0], dirs[i, 0, 1] = cos, sin
        dirs[i, 1, 0], dirs[i, 1, 1] = -sin, cos
    u = np.empty((3, c))
    u_xy, status_xy, it_xy = solve_group(
        hinv, g, m, a, h_a, g_a, a_h_a, u_free[:2].copy(), b_eq[:2].copy(), zmp[:2].copy(),
        center[:, :2].copy(), dirs, half[:2].copy(), v_max, delta, tol, max_iter)
    u_z, status_z, it_z = solve_group(
        hinv, g, m, a, h_a, g_a, a_h_a, u_free[2:].copy(), b_eq[2:].copy(), zmp[2:].copy(),
        center[:, 2:].copy(), np.ones((c, 1, 1)), half[2:].copy(), v_max,
        delta, tol, max_iter)
    for i in range(c):
        u[0, i], u[1, i], u[2, i] = u_xy[0, i], u_xy[1, i], u_z[0, i]
    return u, max(status_xy, status_z), it_xy + it_z


def warm_up() -> None:
    """Compile (or load from the numba cache) the tick kernel on a two-sample problem.

    Only the argument types matter to numba, so the tiny problem compiles the same
    machine code as a real walk; callers time this apart from the walk.
    """
    c = 2
    eye = np.eye(c)
    ones = np.ones(c)
    _solve_tick(eye, eye, eye, ones, ones, ones, 1.0, 1.0, 1.0, np.zeros(3), np.zeros(3),
                np.zeros((c, 3)), np.zeros(c), np.ones(3), 1.0, 0.01, TOLERANCE, 10)


#: The numba kernels a walk compiles (entry points; their callees compile with them).
KERNELS = (_solve_tick,)


class FastMpc:
    """IS-MPC ticks by the structure-exploiting dual active-set kernel.

    Args:
        schedule: The sampled plan.
        max_iter: Iteration limit of the active-set method per axis group.
    """

    def __init__(self, schedule: MpcSchedule, max_iter: int = 2000) -> None:
        self.schedule = schedule
        self.max_iter = int(max_iter)
        mats = condensed_matrices(schedule)
        self._hinv, self._g, self._m = mats["Hinv"], mats["G"], mats["M"]
        self._a, self._h_a, self._g_a = mats["a"], mats["h_a"], mats["g_a"]
        self._a_h_a, self._a0 = float(mats["a_h_a"]), float(mats["a0"])
        self._half = np.asarray(schedule.box_size, dtype=np.float64) / 2.0
        self.last_iterations = 0

    def solve(self, k: int, com: np.ndarray, com_vel: np.ndarray,
              zmp: np.ndarray) -> np.ndarray:
        """Optimal ZMP velocities of tick ``k``.

        Args:
            k: Tick index.
            com: (3,) CoM position [m].
            com_vel: (3,) CoM velocity [m/s].
            zmp: (3,) ZMP position [m].

        Returns:
            (C, 3) ZMP velocities [m/s].

        Raises:
            GaitError: If the QP is infeasible (step and time named).
        """
        sched = self.schedule
        data = sched.tick(k)
        rhs = stability_rhs(sched, data, com, com_vel)
        try:
            u, status, iterations = _solve_tick(
                self._hinv, self._g, self._m, self._a, self._h_a, self._g_a, self._a_h_a,
                self._a0, sched.beta, np.asarray(zmp, dtype=np.float64), rhs,
                np.ascontiguousarray(data.box_center), np.ascontiguousarray(data.box_yaw),
                self._half, sched.v_max, sched.delta, TOLERANCE, self.max_iter)
        except np.linalg.LinAlgError as exc:
            raise sched.gait_error(k, f"active set degenerate ({exc})") from exc
        self.last_iterations = iterations
        if status != STATUS_OPTIMAL:
            what = "QP infeasible" if status == STATUS_INFEASIBLE else "active set did not converge"
            raise sched.gait_error(k, what)
        return u.T
