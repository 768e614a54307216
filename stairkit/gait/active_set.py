"""Dual active-set (Goldfarb-Idnani) QP kernel specialised to the IS-MPC structure.

The QP of one group of axes (x and y together, or z alone), in the condensed ZMP
velocities ``u[k, :]`` of axis ``k``::

    min  sum_k 1/2 u_k^T H u_k + q_k^T u_k
    s.t. a^T u_k = b_k                                    stability (14), one row per axis
         |u_k[l]| <= v_max                                ZMP velocity (16)
         |d_{i,j} . (p_z^{i} - p_mc^{i})| <= half_j       moving box (19), local axis j

with ``p_z^i = z0 + delta * sum_{l<i} u[:, l]``. ``H`` is the same for every axis and never
changes, so ``H^-1`` and every product ``n^T H^-1 n'`` of two constraint normals come from
four precomputed arrays (``Hinv``, ``G = delta H^-1 L^T``, ``M = delta L G``, and the
stability products); only the box directions ``d_{i,j}`` (the yaw) change per tick. Each
iteration of the dual method then costs a small Schur-complement solve of the size of the
active set. The same function runs compiled (numba) and as plain Python
(``solve_group.py_func``), its readable twin. The Schur systems are solved by
:func:`solve_small` (Gaussian elimination with partial pivoting, as LAPACK's ``gesv``) and
the short dot products are written out: numba's ``np.linalg.solve`` and BLAS bindings
cost more compile time (about 11 s of CPU on a cold cache) than the whole rest of the
kernel, for systems of a few rows.
"""

from __future__ import annotations

from typing import Any

import numba
import numpy as np

from stairkit.planner.kernels.jit import inner_kernel

__all__ = ["solve_group", "solve_small", "STATUS_OPTIMAL", "STATUS_INFEASIBLE",
           "STATUS_MAX_ITER"]

#: numba options of the kernels only :func:`solve_group` calls: no CPython wrapper (less
#: cold compile; calling one from Python would crash, which
#: ``tests/planner/test_inner_kernels.py`` checks no code does). ``solve_group`` keeps its
#: wrapper: the Python twin ``_solve_tick.py_func`` calls it.
_INNER: dict[str, Any] = {"cache": True, "no_cpython_wrapper": True, "no_cfunc_wrapper": True}

STATUS_OPTIMAL = 0
STATUS_INFEASIBLE = 1
STATUS_MAX_ITER = 2

_BOX, _VEL = 0, 1


@numba.njit(**_INNER)
def solve_small(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Solve ``a x = b`` for a small square ``a`` by elimination with partial pivoting.

    Raises:
        numpy.linalg.LinAlgError: If a pivot is exactly zero (a singular matrix).
    """
    n = b.shape[0]
    m = a.copy()
    x = b.copy()
    for k in range(n):
        p = k
        for i in range(k + 1, n):
            if abs(m[i, k]) > abs(m[p, k]):
                p = i
        if m[p, k] == 0.0:
            raise np.linalg.LinAlgError("Matrix is singular to machine precision.")
        if p != k:
            for j in range(n):
                m[k, j], m[p, j] = m[p, j], m[k, j]
            x[k], x[p] = x[p], x[k]
        for i in range(k + 1, n):
            factor = m[i, k] / m[k, k]
            for j in range(k, n):
                m[i, j] -= factor * m[k, j]
            x[i] -= factor * x[k]
    for i in range(n - 1, -1, -1):
        total = x[i]
        for j in range(i + 1, n):
            total -= m[i, j] * x[j]
        x[i] = total / m[i, i]
    return x


@numba.njit(**_INNER)
def _normal_dot(kind1: int, i1: int, j1: int, s1: float, kind2: int, i2: int, j2: int,
                s2: float, dirs: np.ndarray, hinv: np.ndarray, g: np.ndarray,
                m: np.ndarray) -> float:
    """``n1^T H^-1 n2`` of two inequality rows (box: sample i, local axis j; vel: l, axis)."""
    if kind1 == _BOX and kind2 == _BOX:
        dot = 0.0
        for k in range(dirs.shape[2]):
            dot += dirs[i1, j1, k] * dirs[i2, j2, k]
        return s1 * s2 * dot * m[i1, i2]
    if kind1 == _VEL and kind2 == _VEL:
        return s1 * s2 * hinv[i1, i2] if j1 == j2 else 0.0
    if kind1 == _BOX:  # box (i1, j1) with velocity of variable i2 on axis j2
        return s1 * s2 * dirs[i1, j1, j2] * g[i2, i1]
    return s1 * s2 * dirs[i2, j2, j1] * g[i1, i2]


@numba.njit(**_INNER)
def _eq_dot(kind: int, i: int, j: int, s: float, axis: int, dirs: np.ndarray,
            h_a: np.ndarray, g_a: np.ndarray) -> float:
    """``n^T H^-1 a_axis`` of an inequality row and the stability row of ``axis``."""
    if kind == _BOX:
        return s * dirs[i, j, axis] * g_a[i]
    return s * h_a[i] if j == axis else 0.0


@numba.njit(**_INNER)
def _add_hinv_normal(out: np.ndarray, scale: float, kind: int, i: int, j: int, s: float,
                     dirs: np.ndarray, hinv: np.ndarray, g: np.ndarray) -> None:
    """``out += scale * H^-1 n`` for one inequality row, ``out`` of shape (axes, C)."""
    if kind == _BOX:  # element by element (see mpc_fast._solve_tick)
        for k in range(out.shape[0]):
            w = scale * s * dirs[i, j, k]
            for q in range(out.shape[1]):
                out[k, q] += w * g[q, i]
    else:
        for q in range(out.shape[1]):
            out[j, q] += scale * s * hinv[q, i]


@numba.njit(**_INNER)
def _most_violated(u: np.ndarray, z0: np.ndarray, center: np.ndarray, dirs: np.ndarray,
                   half: np.ndarray, v_max: float, delta: float) -> tuple[int, int, int, float,
                                                                          float]:
    """Most violated inequality: (kind, i, j, sign, violation)."""
    n_axes, c = u.shape
    best = (0, 0, 0, 1.0, 0.0)
    zmp = z0.copy()
    for i in range(c):
        for k in range(n_axes):
            v = abs(u[k, i]) - v_max
            if v > best[4]:
                best = (_VEL, i, k, 1.0 if u[k, i] > 0 else -1.0, v)
            zmp[k] += delta * u[k, i]
        for j in range(n_axes):
            val = 0.0
            for k in range(n_axes):
                val += dirs[i, j, k] * (zmp[k] - center[i, k])
            v = abs(val) - half[j]
            if v > best[4]:
                best = (_BOX, i, j, 1.0 if val > 0 else -1.0, v)
    return best


@inner_kernel
def solve_group(hinv: np.ndarray, g: np.ndarray, m: np.ndarray, a: np.ndarray,
                h_a: np.ndarray, g_a: np.ndarray, a_h_a: float, u_free: np.ndarray,
                b_eq: np.ndarray, z0: np.ndarray, center: np.ndarray, dirs: np.ndarray,
                half: np.ndarray, v_max: float, delta: float, tol: float,
                max_iter: int) -> tuple[np.ndarray, int, int]:
    """Solve one axis group by the dual active-set method of Goldfarb and Idnani.

    Args:
        hinv: (C, C) ``H^-1``.
        g: (C, C) ``delta H^-1 L^T``: column i is ``H^-1`` times the box row of sample i.
        m: (C, C) ``delta L g``: products of two box rows.
        a: (C,) stability row in u.
        h_a: (C,) ``H^-1 a``.
        g_a: (C,) ``g^T a``.
        a_h_a: ``a^T H^-1 a``.
        u_free: (axes, C) unconstrained minimizer ``-H^-1 q_k``.
        b_eq: (axes,) right sides of the stability rows.
        z0: (axes,) current ZMP [m].
        center: (C, axes) box centres at samples 1..C [m].
        dirs: (C, axes, axes) box axes in the world: ``dirs[i, j]`` is local axis j.
        half: (axes,) half sizes of the box [m].
        v_max: ZMP velocity bound [m/s].
        delta: Sampling time [s].
        tol: Feasibility tolerance (same units as the row).
        max_iter: Iteration limit.

    Returns:
        ``(u, status, iterations)``: (axes, C) solution, one of ``STATUS_*``, and the
        number of inequality additions and drops.
    """
    n_axes, c = u_free.shape
    # 1. Equality-constrained minimizer: the stability rows are decoupled per axis.
    u = u_free.copy()
    lam_eq = np.zeros(n_axes)
    for k in range(n_axes):
        a_u = 0.0
        for i in range(c):
            a_u += a[i] * u_free[k, i]
        lam_eq[k] = (a_u - b_eq[k]) / a_h_a
        for i in range(c):
            u[k, i] -= lam_eq[k] * h_a[i]
    cap = 4 * c * n_axes + 8
    kinds = np.zeros(cap, dtype=np.int64)
    idx_i = np.zeros(cap, dtype=np.int64)
    idx_j = np.zeros(cap, dtype=np.int64)
    signs = np.zeros(cap)
    lam = np.zeros(cap)
    n_act = 0
    it = 0
    while True:
        kp, ip, jp, sp, viol = _most_violated(u, z0, center, dirs, half, v_max, delta)
        if viol <= tol:
            return u, STATUS_OPTIMAL, it
        t_p = 0.0  # multiplier of the constraint being added
        while True:
            it += 1
            if it > max_iter:
                return u, STATUS_MAX_ITER, it
            # Schur complement of the working set (equalities first) and the new row.
            size = n_axes + n_act
            s_mat = np.zeros((size, size))
            rhs = np.zeros(size)
            for k in range(n_axes):
                s_mat[k, k] = a_h_a
                rhs[k] = _eq_dot(kp, ip, jp, sp, k, dirs, h_a, g_a)
            for r1 in range(n_act):
                for k in range(n_axes):
                    v = _eq_dot(kinds[r1], idx_i[r1], idx_j[r1], signs[r1], k, dirs, h_a, g_a)
                    s_mat[n_axes + r1, k] = v
                    s_mat[k, n_axes + r1] = v
                for r2 in range(r1, n_act):
                    v = _normal_dot(kinds[r1], idx_i[r1], idx_j[r1], signs[r1], kinds[r2],
                                    idx_i[r2], idx_j[r2], signs[r2], dirs, hinv, g, m)
                    s_mat[n_axes + r1, n_axes + r2] = v
                    s_mat[n_axes + r2, n_axes + r1] = v
                rhs[n_axes + r1] = _normal_dot(kinds[r1], idx_i[r1], idx_j[r1], signs[r1],
                                               kp, ip, jp, sp, dirs, hinv, g, m)
            r = solve_small(s_mat, rhs)
            # Primal direction z = H^-1 (n_p - N r).
            z = np.zeros((n_axes, c))
            _add_hinv_normal(z, 1.0, kp, ip, jp, sp, dirs, hinv, g)
            for k in range(n_axes):
                for q in range(c):
                    z[k, q] -= r[k] * h_a[q]
            for r1 in range(n_act):
                _add_hinv_normal(z, -r[n_axes + r1], kinds[r1], idx_i[r1], idx_j[r1],
                                 signs[r1], dirs, hinv, g)
            curvature = _normal_dot(kp, ip, jp, sp, kp, ip, jp, sp, dirs, hinv, g, m)
            for q in range(size):
                curvature -= r[q] * rhs[q]
            # Dual step limit: an active inequality whose multiplier reaches zero.
            t_dual = np.inf
            drop = -1
            for r1 in range(n_act):
                if r[n_axes + r1] > 1e-12:
                    t = max(lam[r1], 0.0) / r[n_axes + r1]
                    if t < t_dual:
                        t_dual, drop = t, r1
            full = curvature > 1e-12 * _normal_dot(kp, ip, jp, sp, kp, ip, jp, sp, dirs, hinv,
                                                   g, m)
            t_full = viol / curvature if full else np.inf
            if not full and drop < 0:
                return u, STATUS_INFEASIBLE, it
            step = min(t_full, t_dual)
            if full:
                u -= step * z
            for r1 in range(n_act):
                lam[r1] -= step * r[n_axes + r1]
            t_p += step
            if t_full <= t_dual:
                kinds[n_act], idx_i[n_act], idx_j[n_act] = kp, ip, jp
                signs[n_act], lam[n_act] = sp, t_p
                n_act += 1
                break
            # Drop the blocking constraint and go on with the same row p.
            last = n_act - 1
            kinds[drop], idx_i[drop], idx_j[drop] = kinds[last], idx_i[last], idx_j[last]
            signs[drop], lam[drop] = signs[last], lam[last]
            n_act -= 1
            viol = _row_value(kp, ip, jp, sp, u, z0, center, dirs, delta) - (
                half[jp] if kp == _BOX else v_max)


@numba.njit(**_INNER)
def _row_value(kind: int, i: int, j: int, s: float, u: np.ndarray, z0: np.ndarray,
               center: np.ndarray, dirs: np.ndarray, delta: float) -> float:
    """Signed value of one inequality row at ``u`` (to compare with its bound)."""
    if kind == _VEL:
        return s * u[j, i]
    val = 0.0
    for k in range(u.shape[0]):
        zmp = z0[k] + delta * np.sum(u[k, :i + 1])
        val += dirs[i, j, k] * (zmp - center[i, k])
    return s * val
