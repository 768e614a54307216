"""Tree edits shared by the off-line and on-line RRT* kernels (paper §3.2.3, §4.3).

:func:`step_apex` tests R2 and R3 of one step, :func:`choose_parent` is Procedure 3,
:func:`add_vertex` links v_new under its parent, :func:`rewire` is the rewiring of
Procedure 1 (with the swing regeneration of the children) and :func:`remove_subtree` the
removal of a subtree whose swing fails (footnote 8). All are numba kernels over a
:class:`~stairkit.planner.kernels.tree.TreeView`, with the search numbers in a
:class:`~stairkit.planner.kernels.params.SearchParams` and the map in a
:class:`~stairkit.planner.kernels.params.Terrain`; ``collision`` is the height map the
swing and body tests read (``terrain.strict`` or ``terrain.optimistic``). Their readable
twins are the numpy requirements in :mod:`stairkit.planner.kernels.requirements` and the
checks of ``tests/planner/test_rrtstar.py`` on whole trees.
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.costs import edge_cost
from stairkit.planner.kernels.grid_cells import wrap_angle
from stairkit.planner.kernels.jit import inner_kernel
from stairkit.planner.kernels.metrics import gamma
from stairkit.planner.kernels.online_body import split_body_clear
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.requirements import body_clear, r2_stance_ok
from stairkit.planner.kernels.spatial import grid_collect_disc, grid_insert, grid_remove
from stairkit.planner.kernels.swing import swing_min_apex
from stairkit.planner.kernels.tree import TreeView

__all__ = [
    "COST_TOL",
    "add_vertex",
    "attach",
    "choose_parent",
    "count_failure",
    "remove_subtree",
    "rewire",
    "set_mid",
    "step_apex",
]

#: Tolerance of cost comparisons (a parent must lower the cost by more than this).
COST_TOL = 1e-9


@inner_kernel
def step_apex(collision: np.ndarray, terrain: Terrain, params: SearchParams, swg: np.ndarray,
              sup: np.ndarray, support_foot: int, target: np.ndarray) -> float:
    """R2 and R3 of the step from stance (swg, sup) to ``target``: its swing apex if feasible.

    R1 of ``target`` is the caller's (it does not depend on the stance).

    Returns:
        The apex h >= 0 [m], or -1 (R2 fails), -2 (body volume collides), -3 (no swing).
    """
    x0, y0, res = terrain.x0, terrain.y0, terrain.res
    if not r2_stance_ok(support_foot, sup[0], sup[1], sup[2], sup[3], target[0], target[1],
                        target[2], target[3], params.r2):
        return -1.0
    if params.volume_unknown_free:
        # On-line: B on ``collision``, the volume beyond B with unknown cells free
        # (planner.kernels.online_body).
        clear = split_body_clear(collision, terrain.optimistic, x0, y0, res, sup[0], sup[1],
                                 sup[2], sup[3], target[0], target[1], target[2], target[3],
                                 params.z_b, params.r_b, params.body_ahead, params.body_behind)
    else:
        clear = body_clear(collision, x0, y0, res, sup[0], sup[1], sup[2], sup[3], target[0],
                           target[1], target[2], target[3], params.z_b, params.r_b,
                           params.body_ahead, params.body_behind)
    if not clear:
        return -2.0
    h = swing_min_apex(collision, x0, y0, res, swg[0], swg[1], swg[2], swg[3], target[0],
                       target[1], target[2], target[3], params.half_length, params.half_width,
                       params.h_min, params.h_max, params.dh, params.swing_samples)
    return h if h >= 0.0 else -3.0


@inner_kernel
def set_mid(mid: np.ndarray, v: int, swg: np.ndarray, sup: np.ndarray) -> None:
    """Midpoint (x, y), mean heading and its (cos, sin) of stance ``v`` into ``mid[v]``."""
    mid[v, 0] = 0.5 * (swg[v, 0] + sup[v, 0])
    mid[v, 1] = 0.5 * (swg[v, 1] + sup[v, 1])
    mid[v, 2] = wrap_angle(swg[v, 3] + 0.5 * wrap_angle(sup[v, 3] - swg[v, 3]))
    mid[v, 3] = math.cos(mid[v, 2])
    mid[v, 4] = math.sin(mid[v, 2])


@inner_kernel
def attach(tree: TreeView, v: int, p: int) -> None:
    """Make ``v`` the first child of ``p`` (children are linked lists)."""
    tree.parent[v] = p
    tree.next_sibling[v] = tree.first_child[p]
    tree.first_child[p] = v


@inner_kernel
def _detach(tree: TreeView, v: int) -> None:
    """Unlink ``v`` from its parent's child list."""
    p = tree.parent[v]
    prev = -1
    cur = tree.first_child[p]
    while cur != -1:
        if cur == v:
            if prev == -1:
                tree.first_child[p] = tree.next_sibling[cur]
            else:
                tree.next_sibling[prev] = tree.next_sibling[cur]
            break
        prev = cur
        cur = tree.next_sibling[cur]
    tree.parent[v] = -1
    tree.next_sibling[v] = -1


@inner_kernel
def _is_ancestor(parent: np.ndarray, a: int, v: int) -> bool:
    """Whether ``a`` is ``v`` or one of its ancestors."""
    cur = v
    while cur != -1:
        if cur == a:
            return True
        cur = parent[cur]
    return False


@inner_kernel
def count_failure(tree: TreeView, v: int, retire_after: float) -> None:
    """Count a failed expansion of ``v``; retire it from selection at ``retire_after`` failures.

    A retired vertex leaves the midpoint grid (it stays in the tree and in the support grid,
    so it can still be a parent or be rewired). The root is never retired; 0 disables it.
    """
    tree.fails[v] += 1
    if retire_after > 0.0 and v != 0 and tree.fails[v] >= retire_after:
        grid_remove(tree.mid_head, tree.mid_next, tree.mid_cell, v)


@inner_kernel
def choose_parent(near: int, foot: int, cand: np.ndarray, h_near: float,
                  collision: np.ndarray, terrain: Terrain, params: SearchParams,
                  tree: TreeView) -> tuple[int, float, float]:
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
        terrain: Map arrays (clearance for l3).
        params: Search numbers.
        tree: The tree (its ``buf_index`` and ``buf_value`` are scratch).

    Returns:
        (v_min, its cost through the new edge, the swing apex of that edge [m]).
    """
    r_neigh = params.r_neigh
    swg, sup, cost = tree.swg, tree.sup, tree.cost
    buf_index, buf_value = tree.buf_index, tree.buf_value
    cx, cy, cz, cyaw = cand[0], cand[1], cand[2], cand[3]
    best = near
    h_best = h_near
    c_best = cost[near] + edge_cost(params, terrain, swg[near, 2], cx, cy, cz)
    centre = cand if params.reach else sup[near]
    m = grid_collect_disc(tree.sup_head, tree.sup_next, tree.geo, centre[0], centre[1],
                          r_neigh, buf_index)
    q = 0
    for j in range(m):
        v = buf_index[j]
        if v == near or tree.sup_foot[v] != foot or tree.alive[v] == 0:
            continue
        # Every edge cost is at least w_steps (and rounding is monotone): a cheap exact
        # bound that skips most of a dense neighbourhood before gamma.
        if cost[v] + params.w_steps >= c_best - COST_TOL:
            continue
        if gamma(centre, sup[v], params.k_gamma) > r_neigh:
            continue
        c = cost[v] + edge_cost(params, terrain, swg[v, 2], cx, cy, cz)
        if c >= c_best - COST_TOL:
            continue
        if not r2_stance_ok(foot, sup[v, 0], sup[v, 1], sup[v, 2], sup[v, 3], cx, cy, cz,
                            cyaw, params.r2):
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
        h = step_apex(collision, terrain, params, swg[v], sup[v], foot, cand)
        if h >= 0.0:
            return v, buf_value[j], h
    return best, c_best, h_best


@inner_kernel
def add_vertex(tree: TreeView, parent_v: int, cand: np.ndarray, foot: int, c: float,
               h: float) -> int:
    """Add v_new = (f_sup of ``parent_v``, ``cand``) as a child of ``parent_v``.

    Returns:
        The new vertex's index (the spatial grids are the caller's to update).
    """
    new = int(np.int64(tree.counts[0]))  # int64, as the other callers of the grid kernels
    tree.counts[0] += 1
    tree.counts[1] += 1
    for d in range(4):
        tree.swg[new, d] = tree.sup[parent_v, d]
        tree.sup[new, d] = cand[d]
    tree.sup_foot[new] = 1 - foot
    tree.first_child[new] = -1
    tree.fails[new] = 0
    attach(tree, new, parent_v)
    tree.cost[new] = c
    tree.apex[new] = h
    tree.alive[new] = 1
    set_mid(tree.mid, new, tree.swg, tree.sup)
    return new


@inner_kernel
def remove_subtree(tree: TreeView, root: int) -> None:
    """Remove the subtree rooted at ``root`` (root included) from the tree (footnote 8)."""
    _detach(tree, int(np.int64(root)))
    stack = tree.stack
    top = 0
    stack[top] = root
    top += 1
    while top > 0:
        top -= 1
        u = int(np.int64(stack[top]))  # int64: the grid kernels compile once
        tree.alive[u] = 0
        grid_remove(tree.sup_head, tree.sup_next, tree.sup_cell, u)
        grid_remove(tree.mid_head, tree.mid_next, tree.mid_cell, u)
        tree.counts[1] -= 1
        tree.counts[3] += 1
        child = tree.first_child[u]
        while child != -1:
            stack[top] = child
            top += 1
            child = tree.next_sibling[child]
        tree.first_child[u] = -1


@inner_kernel
def _rewire_candidates(tree: TreeView, params: SearchParams, new: int) -> int:
    """Write the vertices v' that rewiring tries under ``new`` into ``buf_child``.

    N(v_new) in the ``reach`` mode, the children of the vertices of N(v_new) in the
    ``relocation`` mode. Returns their number.
    """
    r_neigh = params.r_neigh
    sup, buf_index, buf_child = tree.sup, tree.buf_index, tree.buf_child
    foot = tree.sup_foot[new]
    m = grid_collect_disc(tree.sup_head, tree.sup_next, tree.geo, sup[new, 0], sup[new, 1],
                          r_neigh, buf_index)
    q = 0
    for j in range(m):
        p = buf_index[j]
        if p == new or tree.alive[p] == 0:
            continue
        if params.reach:
            if (tree.sup_foot[p] != foot and tree.parent[p] != -1
                    and gamma(sup[new], sup[p], params.k_gamma) <= r_neigh):
                buf_child[q] = p
                q += 1
            continue
        if gamma(sup[new], sup[p], params.k_gamma) > r_neigh:
            continue
        if tree.sup_foot[p] != foot:
            continue
        child = tree.first_child[p]
        while child != -1:
            buf_child[q] = child
            q += 1
            child = tree.next_sibling[child]
    return q


@inner_kernel
def _children_swings(collision: np.ndarray, terrain: Terrain, params: SearchParams,
                     tree: TreeView, v: int, lift: np.ndarray, out: np.ndarray) -> bool:
    """Swing apexes of the children of ``v`` lifting off from ``lift`` into ``out``.

    Returns:
        False as soon as one child's swing fails (``out`` then holds the first ones only).
    """
    sup = tree.sup
    k = 0
    child = tree.first_child[v]
    while child != -1:
        hc = swing_min_apex(collision, terrain.x0, terrain.y0, terrain.res, lift[0], lift[1],
                            lift[2], lift[3], sup[child, 0], sup[child, 1], sup[child, 2],
                            sup[child, 3], params.half_length, params.half_width,
                            params.h_min, params.h_max, params.dh, params.swing_samples)
        if hc < 0.0:
            return False
        out[k] = hc
        k += 1
        child = tree.next_sibling[child]
    return True


@inner_kernel
def rewire(new: int, collision: np.ndarray, terrain: Terrain, params: SearchParams,
           tree: TreeView) -> None:
    """Hang v' under v_new when that lowers c(v') and the step is feasible.

    The swing footstep of v' moves to the support of v_new, so the swings of its children
    are regenerated; a child whose swing fails loses its subtree (footnote 8). With
    ``params.keep_subtrees`` a rewire that would remove a subtree is not made (the tree
    never loses a branch, the seeded plan's included; docs/planner.md, "Choose-parent,
    rewire, footnote 8").
    """
    swg, sup, cost, first_child = tree.swg, tree.sup, tree.cost, tree.first_child
    foot = tree.sup_foot[new]
    q = _rewire_candidates(tree, params, new)
    for j in range(q):
        v = int(np.int64(tree.buf_child[j]))  # int64 like every other caller: one signature each
        # Every edge costs at least w_steps and rounding is monotone: an exact early skip.
        if tree.alive[v] == 0 or cost[new] + params.w_steps >= cost[v] - COST_TOL:
            continue
        c = cost[new] + edge_cost(params, terrain, swg[new, 2], sup[v, 0], sup[v, 1], sup[v, 2])
        if c >= cost[v] - COST_TOL:
            continue
        if not r2_stance_ok(foot, sup[new, 0], sup[new, 1], sup[new, 2], sup[new, 3], sup[v, 0],
                            sup[v, 1], sup[v, 2], sup[v, 3], params.r2):
            continue
        if _is_ancestor(tree.parent, v, new):
            continue
        h = step_apex(collision, terrain, params, swg[new], sup[new], foot, sup[v])
        if h < 0.0:
            continue
        if params.keep_subtrees and not _children_swings(collision, terrain, params, tree, v,
                                                         sup[new], tree.buf_value):
            continue
        # Relocate the swing footstep of v' to f_sup^new and hang v' under v_new.
        _detach(tree, v)
        attach(tree, v, new)
        for d in range(4):
            swg[v, d] = sup[new, d]
        tree.apex[v] = h
        retired = tree.mid_cell[v] < 0
        grid_remove(tree.mid_head, tree.mid_next, tree.mid_cell, v)
        set_mid(tree.mid, v, swg, sup)
        if not retired:
            grid_insert(tree.mid_head, tree.mid_next, tree.mid_cell, tree.geo, v,
                        tree.mid[v, 0], tree.mid[v, 1])
        tree.counts[2] += 1
        # Regenerate the swings of the children of v' (their lift-off point moved).
        child = first_child[v]
        k = 0
        while child != -1:
            following = tree.next_sibling[child]
            if params.keep_subtrees:  # every one measured above, none fails
                tree.apex[child] = tree.buf_value[k]
                k += 1
                child = following
                continue
            hc = swing_min_apex(collision, terrain.x0, terrain.y0, terrain.res, swg[v, 0],
                                swg[v, 1], swg[v, 2], swg[v, 3], sup[child, 0], sup[child, 1],
                                sup[child, 2], sup[child, 3], params.half_length,
                                params.half_width, params.h_min, params.h_max, params.dh,
                                params.swing_samples)
            if hc < 0.0:
                remove_subtree(tree, child)
            else:
                tree.apex[child] = hc
            child = following
        # c(v') and every cost below it.
        cost[v] = c
        stack = tree.stack
        top = 0
        stack[top] = v
        top += 1
        while top > 0:
            top -= 1
            u = stack[top]
            child = first_child[u]
            while child != -1:
                cost[child] = cost[u] + edge_cost(params, terrain, swg[u, 2], sup[child, 0],
                                                  sup[child, 1], sup[child, 2])
                stack[top] = child
                top += 1
                child = tree.next_sibling[child]
