"""Tree storage of the footstep planner: preallocated structure-of-arrays.

A vertex ``v = (f_swg, f_sup)`` is a stance (paper §3.2). Arrays, indexed by vertex:

* ``swg``, ``sup`` (N, 4): swing and support footsteps (x, y, z, yaw) [m, rad];
* ``sup_foot`` (N,) int8: foot of ``f_sup`` (0 left, 1 right); the identity id(v) of
  §3.2.2 is the other foot;
* ``mid`` (N, 5): stance midpoint, sagittal yaw and its cosine and sine, for mu;
* ``parent``, ``first_child``, ``next_sibling`` (N,) int32: the tree, children as a
  singly linked list (-1: none);
* ``cost`` (N,): c(v); ``apex`` (N,): apex h of the swing of the edge parent -> v;
* ``alive`` (N,) uint8: 0 once a subtree was removed (footnote 8); slots are not reused;
* ``fails`` (N,) int32: failed expansions of the vertex (``retire_after``,
  docs/planner.md); a retired vertex leaves the midpoint grid, so it is no longer selected;
* ``flags`` (N,) uint8: free bits for the sensor-based planner of §4.3 (frontier marks);
* two :mod:`~stairkit.planner.kernels.spatial` grids (supports and midpoints) and scratch buffers.

The same arrays can be kept across planner calls (tree reuse of §4.3): nothing in them
depends on the map except the apex and feasibility already checked.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import NamedTuple

import numpy as np

from stairkit.errors import PlannerError
from stairkit.planner.kernels.spatial import grid_insert

__all__ = ["TreeArrays", "TreeView", "allocate_tree", "grow_tree", "branch_to_root", "GRID_CELL"]

#: Side of the spatial-grid cells [m]: about the neighbourhood radius and a step length.
GRID_CELL = 0.2

_PER_VERTEX = ("swg", "sup", "mid", "sup_foot", "parent", "first_child", "next_sibling",
               "cost", "apex", "alive", "fails", "flags", "sup_next", "sup_cell", "mid_next",
               "mid_cell", "buf_index", "buf_value", "buf_child", "stack")


class TreeView(NamedTuple):
    """The arrays of a :class:`TreeArrays`, as the compiled kernels take them (same fields)."""

    swg: np.ndarray
    sup: np.ndarray
    mid: np.ndarray
    sup_foot: np.ndarray
    parent: np.ndarray
    first_child: np.ndarray
    next_sibling: np.ndarray
    cost: np.ndarray
    apex: np.ndarray
    alive: np.ndarray
    fails: np.ndarray
    flags: np.ndarray
    sup_head: np.ndarray
    sup_next: np.ndarray
    sup_cell: np.ndarray
    mid_head: np.ndarray
    mid_next: np.ndarray
    mid_cell: np.ndarray
    geo: np.ndarray
    buf_index: np.ndarray
    buf_value: np.ndarray
    buf_child: np.ndarray
    stack: np.ndarray
    counts: np.ndarray


@dataclass
class TreeArrays:
    """Mutable storage of the planner tree; ``n`` slots are used (dead ones included)."""

    swg: np.ndarray
    sup: np.ndarray
    mid: np.ndarray
    sup_foot: np.ndarray
    parent: np.ndarray
    first_child: np.ndarray
    next_sibling: np.ndarray
    cost: np.ndarray
    apex: np.ndarray
    alive: np.ndarray
    fails: np.ndarray
    flags: np.ndarray
    sup_head: np.ndarray
    sup_next: np.ndarray
    sup_cell: np.ndarray
    mid_head: np.ndarray
    mid_next: np.ndarray
    mid_cell: np.ndarray
    geo: np.ndarray
    buf_index: np.ndarray
    buf_value: np.ndarray
    buf_child: np.ndarray
    stack: np.ndarray
    #: counts: [0] used slots n, [1] alive vertices, [2] rewirings, [3] removed vertices,
    #: candidates rejected by [4] R1, [5] R2, [6] the body cylinder, [7] the swing engine,
    #: [8] the frontier level in the field guide (:mod:`~stairkit.planner.kernels.guide`;
    #: -1: not tracked).
    counts: np.ndarray

    def view(self) -> TreeView:
        """The current arrays as a :class:`TreeView` (valid until :func:`grow_tree`)."""
        return TreeView(*(getattr(self, name) for name in TreeView._fields))

    @property
    def capacity(self) -> int:
        """Number of allocated vertex slots."""
        return int(self.cost.shape[0])

    @property
    def n(self) -> int:
        """Number of used slots (alive or removed)."""
        return int(self.counts[0])

    @property
    def size(self) -> int:
        """Number of vertices in the tree."""
        return int(self.counts[1])


def _empty(capacity: int, n_cells: int) -> dict[str, np.ndarray]:
    return {
        "swg": np.zeros((capacity, 4)), "sup": np.zeros((capacity, 4)),
        "mid": np.zeros((capacity, 5)), "sup_foot": np.zeros(capacity, np.int8),
        "parent": np.full(capacity, -1, np.int32),
        "first_child": np.full(capacity, -1, np.int32),
        "next_sibling": np.full(capacity, -1, np.int32),
        "cost": np.zeros(capacity), "apex": np.zeros(capacity),
        "alive": np.zeros(capacity, np.uint8), "fails": np.zeros(capacity, np.int32),
        "flags": np.zeros(capacity, np.uint8),
        "sup_head": np.full(n_cells, -1, np.int32), "sup_next": np.full(capacity, -1, np.int32),
        "sup_cell": np.full(capacity, -1, np.int32),
        "mid_head": np.full(n_cells, -1, np.int32), "mid_next": np.full(capacity, -1, np.int32),
        "mid_cell": np.full(capacity, -1, np.int32),
        "buf_index": np.zeros(capacity, np.int32), "buf_value": np.zeros(capacity),
        "buf_child": np.zeros(capacity, np.int32), "stack": np.zeros(capacity, np.int32),
    }


def allocate_tree(root_swing: np.ndarray, root_support: np.ndarray, support_foot: int,
                  geo: np.ndarray, capacity: int = 4096) -> TreeArrays:
    """A tree holding only the root stance ``(f_swg^ini, f_sup^ini)``.

    Args:
        root_swing: Initial swing footstep (x, y, z, yaw).
        root_support: Initial support footstep (x, y, z, yaw).
        support_foot: Foot of the initial support (0 left, 1 right).
        geo: Spatial-grid geometry
            (:func:`~stairkit.planner.kernels.spatial.make_grid_geometry`).
        capacity: Initial number of vertex slots (grown on demand).
    """
    arrays = _empty(capacity, int(geo[3]) * int(geo[4]))
    tree = TreeArrays(geo=geo.copy(), counts=np.zeros(9, np.int64), **arrays)
    tree.counts[8] = -1
    tree.swg[0] = root_swing
    tree.sup[0] = root_support
    tree.sup_foot[0] = support_foot
    dyaw = (root_support[3] - root_swing[3] + np.pi) % (2 * np.pi) - np.pi
    yaw = root_swing[3] + 0.5 * dyaw
    tree.mid[0] = (0.5 * (root_swing[0] + root_support[0]),
                   0.5 * (root_swing[1] + root_support[1]), yaw, np.cos(yaw), np.sin(yaw))
    tree.alive[0] = 1
    grid_insert(tree.sup_head, tree.sup_next, tree.sup_cell, tree.geo, 0,
                root_support[0], root_support[1])
    grid_insert(tree.mid_head, tree.mid_next, tree.mid_cell, tree.geo, 0,
                tree.mid[0, 0], tree.mid[0, 1])
    tree.counts[0] = 1
    tree.counts[1] = 1
    return tree


def grow_tree(tree: TreeArrays, factor: int = 2) -> None:
    """Enlarge every per-vertex array in place (new slots empty), keeping the contents."""
    old = tree.capacity
    new = old * factor
    fresh = _empty(new, 0)
    for f in fields(tree):
        if f.name not in _PER_VERTEX:
            continue
        array = fresh[f.name]
        array[:old] = getattr(tree, f.name)
        setattr(tree, f.name, array)


def branch_to_root(parent: np.ndarray, v: int) -> list[int]:
    """Vertices from the root to ``v`` (inclusive), following ``parent``."""
    branch = [v]
    while parent[branch[-1]] != -1:
        branch.append(int(parent[branch[-1]]))
        if len(branch) > parent.shape[0]:
            raise PlannerError(f"vertex {v}: its parent links form a cycle")
    return branch[::-1]
