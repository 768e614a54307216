"""3D LIP prediction model (10), stability constraint (14)-(15) and v_max (21).

Each axis has the state ``(c, c_dot, p_z)``: CoM position, CoM velocity and ZMP position;
the input is the ZMP velocity, constant over each sampling interval delta. Model (10),
``c_ddot = eta^2 (c - p_z) - g_axis``, is discretized exactly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from stairkit.robot.params import GaitParams

__all__ = ["LipModel", "max_zmp_velocity", "stability_weights", "tail_integrals"]


@dataclass(frozen=True)
class LipModel:
    """Exact discretization of (10) with a piecewise-constant ZMP velocity.

    Attributes:
        eta: Pendulum constant [1/s].
        gravity: g [m/s^2].
        delta: Sampling time [s].
        a: (3, 3) state matrix of one axis, state ``(c, c_dot, p_z)``.
        b: (3,) input vector (ZMP velocity) [s].
        drift: (3,) response to a unit constant downward acceleration over delta; the z
            axis adds ``gravity * drift``.
    """

    eta: float
    gravity: float
    delta: float
    a: np.ndarray
    b: np.ndarray
    drift: np.ndarray

    @classmethod
    def from_params(cls, gait: GaitParams) -> LipModel:
        """Discretize with the robot's eta, g and delta."""
        eta2 = gait.eta**2
        # Augmented state (c, c_dot, p_z, u, 1): c_ddot = eta^2 (c - p_z) - 1 * g_unit.
        m = np.zeros((5, 5))
        m[0, 1] = 1.0
        m[1, 0], m[1, 2], m[1, 4] = eta2, -eta2, -1.0
        m[2, 3] = 1.0
        e = expm(m * gait.delta)
        return cls(gait.eta, gait.gravity, gait.delta, e[:3, :3].copy(), e[:3, 3].copy(),
                   e[:3, 4].copy())

    @property
    def gravity_vector(self) -> np.ndarray:
        """(0, 0, g) [m/s^2]."""
        return np.array([0.0, 0.0, self.gravity])

    @property
    def com_offset(self) -> float:
        """Equilibrium CoM height above the ZMP, g / eta^2 [m]."""
        return self.gravity / self.eta**2

    def integrate(self, com: np.ndarray, com_vel: np.ndarray, zmp: np.ndarray,
                  zmp_vel: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """One delta of (10) on all three axes.

        Args:
            com: (3,) CoM position [m].
            com_vel: (3,) CoM velocity [m/s].
            zmp: (3,) ZMP position [m].
            zmp_vel: (3,) ZMP velocity input [m/s].

        Returns:
            Next (com, com_vel, zmp).
        """
        state = np.vstack([com, com_vel, zmp])  # (3 quantities, 3 axes)
        nxt = self.a @ state + np.outer(self.b, zmp_vel)
        nxt[:, 2] += self.gravity * self.drift
        return nxt[0], nxt[1], nxt[2]

    def com_acceleration(self, com: np.ndarray, zmp: np.ndarray) -> np.ndarray:
        """CoM acceleration of (10) [m/s^2]."""
        return self.eta**2 * (com - zmp) - self.gravity_vector


def stability_weights(eta: float, delta: float) -> tuple[float, float]:
    """Weights of a linear ZMP segment in ``eta * int_0^delta exp(-eta s) p_z(s) ds``.

    For ``p_z`` linear from ``p0`` to ``p1`` over delta the integral is ``w0 p0 + w1 p1``.

    Returns:
        ``(w0, w1)``.
    """
    decay = math.exp(-eta * delta)
    total = 1.0 - decay
    w1 = total / (eta * delta) - decay
    return total - w1, w1


def tail_integrals(samples: np.ndarray, eta: float, delta: float) -> np.ndarray:
    """``S_m = eta * int_{t_m}^inf exp(-eta (tau - t_m)) p(tau) dtau`` for every sample.

    ``p`` is the piecewise-linear signal through ``samples`` (one per delta), constant
    after the last one: the conjectured ZMP of the anticipative tail (15) is the moving box
    centre, which comes to rest at the final stance.

    Args:
        samples: (M + 1, D) values at ``t_m = m delta``.
        eta: Pendulum constant [1/s].
        delta: Sampling time [s].

    Returns:
        (M + 1, D) integrals; (15) is ``c_tilde^k = exp(-eta C delta) S_{k + C}``.
    """
    w0, w1 = stability_weights(eta, delta)
    decay = math.exp(-eta * delta)
    out = np.empty_like(samples, dtype=np.float64)
    out[-1] = samples[-1]
    for m in range(len(samples) - 2, -1, -1):
        out[m] = w0 * samples[m] + w1 * samples[m + 1] + decay * out[m + 1]
    return out


def max_zmp_velocity(gait: GaitParams, foot_size: tuple[float, float]) -> float:
    """Largest v_max of Proposition 2, eq. (20)-(21).

    ``v_max_{x,y} = eta (g/eta^2 - d s) / (1 + s)`` with ``s = d~z / (d - d~)`` for the sole
    size ``d`` and the moving box size ``d~`` along x and y.

    Args:
        gait: Gait parameters (eta, g, box size).
        foot_size: Sole length and width (d_x, d_y) [m].

    Returns:
        ``min(v_max_x, v_max_y)`` [m/s].

    Raises:
        ValueError: If the box is not smaller than the sole or the bound is not positive.
    """
    d_box_z = gait.box_size[2]
    bounds = []
    for d_foot, d_box in zip(foot_size, gait.box_size[:2]):
        if d_box >= d_foot:
            raise ValueError(f"moving box size {d_box} m must be smaller than the sole {d_foot} m")
        s = d_box_z / (d_foot - d_box)
        bounds.append(gait.eta * (gait.com_height - d_foot * s) / (1.0 + s))
    v_max = min(bounds)
    if v_max <= 0.0:
        raise ValueError(f"v_max = {v_max:.4f} m/s from eq. (21) is not positive")
    return float(v_max)
