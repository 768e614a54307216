"""The RRT* expansion loop (paper §3.2.3, Procedure 1), one body for both planners.

One call runs up to ``n_iter`` iterations of: sample a point, nearest vertex by mu,
candidate footstep from the catalogue, R1-R3, choose parent, add vertex, rewire (with
swing regeneration of the children and removal of the subtrees whose swing fails,
footnote 8). It stops early, before touching anything, when the tree is full, so the
driver can grow the arrays and call again: results never depend on how a run is cut into
calls. Randomness comes from the :mod:`~stairkit.planner.kernels.rng` state only. The
sampling (goal bias, walkable cells) and the retirement of vertices that keep failing
follow the same :class:`~stairkit.planner.kernels.params.SearchParams` in both planners.

Off-line (``online=False``, §3.2) the candidate's z is the height under its centre and R1
is :func:`~stairkit.planner.kernels.requirements.r1_footstep_ok`. On-line (§4.3) z and R1
come from the known cells (:func:`~stairkit.planner.kernels.known_cells.footstep_height`),
a candidate violating R1 or covering a gap cell is slid, with ``params.adjust``, onto known
cells of one height (:func:`~stairkit.planner.kernels.adjust.adjust_known_footstep`);
one left over a gap cell (:data:`~stairkit.planner.kernels.known_cells.Z_GAP`) has its z
unspecified, and a candidate whose z is unspecified is tested against
``terrain.optimistic`` and added as a leaf under v_near, marked :data:`FLAG_UNKNOWN` and
kept out of both grids (never v_near, never a parent candidate, never rewired).

The mode is a constant of each compiled loop: :func:`expand_offline` and
:func:`expand_online` are the same body compiled twice, and numba drops the other mode's
branch, so the off-line planner never compiles the known-cell kernels (nor the on-line
planner the off-line R1 test and footstep adjustment). :func:`expand_tree` takes
the mode as an argument.

Neighbourhoods (docs/planner.md): in the default ``reach`` mode choose-parent examines
N(v_cand) of eq. (4), the vertices whose support lies within the R2 reach of f_sup^cand
and whose identity matches v_near's, and rewire examines N(v_new) likewise. In the
``relocation`` mode, choose-parent examines N(v_near) and rewire the children of the
vertices of N(v_new), with a small radius: the stances whose relocated swing footstep
moves by at most ``r_neigh``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numba import njit, typeof, types

from stairkit.planner.kernels.adjust import adjust_footstep, adjust_known_footstep, sole_may_fit
from stairkit.planner.kernels.costs import edge_cost
from stairkit.planner.kernels.guide import (
    GOAL_REACHED,
    descending_primitive,
    next_frontier,
    scan_frontier,
)
from stairkit.planner.kernels.jit import entry_kernel
from stairkit.planner.kernels.known_cells import (
    Z_GAP,
    Z_KNOWN,
    Z_UNKNOWN,
    Z_VIOLATED,
    footstep_height,
)
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.requirements import apply_primitive, r1_footstep_ok
from stairkit.planner.kernels.rng import random_unit
from stairkit.planner.kernels.sampling import sample_point
from stairkit.planner.kernels.spatial import grid_insert, nearest_by_mu
from stairkit.planner.kernels.tree import TreeView
from stairkit.planner.kernels.tree_edit import (
    add_vertex,
    choose_parent,
    count_failure,
    rewire,
    step_apex,
)

__all__ = ["FLAG_UNKNOWN", "NO_BRANCH", "compile_selection", "expand_offline", "expand_online",
           "expand_tree", "insert_branch"]

#: Bit of ``TreeArrays.flags``: the support footstep's z is unspecified (frontier stance).
FLAG_UNKNOWN = np.uint8(1)


@njit(inline="always")
def _insert_chain(chain: np.ndarray, terrain: Terrain, params: SearchParams, tree: TreeView,
                  cand: np.ndarray) -> int:
    """The body of :func:`insert_branch`, inlined into the off-line loop (``cand``: scratch)."""
    counts = tree.counts
    v = np.int64(0)  # not a literal 0: add_vertex would compile a second signature for it
    for i in range(chain.shape[0]):
        for d in range(4):
            cand[d] = chain[i, d]
        foot = tree.sup_foot[v]
        if not r1_footstep_ok(terrain.heights, terrain.x0, terrain.y0, terrain.res, cand[0],
                              cand[1], cand[2], cand[3], params.half_length,
                              params.half_width):
            return i
        h = step_apex(terrain.strict, terrain, params, tree.swg[v], tree.sup[v], foot, cand)
        if h < 0.0:
            return i
        c = tree.cost[v] + edge_cost(params, terrain, tree.swg[v, 2], cand[0], cand[1],
                                     cand[2])
        new = add_vertex(tree, v, cand, foot, c, h)
        tree.flags[new] = 0
        grid_insert(tree.sup_head, tree.sup_next, tree.sup_cell, tree.geo, new, cand[0],
                    cand[1])
        grid_insert(tree.mid_head, tree.mid_next, tree.mid_cell, tree.geo, new,
                    tree.mid[new, 0], tree.mid[new, 1])
        counts[8] = next_frontier(terrain.guide, counts[8], cand[0], cand[1], params.goal_x,
                                  params.goal_y, params.goal_r)
        rewire(new, terrain.strict, terrain, params, tree)
        v = new
    return chain.shape[0]


def _expansion_loop(online: bool) -> Any:
    """The expansion kernel of one mode (``online`` is a compile-time constant of it)."""
    offline = not online  # a constant of the compiled loop, as ``online``

    def expand_loop(n_iter: int, terrain: Terrain, params: SearchParams,
                    prim_right: np.ndarray, prim_left: np.ndarray, rng: np.ndarray,
                    tree: TreeView, chain: Any = None) -> int:
        """Run up to ``n_iter`` RRT* iterations; return how many ran (fewer only when full).

        Off-line, a non-empty ``chain`` is instead inserted as a branch below the root
        (:func:`insert_branch`, which returns how many footsteps were added): the same
        compiled kernel does both, so that the code of the tree edits they share is
        optimized and compiled once, not once in each of two kernels.

        Args:
            n_iter: Iterations to run.
            terrain: The map arrays.
            params: The search numbers.
            prim_right: Catalogue (dx, dy, dtheta) for a right support (n, 3).
            prim_left: Catalogue for a left support (n, 3).
            rng: Generator state (:func:`~stairkit.planner.kernels.rng.seed_state`).
            tree: The tree, edited in place; ``counts`` [4:8] count the rejections by R1,
                R2, the body cylinder and the swing; ``counts[8]`` is its frontier level in
                the field guide (:mod:`~stairkit.planner.kernels.guide`), lowered as
                vertices are added, ``GOAL_REACHED`` (guide off) while the tree holds a
                goal stance.
            chain: Off-line: footsteps (m, 4) to insert as a branch (:func:`insert_branch`;
                (0, 4): none, the expansion runs). On-line: omitted.
        """
        capacity = tree.cost.shape[0]
        sup, counts = tree.sup, tree.counts
        cand = np.empty(4)
        if offline:
            if chain.shape[0] > 0:
                return _insert_chain(chain, terrain, params, tree, cand)
        for it in range(n_iter):
            if counts[0] >= capacity:
                return it
            # Selecting a vertex for expansion.
            px, py, guided = sample_point(rng, params, terrain, counts[8])
            u_prim = random_unit(rng)
            near = nearest_by_mu(tree.mid_head, tree.mid_next, tree.geo, tree.mid, px, py,
                                 params.field_k_mu if guided else params.k_mu)
            if near < 0:  # every vertex retired or unknown
                return n_iter
            # Generating a candidate vertex (a field-guided sample descends the guide field).
            foot = tree.sup_foot[near]
            prims = prim_right if foot == 1 else prim_left
            if guided:
                k = descending_primitive(terrain.guide, prims, sup[near, 0], sup[near, 1],
                                         sup[near, 3], u_prim)
            else:
                k = min(int(u_prim * prims.shape[0]), prims.shape[0] - 1)
            cx, cy, cz, cyaw = apply_primitive(terrain.heights, terrain.x0, terrain.y0, terrain.res,
                                               sup[near, 0], sup[near, 1], sup[near, 3],
                                               prims[k, 0], prims[k, 1], prims[k, 2])
            unknown = False
            if online:
                cz, status = footstep_height(terrain.heights, terrain.x0, terrain.y0, terrain.res,
                                             cx, cy, cyaw, params.half_length, params.half_width,
                                             params.known_ratio, params.height_tolerance,
                                             sup[near, 2])
                if (status == Z_VIOLATED or status == Z_GAP) and params.adjust.shape[0] > 0:
                    # Slide the candidate onto known cells of one height, within R2.
                    found, ax, ay, az, ayaw = adjust_known_footstep(
                        terrain.heights, terrain.x0, terrain.y0, terrain.res, params.adjust,
                        params.half_length, params.half_width, params.known_ratio,
                        params.height_tolerance, params.r2, foot, sup[near], cx, cy, cyaw)
                    if found:
                        cx, cy, cz, cyaw, status = ax, ay, az, ayaw, Z_KNOWN
                feasible = status != Z_VIOLATED
                # Over a gap cell (not slid off it) the footstep's z is not known: a
                # frontier child, so that the robot goes closer and looks.
                unknown = status == Z_UNKNOWN or status == Z_GAP
            else:
                feasible = (sole_may_fit(terrain.footable, terrain.heights, terrain.x0, terrain.y0,
                                         terrain.res, cx, cy, cz, cyaw, params.half_length,
                                         params.half_width)
                            and r1_footstep_ok(terrain.heights, terrain.x0, terrain.y0,
                                               terrain.res, cx, cy, cz, cyaw, params.half_length,
                                               params.half_width))
                if not feasible and params.adjust.shape[0] > 0:
                    feasible, cx, cy, cz, cyaw = adjust_footstep(
                        terrain.heights, terrain.footable, terrain.x0, terrain.y0, terrain.res,
                        params.adjust,
                        params.half_length, params.half_width, params.r2, foot, sup[near], cx, cy,
                        cyaw)
            if not feasible:
                counts[4] += 1
                count_failure(tree, near, params.retire_after)
                continue
            cand[0] = cx
            cand[1] = cy
            cand[2] = cz
            cand[3] = cyaw
            collision = terrain.optimistic if unknown else terrain.strict
            h_best = step_apex(collision, terrain, params, tree.swg[near], sup[near], foot, cand)
            if h_best < 0.0:
                counts[4 - int(h_best)] += 1
                count_failure(tree, near, params.retire_after)
                continue
            if unknown:
                best = near
                c_best = tree.cost[near] + edge_cost(params, terrain, tree.swg[near, 2], cx, cy, cz)
            else:
                # Choosing a parent, cheapest first, among N(v_cand) (reach) or N(v_near).
                best, c_best, h_best = choose_parent(near, foot, cand, h_best, collision, terrain,
                                                     params, tree)
            # Adding v_new = (f_sup^min, f_sup^cand) as a child of v_min.
            new = add_vertex(tree, best, cand, foot, c_best, h_best)
            if unknown:
                tree.flags[new] = FLAG_UNKNOWN
                tree.sup_cell[new] = -1
                tree.mid_cell[new] = -1
                continue
            tree.flags[new] = 0
            grid_insert(tree.sup_head, tree.sup_next, tree.sup_cell, tree.geo, new, cx, cy)
            grid_insert(tree.mid_head, tree.mid_next, tree.mid_cell, tree.geo, new,
                        tree.mid[new, 0], tree.mid[new, 1])
            counts[8] = next_frontier(terrain.guide, counts[8], cx, cy, params.goal_x,
                                      params.goal_y, params.goal_r)
            removed = counts[3]
            rewire(new, collision, terrain, params, tree)
            if counts[8] == GOAL_REACHED and counts[3] != removed:
                # The rewiring removed subtrees (footnote 8): steer again if no plan is left.
                counts[8] = scan_frontier(terrain.guide, sup, tree.alive, counts[0],
                                          params.goal_x, params.goal_y, params.goal_r)
        return n_iter

    # Its own name, so that the two modes are cached in two files.
    expand_loop.__qualname__ = expand_loop.__name__ = (
        "expand_online" if online else "expand_offline")
    return entry_kernel(expand_loop)


#: The loop of the off-line planner (§3.2): z is the height under the candidate's centre.
expand_offline = _expansion_loop(False)
#: The loop of the on-line planner (§4.3): z and R1 from the known cells.
expand_online = _expansion_loop(True)


@entry_kernel
def expand_tree(n_iter: int, terrain: Terrain, params: SearchParams, prim_right: np.ndarray,
                prim_left: np.ndarray, rng: np.ndarray, tree: TreeView, online: bool) -> int:
    """:func:`expand_offline` or (``online``) :func:`expand_online`, same arguments.

    Compiles both loops: the planners call theirs directly.
    """
    if online:
        return expand_online(n_iter, terrain, params, prim_right, prim_left, rng, tree)
    return expand_offline(n_iter, terrain, params, prim_right, prim_left, rng, tree,
                          np.empty((0, 4)))


#: "No branch to insert": the ``chain`` of an off-line expansion (:func:`expand_offline`).
NO_BRANCH = np.empty((0, 4))
#: Catalogue and generator state an insertion passes (unused; the loop's argument types).
_NO_PRIMS = np.empty((0, 3))
_NO_RNG = np.zeros(1, np.uint64)


def insert_branch(chain: np.ndarray, terrain: Terrain, params: SearchParams,
                  tree: TreeView) -> int:
    """Add the footsteps ``chain`` (m, 4) as a branch below the root, each step tested.

    Footstep i is the next support of the stance reached by footsteps 0..i-1 (the first
    one after the root's support). Each step goes through the off-line loop's tests and
    edits: R1 of the footstep (:func:`~stairkit.planner.kernels.requirements.
    r1_footstep_ok`), R2, the body cylinder and the swing from the stance
    (:func:`~stairkit.planner.kernels.tree_edit.step_apex`), then
    :func:`~stairkit.planner.kernels.tree_edit.add_vertex` below the previous vertex, the
    two spatial grids, the frontier level and
    :func:`~stairkit.planner.kernels.tree_edit.rewire`. The tree must have room for
    ``m`` more vertices. It runs in :func:`expand_offline`'s compiled kernel (no kernel of
    its own: the tree edits are compiled once for both).

    Args:
        chain: Footsteps (m, 4) float64, C-contiguous (x, y, z, yaw).
        terrain: The map arrays.
        params: The search numbers.
        tree: The tree, edited in place.

    Returns:
        How many footsteps were added (fewer than ``m``: footstep ``i`` failed a test, and
        the branch stops there).
    """
    if chain.shape[0] == 0:
        return 0
    return int(expand_offline(0, terrain, params, _NO_PRIMS, _NO_PRIMS, _NO_RNG, tree, chain))


def compile_selection(terrain: Terrain, params: SearchParams, prims: np.ndarray,
                      rng: np.ndarray, tree: TreeView) -> None:
    """Compile the loop's vertex-selection kernels for the argument types it passes them.

    Sampling p_rand, the nearest vertex by mu and the field-guided primitive call none of
    the tree edits, and the off-line loop's compile reaches them last: a process warming
    another group compiles them (no call: each kernel's ``compile`` on the loop's types),
    and the tree's process, compiling the loop at the same time, loads them from the
    cache instead of compiling them (``tests/cli/test_prewarm.py`` checks that the loop
    then adds no signature of its own).

    Args:
        terrain: A terrain of the loop's types (its arrays' dtypes and layouts).
        params: Search numbers of the loop's types.
        prims: A catalogue (n, 3) float64.
        rng: A generator state (:func:`~stairkit.planner.kernels.rng.seed_state`).
        tree: A tree view.
    """
    f8, i8 = types.float64, types.int64
    sample_point.inner.compile((typeof(rng), typeof(params), typeof(terrain), i8))
    nearest_by_mu.inner.compile((typeof(tree.mid_head), typeof(tree.mid_next),
                                 typeof(tree.geo), typeof(tree.mid), f8, f8, f8))
    descending_primitive.inner.compile((typeof(terrain.guide), typeof(prims), f8, f8, f8, f8))
