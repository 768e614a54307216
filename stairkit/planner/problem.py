"""A footstep planning problem: map arrays, robot numbers and task, validated once.

:func:`build_problem` turns the inputs of :func:`~stairkit.planner.plan_footsteps` into a
:class:`PlanningProblem` whose ``search`` holds every number the compiled kernels read
(a :class:`~stairkit.planner.kernels.params.SearchParams`) and whose :meth:`terrain
<PlanningProblem.terrain>` holds the map arrays, so that tests can inspect a problem apart
from solving it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from stairkit.errors import PlannerError
from stairkit.planner.kernels.params import SearchParams, Terrain, offline_terrain
from stairkit.planner.kernels.requirements import LEFT, RIGHT, r1_footstep_ok_reference
from stairkit.robot.params import PlannerParams
from stairkit.world.criterion import CRITERIA, format_criterion, parse_criterion

__all__ = [
    "PlanningProblem",
    "build_problem",
    "criterion_weights",
    "foot_code",
    "FOOT_NAMES",
    "NEIGHBOURHOODS",
    "SAMPLINGS",
    "neighbourhood_mode",
    "reach_radius",
    "retire_after",
    "goal_margin",
    "sampling_options",
    "walkable_cells",
]

FOOT_NAMES = ("left", "right")
#: Neighbourhood modes of choose-parent and rewire (docs/planner.md, "Neighbourhoods").
NEIGHBOURHOODS = ("reach", "relocation")
#: Regions the sample point is drawn from (docs/planner.md, "Sampling").
SAMPLINGS = ("extent", "walkable")

def foot_code(name: str) -> int:
    """0 for ``left``, 1 for ``right``."""
    if name not in FOOT_NAMES:
        raise PlannerError(f"support foot {name!r}: expected 'left' or 'right'")
    return LEFT if name == "left" else RIGHT


def criterion_weights(criterion: str) -> np.ndarray:
    """Weights (steps, height, clearance) of the edge costs l1, l2, l3 for a criterion.

    Args:
        criterion: ``steps``, ``height``, ``clearance`` or a weighted sum such as
            ``steps+0.5*clearance`` (grammar of :func:`stairkit.world.parse_criterion`).
    """
    terms = dict(parse_criterion(criterion))
    return np.array([terms.get(name, 0.0) for name in CRITERIA], dtype=np.float64)


@dataclass(frozen=True)
class PlanningProblem:
    """Everything one planner run reads.

    Attributes:
        heights: Elevation map (ny, nx) float32 [m] (-inf hole, NaN unknown).
        origin: Grid corner (xmin, ymin) [m].
        resolution: Cell side [m].
        clearance: Clearance map (ny, nx) float32 [m].
        params: The robot's planner parameters.
        foot_size: Sole (length, width) [m].
        criterion: Canonical criterion text.
        weights: Weights of (l1, l2, l3).
        start_swing: Initial swing footstep (x, y, z, yaw).
        start_support: Initial support footstep (x, y, z, yaw).
        support_foot: Foot of the initial support (0 left, 1 right).
        goal_center: Goal disc centre (x, y) [m].
        goal_radius: Radius of the disc the plan's last support footstep must reach [m]:
            the world's goal radius less ``goal_margin``.
        goal_margin: The world's goal radius minus ``goal_radius`` [m] (:func:`goal_margin`).
        search: The numbers the kernels read.
        prim_right: Catalogue for right support (n, 3) (dx, dy, dtheta).
        prim_left: Catalogue for left support (n, 3).
        sample_cells: Flat indices (row-major) of the cells the sample point is drawn
            from (:func:`walkable_cells`); empty: uniformly over the map extent.
    """

    heights: np.ndarray
    origin: tuple[float, float]
    resolution: float
    clearance: np.ndarray
    params: PlannerParams
    foot_size: tuple[float, float]
    criterion: str
    weights: np.ndarray
    start_swing: np.ndarray
    start_support: np.ndarray
    support_foot: int
    goal_center: tuple[float, float]
    goal_radius: float
    goal_margin: float
    search: SearchParams
    prim_right: np.ndarray
    prim_left: np.ndarray
    sample_cells: np.ndarray

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) of the map [m]."""
        ny, nx = self.heights.shape
        x0, y0 = self.origin
        return (x0, y0, x0 + nx * self.resolution, y0 + ny * self.resolution)

    @property
    def r2_bounds(self) -> np.ndarray:
        """R2 bounds (dx-, dx+, dy-, dy+, dz-, dz+, dtheta-, dtheta+, ell)."""
        return self.search.r2

    @property
    def half_footprint(self) -> tuple[float, float]:
        """Half length and half width of the enlarged footprint of R1 [m]."""
        return self.search.half_length, self.search.half_width

    def terrain(self) -> Terrain:
        """The map arrays of an off-line search on this problem."""
        return offline_terrain(self.heights, self.clearance, self.sample_cells, self.origin,
                               self.resolution)


def neighbourhood_mode(params: PlannerParams) -> str:
    """``reach`` (default) or ``relocation``: the ``neighbourhood`` key of the planner block.

    Validated by the robot loader (the planner key table); a value built in code that is
    not one of :data:`NEIGHBOURHOODS` raises PlannerError.
    """
    mode = params.neighbourhood
    if mode not in NEIGHBOURHOODS:
        raise PlannerError(f"planner.neighbourhood: expected one of {', '.join(NEIGHBOURHOODS)},"
                           f" got {mode!r}")
    return str(mode)


def retire_after(params: PlannerParams) -> int:
    """``retire_after`` of the planner block: failed expansions that retire a vertex.

    0: never (the paper's selection). Validated by the robot loader.
    """
    return int(params.retire_after)


def goal_margin(params: PlannerParams, goal_radius: float) -> float:
    """How far inside the goal disc the planner's last footstep must lie [m].

    ``goal_margin`` of the planner block (0: the disc itself, the paper's goal test), at
    most half the radius: the planner aims at the disc of radius ``goal_radius - margin``,
    so a walk that lands within the margin of its plan still ends with a support foot in
    the goal (the contract's ``reaches_goal``). Validated by the robot loader.
    """
    margin = float(params.extra.get("goal_margin", 0.0))
    if not (margin >= 0.0 and math.isfinite(margin)):
        raise PlannerError(f"planner.goal_margin: expected a length >= 0, got {margin!r}")
    return min(margin, 0.5 * float(goal_radius))


def sampling_options(params: PlannerParams) -> tuple[float, str]:
    """``goal_bias`` and ``sampling`` of the planner block (docs/planner.md, "Sampling").

    The defaults are the paper's sampling: no goal bias, uniform over the map extent.
    Validated by the robot loader (the planner key table); a value built in code outside
    the table's range raises PlannerError.
    """
    bias, mode = params.goal_bias, params.sampling
    if not 0.0 <= bias < 1.0:
        raise PlannerError(f"planner.goal_bias: expected a probability in [0, 1), got {bias!r}")
    if mode not in SAMPLINGS:
        raise PlannerError(f"planner.sampling: expected one of {', '.join(SAMPLINGS)}, "
                           f"got {mode!r}")
    return float(bias), str(mode)


def walkable_cells(heights: np.ndarray, clearance: np.ndarray, half_width: float) -> np.ndarray:
    """Flat indices of the cells a footstep could be centred on.

    A cell qualifies when its height is finite (not a hole, not unknown) and its clearance
    is at least ``half_width``: the enlarged footprint contains the disc of that radius
    around its centre, so nearer a cell of a too different height R1 fails at every yaw.

    Args:
        heights: Elevation map (ny, nx) [m].
        clearance: Clearance map (ny, nx) [m].
        half_width: Half width of the enlarged footprint [m].
    """
    ok = np.isfinite(heights) & (clearance >= half_width)
    return np.flatnonzero(ok.reshape(-1)).astype(np.int64)


def reach_radius(params: PlannerParams) -> float:
    """Largest gamma, eq. (4), between two footsteps of a stance that R2 admits [m].

    Any vertex farther than this from a footstep can be neither its parent's support nor
    its child's, so it is the neighbourhood radius of the ``reach`` mode.
    """
    forward = max(params.dx_minus, params.dx_plus)
    lateral = params.ell + max(params.dy_minus, params.dy_plus)
    vertical = max(params.dz_minus, params.dz_plus)
    turn = max(params.dtheta_minus, params.dtheta_plus)
    return math.sqrt(forward**2 + lateral**2 + vertical**2) + params.k_gamma * turn + 1e-9


def _pose(name: str, value: tuple[float, ...]) -> np.ndarray:
    pose = np.asarray(value, dtype=np.float64).reshape(-1)
    if pose.shape != (4,) or not np.isfinite(pose[[0, 1, 3]]).all():
        raise PlannerError(f"{name}: expected a finite footstep (x, y, z, yaw), got {value!r}")
    return pose


def build_problem(heights: np.ndarray, origin: tuple[float, float], resolution: float,
                  clearance: np.ndarray | None, start_swing: tuple[float, ...],
                  start_support: tuple[float, ...], support_foot: str,
                  goal_center: tuple[float, float], goal_radius: float, params: PlannerParams,
                  foot_size: tuple[float, float], criterion: str = "steps",
                  swing_samples: int = 41) -> PlanningProblem:
    """Validate the inputs of a planner run and pack them.

    Raises:
        PlannerError: If the start stance violates R1 or the goal is not a disc.
        InputError: On an unknown criterion (the message lists the valid ones).
    """
    heights = np.ascontiguousarray(heights, dtype=np.float32)
    if heights.ndim != 2 or min(heights.shape) < 1:
        raise PlannerError(f"elevation map: expected a 2-D array, got shape {heights.shape}")
    if clearance is None:
        clearance = np.full(heights.shape, np.inf, dtype=np.float32)
    clearance = np.ascontiguousarray(clearance, dtype=np.float32)
    if clearance.shape != heights.shape:
        raise PlannerError(f"clearance map shape {clearance.shape} differs from the "
                           f"elevation map's {heights.shape}")
    if not (goal_radius > 0 and math.isfinite(goal_radius)):
        raise PlannerError(f"goal radius: expected a positive number, got {goal_radius!r}")
    margin = goal_margin(params, goal_radius)
    goal_radius = float(goal_radius) - margin
    weights = criterion_weights(criterion)
    swing = _pose("start swing footstep", start_swing)
    support = _pose("start support footstep", start_support)
    foot = foot_code(support_foot)
    x0, y0 = float(origin[0]), float(origin[1])
    half_length = 0.5 * foot_size[0] + params.footprint_margin
    half_width = 0.5 * foot_size[1] + params.footprint_margin
    for name, pose in (("swing", swing), ("support", support)):
        if not r1_footstep_ok_reference(heights, x0, y0, resolution, pose[0], pose[1], pose[2],
                                        pose[3], half_length, half_width):
            raise PlannerError(
                f"start {name} footstep at ({pose[0]:.3f}, {pose[1]:.3f}) violates R1: its "
                f"enlarged footprint does not lie on one patch of height {pose[2]:.3f} m"
            )
    ny, nx = heights.shape
    mode = neighbourhood_mode(params)
    goal_bias, sampling = sampling_options(params)
    search = SearchParams(
        half_length=float(half_length), half_width=float(half_width),
        h_min=float(params.h_min), h_max=float(params.h_max), dh=float(params.dh),
        swing_samples=int(swing_samples),
        r2=np.array([params.dx_minus, params.dx_plus, params.dy_minus, params.dy_plus,
                     params.dz_minus, params.dz_plus, params.dtheta_minus, params.dtheta_plus,
                     params.ell], dtype=np.float64),
        z_b=float(params.z_b), r_b=float(params.r_b), body_ahead=float(params.body_ahead),
        body_behind=float(params.body_behind), k_mu=float(params.k_mu),
        k_gamma=float(params.k_gamma),
        r_neigh=float(reach_radius(params) if mode == "reach" else params.r_neigh),
        reach=mode == "reach", w_steps=float(weights[0]), w_height=float(weights[1]),
        w_clearance=float(weights[2]), goal_x=float(goal_center[0]),
        goal_y=float(goal_center[1]), goal_r=float(goal_radius), xmin=x0, ymin=y0,
        xmax=float(x0 + nx * resolution), ymax=float(y0 + ny * resolution),
        goal_bias=float(goal_bias),
        retire_after=float(retire_after(params)), known_ratio=0.0, height_tolerance=0.0)
    cells = (walkable_cells(heights, clearance, half_width) if sampling == "walkable"
             else np.zeros(0, np.int64))
    return PlanningProblem(
        heights=heights, origin=(x0, y0), resolution=float(resolution), clearance=clearance,
        params=params, foot_size=(float(foot_size[0]), float(foot_size[1])),
        criterion=format_criterion(parse_criterion(criterion)), weights=weights,
        start_swing=swing, start_support=support, support_foot=foot,
        goal_center=(float(goal_center[0]), float(goal_center[1])),
        goal_radius=float(goal_radius), goal_margin=margin, search=search,
        prim_right=np.ascontiguousarray(params.primitives_right_support, dtype=np.float64),
        prim_left=np.ascontiguousarray(params.primitives_left_support, dtype=np.float64),
        sample_cells=cells,
    )
