"""Compiled steps of the branch refinement (:mod:`~stairkit.planner.online.refine`).

* :func:`search_branch`: a bounded best-first search over the catalogue from the root
  stance, on *known* stances only, to a stance that reaches the subgoal: a support in the
  goal disc (``goal`` mode) or a stance from which the subgoal vertex's support is one
  feasible step (``vertex`` mode). Each footstep gets its z and R1 from the known cells
  (:func:`~stairkit.planner.kernels.known_cells.footstep_height`, slid with
  ``params.adjust`` as the expansion does) and must have a known z; R2, the body volume
  and the swing are :func:`~stairkit.planner.kernels.tree_edit.step_apex` on
  ``terrain.strict`` (unknown cells are obstacles), the tests of a known vertex in the
  on-line RRT* loop (:mod:`~stairkit.planner.kernels.expand`). R2 is tested when a
  footstep is generated, the body and swing tests when it is popped (lazily: most
  generated footsteps are never popped).
* :func:`insert_branch_online`: the found footsteps as a branch below the root, each step
  tested again, added with :func:`~stairkit.planner.kernels.tree_edit.add_vertex`, put in
  both spatial grids and rewired (:func:`~stairkit.planner.kernels.tree_edit.rewire`,
  ``terrain.strict``) as the on-line loop adds a known vertex: the subgoal vertex and the
  vertices around the branch are hung under it where that is cheaper, so the tree stays an
  RRT* tree for the next invocation.

States are told apart by the support footstep only (its foot, x and y to
:data:`POSITION_BIN`, yaw to :data:`YAW_BINS` bins): the swing footstep changes only the
swing test. The priority is g + ``epsilon`` * h with h the distance left along the
tree's own branch to v* (to its nearest point, then along it) over ``forward`` (the
catalogue's longest forward offset): an estimate of the steps left, not a bound. A
footstep is not pushed when g plus the admissible bound (the straight-line distance over
the longest step) reaches ``bound``: it cannot give a shorter branch.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from stairkit.planner.kernels.adjust import adjust_known_footstep
from stairkit.planner.kernels.costs import edge_cost
from stairkit.planner.kernels.known_cells import Z_GAP, Z_KNOWN, Z_VIOLATED, footstep_height
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.requirements import apply_primitive, r2_stance_ok
from stairkit.planner.kernels.spatial import grid_insert
from stairkit.planner.kernels.tree import TreeView
from stairkit.planner.kernels.tree_edit import add_vertex, rewire, step_apex

__all__ = ["MODE_GOAL", "MODE_VERTEX", "POSITION_BIN", "YAW_BINS", "insert_branch_online",
           "search_branch"]

#: Target of :func:`search_branch`: a support in the goal disc.
MODE_GOAL = 0
#: Target of :func:`search_branch`: a stance the subgoal vertex is one step from.
MODE_VERTEX = 1
#: Side of the position bins telling states apart [m].
POSITION_BIN = 0.02
#: Yaw bins telling states apart (over 2 pi).
YAW_BINS = 64


@njit(cache=True)
def _key(foot: int, x: float, y: float, yaw: float) -> int:
    """The state key of a support footstep (foot, position bins, yaw bin)."""
    ix = int(math.floor(x / POSITION_BIN + 0.5)) + (1 << 20)
    iy = int(math.floor(y / POSITION_BIN + 0.5)) + (1 << 20)
    iyaw = int(math.floor((yaw + math.pi) / (2.0 * math.pi) * YAW_BINS + 0.5)) % YAW_BINS
    return ((ix * (1 << 21) + iy) * YAW_BINS + iyaw) * 2 + foot


@njit(cache=True)
def _before(heap_f: np.ndarray, heap_v: np.ndarray, a: int, b: int) -> bool:
    """Whether heap entry ``a`` comes before ``b`` (lower f, then the older footstep)."""
    return heap_f[a] < heap_f[b] or (heap_f[a] == heap_f[b] and heap_v[a] < heap_v[b])


@njit(cache=True)
def _push(heap_f: np.ndarray, heap_v: np.ndarray, size: int, f: float, v: int) -> int:
    """Push (f, v) on the binary min-heap; returns its new size."""
    i = size
    heap_f[i] = f
    heap_v[i] = v
    while i > 0:
        up = (i - 1) // 2
        if _before(heap_f, heap_v, up, i):
            break
        heap_f[up], heap_f[i] = heap_f[i], heap_f[up]
        heap_v[up], heap_v[i] = heap_v[i], heap_v[up]
        i = up
    return size + 1


@njit(cache=True)
def _pop(heap_f: np.ndarray, heap_v: np.ndarray, size: int) -> int:
    """Remove the heap's top (read it first from ``heap_v[0]``); returns the new size."""
    size -= 1
    heap_f[0] = heap_f[size]
    heap_v[0] = heap_v[size]
    i = 0
    while True:
        a, b, m = 2 * i + 1, 2 * i + 2, i
        if a < size and _before(heap_f, heap_v, a, m):
            m = a
        if b < size and _before(heap_f, heap_v, b, m):
            m = b
        if m == i:
            return size
        heap_f[m], heap_f[i] = heap_f[i], heap_f[m]
        heap_v[m], heap_v[i] = heap_v[i], heap_v[m]
        i = m


@njit(cache=True)
def _guide_distance(guide: np.ndarray, x: float, y: float) -> float:
    """Distance [m] from (x, y) to v* along the tree's branch (``guide``).

    To the branch's nearest point, then the branch's length left from it: the search's
    estimate, not a bound (it follows the branch round walls and corners where the
    straight line does not).
    """
    best, left = math.inf, 0.0
    for i in range(guide.shape[0]):
        d = math.hypot(x - guide[i, 0], y - guide[i, 1])
        if d < best:
            best, left = d, guide[i, 2]
    return best + left


@njit(cache=True, nogil=True)
def search_branch(terrain: Terrain, params: SearchParams, prim_right: np.ndarray,
                  prim_left: np.ndarray, root_swg: np.ndarray, root_sup: np.ndarray,
                  root_foot: int, mode: int, target: np.ndarray, target_foot: int,
                  radius: float, bound: float, max_expansions: int, epsilon: float,
                  forward: float, longest: float, guide: np.ndarray,
                  out: np.ndarray) -> tuple[int, int]:
    """Search footsteps from the root stance to the target; the fewest-cost found first.

    Args:
        terrain: The invocation's maps.
        params: The on-line search numbers.
        prim_right: Catalogue (dx, dy, dtheta) for a right support (n, 3).
        prim_left: Catalogue for a left support (n, 3).
        root_swg: The root's swing footstep (x, y, z, yaw).
        root_sup: The root's support footstep.
        root_foot: The root's support foot (0 left, 1 right).
        mode: :data:`MODE_GOAL` or :data:`MODE_VERTEX`.
        target: ``goal``: the goal disc's centre (x, y, ., .); ``vertex``: the subgoal
            vertex's support footstep (x, y, z, yaw).
        target_foot: ``vertex``: the subgoal vertex's support foot (the found stance's is
            the other one); unused in ``goal`` mode.
        radius: ``goal``: the goal disc's radius [m]; unused in ``vertex`` mode.
        bound: Cost to beat: a branch costing as much (the subgoal's step included) or
            more is not searched.
        max_expansions: Footsteps popped and tested at most.
        epsilon: Weight of h in the priority.
        forward: The catalogue's longest forward offset [m] (h's step).
        longest: The catalogue's longest step [m] (the admissible bound's step).
        guide: (k, 3) float64: the tree's branch to v* as points (x, y) [m] with the
            length of the branch left from each to v* [m] (:func:`_guide_distance`).
        out: (m, 4) float64 scratch for the found footsteps (m: at least the bound's steps).

    Returns:
        (footsteps written to ``out``, 0: none found; footsteps popped and tested).
    """
    n_prim = prim_right.shape[0]
    cap = max_expansions * n_prim + 1
    sup = np.empty((cap, 4))
    foot_of = np.empty(cap, np.int64)
    parent = np.empty(cap, np.int64)
    g = np.empty(cap)
    heap_f = np.empty(cap)
    heap_v = np.empty(cap, np.int64)
    closed = {0: 0}  # numba: a typed dict of int64 keys and values
    closed.clear()
    for d in range(4):
        sup[0, d] = root_sup[d]
    foot_of[0], parent[0], g[0] = root_foot, -1, 0.0
    n, size = 1, _push(heap_f, heap_v, 0, 0.0, 0)
    lift = np.empty(4)
    cand = np.empty(4)
    tx, ty = target[0], target[1]
    w = params.w_steps
    popped = 0
    while size > 0 and popped < max_expansions:
        v = heap_v[0]
        size = _pop(heap_f, heap_v, size)
        key = _key(foot_of[v], sup[v, 0], sup[v, 1], sup[v, 3])
        if key in closed:
            continue
        if v > 0:
            p = parent[v]
            for d in range(4):
                lift[d] = root_swg[d] if p == 0 else sup[parent[p], d]
            popped += 1
            if step_apex(terrain.strict, terrain, params, lift, sup[p], foot_of[p],
                         sup[v]) < 0.0:
                continue
        closed[key] = v
        # The target: in the goal disc, or the subgoal one feasible step away.
        done = False
        if mode == MODE_GOAL:
            done = v > 0 and math.hypot(sup[v, 0] - tx, sup[v, 1] - ty) <= radius
        elif foot_of[v] != target_foot and g[v] + w < bound:
            if math.hypot(sup[v, 0] - tx, sup[v, 1] - ty) <= longest + 1e-9:
                for d in range(4):
                    lift[d] = root_swg[d] if v == 0 else sup[parent[v], d]
                done = v > 0 and step_apex(terrain.strict, terrain, params, lift, sup[v],
                                           foot_of[v], target) >= 0.0
        if done:
            m = 0
            u = v
            while u > 0:
                m += 1
                u = parent[u]
            u = v
            for i in range(m - 1, -1, -1):
                for d in range(4):
                    out[i, d] = sup[u, d]
                u = parent[u]
            return m, popped
        if n + n_prim > cap:
            continue
        foot = foot_of[v]
        prims = prim_right if foot == 1 else prim_left
        for k in range(n_prim):
            cx, cy, cz, cyaw = apply_primitive(terrain.heights, terrain.x0, terrain.y0,
                                               terrain.res, sup[v, 0], sup[v, 1], sup[v, 3],
                                               prims[k, 0], prims[k, 1], prims[k, 2])
            if _key(1 - foot, cx, cy, cyaw) in closed:  # before the known-cell tests
                continue
            cz, status = footstep_height(terrain.heights, terrain.x0, terrain.y0, terrain.res,
                                         cx, cy, cyaw, params.half_length, params.half_width,
                                         params.known_ratio, params.height_tolerance, sup[v, 2])
            if (status == Z_VIOLATED or status == Z_GAP) and params.adjust.shape[0] > 0:
                found, ax, ay, az, ayaw = adjust_known_footstep(
                    terrain.heights, terrain.x0, terrain.y0, terrain.res, params.adjust,
                    params.half_length, params.half_width, params.known_ratio,
                    params.height_tolerance, params.r2, foot, sup[v], cx, cy, cyaw)
                if found:
                    cx, cy, cz, cyaw, status = ax, ay, az, ayaw, Z_KNOWN
            if status != Z_KNOWN:
                continue
            if _key(1 - foot, cx, cy, cyaw) in closed:
                continue
            if not r2_stance_ok(foot, sup[v, 0], sup[v, 1], sup[v, 2], sup[v, 3], cx, cy, cz,
                                cyaw, params.r2):
                continue
            c = g[v] + edge_cost(params, terrain, root_swg[2] if v == 0 else sup[parent[v], 2],
                                 cx, cy, cz)
            reach = radius if mode == MODE_GOAL else longest
            last = 0.0 if mode == MODE_GOAL else w
            left = max(math.hypot(cx - tx, cy - ty) - reach, 0.0)
            if c + last + w * left / longest >= bound:
                continue
            left = max(_guide_distance(guide, cx, cy) - reach, 0.0)
            cand[0], cand[1], cand[2], cand[3] = cx, cy, cz, cyaw
            for d in range(4):
                sup[n, d] = cand[d]
            foot_of[n], parent[n], g[n] = 1 - foot, v, c
            size = _push(heap_f, heap_v, size, c + epsilon * w * left / forward, n)
            n += 1
    return 0, popped


@njit(cache=True, nogil=True)
def insert_branch_online(chain: np.ndarray, m: int, terrain: Terrain, params: SearchParams,
                         tree: TreeView) -> int:
    """Add ``chain[:m]`` as a branch below the root as the on-line loop adds known vertices.

    Footstep i is the next support after footsteps 0..i-1 (the first after the root's
    support). Each must have a known z satisfying R1 on the known cells at its own x, y,
    yaw (the z is read again) and pass R2, the body volume and the swing on
    ``terrain.strict`` from its stance; it is then added, put in both grids and rewired.
    The tree must have room for ``m`` more vertices.

    Returns:
        The last vertex added (0: none; the branch stops at the first footstep failing).
    """
    v = np.int64(0)
    cand = np.empty(4)
    for i in range(m):
        for d in range(4):
            cand[d] = chain[i, d]
        foot = tree.sup_foot[v]
        z, status = footstep_height(terrain.heights, terrain.x0, terrain.y0, terrain.res,
                                    cand[0], cand[1], cand[3], params.half_length,
                                    params.half_width, params.known_ratio,
                                    params.height_tolerance, tree.sup[v, 2])
        if status != Z_KNOWN:
            return int(v)
        cand[2] = z
        h = step_apex(terrain.strict, terrain, params, tree.swg[v], tree.sup[v], foot, cand)
        if h < 0.0:
            return int(v)
        c = tree.cost[v] + edge_cost(params, terrain, tree.swg[v, 2], cand[0], cand[1], z)
        new = add_vertex(tree, v, cand, foot, c, h)
        tree.flags[new] = 0
        grid_insert(tree.sup_head, tree.sup_next, tree.sup_cell, tree.geo, new, cand[0],
                    cand[1])
        grid_insert(tree.mid_head, tree.mid_next, tree.mid_cell, tree.geo, new,
                    tree.mid[new, 0], tree.mid[new, 1])
        rewire(new, terrain.strict, terrain, params, tree)
        v = new
    return int(v)
