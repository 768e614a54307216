"""The contact-rooted DLS step: the base moving only as the soles on the ground imply.

In physics the base is re-measured every tick, so base motion that no joint realizes is
thrown away: a correction that the free-floating solve puts into the base's roll (the
cheapest way to re-tilt a rolled support sole) never happens and leaves a steady error
elsewhere (measured on building_stairs: the landing sole 2 cm above its tread for 0.45 s
while the support sole rolled 0.145 rad). The rooted step makes the soles on the ground
the kinematic root (``ControllerOptions.contact_root``, off by default: measured on
building_stairs and the robust walks it turns every whole-body attitude error into joint
motion and falls on the climbs; docs/simulation.md).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from stairkit.control.dls import dls_step

__all__ = ["RootedSolver", "contact_roots"]


def contact_roots(feet: Sequence[int], toe_now: np.ndarray, toe_next: np.ndarray,
                  loaded: np.ndarray | None) -> tuple[int, ...]:
    """The soles that root the step.

    The anchoring soles that bear weight, except one whose heel lifts (it rolls about its
    toe edge by design, it does not stay put).

    Args:
        feet: The anchoring soles of the tick (0 left, 1 right).
        toe_now: (2,) heel lift of each sole at this tick [rad].
        toe_next: (2,) heel lift of each sole at the next tick [rad].
        loaded: (2,) bool, each sole bearing weight, or ``None`` (all count as loaded).

    Returns:
        The rooting soles, in the order of ``feet``.
    """
    return tuple(f for f in feet if toe_now[f] == 0.0 and toe_next[f] == 0.0
                 and (loaded is None or loaded[f]))


class RootedSolver:
    """The DLS step with the base motion implied by the rooting soles.

    The base velocity is the one that keeps the rooting soles where they are,
    ``v_b = M v_j`` with ``M = -J_b^+ J_j`` (their stacked Jacobians; exact for one sole,
    whose base block is invertible, least squares for two; angular rows scaled by the half
    sole length [m] so that both rows are corner displacements). Every task row is then a
    function of the joints alone; the rooted soles' own rows vanish for one sole and
    become their relative motion for two. The base is not damped (it is no longer a
    variable); the joints are, as in :func:`~stairkit.control.dls.dls_step`.

    Args:
        nv: Velocity dimension of the model (free base first).
        v_index: (nj,) velocity indices of the actuated joints.
        half_length: Half the sole length [m].
    """

    def __init__(self, nv: int, v_index: np.ndarray, half_length: float) -> None:
        nj = len(v_index)
        self.v_index = np.asarray(v_index)
        self._expand = np.zeros((nv, nj))  # dv = _expand @ dv_joints
        self._expand[self.v_index, np.arange(nj)] = 1.0
        self._hessian = np.zeros((nj, nj))
        self._index = np.arange(nj)
        self._scale = np.array([1.0, 1.0, 1.0] + [half_length] * 3)

    def solve(self, rows: np.ndarray, rhs: np.ndarray, sole_jac: np.ndarray,
              roots: Sequence[int], damping: float, posture_w: np.ndarray,
              posture_rhs: np.ndarray) -> np.ndarray:
        """The rooted step of the stacked task rows.

        Args:
            rows: (m, nv) stacked, scaled task Jacobians.
            rhs: (m,) stacked, scaled task errors.
            sole_jac: (2, 6, nv) each sole's LOCAL_WORLD_ALIGNED frame Jacobian.
            roots: The rooting soles (:func:`contact_roots`), at least one.
            damping: Levenberg-Marquardt damping of the joints.
            posture_w: (nj,) posture weights of the joints.
            posture_rhs: (nj,) posture task right sides (weight times error).

        Returns:
            (nv,) the step (base part ``M v_j``); NaN if not positive definite.
        """
        jac = sole_jac[list(roots)] * self._scale[None, :, None]
        jac = jac.reshape(6 * len(roots), -1)
        base = jac[:, :6]
        expand = self._expand
        expand[:6] = -np.linalg.lstsq(base, jac[:, self.v_index], rcond=None)[0]
        dq = dls_step(rows @ expand, rhs, self._hessian, damping, self._index, posture_w,
                      posture_rhs)
        return expand @ dq
