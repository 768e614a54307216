"""Tree edits shared by the off-line and on-line RRT* kernels (paper §3.2.3, §4.3).

:func:`step_apex` tests R2 and R3 of one step, :func:`choose_parent` is Procedure 3,
:func:`add_vertex` links v_new under its parent; :func:`gamma` is eq. (4). All are numba
kernels over the arrays of :class:`~stairkit.planner.tree.TreeArrays`; their readable
twins are the numpy requirements in :mod:`stairkit.planner.requirements` and the checks of
``tests/planner/test_rrtstar.py`` on whole trees.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from stairkit.planner.costs import edge_cost
from stairkit.planner.grid_cells import wrap_angle
from stairkit.planner.problem import (
    P_DH,
    P_H_MAX,
    P_H_MIN,
    P_HALF_LENGTH,
    P_HALF_WIDTH,
    P_K_GAMMA,
    P_NEIGH_MODE,
    P_R2,
    P_R_B,
    P_R_NEIGH,
    P_SWING_SAMPLES,
    P_W_STEPS,
    P_Z_B,
)
from stairkit.planner.requirements import body_clear, r2_stance_ok
from stairkit.planner.spatial import grid_collect_disc
from stairkit.planner.swing import swing_min_apex

__all__ = ["COST_TOL", "add_vertex", "attach", "choose_parent", "gamma", "set_mid", "step_apex"]

#: Tolerance of cost comparisons (a parent must lower the cost by more than this).
COST_TOL = 1e-9


@njit(cache=True)
def step_apex(heights: np.ndarray, x0: float, y0: float, res: float, P: np.ndarray,
              swg: np.ndarray, sup: np.ndarray, support_foot: int, target: np.ndarray) -> float:
    """R2 and R3 of the step from stance (swg, sup) to ``target``: its swing apex if feasible.

    R1 of ``target`` is the caller's (it does not depend on the stance).

    Returns:
        The apex h >= 0 [m], or -1 (R2 fails), -2 (body cylinder collides), -3 (no swing).
    """
    if not r2_stance_ok(support_foot, sup[0], sup[1], sup[2], sup[3], target[0], target[1],
                        target[2], target[3], P[P_R2:P_R2 + 9]):
        return -1.0
    if not body_clear(heights, x0, y0, res, sup[0], sup[1], sup[2], target[0], target[1],
                      target[2], P[P_Z_B], P[P_R_B]):
        return -2.0
    h = swing_min_apex(heights, x0, y0, res, swg[0], swg[1], swg[2], swg[3], target[0],
                          target[1], target[2], target[3], P[P_HALF_LENGTH], P[P_HALF_WIDTH],
                          P[P_H_MIN], P[P_H_MAX], P[P_DH], int(P[P_SWING_SAMPLES]))
    return h if h >= 0.0 else -3.0


@njit(cache=True)
def gamma(a: np.ndarray, b: np.ndarray, k_gamma: float) -> float:
    """Footstep-to-footstep metric gamma, eq. (4) [m]."""
    d = math.sqrt((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2 + (a[2] - b[2]) ** 2)
    return d + k_gamma * abs(wrap_angle(a[3] - b[3]))


@njit(cache=True)
def set_mid(mid: np.ndarray, v: int, swg: np.ndarray, sup: np.ndarray) -> None:
    """Midpoint (x, y), mean heading and its (cos, sin) of stance ``v`` into ``mid[v]``."""
    mid[v, 0] = 0.5 * (swg[v, 0] + sup[v, 0])
    mid[v, 1] = 0.5 * (swg[v, 1] + sup[v, 1])
    mid[v, 2] = wrap_angle(swg[v, 3] + 0.5 * wrap_angle(sup[v, 3] - swg[v, 3]))
    mid[v, 3] = math.cos(mid[v, 2])
    mid[v, 4] = math.sin(mid[v, 2])


@njit(cache=True)
def attach(parent: np.ndarray, first_child: np.ndarray, next_sibling: np.ndarray, v: int,
           p: int) -> None:
    """Make ``v`` the first child of ``p`` (children are linked lists)."""
    parent[v] = p
    next_sibling[v] = first_child[p]
    first_child[p] = v

@njit(cache=True)
def choose_parent(near: int, foot: int, cand: np.ndarray, h_near: float,
                  collision: np.ndarray, x0: float, y0: float, res: float,
                  clearance: np.ndarray, P: np.ndarray, swg: np.ndarray, sup: np.ndarray,
                  sup_foot: np.ndarray, cost: np.ndarray, alive: np.ndarray,
                  sup_head: np.ndarray, sup_next: np.ndarray, geo: np.ndarray,
                  buf_index: np.ndarray, buf_value: np.ndarray) -> tuple[int, float, float]:
    """Procedure 3 (ChooseParent): the cheapest feasible parent of ``cand``.

    The neighbours (support foot of the same foot as ``near``'s, within r_neigh by gamma of
    the candidate (reach mode) or of ``near``) that would lower the cost and satisfy R2 are
    sorted by (cost, index); the first whose swing is collision-free against ``collision``
    wins, so the swing engine runs only until a parent is found.

    Args:
        near: v_near, the default parent.
        foot: Foot of ``near``'s support (0 left, 1 right).
        cand: Candidate support footstep (x, y, z, yaw) [m, rad].
        h_near: Swing apex of the edge from ``near`` [m].
        collision: Heights the swings are tested against [m].
        x0: Map origin x [m].
        y0: Map origin y [m].
        res: Map resolution [m].
        clearance: Clearance map (for l3) [m].
        P: Packed planner parameters (:mod:`stairkit.planner.problem`).
        swg: Swing footsteps of the tree (capacity, 4).
        sup: Support footsteps of the tree (capacity, 4).
        sup_foot: Foot of each support (0 left, 1 right).
        cost: Vertex costs.
        alive: 1 for a vertex in the tree.
        sup_head: Grid heads of the support-foot index.
        sup_next: Grid links of the support-foot index.
        geo: Grid geometry.
        buf_index: Scratch buffer of vertex indices.
        buf_value: Scratch buffer of costs.

    Returns:
        (v_min, its cost through the new edge, the swing apex of that edge [m]).
    """
    r_neigh = P[P_R_NEIGH]
    k_gamma = P[P_K_GAMMA]
    w_steps = P[P_W_STEPS]
    cx, cy, cz, cyaw = cand[0], cand[1], cand[2], cand[3]
    best = near
    h_best = h_near
    c_best = cost[near] + edge_cost(P, clearance, x0, y0, res, swg[near, 2], cx, cy, cz)
    centre = cand if P[P_NEIGH_MODE] > 0.0 else sup[near]
    m = grid_collect_disc(sup_head, sup_next, geo, centre[0], centre[1], r_neigh, buf_index)
    q = 0
    for j in range(m):
        v = buf_index[j]
        if v == near or sup_foot[v] != foot or alive[v] == 0:
            continue
        # Every edge cost is at least w_steps (and rounding is monotone): a cheap exact
        # bound that skips most of a dense neighbourhood before gamma.
        if cost[v] + w_steps >= c_best - COST_TOL:
            continue
        if gamma(centre, sup[v], k_gamma) > r_neigh:
            continue
        c = cost[v] + edge_cost(P, clearance, x0, y0, res, swg[v, 2], cx, cy, cz)
        if c >= c_best - COST_TOL:
            continue
        if not r2_stance_ok(foot, sup[v, 0], sup[v, 1], sup[v, 2], sup[v, 3], cx, cy, cz,
                            cyaw, P[P_R2:P_R2 + 9]):
            continue
        # Insertion sort by (cost, index) into buf_index[:q]; q <= j, so the entries
        # still to be read (after j) are never overwritten.
        pos = q
        while pos > 0 and (buf_value[pos - 1] > c or (buf_value[pos - 1] == c
                                                      and buf_index[pos - 1] > v)):
            buf_value[pos] = buf_value[pos - 1]
            buf_index[pos] = buf_index[pos - 1]
            pos -= 1
        buf_value[pos] = c
        buf_index[pos] = v
        q += 1
    for j in range(q):
        v = buf_index[j]
        h = step_apex(collision, x0, y0, res, P, swg[v], sup[v], foot, cand)
        if h >= 0.0:
            return v, buf_value[j], h
    return best, c_best, h_best


@njit(cache=True)
def add_vertex(parent_v: int, cand: np.ndarray, foot: int, c: float, h: float,
               swg: np.ndarray, sup: np.ndarray, sup_foot: np.ndarray, parent: np.ndarray,
               first_child: np.ndarray, next_sibling: np.ndarray, cost: np.ndarray,
               apex: np.ndarray, alive: np.ndarray, fails: np.ndarray, mid: np.ndarray,
               counts: np.ndarray) -> int:
    """Add v_new = (f_sup of ``parent_v``, ``cand``) as a child of ``parent_v``.

    Returns:
        The new vertex's index (the spatial grids are the caller's to update).
    """
    new = counts[0]
    counts[0] += 1
    counts[1] += 1
    for d in range(4):
        swg[new, d] = sup[parent_v, d]
        sup[new, d] = cand[d]
    sup_foot[new] = 1 - foot
    first_child[new] = -1
    fails[new] = 0
    attach(parent, first_child, next_sibling, new, parent_v)
    cost[new] = c
    apex[new] = h
    alive[new] = 1
    set_mid(mid, new, swg, sup)
    return new
