"""Compiled steps of the sensor-based planner (paper §4.3) over a tree's arrays.

* :func:`preorder`: the subtree rooted at ``v_root`` in pre-order, with depths
  (Initializing: the subtree becomes the new tree, compacted so that every parent
  precedes its children).
* :func:`update_vertices`: Updating. On the compacted tree a single forward sweep is a
  pre-order traversal: a vertex of depth at most ``kappa`` gets its swing footstep
  relocated to its parent's support and its z from the new map
  (:func:`~stairkit.planner.kernels.known_cells.footstep_height`), then R1-R3; a violating
  vertex dies with its descendants (they follow it in the sweep). Deeper vertices keep
  their footsteps; every cost is recomputed from the edge costs.
* :func:`rebuild_index`: child lists and the two spatial grids of the alive vertices;
  vertices whose support z is unspecified stay out of both grids, so they are never
  ``v_near``, never a choose-parent candidate and never rewired.

Expanding is the shared loop :func:`~stairkit.planner.kernels.expand.expand_tree` with
``online=True``.

``terrain.heights`` is the raw snapshot M_z^j (NaN unknown) for footstep heights. The swing
and body tests read known cells lowered by the swing tolerance (map noise) and unknown
cells as follows: for a stance whose z is known, ``terrain.strict`` (unknown cells stay
NaN, which the kernels count as obstacles: a stance that can be executed never swings or
stands over unseen ground); for a stance whose z is unspecified, ``terrain.optimistic``
(unknown cells free, ``-inf``: its footprint is partly unseen by definition). Vertices
with unspecified z carry :data:`~stairkit.planner.kernels.expand.FLAG_UNKNOWN` in ``flags``.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from stairkit.planner.kernels.costs import edge_cost
from stairkit.planner.kernels.expand import FLAG_UNKNOWN
from stairkit.planner.kernels.known_cells import Z_GAP, Z_UNKNOWN, Z_VIOLATED, footstep_height
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.requirements import body_clear
from stairkit.planner.kernels.spatial import grid_insert
from stairkit.planner.kernels.tree import TreeView
from stairkit.planner.kernels.tree_edit import attach, set_mid, step_apex

__all__ = ["preorder", "rebuild_index", "strict_first_steps", "update_vertices"]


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
def update_vertices(m: int, terrain: Terrain, params: SearchParams, kappa: int,
                    tree: TreeView, depth: np.ndarray) -> int:
    """Check the first ``m`` vertices (parents first) against the new map.

    Vertex 0 is the (relocated) root and is not modified. Returns the number removed.

    Args:
        m: Vertices to check (slots 0..m-1, in pre-order).
        terrain: The snapshot's arrays.
        params: Search numbers (``known_ratio``, ``height_tolerance`` of the on-line z).
        kappa: Depth bound of the updating traversal.
        tree: The compacted tree (only parent links, poses, costs, apexes and flags).
        depth: Depth of each vertex below the new root.
    """
    swg, sup, parent, alive, flags = tree.swg, tree.sup, tree.parent, tree.alive, tree.flags
    removed = 0
    tree.cost[0] = 0.0
    for v in range(1, m):
        p = parent[v]
        if alive[p] == 0 or (flags[p] & FLAG_UNKNOWN) != 0:
            alive[v] = 0
            removed += 1
            continue
        for d in range(4):
            swg[v, d] = sup[p, d]
        if depth[v] <= kappa:
            z, status = footstep_height(terrain.heights, terrain.x0, terrain.y0, terrain.res,
                                        sup[v, 0], sup[v, 1], sup[v, 3], params.half_length,
                                        params.half_width, params.known_ratio,
                                        params.height_tolerance, swg[v, 2])
            if status == Z_VIOLATED:
                alive[v] = 0
                removed += 1
                continue
            sup[v, 2] = z
            # Over a gap cell (planner.kernels.known_cells.Z_GAP) z is not known either.
            unknown = status == Z_UNKNOWN or status == Z_GAP
            collision = terrain.optimistic if unknown else terrain.strict
            h = step_apex(collision, terrain, params, swg[p], sup[p], tree.sup_foot[p], sup[v])
            if h < 0.0:
                alive[v] = 0
                removed += 1
                continue
            tree.apex[v] = h
            if unknown:
                flags[v] |= FLAG_UNKNOWN
            else:
                flags[v] &= ~FLAG_UNKNOWN
        tree.cost[v] = tree.cost[p] + edge_cost(params, terrain, swg[p, 2], sup[v, 0],
                                                sup[v, 1], sup[v, 2])
    return removed


@njit(cache=True)
def rebuild_index(m: int, tree: TreeView) -> int:
    """Child lists and grids of the first ``m`` slots; returns the alive count."""
    tree.sup_head[:] = -1
    tree.mid_head[:] = -1
    tree.first_child[:m] = -1
    tree.next_sibling[:m] = -1
    tree.sup_cell[:m] = -1
    tree.mid_cell[:m] = -1
    count = 0
    for v in range(m - 1, -1, -1):
        if tree.alive[v] == 0:
            continue
        count += 1
        set_mid(tree.mid, v, tree.swg, tree.sup)
        if v > 0:
            attach(tree, v, tree.parent[v])
        if (tree.flags[v] & FLAG_UNKNOWN) == 0:
            grid_insert(tree.sup_head, tree.sup_next, tree.sup_cell, tree.geo, v,
                        tree.sup[v, 0], tree.sup[v, 1])
            grid_insert(tree.mid_head, tree.mid_next, tree.mid_cell, tree.geo, v,
                        tree.mid[v, 0], tree.mid[v, 1])
    return count


@njit(cache=True, nogil=True)
def strict_first_steps(terrain: Terrain, params: SearchParams, tree: TreeView) -> int:
    """Remove the root's children of known z whose whole body volume meets an unknown cell.

    With ``params.volume_unknown_free`` the body volume beyond B reads unknown cells as
    free (:mod:`~stairkit.planner.kernels.online_body`); the step the robot walks next is
    a child of the root, and for it the whole volume reads ``terrain.strict`` (unknown
    cells obstacles), as without the rule: the walked stance never has unseen ground in
    its volume (measured: ``online_door``, a stance whose volume beyond B covered the
    unseen door broke R3 at landing). The removed subtrees stay in the grids; call this
    after the expansion, before the retrieval. Returns the number of vertices removed.
    """
    removed = 0
    child = tree.first_child[0]
    while child != -1:
        v = child
        child = tree.next_sibling[child]
        if tree.alive[v] == 0 or (tree.flags[v] & FLAG_UNKNOWN) != 0:
            continue
        a, b = tree.swg[v], tree.sup[v]
        if body_clear(terrain.strict, terrain.x0, terrain.y0, terrain.res, a[0], a[1], a[2],
                      a[3], b[0], b[1], b[2], b[3], params.z_b, params.r_b,
                      params.body_ahead, params.body_behind):
            continue
        tree.stack[0] = v
        top = 1
        while top > 0:
            top -= 1
            u = tree.stack[top]
            if tree.alive[u] != 0:
                tree.alive[u] = 0
                removed += 1
            c = tree.first_child[u]
            while c != -1:
                tree.stack[top] = c
                top += 1
                c = tree.next_sibling[c]
    return removed
