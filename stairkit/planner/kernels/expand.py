"""Compiled RRT* iteration loop (paper §3.2.3, Procedure 1) over :class:`TreeArrays`.

One call runs up to ``n_iter`` iterations of: sample a point, nearest vertex by mu,
candidate footstep from the catalogue, R1-R3, choose parent, add vertex, rewire
(with swing regeneration of the children and removal of the subtrees whose swing
fails, footnote 8). It stops early, before touching anything, when the tree is full, so
the driver can grow the arrays and call again: results never depend on how a run is cut
into calls. Randomness comes from a xorshift64* state in ``rng`` only.

Neighbourhoods (docs/planner.md): in the default ``reach`` mode (``P[P_NEIGH_MODE] = 1``)
choose-parent examines N(v_cand) of eq. (4), the vertices whose support lies within the
R2 reach of f_sup^cand and whose identity matches v_near's, and rewire examines N(v_new)
likewise. In the ``relocation`` mode (0), choose-parent examines N(v_near) and rewire the
children of the vertices of N(v_new), with a small radius: the stances whose relocated
swing footstep moves by at most ``r_neigh``.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from stairkit.planner.costs import edge_cost
from stairkit.planner.problem import (
    P_DH,
    P_H_MAX,
    P_H_MIN,
    P_HALF_LENGTH,
    P_HALF_WIDTH,
    P_K_GAMMA,
    P_K_MU,
    P_NEIGH_MODE,
    P_R2,
    P_R_NEIGH,
    P_RETIRE,
    P_SWING_SAMPLES,
    P_W_STEPS,
)
from stairkit.planner.requirements import apply_primitive, r1_footstep_ok, r2_stance_ok
from stairkit.planner.sampling import random_unit, sample_point
from stairkit.planner.spatial import grid_collect_disc, grid_insert, grid_remove, nearest_by_mu
from stairkit.planner.swing import swing_min_apex
from stairkit.planner.tree_edit import (
    COST_TOL,
    add_vertex,
    attach,
    choose_parent,
    gamma,
    set_mid,
    step_apex,
)

__all__ = ["expand_tree", "random_unit", "rewire"]



@njit(cache=True)
def _failed(v: int, retire_after: float, fails: np.ndarray, mid_head: np.ndarray,
            mid_next: np.ndarray, mid_cell: np.ndarray) -> None:
    """Count a failed expansion of ``v``; retire it from selection at ``retire_after`` failures.

    A retired vertex leaves the midpoint grid (it stays in the tree and in the support grid,
    so it can still be a parent or be rewired). The root is never retired; 0 disables it.
    """
    fails[v] += 1
    if retire_after > 0.0 and v != 0 and fails[v] >= retire_after:
        grid_remove(mid_head, mid_next, mid_cell, v)


@njit(cache=True)
def _detach(parent: np.ndarray, first_child: np.ndarray, next_sibling: np.ndarray,
            v: int) -> None:
    p = parent[v]
    prev = -1
    cur = first_child[p]
    while cur != -1:
        if cur == v:
            if prev == -1:
                first_child[p] = next_sibling[cur]
            else:
                next_sibling[prev] = next_sibling[cur]
            break
        prev = cur
        cur = next_sibling[cur]
    parent[v] = -1
    next_sibling[v] = -1


@njit(cache=True)
def _is_ancestor(parent: np.ndarray, a: int, v: int) -> bool:
    """Whether ``a`` is ``v`` or one of its ancestors."""
    cur = v
    while cur != -1:
        if cur == a:
            return True
        cur = parent[cur]
    return False


@njit(cache=True)
def expand_tree(n_iter: int, heights: np.ndarray, x0: float, y0: float, res: float,
                clearance: np.ndarray, P: np.ndarray, prim_right: np.ndarray,
                prim_left: np.ndarray, sample_cells: np.ndarray, rng: np.ndarray,
                swg: np.ndarray, sup: np.ndarray, mid: np.ndarray, sup_foot: np.ndarray,
                parent: np.ndarray, first_child: np.ndarray, next_sibling: np.ndarray,
                cost: np.ndarray, apex: np.ndarray, alive: np.ndarray, fails: np.ndarray,
                sup_head: np.ndarray, sup_next: np.ndarray, sup_cell: np.ndarray,
                mid_head: np.ndarray, mid_next: np.ndarray, mid_cell: np.ndarray,
                geo: np.ndarray, buf_index: np.ndarray, buf_value: np.ndarray,
                buf_child: np.ndarray, stack: np.ndarray, counts: np.ndarray) -> int:
    """Run up to ``n_iter`` RRT* iterations; return how many ran (fewer only when full)."""
    capacity = cost.shape[0]
    cand = np.empty(4)
    nx_map = heights.shape[1]
    for it in range(n_iter):
        if counts[0] >= capacity:
            return it
        # Selecting a vertex for expansion.
        px, py = sample_point(rng, P, sample_cells, nx_map, x0, y0, res)
        u_prim = random_unit(rng)
        near = nearest_by_mu(mid_head, mid_next, geo, mid, px, py, P[P_K_MU])
        # Generating a candidate vertex.
        foot = sup_foot[near]
        prims = prim_right if foot == 1 else prim_left
        k = min(int(u_prim * prims.shape[0]), prims.shape[0] - 1)
        cx, cy, cz, cyaw = apply_primitive(heights, x0, y0, res, sup[near, 0], sup[near, 1],
                                           sup[near, 3], prims[k, 0], prims[k, 1], prims[k, 2])
        cand[0] = cx
        cand[1] = cy
        cand[2] = cz
        cand[3] = cyaw
        if not r1_footstep_ok(heights, x0, y0, res, cx, cy, cz, cyaw, P[P_HALF_LENGTH],
                              P[P_HALF_WIDTH]):
            counts[4] += 1
            _failed(near, P[P_RETIRE], fails, mid_head, mid_next, mid_cell)
            continue
        h_best = step_apex(heights, x0, y0, res, P, swg[near], sup[near], foot, cand)
        if h_best < 0.0:
            counts[4 - int(h_best)] += 1
            _failed(near, P[P_RETIRE], fails, mid_head, mid_next, mid_cell)
            continue
        # Choosing a parent, cheapest first, among N(v_cand) (reach) or N(v_near).
        best, c_best, h_best = choose_parent(near, foot, cand, h_best, heights, x0, y0, res,
                                             clearance, P, swg, sup, sup_foot, cost, alive,
                                             sup_head, sup_next, geo, buf_index, buf_value)
        # Adding v_new = (f_sup^min, f_sup^cand) as a child of v_min.
        new = add_vertex(best, cand, foot, c_best, h_best, swg, sup, sup_foot, parent,
                         first_child, next_sibling, cost, apex, alive, fails, mid, counts)
        grid_insert(sup_head, sup_next, sup_cell, geo, new, cx, cy)
        grid_insert(mid_head, mid_next, mid_cell, geo, new, mid[new, 0], mid[new, 1])
        rewire(new, heights, x0, y0, res, clearance, P, swg, sup, mid, sup_foot, parent,
                first_child, next_sibling, cost, apex, alive, fails, sup_head, sup_next, sup_cell,
                mid_head, mid_next, mid_cell, geo, buf_index, buf_child, stack, counts)
    return n_iter


@njit(cache=True)
def rewire(new: int, heights: np.ndarray, x0: float, y0: float, res: float,
            clearance: np.ndarray, P: np.ndarray, swg: np.ndarray, sup: np.ndarray,
            mid: np.ndarray, sup_foot: np.ndarray, parent: np.ndarray, first_child: np.ndarray,
            next_sibling: np.ndarray, cost: np.ndarray, apex: np.ndarray, alive: np.ndarray,
            fails: np.ndarray, sup_head: np.ndarray, sup_next: np.ndarray, sup_cell: np.ndarray,
            mid_head: np.ndarray, mid_next: np.ndarray, mid_cell: np.ndarray, geo: np.ndarray,
            buf_index: np.ndarray, buf_child: np.ndarray, stack: np.ndarray,
            counts: np.ndarray) -> None:
    """Hang v' under v_new when that lowers c(v') and the step is feasible.

    The candidates v' are N(v_new) in the ``reach`` mode, the children of the vertices of
    N(v_new) in the ``relocation`` mode.
    """
    r_neigh = P[P_R_NEIGH]
    foot = sup_foot[new]
    m = grid_collect_disc(sup_head, sup_next, geo, sup[new, 0], sup[new, 1], r_neigh,
                          buf_index)
    q = 0
    reach = P[P_NEIGH_MODE] > 0.0
    for j in range(m):
        p = buf_index[j]
        if p == new or alive[p] == 0:
            continue
        if reach:
            if (sup_foot[p] != foot and parent[p] != -1
                    and gamma(sup[new], sup[p], P[P_K_GAMMA]) <= r_neigh):
                buf_child[q] = p
                q += 1
            continue
        if gamma(sup[new], sup[p], P[P_K_GAMMA]) > r_neigh:
            continue
        if sup_foot[p] != foot:
            continue
        child = first_child[p]
        while child != -1:
            buf_child[q] = child
            q += 1
            child = next_sibling[child]
    for j in range(q):
        v = buf_child[j]
        # Every edge costs at least w_steps and rounding is monotone: an exact early skip.
        if alive[v] == 0 or cost[new] + P[P_W_STEPS] >= cost[v] - COST_TOL:
            continue
        c = cost[new] + edge_cost(P, clearance, x0, y0, res, swg[new, 2], sup[v, 0], sup[v, 1],
                                  sup[v, 2])
        if c >= cost[v] - COST_TOL:
            continue
        if not r2_stance_ok(foot, sup[new, 0], sup[new, 1], sup[new, 2], sup[new, 3], sup[v, 0],
                            sup[v, 1], sup[v, 2], sup[v, 3], P[P_R2:P_R2 + 9]):
            continue
        if _is_ancestor(parent, v, new):
            continue
        h = step_apex(heights, x0, y0, res, P, swg[new], sup[new], foot, sup[v])
        if h < 0.0:
            continue
        # Relocate the swing footstep of v' to f_sup^new and hang v' under v_new.
        _detach(parent, first_child, next_sibling, v)
        attach(parent, first_child, next_sibling, v, new)
        for d in range(4):
            swg[v, d] = sup[new, d]
        apex[v] = h
        retired = mid_cell[v] < 0
        grid_remove(mid_head, mid_next, mid_cell, v)
        set_mid(mid, v, swg, sup)
        if not retired:
            grid_insert(mid_head, mid_next, mid_cell, geo, v, mid[v, 0], mid[v, 1])
        counts[2] += 1
        # Regenerate the swings of the children of v' (their lift-off point moved).
        child = first_child[v]
        while child != -1:
            following = next_sibling[child]
            hc = swing_min_apex(heights, x0, y0, res, swg[v, 0], swg[v, 1], swg[v, 2],
                                swg[v, 3], sup[child, 0], sup[child, 1], sup[child, 2],
                                sup[child, 3], P[P_HALF_LENGTH], P[P_HALF_WIDTH], P[P_H_MIN],
                                P[P_H_MAX], P[P_DH], int(P[P_SWING_SAMPLES]))
            if hc < 0.0:
                _remove_subtree(child, parent, first_child, next_sibling, alive, sup_head,
                                sup_next, sup_cell, mid_head, mid_next, mid_cell, stack, counts)
            else:
                apex[child] = hc
            child = following
        # c(v') and every cost below it.
        cost[v] = c
        top = 0
        stack[top] = v
        top += 1
        while top > 0:
            top -= 1
            u = stack[top]
            child = first_child[u]
            while child != -1:
                cost[child] = cost[u] + edge_cost(P, clearance, x0, y0, res, swg[u, 2],
                                                  sup[child, 0], sup[child, 1], sup[child, 2])
                stack[top] = child
                top += 1
                child = next_sibling[child]


@njit(cache=True)
def _remove_subtree(root: int, parent: np.ndarray, first_child: np.ndarray,
                    next_sibling: np.ndarray, alive: np.ndarray, sup_head: np.ndarray,
                    sup_next: np.ndarray, sup_cell: np.ndarray, mid_head: np.ndarray,
                    mid_next: np.ndarray, mid_cell: np.ndarray, stack: np.ndarray,
                    counts: np.ndarray) -> None:
    """Remove the subtree rooted at ``root`` (root included) from the tree (footnote 8)."""
    _detach(parent, first_child, next_sibling, root)
    top = 0
    stack[top] = root
    top += 1
    while top > 0:
        top -= 1
        u = stack[top]
        alive[u] = 0
        grid_remove(sup_head, sup_next, sup_cell, u)
        grid_remove(mid_head, mid_next, mid_cell, u)
        counts[1] -= 1
        counts[3] += 1
        child = first_child[u]
        while child != -1:
            stack[top] = child
            top += 1
            child = next_sibling[child]
        first_child[u] = -1
