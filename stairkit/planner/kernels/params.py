"""Named structures the compiled kernels read: the numbers of a search and the terrain.

Both are :class:`typing.NamedTuple` s, which numba passes to ``@njit`` kernels as typed
tuples (fields read by name, no indexed vector). :func:`~stairkit.planner.problem.
build_problem` fills a :class:`SearchParams` once per problem from the robot's and the
world's planner block; the on-line planner of §4.3 replaces its ``known_ratio`` and
``height_tolerance``. A :class:`Terrain` is built per call from the map arrays.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from stairkit.planner.kernels.adjust import NO_OFFSETS
from stairkit.planner.kernels.guide import NO_GUIDE, FieldGuide

__all__ = ["SearchParams", "Terrain", "offline_terrain", "NO_CELLS"]

#: No footable-cell map (a (0, 0) bool array).
NO_CELLS = np.zeros((0, 0), dtype=np.bool_)


class SearchParams(NamedTuple):
    """Every number of one footstep search (units: m, rad).

    Attributes:
        half_length: Half length of the enlarged footprint of R1 [m].
        half_width: Half width of the enlarged footprint of R1 [m].
        h_min: Lowest swing apex above the higher foot [m].
        h_max: Highest swing apex [m].
        dh: Apex increment of the swing engine [m].
        swing_samples: Points per swing in the collision test.
        r2: R2 bounds (dx-, dx+, dy-, dy+, dz-, dz+, dtheta-, dtheta+, ell) (9,).
        z_b: Height of the body cylinder's base above the support [m].
        r_b: Radius of the body cylinder [m].
        body_ahead: Length of R3's body volume axis ahead of the stance midpoint, along
            the stance heading [m] (0 with ``body_behind`` 0: the paper's cylinder;
            :mod:`~stairkit.planner.kernels.body_volume`).
        body_behind: Length of that axis behind the midpoint [m].
        k_mu: Heading weight of mu [m/rad].
        k_gamma: Yaw weight of gamma, eq. (4) [m/rad].
        r_neigh: Neighbourhood radius of choose-parent and rewire [m].
        reach: True: ``reach`` neighbourhoods; False: ``relocation`` (docs/planner.md).
        w_steps: Weight of l1, eq. (5).
        w_height: Weight of l2, eq. (6).
        w_clearance: Weight of l3, eq. (7).
        goal_x: Goal disc centre x [m].
        goal_y: Goal disc centre y [m].
        goal_r: Goal disc radius [m].
        xmin: Map extent, lowest x [m].
        ymin: Map extent, lowest y [m].
        xmax: Map extent, highest x [m].
        ymax: Map extent, highest y [m].
        goal_bias: Probability of sampling p_rand in the goal disc.
        retire_after: Failed expansions that retire a vertex from selection (0: never).
        known_ratio: On-line n-bar: a footstep's z is known above this share of known
            cells (0 off-line, where every cell is known).
        height_tolerance: On-line z-bar: R1 tolerance on known heights [m].
        field_bias: Probability of drawing p_rand just beyond the tree's frontier in the
            distance field (:mod:`~stairkit.planner.kernels.guide`; used only with a
            ``Terrain.guide``).
        field_spread: Mean number of extra levels of that draw.
        field_k_mu: Heading weight of mu selecting v_near for that draw [m/rad].
        adjust: (m, 3) sole-frame displacements tried on an off-line candidate that fails
            R1 (:mod:`~stairkit.planner.kernels.adjust`); (0, 3): none.
        keep_subtrees: True: a rewire whose relocation would fail a child's swing is not
            made, instead of removing that child's subtree (footnote 8; False: the paper).
        volume_unknown_free: True (the on-line planner): R3's body volume beyond the
            cylinder B reads ``Terrain.optimistic`` (unknown cells free), B the step's own
            collision map (:mod:`~stairkit.planner.kernels.online_body`); False: the whole
            volume reads the collision map.
    """

    half_length: float
    half_width: float
    h_min: float
    h_max: float
    dh: float
    swing_samples: int
    r2: np.ndarray
    z_b: float
    r_b: float
    body_ahead: float
    body_behind: float
    k_mu: float
    k_gamma: float
    r_neigh: float
    reach: bool
    w_steps: float
    w_height: float
    w_clearance: float
    goal_x: float
    goal_y: float
    goal_r: float
    xmin: float
    ymin: float
    xmax: float
    ymax: float
    goal_bias: float
    retire_after: float
    known_ratio: float
    height_tolerance: float
    field_bias: float = 0.0
    field_spread: float = 0.0
    field_k_mu: float = 0.0
    adjust: np.ndarray = NO_OFFSETS
    keep_subtrees: bool = False
    volume_unknown_free: bool = False


class Terrain(NamedTuple):
    """The map arrays of a search, on one grid.

    Attributes:
        heights: Elevation map (ny, nx) float32 [m] the footstep heights are read from.
        strict: Heights the swing and body tests of a stance with a known z read [m].
        optimistic: Heights those tests read for a stance whose z is unspecified (on-line
            frontier stances; off-line the same array as ``strict``) [m].
        clearance: Clearance map (ny, nx) float32 [m] for l3.
        cells: Flat indices of the cells p_rand is drawn from (empty: the map extent).
        x0: Grid corner x [m].
        y0: Grid corner y [m].
        res: Cell side [m].
        guide: Levels of the distance field for field-guided sampling (default: none).
        footable: (ny, nx) bool: cells a footstep satisfying R1 can be centred in, the
            quick rejection of footstep adjustment ((0, 0): none).
    """

    heights: np.ndarray
    strict: np.ndarray
    optimistic: np.ndarray
    clearance: np.ndarray
    cells: np.ndarray
    x0: float
    y0: float
    res: float
    guide: FieldGuide = NO_GUIDE
    footable: np.ndarray = NO_CELLS


def offline_terrain(heights: np.ndarray, clearance: np.ndarray, cells: np.ndarray,
                    origin: tuple[float, float], res: float,
                    guide: FieldGuide = NO_GUIDE, footable: np.ndarray = NO_CELLS) -> Terrain:
    """The terrain of an off-line search: every test reads the one known map."""
    return Terrain(heights, heights, heights, clearance, cells, float(origin[0]),
                   float(origin[1]), float(res), guide, footable)
