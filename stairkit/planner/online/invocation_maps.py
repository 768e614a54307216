"""The map arrays of one on-line invocation, from the snapshot M_z^j (paper §4.3).

One function, :func:`invocation_maps`, turns a snapshot and the stance the robot will
stand on into the :class:`~stairkit.planner.kernels.params.Terrain` the on-line kernels
read, in the order each rule needs the previous one:

1. unseen cells under the two soles stood on at their height
   (:mod:`~stairkit.planner.online.stance_ground`);
2. the footstep rule's map (z and R1): unseen cells behind a step down at the lower
   surface beside them (:mod:`~stairkit.planner.online.shadow`; reach: the enlarged
   footprint's diagonal, the largest drop: R2's Delta_z bound), and the unseen last cell
   before such a shadow at the surface beside it (:mod:`~stairkit.planner.online.nosing`);
3. the swing and body tests' strict and optimistic maps
   (:mod:`~stairkit.planner.online.swing_maps`);
4. R1's support: unknown cells between known surfaces of different heights
   (:mod:`~stairkit.planner.online.gaps`) and edge cells
   (:mod:`~stairkit.planner.online.edges`) do not support a known z.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from stairkit.planner.kernels.params import Terrain
from stairkit.planner.online.edges import tread_depth, with_edges
from stairkit.planner.online.gaps import with_gaps
from stairkit.planner.online.nosing import with_nosings
from stairkit.planner.online.shadow import with_deep_drops, with_drops
from stairkit.planner.online.stance_ground import stance_ground
from stairkit.planner.online.swing_maps import swing_maps
from stairkit.planner.online.types import OnlineParams, Stance
from stairkit.planner.problem import PlanningProblem

__all__ = ["InvocationMaps", "invocation_maps"]


class InvocationMaps(NamedTuple):
    """What :func:`invocation_maps` returns.

    Attributes:
        terrain: The kernels' maps (support, strict, optimistic, clearance, cells).
        footsteps: (ny, nx) the footstep rule's map (drop and nosing cells filled; NaN
            unknown) [m].
    """

    terrain: Terrain
    footsteps: np.ndarray


def invocation_maps(problem: PlanningProblem, online: OnlineParams, snapshot: Any,
                    stance: Stance, clearance: np.ndarray, footprint_reach: float,
                    body_margin: float, walkable: bool) -> InvocationMaps:
    """The maps of one invocation on the snapshot ``snapshot`` from ``stance``.

    Args:
        problem: The on-line planner's problem (grid, robot numbers).
        online: The on-line parameters (z-bar, swing tolerance, edge cells).
        snapshot: Map snapshot (``heights``; optional ``ceiling`` and ``faces``) [m].
        stance: The stance the robot reaches at the end of the step in progress.
        clearance: (ny, nx) clearance map for l3 [m].
        footprint_reach: The enlarged footprint's diagonal [m].
        body_margin: Growth of known obstacles for the body test [m].
        walkable: Draw p_rand over the cells that are not known holes.
    """
    p = problem
    origin, margin = np.asarray(p.origin, dtype=np.float64), float(p.params.footprint_margin)
    raw = np.ascontiguousarray(snapshot.heights, dtype=np.float32)
    lifted, heights = stance_ground(raw, origin, p.resolution, (stance.swing, stance.support),
                                    p.foot_size, margin)
    ceiling = getattr(snapshot, "ceiling", None)
    tol, edges = float(online.height_tolerance), int(online.edge_cells)
    # Drop cells: an unseen cell whose ceiling is below a known surface by more than the
    # map's noise (swing_tolerance), read at the lower surface (planner.online.shadow).
    footsteps = with_drops(heights, ceiling, float(online.swing_tolerance),
                           float(p.params.clearance_threshold), footprint_reach, p.resolution)
    # Nosing cells: an unseen cell before such a shadow whose ceiling is at the known
    # surface beside it, read at that surface (planner.online.nosing).
    footsteps = with_nosings(heights, footsteps, ceiling, float(online.swing_tolerance), tol)
    strict, optimistic = swing_maps(lifted, getattr(snapshot, "faces", None), ceiling,
                                    float(online.swing_tolerance), body_margin, p.resolution,
                                    footsteps, tol, 1 + edges)
    support = with_edges(with_gaps(footsteps, tol, footprint_reach, p.resolution),
                         footsteps, tol, edges, tread_depth(p.search, p.resolution, edges))
    # Deep drop cells: drop cells no lower surface explains, their ceiling more than z-bar
    # under the edge (a pit's side), are gap cells (planner.online.shadow).
    support = with_deep_drops(support, footsteps, ceiling, tol,
                              float(p.params.clearance_threshold), footprint_reach,
                              p.resolution)
    cells = (np.flatnonzero(~np.isneginf(heights).reshape(-1)).astype(np.int64)
             if walkable else np.zeros(0, np.int64))
    terrain = Terrain(support, strict, optimistic, clearance, cells, float(origin[0]),
                      float(origin[1]), p.resolution)
    return InvocationMaps(terrain, footsteps)
