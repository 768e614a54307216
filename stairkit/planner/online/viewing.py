"""Viewing stances: where the robot steps to map ground hidden in its blind zone (§4.5).

The head camera never images the ground within about 0.45 m of the feet (the neck
pitches down 0.8 rad at most: docs/online.md, "blind zone"). Unknown ground the robot
stands next to, not seen on the way there, stays unknown: its cells are viewed from
close by until :class:`~stairkit.planner.online.unobservable.FrontierViews` drops them
from V_fron (*hidden* cells). When that leaves the tree with neither a goal nor a
frontier vertex while hidden cells remain, the retrieval takes a *viewing stance*
instead of the §4.5 fallback: the cheapest vertex of known z (by c(v) + g(v), as
eq. (24), plus the steps left to turn towards them) whose soles both lie at least
``near`` from every hidden cell and whose midpoint lies at most ``near + far`` from their
centroid; the plan's gaze is on their centroid
(:attr:`~stairkit.planner.online.types.OnlinePlan.look_at`). A stance that also faces
them (within :data:`VIEW_BEARING`) views them: at the root, that look is counted.

Measured on ``tests/data/online_door.yaml`` (a closet whose door closes at t = 0.5 s
and opens at t = 8 s; kinematic, 2000 iterations, adjustment 0.06, seeds 0, 1, 2 on
main 3e85c90): the door's cells, forgotten when it opened, lay 0.15-0.33 m ahead of the
feet of the robot standing at the doorway, were never imaged again, and the walk ended
after 30 s standing still with no subgoal on every seed.
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.expand import FLAG_UNKNOWN
from stairkit.planner.kernels.tree import TreeArrays

__all__ = ["VIEW_BEARING", "view_geometry", "viewing_stances", "view_vertex"]

#: Largest angle between a viewing stance's heading and the hidden cells' centroid [rad].
VIEW_BEARING = 1.0


def view_geometry(swing: np.ndarray, support: np.ndarray, targets: np.ndarray
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(nearest, reach, bearing) of stances (``swing[i]``, ``support[i]``) to ``targets``.

    Args:
        swing: (k, 4) swing footsteps (x, y, z, yaw) [m, rad].
        support: (k, 4) support footsteps [m, rad].
        targets: (m, 2) hidden cell centres (x, y) [m], m >= 1.

    Returns:
        (k,) nearest distance of a target from either sole's centre [m], (k,) distance of
        the targets' centroid from the stance's midpoint [m], (k,) angle from the
        stance's heading (mean yaw of its feet) to the centroid, in [-pi, pi) [rad].
    """
    swing = np.asarray(swing, dtype=np.float64).reshape(-1, 4)
    support = np.asarray(support, dtype=np.float64).reshape(-1, 4)
    targets = np.asarray(targets, dtype=np.float64).reshape(-1, 2)
    nearest = np.full(len(swing), np.inf)
    for sole in (swing, support):
        d = np.hypot(targets[None, :, 0] - sole[:, None, 0], targets[None, :, 1] - sole[:, None, 1])
        nearest = np.minimum(nearest, d.min(axis=1))
    mid = 0.5 * (swing[:, :2] + support[:, :2])
    way = targets.mean(axis=0)[None, :] - mid
    heading = support[:, 3] + 0.5 * _wrap(swing[:, 3] - support[:, 3])
    bearing = _wrap(np.arctan2(way[:, 1], way[:, 0]) - heading)
    return nearest, np.hypot(way[:, 0], way[:, 1]), bearing


def _wrap(angle: np.ndarray) -> np.ndarray:
    """Angles wrapped into [-pi, pi) [rad]."""
    return np.remainder(angle + math.pi, 2.0 * math.pi) - math.pi


def viewing_stances(swing: np.ndarray, support: np.ndarray, targets: np.ndarray,
                    near: float, far: float) -> np.ndarray:
    """(k,) whether each stance (``swing[i]``, ``support[i]``) views ``targets``.

    Both soles at least ``near`` from every target, the targets' centroid at most
    ``near + far`` from the midpoint and within :data:`VIEW_BEARING` of the heading
    (:func:`view_geometry`'s arguments).
    """
    nearest, reach, bearing = view_geometry(swing, support, targets)
    return (nearest >= near) & (reach <= near + far) & (np.abs(bearing) <= VIEW_BEARING)


def view_vertex(tree: TreeArrays, targets: np.ndarray, near: float, far: float,
                to_go: np.ndarray, step_cost: float, turn_step: float) -> int:
    """The viewing vertex of the hidden ``targets``, or 0 if none.

    The vertices of known z (the root excepted) whose soles and midpoint satisfy the
    distances of :func:`viewing_stances`; v* minimizes c(v) + g(v) plus the steps it
    still has to turn to face the targets (``step_cost`` each, ``turn_step`` per step):
    a tree grown from the doorway reaches the ground far enough from it only by turning
    round (backward steps are short), and the robot then turns back on the spot.

    Args:
        tree: The tree after the expansion.
        targets: (m, 2) hidden cell centres (x, y) [m].
        near: See :func:`viewing_stances` [m].
        far: See :func:`viewing_stances` [m].
        to_go: (tree.n,) g(v) of every slot, eq. (24).
        step_cost: Cost of one step (``w_steps``).
        turn_step: Largest turn of one catalogue step [rad].
    """
    n = tree.n
    candidates = np.flatnonzero((tree.alive[:n] != 0) & ((tree.flags[:n] & FLAG_UNKNOWN) == 0))
    candidates = candidates[candidates > 0]
    if candidates.size == 0 or len(targets) == 0:
        return 0
    nearest, reach, bearing = view_geometry(tree.swg[candidates], tree.sup[candidates], targets)
    ok = (nearest >= near) & (reach <= near + far)
    if not ok.any():
        return 0
    turns = np.ceil(np.maximum(np.abs(bearing[ok]) - VIEW_BEARING, 0.0) / max(turn_step, 1e-6))
    candidates = candidates[ok]
    total = tree.cost[candidates] + to_go[candidates] + step_cost * turns
    return int(candidates[np.argmin(total)])
