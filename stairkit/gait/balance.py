"""Numerical checks of the balance theory of §3.3 on a generated gait.

* :func:`box_violation`: the ZMP stays in the moving box (19).
* :func:`com_zmp_bound_violation`: the CoM-ZMP displacement satisfies (13).
* :func:`pyramid_margins`: the 3D balance condition of §3.3.4, the ZMP inside the pyramid
  with apex at the CoM over the convex hull of the contact surfaces (Fig. 10).
* :func:`friction_ratio`: assumption A4 (§3.5): the horizontal over vertical ratio of the
  ground reaction force, which (10) directs along ``p_c - p_z``.

The pyramid is the cone from the CoM through the soles in contact (the contact force
resultant acts along the line from the ZMP to the CoM, so it must cross the support
surfaces). Membership is tested by central projection from the CoM onto the plane one
metre below it: a point ``p`` below the CoM is in the cone iff its projection
``c + (p - c) / (c_z - p_z)`` lies in the 2D convex hull of the projected sole corners.
The margin is the signed distance there (positive inside) [m per m of depth].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stairkit.gait.gait import Gait

__all__ = ["BalanceReport", "box_violation", "com_zmp_bound_violation", "friction_ratio",
           "sole_corners", "cone_margin", "pyramid_margins", "check_balance"]


def box_violation(gait: Gait) -> np.ndarray:
    """(T,) largest excess of ``|R^T (p_z - p_mc)|`` over ``d~ / 2`` [m] (<= 0 inside)."""
    d = gait.zmp - gait.box_center
    cos, sin = np.cos(gait.box_yaw), np.sin(gait.box_yaw)
    local = np.column_stack([cos * d[:, 0] + sin * d[:, 1], -sin * d[:, 0] + cos * d[:, 1],
                             d[:, 2]])
    return np.max(np.abs(local) - gait.box_size / 2.0, axis=1)


def com_zmp_bound_violation(gait: Gait) -> np.ndarray:
    """(T,) largest excess of ``|p_c - p_z - g / eta^2|`` over ``v_max / eta``, bound (13) [m]."""
    offset = np.array([0.0, 0.0, gait.gravity / gait.eta**2])
    return np.max(np.abs(gait.com - gait.zmp - offset), axis=1) - gait.v_max / gait.eta


def friction_ratio(gait: Gait) -> np.ndarray:
    """(T,) ``|f_xy| / f_z`` of the ground reaction force ``f = m eta^2 (p_c - p_z)`` of (10)."""
    d = gait.com - gait.zmp
    return np.hypot(d[:, 0], d[:, 1]) / d[:, 2]


def sole_corners(position: np.ndarray, yaw: float, foot_size: tuple[float, float]) -> np.ndarray:
    """(4, 3) world corners of a sole of size (d_x, d_y) centred at ``position`` [m]."""
    hx, hy = foot_size[0] / 2.0, foot_size[1] / 2.0
    local = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
    cos, sin = np.cos(yaw), np.sin(yaw)
    xy = local @ np.array([[cos, sin], [-sin, cos]]) + position[:2]
    return np.column_stack([xy, np.full(4, position[2])])


def cone_margin(apex: np.ndarray, base: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Signed margin of ``points`` inside the cone from ``apex`` through ``base``.

    Args:
        apex: (3,) apex (the CoM) [m].
        base: (N, 3) points spanning the base (sole corners), all below the apex [m].
        points: (P, 3) points to test [m].

    Returns:
        (P,) margins in the projection plane one metre below the apex (positive inside;
        ``-inf`` for a point not below the apex).
    """
    def project(p: np.ndarray) -> np.ndarray:
        depth = apex[2] - p[:, 2]
        return (p[:, :2] - apex[:2]) / depth[:, None]

    from scipy.spatial import ConvexHull

    hull = ConvexHull(project(base))
    eq = hull.equations  # rows (n_x, n_y, offset), unit normals pointing out
    below = apex[2] - points[:, 2] > 1e-9
    out = np.full(len(points), -np.inf)
    if below.any():
        q = project(points[below])
        out[below] = -np.max(q @ eq[:, :2].T + eq[:, 2], axis=1)
    return out


def pyramid_margins(gait: Gait, foot_size: tuple[float, float],
                    with_box: bool = False) -> np.ndarray:
    """Margin of the ZMP (or of the 8 box corners) in the pyramid Z at every sample.

    Args:
        gait: The gait.
        foot_size: Sole size (d_x, d_y) [m].
        with_box: Test the corners of the moving box (Proposition 2) instead of the ZMP.

    Returns:
        (T,) smallest margin per sample (positive inside).
    """
    timeline = gait.timeline
    poses = timeline.poses
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    out = np.empty(len(gait.time))
    for k, t in enumerate(gait.time):
        base = np.vstack([sole_corners(poses[i, :3], poses[i, 3], foot_size)
                          for i in timeline.stance_indices(float(t))])
        if with_box:
            yaw = gait.box_yaw[k]
            rot = np.array([[np.cos(yaw), -np.sin(yaw), 0.0], [np.sin(yaw), np.cos(yaw), 0.0],
                            [0.0, 0.0, 1.0]])
            pts = gait.box_center[k] + (signs * gait.box_size / 2.0) @ rot.T
        else:
            pts = gait.zmp[k][None, :]
        out[k] = float(np.min(cone_margin(gait.com[k], base, pts)))
    return out


@dataclass(frozen=True)
class BalanceReport:
    """Worst values of the checks over a gait.

    Attributes:
        box_excess: Largest excess of the ZMP over the moving box [m] (<= 0 holds).
        bound_excess: Largest excess over bound (13) [m] (<= 0 holds).
        pyramid_margin: Smallest ZMP margin in the pyramid (>= 0 holds).
        final_com_error: Distance of the final CoM from rest over the last stance [m].
        final_com_speed: Final CoM speed [m/s].
        friction_ratio: Largest horizontal over vertical ground reaction force (A4).
    """

    box_excess: float
    bound_excess: float
    pyramid_margin: float
    final_com_error: float
    final_com_speed: float
    friction_ratio: float


def check_balance(gait: Gait, foot_size: tuple[float, float]) -> BalanceReport:
    """All checks of §3.3 on ``gait``."""
    rest = gait.timeline.final_point + np.array([0.0, 0.0, gait.gravity / gait.eta**2])
    return BalanceReport(
        box_excess=float(box_violation(gait).max()),
        bound_excess=float(com_zmp_bound_violation(gait).max()),
        pyramid_margin=float(pyramid_margins(gait, foot_size).min()),
        final_com_error=float(np.linalg.norm(gait.com[-1] - rest)),
        final_com_speed=float(np.linalg.norm(gait.com_vel[-1])),
        friction_ratio=float(friction_ratio(gait).max()),
    )
