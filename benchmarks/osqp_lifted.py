"""Reference solver for bench_mpc: the same IS-MPC QP, lifted and sparse, by OSQP warm-started.

Variables ``x = [u (C, 3), p (C, 3)]`` row-major (``p`` are the ZMP positions at samples
k+1..k+C). Only ``q``, the bounds and the rotation entries of the box rows change per tick;
they are written into the CSC data in place (``update(q=, l=, u=, Ax=)``).
"""

from __future__ import annotations

import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)
import numpy as np
import osqp
import scipy.sparse as sp

from stairkit.gait.mpc_cvxpy import stability_rhs
from stairkit.gait.schedule import MpcSchedule


class OsqpLifted:
    """OSQP on the lifted form (the issue's 'OSQP warm start ~0.8 ms' baseline)."""

    def __init__(self, sched: MpcSchedule, eps: float = 1e-6) -> None:
        c, d = sched.horizon, sched.delta
        self.sched, self.c = sched, c
        nu = 3 * c

        def iu(i: int, a: int) -> int:
            return 3 * i + a

        def ip(i: int, a: int) -> int:
            return nu + 3 * i + a

        rows, cols, vals, rot = [], [], [], []  # rot: (entry, sample, kind) for yaw terms
        r = 0
        for i in range(c):  # dynamics p_{i+1} - p_i - d u_i = (z0 if i == 0)
            for a in range(3):
                rows += [r, r]
                cols += [ip(i, a), iu(i, a)]
                vals += [1.0, -d]
                if i > 0:
                    rows.append(r)
                    cols.append(ip(i - 1, a))
                    vals.append(-1.0)
                r += 1
        self.n_dyn = r
        row = sched.stability_row
        for a in range(3):  # stability (14)
            for i in range(c):
                rows.append(r)
                cols.append(ip(i, a))
                vals.append(row[i + 1])
            r += 1
        self.r_box = r
        for i in range(c):  # box (19): rows (cos, sin), (-sin, cos), z
            for k, (fx, fy) in enumerate(((0, 1), (2, 3))):
                for a, f in ((0, fx), (1, fy)):
                    rot.append((len(vals), i, f))
                    rows.append(r)
                    cols.append(ip(i, a))
                    vals.append(1.0)
                r += 1
            rows.append(r)
            cols.append(ip(i, 2))
            vals.append(1.0)
            r += 1
        self.r_vel = r
        for j in range(nu):  # velocity (16)
            rows.append(r)
            cols.append(j)
            vals.append(1.0)
            r += 1
        rows_a, cols_a = np.array(rows), np.array(cols)
        order = np.lexsort((rows_a, cols_a))
        self.position = np.empty(len(order), dtype=np.int64)
        self.position[order] = np.arange(len(order))  # entry -> CSC data index
        self.vals = np.array(vals)
        self.rot = np.array(rot, dtype=np.int64)
        a_mat = sp.csc_matrix((self.vals, (rows_a, cols_a)), shape=(r, 2 * nu))
        a_mat.sort_indices()
        p_diag = np.concatenate([np.full(nu, 2.0), np.full(nu, 2.0 * sched.beta)])
        self.l, self.u = np.zeros(r), np.zeros(r)
        self.l[self.r_vel:], self.u[self.r_vel:] = -sched.v_max, sched.v_max
        self.last_status = ""
        self.solver = osqp.OSQP()
        self.solver.setup(sp.diags(p_diag, format="csc"), np.zeros(2 * nu), a_mat, self.l,
                          self.u, warm_starting=True, eps_abs=eps, eps_rel=eps, verbose=False,
                          polishing=False, max_iter=4000)

    def solve(self, k: int, com: np.ndarray, com_vel: np.ndarray, zmp: np.ndarray) -> np.ndarray:
        """(C, 3) ZMP velocities of tick ``k``."""
        sched, c = self.sched, self.c
        data = sched.tick(k)
        cos, sin = np.cos(data.box_yaw), np.sin(data.box_yaw)
        factors = np.column_stack([cos, sin, -sin, cos])
        vals = self.vals.copy()
        vals[self.rot[:, 0]] = factors[self.rot[:, 1], self.rot[:, 2]]
        ax = np.empty_like(vals)
        ax[self.position] = vals
        q = np.concatenate([np.zeros(3 * c), -2.0 * sched.beta * data.box_center.ravel()])
        lo, hi = self.l, self.u
        lo[:3] = hi[:3] = zmp
        lo[3:self.n_dyn] = hi[3:self.n_dyn] = 0.0
        rhs = stability_rhs(sched, data, com, com_vel) - sched.stability_row[0] * zmp
        lo[self.n_dyn:self.r_box] = hi[self.n_dyn:self.r_box] = rhs
        centre = data.box_center
        local = np.column_stack([cos * centre[:, 0] + sin * centre[:, 1],
                                 -sin * centre[:, 0] + cos * centre[:, 1], centre[:, 2]])
        half = sched.box_size / 2.0
        lo[self.r_box:self.r_vel] = (local - half).ravel()
        hi[self.r_box:self.r_vel] = (local + half).ravel()
        self.solver.update(q=q, l=lo, u=hi, Ax=ax)
        res = self.solver.solve()
        self.last_status = str(res.info.status)
        return np.asarray(res.x[:3 * c]).reshape(c, 3)
