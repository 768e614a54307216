"""The ``online:`` section of ``robot.yaml``: sensor-based planner, depth camera, mapper.

Read once by :func:`stairkit.robot.load_robot` against the key tables below (every key with
its line, every default written here only); the on-line planner, the camera and the mapper
take these frozen dataclasses as they are.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from stairkit.world.keytable import BOOL, CHOICE, INTEGER, NUMBER, NUMBERS, SECTION, Key

__all__ = ["BACKENDS", "COST_TO_GO", "OnlineParams", "CameraParams", "MappingParams",
           "OnlineSection",
           "ONLINE_KEYS", "CAMERA_KEYS", "MAPPING_KEYS", "online_section"]

#: Depth image backends.
BACKENDS = ("auto", "renderer", "raycast")
#: g of eq. (24) for V_fron (``online.cost_to_go``): the straight line to the goal (the
#: paper's), or the map's cost-to-go field (:mod:`stairkit.planner.online.cost_to_go`).
COST_TO_GO = ("line", "field")


@dataclass(frozen=True)
class OnlineParams:
    """Numbers of the sensor-based planner (``online`` block of ``robot.yaml``).

    Attributes:
        known_ratio: n-bar, known-cell ratio above which a footstep's z is known.
        height_tolerance: z-bar, largest deviation of a known height from z for R1 [m].
        max_depth: kappa-bar, depth bound of the updating traversal.
        k_gamma: k_gamma of eq. (4) used inside zeta, eq. (23) [m/rad].
        swing_tolerance: Known heights are lowered by this for the swing and body tests [m].
        body_reach: The walking robot's largest horizontal reach from its soles'
            midpoint above z_b [m], measured (:func:`stairkit.sim.online.reach.
            body_reach`): known obstacle cells are grown by ``body_reach - r_b`` (when
            positive) for the on-line swing and body tests and the check of the step
            that stops the robot (docs/online.md, "Body cylinder"); 0: the paper's R3.
        adjust_shift: Footstep adjustment on-line: largest shift of a candidate failing
            the known-cell R1 [m] (its turns: the planner block's ``adjust_turn``); 0:
            none, the paper's catalogue (docs/online.md, "Footstep adjustment on-line").
        apex_margin: Added to the swing apex of every planned step that clears something
            (a level change or an apex above the catalogue's lowest), at most up to its
            highest [m]: a clearance over riser edges that the swing test, reading known
            cells lowered by ``swing_tolerance``, does not keep (docs/online.md, "Swing
            clearance"); 0: the apex of the swing test.
        fallback_repeats: Fallbacks in a row after which the robot stops at its subgoal.
        standstill_budget: Longest search while standing still [s].
        frontier_views: Views of unknown frontier ground from close by after which its
            cells count as unobservable from there and leave V_fron
            (:mod:`stairkit.planner.online.unobservable`); 0: never.
        view_radius: Farthest distance of a counted cell from the stance's midpoint [m].
        view_distance: The camera's blind zone: nearest distance from the soles of the
            ground it images [m]; with no goal and no frontier vertex the robot steps
            to a stance this far from the unobservable cells to map them
            (:mod:`stairkit.planner.online.viewing`); 0: never.
        edge_cells: Edge margin of a footstep of known z [cells]: its enlarged footprint
            covers no known cell more than z-bar above a known cell or hole within this
            many cells (the top of a riser, where the mapper smears the upper tread one
            cell onto the lower one: :mod:`stairkit.planner.online.edges`); 0: none.
        volume_unknown_free: R3's body volume beyond the cylinder B reads unknown cells
            as free for the on-line swing and body tests (B keeps them as obstacles:
            :mod:`stairkit.planner.kernels.online_body`); false: the whole volume reads
            them as obstacles (docs/online.md, "Body volume on-line").
        cost_to_go: g of eq. (24) for the frontier vertices: ``line``, the straight line
            to the goal disc over the longest step (the paper's), or ``field``, the steps
            of the map's cost-to-go field with unseen ground free except cells with a
            seen face (at their face bound) and cells viewed from close by without being
            mapped (blocked) (:mod:`stairkit.planner.online.cost_to_go`).
        keep_margin: The previous plan's subgoal stays v* while it is a frontier vertex
            unless another costs this many steps less by eq. (24)
            (:func:`stairkit.planner.online.retrieval.select_vertex`); 0: no hysteresis.
        to_go_weight: Factor on g(v) of eq. (24) for the frontier vertices (1: the
            paper's; above 1 the cost to go weighs more than the steps to the frontier).
    """

    known_ratio: float = 0.9
    height_tolerance: float = 0.02
    max_depth: int = 5
    k_gamma: float = 1.0
    swing_tolerance: float = 0.005
    body_reach: float = 0.0
    adjust_shift: float = 0.06
    apex_margin: float = 0.02
    fallback_repeats: int = 2
    standstill_budget: float = 30.0
    frontier_views: int = 3
    view_radius: float = 1.0
    view_distance: float = 0.5
    edge_cells: int = 0
    volume_unknown_free: bool = False
    cost_to_go: str = "line"
    keep_margin: float = 1.0
    to_go_weight: float = 1.0


@dataclass(frozen=True)
class CameraParams:
    """Numbers of the depth camera (``online.camera`` of ``robot.yaml``).

    Attributes:
        width: Image width [px].
        height: Image height [px].
        far: Depths beyond this are dropped [m].
        noise: (a, b, c) of ``sigma(d) = a + b (d - c)^2`` [m, 1/m, m]; None: no noise.
        normal_min_z: Keep points whose unit normal has ``|n_z|`` at least this (0: all);
            written as ``online.mapping.normal_min_z``.
        backend: ``auto``, ``renderer`` or ``raycast``.
        period: One depth image every this many seconds of walk [s].
    """

    width: int = 240
    height: int = 180
    far: float = 8.0
    noise: tuple[float, float, float] | None = (0.0012, 0.0019, 0.4)
    normal_min_z: float = 0.9
    backend: str = "auto"
    period: float = 0.25


@dataclass(frozen=True)
class MappingParams:
    """Numbers of the mapper (``online.mapping`` of ``robot.yaml``; docs/online.md).

    Attributes:
        min_points: Fewest points of one image that make a cell measurement.
        measurement_sigma: Standard deviation added to every cell measurement [m].
        default_sigma: Vertical standard deviation of points given without one [m].
        gate: A measurement within this many standard deviations is Kalman-fused.
        outlier_count: Lower outliers in a row that replace a cell's estimate.
        process_sigma: Standard deviation added to a cell at each fusion [m].
        known_sigma: A cell is known when its standard deviation is at most this [m].
        forget_tolerance: A stored height a free ray passed this far below is forgotten [m].
        spill_sigmas: A point is a cell's own when the depth noise would have to move it
            this many of its horizontal standard deviations along its ray to bring it
            from a neighbouring cell (0: every point is its cell's own, the rule before).
        spill_tolerance: A cell with too few points of its own is measured only when its
            two neighbours along the ray are measured within this of it [m].
        hole_z: Points below this height mark their cell as a hole [m] (set from the
            scene by the simulator: its floor plus 1 m).
    """

    min_points: int = 2
    measurement_sigma: float = 0.002
    default_sigma: float = 0.005
    gate: float = 3.0
    outlier_count: int = 2
    process_sigma: float = 0.0005
    known_sigma: float = 0.01
    forget_tolerance: float = 0.02
    spill_sigmas: float = 2.5
    spill_tolerance: float = 0.02
    hole_z: float = -1.0


@dataclass(frozen=True)
class OnlineSection:
    """The whole ``online`` section.

    Attributes:
        planner: The sensor-based planner's numbers.
        camera: The depth camera.
        mapping: The mapper.
        known_radius: Exogenous knowledge: the map is known this far around the start
            feet [m].
    """

    planner: OnlineParams = field(default_factory=OnlineParams)
    camera: CameraParams = field(default_factory=CameraParams)
    mapping: MappingParams = field(default_factory=MappingParams)
    known_radius: float = 0.6


_CAM, _MAP, _ONL = CameraParams(), MappingParams(), OnlineParams()

#: ``online.camera``.
CAMERA_KEYS = (
    Key("width", INTEGER, "the image width [px]", default=_CAM.width, low=2, high=4096),
    Key("height", INTEGER, "the image height [px]", default=_CAM.height, low=2, high=4096),
    Key("far", NUMBER, "the farthest depth kept [m]", default=_CAM.far, low=0.0, above=True,
        high=1000.0),
    Key("noise", NUMBERS, "[a, b, c] of sigma = a + b (d - c)^2", default=_CAM.noise,
        length=3, low=-100.0, high=100.0),
    Key("period", NUMBER, "the time between depth images [s]", default=_CAM.period,
        low=0.01, high=60.0),
    Key("backend", CHOICE, " or ".join(BACKENDS), default=_CAM.backend, choices=BACKENDS),
)
#: ``online.mapping``.
MAPPING_KEYS = (
    Key("normal_min_z", NUMBER, "the least |n_z| of a kept point", default=_CAM.normal_min_z,
        low=0.0, high=1.0),
    Key("min_points", INTEGER, "the fewest points that make a cell measurement",
        default=_MAP.min_points, low=1, high=10**6),
    Key("measurement_sigma", NUMBER, "the sigma added to a cell measurement [m]",
        default=_MAP.measurement_sigma, low=0.0, high=1.0),
    Key("default_sigma", NUMBER, "the sigma of points given without one [m]",
        default=_MAP.default_sigma, low=0.0, high=1.0),
    Key("gate", NUMBER, "the fusion gate [sigmas]", default=_MAP.gate, low=0.0, above=True,
        high=100.0),
    Key("outlier_count", INTEGER, "the lower outliers that replace a cell",
        default=_MAP.outlier_count, low=1, high=1000),
    Key("process_sigma", NUMBER, "the sigma added at each fusion [m]",
        default=_MAP.process_sigma, low=0.0, high=1.0),
    Key("known_sigma", NUMBER, "the largest sigma of a known cell [m]",
        default=_MAP.known_sigma, low=0.0, above=True, high=10.0),
    Key("forget_tolerance", NUMBER, "the free-ray tolerance that forgets a height [m]",
        default=_MAP.forget_tolerance, low=0.0, high=10.0),
    Key("spill_sigmas", NUMBER, "the horizontal sigmas that make a point its cell's own",
        default=_MAP.spill_sigmas, low=0.0, high=100.0),
    Key("spill_tolerance", NUMBER, "the neighbours' agreement of a cell without own points [m]",
        default=_MAP.spill_tolerance, low=0.0, high=10.0),
)
#: ``online``.
ONLINE_KEYS = (
    Key("known_ratio", NUMBER, "n-bar in [0, 1)", default=_ONL.known_ratio, low=0.0,
        high=0.999),
    Key("height_tolerance", NUMBER, "z-bar [m]", default=_ONL.height_tolerance, low=0.0,
        high=1.0),
    Key("max_depth", INTEGER, "kappa-bar", default=_ONL.max_depth, low=1, high=1000),
    Key("k_gamma", NUMBER, "k_gamma inside zeta [m/rad]", default=_ONL.k_gamma, low=0.0,
        high=100.0),
    Key("swing_tolerance", NUMBER, "the swing test tolerance [m]",
        default=_ONL.swing_tolerance, low=0.0, high=1.0),
    Key("body_reach", NUMBER, "the walking robot's measured reach [m]",
        default=_ONL.body_reach, low=0.0, high=2.0),
    Key("adjust_shift", NUMBER, "the on-line footstep adjustment's largest shift [m]",
        default=_ONL.adjust_shift, low=0.0, high=0.2),
    Key("apex_margin", NUMBER, "the swing apex margin [m]",
        default=_ONL.apex_margin, low=0.0, high=0.2),
    Key("fallback_repeats", INTEGER, "fallbacks before stopping",
        default=_ONL.fallback_repeats, low=1, high=1000),
    Key("standstill_budget", NUMBER, "the standstill search budget [s]",
        default=_ONL.standstill_budget, low=0.0, above=True, high=86400.0),
    Key("frontier_views", INTEGER, "the views of unknown frontier ground before it is dropped",
        default=_ONL.frontier_views, low=0, high=1000),
    Key("view_radius", NUMBER, "the radius of the counted frontier views [m]",
        default=_ONL.view_radius, low=0.0, high=100.0),
    Key("view_distance", NUMBER, "the camera's blind zone from the soles [m]",
        default=_ONL.view_distance, low=0.0, high=100.0),
    Key("edge_cells", INTEGER, "the edge margin of a known footstep [cells]",
        default=_ONL.edge_cells, low=0, high=10),
    Key("volume_unknown_free", BOOL, "whether R3's volume beyond B reads unknown cells as "
        "free", default=_ONL.volume_unknown_free),
    Key("cost_to_go", CHOICE, " or ".join(COST_TO_GO), default=_ONL.cost_to_go,
        choices=COST_TO_GO),
    Key("keep_margin", NUMBER, "the steps by which a frontier vertex must beat the previous "
        "subgoal", default=_ONL.keep_margin, low=0.0, high=1000.0),
    Key("to_go_weight", NUMBER, "the factor on the cost to go of eq. (24)",
        default=_ONL.to_go_weight, low=0.0, high=100.0),
    Key("known_radius", NUMBER, "the known radius around the start feet [m]",
        default=OnlineSection().known_radius, low=0.0, high=100.0),
    Key("camera", SECTION, "a mapping", default={}, table=CAMERA_KEYS),
    Key("mapping", SECTION, "a mapping", default={}, table=MAPPING_KEYS),
)


def online_section(values: dict[str, Any]) -> OnlineSection:
    """The section from the validated values of :data:`ONLINE_KEYS`."""
    camera = dict(values["camera"])
    mapping = dict(values["mapping"])
    noise = camera.pop("noise")
    planner = OnlineParams(**{k.name: values[k.name] for k in ONLINE_KEYS
                              if k.name in OnlineParams.__dataclass_fields__})
    return OnlineSection(
        planner=planner,
        camera=CameraParams(noise=None if noise is None else (noise[0], noise[1], noise[2]),
                            normal_min_z=mapping.pop("normal_min_z"), **camera),
        mapping=MappingParams(**mapping),
        known_radius=values["known_radius"],
    )
