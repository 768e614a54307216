"""The three metrics of the planners, side by side (paper §3.2.3, eq. (4), eq. (23)).

* mu (:func:`mu_metric`): vertex to point, for selecting v_near: the planar distance from
  the stance midpoint to p_rand plus ``k_mu`` times the angle between the stance's
  sagittal axis and the direction to p_rand [m];
  :func:`~stairkit.planner.kernels.spatial.nearest_by_mu` minimizes it over the tree;
* gamma (:func:`gamma`), eq. (4): footstep to footstep, for the neighbourhoods of
  choose-parent and rewire: the 3-D distance plus ``k_gamma`` times the yaw difference [m];
* zeta (:func:`zeta`), eq. (23): stance to stance, for re-rooting the on-line tree: gamma
  of the swing footsteps plus gamma of the support footsteps [m].
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.grid_cells import wrap_angle
from stairkit.planner.kernels.jit import inner_kernel

__all__ = ["gamma", "gamma_many", "mu_metric", "zeta"]


@inner_kernel
def mu_metric(mx: float, my: float, myaw: float, px: float, py: float, k_mu: float) -> float:
    """Vertex-to-point metric mu: distance plus k_mu times the heading error [m].

    Args:
        mx: Stance midpoint x [m].
        my: Stance midpoint y [m].
        myaw: Sagittal yaw of the stance [rad].
        px: Point x [m].
        py: Point y [m].
        k_mu: Heading weight [m/rad].
    """
    dx = px - mx
    dy = py - my
    dist = math.sqrt(dx * dx + dy * dy)
    if dist == 0.0:
        return 0.0
    return dist + k_mu * abs(wrap_angle(math.atan2(dy, dx) - myaw))


@inner_kernel
def gamma(a: np.ndarray, b: np.ndarray, k_gamma: float) -> float:
    """Footstep-to-footstep metric gamma, eq. (4), of (x, y, z, yaw) footsteps [m]."""
    d = math.sqrt((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2 + (a[2] - b[2]) ** 2)
    return d + k_gamma * abs(wrap_angle(a[3] - b[3]))


def gamma_many(poses: np.ndarray, target: np.ndarray, k_gamma: float) -> np.ndarray:
    """Numpy gamma, eq. (4), from each footstep of ``poses`` (n, 4) to ``target`` [m]."""
    dyaw = (poses[:, 3] - target[3] + np.pi) % (2.0 * np.pi) - np.pi
    return np.linalg.norm(poses[:, :3] - target[:3], axis=1) + k_gamma * np.abs(dyaw)


def zeta(swings: np.ndarray, supports: np.ndarray, swing: np.ndarray, support: np.ndarray,
         k_gamma: float) -> np.ndarray:
    """Stance-to-stance metric zeta, eq. (23), from each stance (swings[i], supports[i]) [m].

    Args:
        swings: Swing footsteps (n, 4) of the stances.
        supports: Support footsteps (n, 4).
        swing: Swing footstep of the target stance (4,).
        support: Support footstep of the target stance (4,).
        k_gamma: Yaw weight of gamma [m/rad].
    """
    return gamma_many(swings, swing, k_gamma) + gamma_many(supports, support, k_gamma)
