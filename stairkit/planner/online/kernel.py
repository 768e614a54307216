"""Compiled steps of the sensor-based planner (paper §4.3) over :class:`TreeArrays`.

* :func:`preorder`: the subtree rooted at ``v_root`` in pre-order, with depths
  (Initializing: the subtree becomes the new tree, compacted so that every parent
  precedes its children).
* :func:`update_vertices`: Updating. On the compacted tree a single forward sweep is a
  pre-order traversal: a vertex of depth at most ``kappa`` gets its swing footstep
  relocated to its parent's support and its z from the new map
  (:func:`~stairkit.planner.online_cells.footstep_height`), then R1-R3; a violating
  vertex dies with its descendants (they follow it in the sweep). Deeper vertices keep
  their footsteps; every cost is recomputed from the edge costs.
* :func:`rebuild_index`: child lists and the two spatial grids of the alive vertices;
  vertices whose support z is unspecified stay out of both grids, so they are never
  ``v_near``, never a choose-parent candidate and never rewired.
* :func:`expand_online`: Expanding, the loop of
  :func:`~stairkit.planner.rrtstar_kernel.expand_tree` with the on-line z and R1 of the
  candidate; a candidate with unspecified z is added as a leaf under ``v_near``.

``heights`` is the raw snapshot M_z^j (NaN unknown) for footstep heights. The swing and
body tests read known cells lowered by the swing tolerance (map noise) and unknown cells
as follows: for a candidate whose z is known, ``strict`` (unknown cells stay NaN, which
the reused kernels count as obstacles: a stance that can be executed never swings or
stands over unseen ground); for a candidate whose z is unspecified, ``optimistic``
(unknown cells free, ``-inf``: its footprint is partly unseen by definition). Vertices
with unspecified z carry :data:`FLAG_UNKNOWN` in ``flags``.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from stairkit.planner.costs import edge_cost
from stairkit.planner.online_cells import Z_UNKNOWN, Z_VIOLATED, footstep_height
from stairkit.planner.problem import (
    P_HALF_LENGTH,
    P_HALF_WIDTH,
    P_K_MU,
    P_XMAX,
    P_XMIN,
    P_YMAX,
    P_YMIN,
)
from stairkit.planner.requirements import apply_primitive
from stairkit.planner.rrtstar_kernel import rewire
from stairkit.planner.sampling import random_unit
from stairkit.planner.spatial import grid_insert, nearest_by_mu
from stairkit.planner.tree_edit import add_vertex, attach, choose_parent, set_mid, step_apex

__all__ = ["FLAG_UNKNOWN", "preorder", "update_vertices", "rebuild_index", "expand_online"]

#: Bit of ``TreeArrays.flags``: the support footstep's z is unspecified (frontier stance).
FLAG_UNKNOWN = np.uint8(1)
_COST_TOL = 1e-9


@njit(cache=True)
def preorder(first_child: np.ndarray, next_sibling: np.ndarray, alive: np.ndarray,
             root: int, order: np.ndarray, depth: np.ndarray, stack: np.ndarray) -> int:
    """Write the alive subtree of ``root`` in pre-order into ``order`` (depths in ``depth``).

    Returns:
        The number of vertices written.
    """
    stack[0] = root
    depth[root] = 0
    top = 1
    m = 0
    while top > 0:
        top -= 1
        u = stack[top]
        order[m] = u
        m += 1
        count = 0
        child = first_child[u]
        while child != -1:
            if alive[child] != 0:
                depth[child] = depth[u] + 1
                stack[top + count] = child
                count += 1
            child = next_sibling[child]
        # Reverse the pushed block so that the first child pops first.
        for i in range(count // 2):
            a = stack[top + i]
            stack[top + i] = stack[top + count - 1 - i]
            stack[top + count - 1 - i] = a
        top += count
    return m


@njit(cache=True)
def update_vertices(m: int, heights: np.ndarray, strict: np.ndarray, optimistic: np.ndarray,
                    x0: float, y0: float, res: float, clearance: np.ndarray, P: np.ndarray,
                    n_bar: float, z_bar: float, kappa: int, swg: np.ndarray, sup: np.ndarray,
                    sup_foot: np.ndarray, parent: np.ndarray, cost: np.ndarray,
                    apex: np.ndarray, alive: np.ndarray, flags: np.ndarray,
                    depth: np.ndarray) -> int:
    """Check the first ``m`` vertices (parents first) against the new map.

    Vertex 0 is the (relocated) root and is not modified. Returns the number removed.
    """
    removed = 0
    cost[0] = 0.0
    for v in range(1, m):
        p = parent[v]
        if alive[p] == 0 or (flags[p] & FLAG_UNKNOWN) != 0:
            alive[v] = 0
            removed += 1
            continue
        for d in range(4):
            swg[v, d] = sup[p, d]
        if depth[v] <= kappa:
            z, status = footstep_height(heights, x0, y0, res, sup[v, 0], sup[v, 1], sup[v, 3],
                                        P[P_HALF_LENGTH], P[P_HALF_WIDTH], n_bar, z_bar,
                                        swg[v, 2])
            if status == Z_VIOLATED:
                alive[v] = 0
                removed += 1
                continue
            sup[v, 2] = z
            collision = optimistic if status == Z_UNKNOWN else strict
            h = step_apex(collision, x0, y0, res, P, swg[p], sup[p], sup_foot[p], sup[v])
            if h < 0.0:
                alive[v] = 0
                removed += 1
                continue
            apex[v] = h
            if status == Z_UNKNOWN:
                flags[v] |= FLAG_UNKNOWN
            else:
                flags[v] &= ~FLAG_UNKNOWN
        cost[v] = cost[p] + edge_cost(P, clearance, x0, y0, res, swg[p, 2], sup[v, 0],
                                      sup[v, 1], sup[v, 2])
    return removed


@njit(cache=True)
def rebuild_index(m: int, parent: np.ndarray, alive: np.ndarray, flags: np.ndarray,
                  first_child: np.ndarray, next_sibling: np.ndarray, swg: np.ndarray,
                  sup: np.ndarray, mid: np.ndarray, sup_head: np.ndarray,
                  sup_next: np.ndarray, sup_cell: np.ndarray, mid_head: np.ndarray,
                  mid_next: np.ndarray, mid_cell: np.ndarray, geo: np.ndarray) -> int:
    """Child lists and grids of the first ``m`` slots; returns the alive count."""
    sup_head[:] = -1
    mid_head[:] = -1
    first_child[:m] = -1
    next_sibling[:m] = -1
    sup_cell[:m] = -1
    mid_cell[:m] = -1
    count = 0
    for v in range(m - 1, -1, -1):
        if alive[v] == 0:
            continue
        count += 1
        set_mid(mid, v, swg, sup)
        if v > 0:
            attach(parent, first_child, next_sibling, v, parent[v])
        if (flags[v] & FLAG_UNKNOWN) == 0:
            grid_insert(sup_head, sup_next, sup_cell, geo, v, sup[v, 0], sup[v, 1])
            grid_insert(mid_head, mid_next, mid_cell, geo, v, mid[v, 0], mid[v, 1])
    return count


@njit(cache=True)
def expand_online(n_iter: int, heights: np.ndarray, strict: np.ndarray,
                  optimistic: np.ndarray, x0: float, y0: float, res: float,
                  clearance: np.ndarray, P: np.ndarray, n_bar: float, z_bar: float,
                  prim_right: np.ndarray, prim_left: np.ndarray, rng: np.ndarray,
                  swg: np.ndarray, sup: np.ndarray, mid: np.ndarray,
                  sup_foot: np.ndarray, parent: np.ndarray, first_child: np.ndarray,
                  next_sibling: np.ndarray, cost: np.ndarray, apex: np.ndarray,
                  alive: np.ndarray, fails: np.ndarray, flags: np.ndarray,
                  sup_head: np.ndarray, sup_next: np.ndarray, sup_cell: np.ndarray,
                  mid_head: np.ndarray, mid_next: np.ndarray, mid_cell: np.ndarray,
                  geo: np.ndarray, buf_index: np.ndarray, buf_value: np.ndarray,
                  buf_child: np.ndarray, stack: np.ndarray, counts: np.ndarray) -> int:
    """Run up to ``n_iter`` on-line RRT* iterations; return how many ran (fewer when full)."""
    capacity = cost.shape[0]
    cand = np.empty(4)
    for it in range(n_iter):
        if counts[0] >= capacity:
            return it
        px = P[P_XMIN] + random_unit(rng) * (P[P_XMAX] - P[P_XMIN])
        py = P[P_YMIN] + random_unit(rng) * (P[P_YMAX] - P[P_YMIN])
        u_prim = random_unit(rng)
        near = nearest_by_mu(mid_head, mid_next, geo, mid, px, py, P[P_K_MU])
        if near < 0:
            return n_iter
        foot = sup_foot[near]
        prims = prim_right if foot == 1 else prim_left
        k = min(int(u_prim * prims.shape[0]), prims.shape[0] - 1)
        cx, cy, _, cyaw = apply_primitive(heights, x0, y0, res, sup[near, 0], sup[near, 1],
                                          sup[near, 3], prims[k, 0], prims[k, 1], prims[k, 2])
        cz, status = footstep_height(heights, x0, y0, res, cx, cy, cyaw, P[P_HALF_LENGTH],
                                     P[P_HALF_WIDTH], n_bar, z_bar, sup[near, 2])
        if status == Z_VIOLATED:
            counts[4] += 1
            continue
        cand[0] = cx
        cand[1] = cy
        cand[2] = cz
        cand[3] = cyaw
        unknown = status == Z_UNKNOWN
        collision = optimistic if unknown else strict
        h_best = step_apex(collision, x0, y0, res, P, swg[near], sup[near], foot, cand)
        if h_best < 0.0:
            counts[4 - int(h_best)] += 1
            continue
        if unknown:
            best = near
            c_best = cost[near] + edge_cost(P, clearance, x0, y0, res, swg[near, 2], cx, cy,
                                            cz)
        else:
            # Choose-parent among known stances (the grids hold no others), cheapest first.
            best, c_best, h_best = choose_parent(near, foot, cand, h_best, strict, x0, y0, res,
                                                 clearance, P, swg, sup, sup_foot, cost, alive,
                                                 sup_head, sup_next, geo, buf_index,
                                                 buf_value)
        new = add_vertex(best, cand, foot, c_best, h_best, swg, sup, sup_foot, parent,
                         first_child, next_sibling, cost, apex, alive, fails, mid, counts)
        if unknown:
            flags[new] = FLAG_UNKNOWN
            sup_cell[new] = -1
            mid_cell[new] = -1
            continue
        flags[new] = 0
        grid_insert(sup_head, sup_next, sup_cell, geo, new, cx, cy)
        grid_insert(mid_head, mid_next, mid_cell, geo, new, mid[new, 0], mid[new, 1])
        rewire(new, strict, x0, y0, res, clearance, P, swg, sup, mid, sup_foot, parent,
                first_child, next_sibling, cost, apex, alive, fails, sup_head, sup_next,
                sup_cell, mid_head, mid_next, mid_cell, geo, buf_index, buf_child, stack,
                counts)
    return n_iter
