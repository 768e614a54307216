"""Robot parameters: the frozen dataclasses of ``robots/<name>/robot.yaml``.

Every robot-specific number (foot size, kinematic bounds of R2, the catalogue of
primitives, gait parameters) is described once by a key table (the planner's in
:mod:`stairkit.world.planner_keys`, shared with the world's overrides; the gait's here),
read and validated once by :func:`stairkit.robot.load_robot`, and trusted downstream.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np

from stairkit.robot.control_params import ControlParams
from stairkit.robot.online_params import OnlineSection
from stairkit.world.keytable import INTEGER, NUMBER, NUMBERS, Key

__all__ = [
    "PlannerParams",
    "GaitParams",
    "Robot",
    "GAIT_KEYS",
    "MAX_MPC_HORIZON_S",
    "build_primitives",
    "planner_params",
    "gait_params",
]


@dataclass(frozen=True)
class PlannerParams:
    """Footstep planner parameters (paper §3.2.4).

    Attributes:
        criterion: Default optimality criterion: ``steps``, ``height`` or ``clearance``.
        budget: Default time budget [s].
        seed: Default random seed.
        k_mu: Weight of the angle in the vertex-to-point metric mu [m/rad].
        k_gamma: Weight of the angle in the footstep metric gamma, eq. (4) [m/rad].
        h_min: Smallest swing apex height tried [m].
        h_max: Largest swing apex height tried [m].
        dh: Apex increment [m].
        dx_minus: R2 longitudinal lower bound Delta_x^- [m].
        dx_plus: R2 longitudinal upper bound Delta_x^+ [m].
        dy_minus: R2 lateral lower bound Delta_y^- [m].
        dy_plus: R2 lateral upper bound Delta_y^+ [m].
        dz_minus: R2 height lower bound Delta_z^- [m].
        dz_plus: R2 height upper bound Delta_z^+ [m].
        dtheta_minus: R2 yaw lower bound [rad].
        dtheta_plus: R2 yaw upper bound [rad].
        ell: Nominal lateral distance between the feet [m].
        z_b: Vertical offset of the body cylinder B above the feet midpoint [m].
        h_b: Height of the body cylinder [m].
        r_b: Radius of the body cylinder [m].
        footprint_margin: Margin added on every side of the sole for R1 [m].
        r_neigh: Neighbourhood radius of gamma for choose-parent and rewire [m].
        primitives_right_support: Catalogue for right support, rows (dx, dy, dtheta) of
            the left foot in the right sole frame [m, m, rad].
        primitives_left_support: Mirror image for left support.
        neighbourhood: ``reach`` or ``relocation`` (docs/planner.md).
        sampling: ``extent`` or ``walkable``: where p_rand is sampled.
        goal_bias: Probability of sampling p_rand in the goal disc.
        retire_after: Failed expansions after which a vertex is no longer selected
            (0: never, the paper's selection).
        body_ahead: R3's body volume: how far its axis runs ahead of the stance midpoint
            along the stance heading [m] (0 with ``body_behind`` 0: the paper's cylinder
            B; :mod:`stairkit.planner.kernels.body_volume`).
        body_behind: How far that axis runs behind the midpoint [m].
        extra: Further rows of the planner key table without a field here (validated).
    """

    criterion: str
    budget: float
    seed: int
    k_mu: float
    k_gamma: float
    h_min: float
    h_max: float
    dh: float
    dx_minus: float
    dx_plus: float
    dy_minus: float
    dy_plus: float
    dz_minus: float
    dz_plus: float
    dtheta_minus: float
    dtheta_plus: float
    ell: float
    z_b: float
    h_b: float
    r_b: float
    footprint_margin: float
    r_neigh: float
    primitives_right_support: np.ndarray
    primitives_left_support: np.ndarray
    neighbourhood: str = "reach"
    sampling: str = "extent"
    goal_bias: float = 0.0
    retire_after: int = 0
    body_ahead: float = 0.0
    body_behind: float = 0.0
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def clearance_threshold(self) -> float:
        """Height difference that makes a cell an obstacle for the clearance map [m]."""
        return max(self.dz_minus, self.dz_plus)

    @property
    def longest_step(self) -> float:
        """Longest planar displacement of the catalogue [m] (for cost-to-go heuristics)."""
        prim = self.primitives_right_support
        return float(np.max(np.hypot(prim[:, 0], prim[:, 1])))


@dataclass(frozen=True)
class GaitParams:
    """IS-MPC gait parameters (paper §3.3 and §3.5).

    Attributes:
        eta: Pendulum constant eta [1/s].
        gravity: Gravity acceleration g [m/s^2].
        single_support: Single support duration T_ss [s].
        double_support: Double support duration T_ds [s].
        box_size: Moving box size (d~x, d~y, d~z) [m].
        beta: Weight of the ZMP-to-box-centre term of the cost.
        horizon: Control horizon C [samples].
        delta: Sampling time delta [s].
        initial_rest: Standing still at the start, before the moving box first slides [s].
        rest: Standing still after the last step [s].
        extra: Unused (kept for callers that replace fields through it).
    """

    eta: float
    gravity: float
    single_support: float
    double_support: float
    box_size: tuple[float, float, float]
    beta: float
    horizon: int
    delta: float
    initial_rest: float = 0.6
    rest: float = 2.0
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def com_height(self) -> float:
        """Equilibrium CoM height above the ZMP, g / eta^2 [m]."""
        return self.gravity / self.eta**2

    @property
    def step_duration(self) -> float:
        """Duration of one step T_s = T_ss + T_ds [s]."""
        return self.single_support + self.double_support

    @property
    def first_lift(self) -> float:
        """Time the first swing foot lifts: initial rest plus the first double support [s]."""
        return self.initial_rest + self.double_support

    def lift_time(self, k: int) -> float:
        """Start time [s] of the step that lifts footstep ``k`` (``footsteps[k].t``)."""
        return self.first_lift + k * self.step_duration


@dataclass(frozen=True)
class Robot:
    """A robot folder: its URDF and its parameters.

    Attributes:
        name: Robot name (the folder name for bundled robots).
        folder: Absolute path of the robot folder.
        urdf_path: Absolute path of the URDF.
        foot_size: Sole length and width (d_x, d_y) [m].
        left_sole_frame: URDF frame at the centre of the left sole.
        right_sole_frame: URDF frame at the centre of the right sole.
        camera_frame: URDF frame of the head camera.
        planner: Planner parameters.
        gait: Gait parameters.
        control: Controller, actuators, contact and fall thresholds (None when the
            folder has no ``control`` section: planning only).
        online: The sensor-based planner, camera and mapper of the on-line walk.
        sha256: Hex SHA-256 of ``robot.yaml`` and the URDF (cache key of derived models).
    """

    name: str
    folder: Path
    urdf_path: Path
    foot_size: tuple[float, float]
    left_sole_frame: str
    right_sole_frame: str
    camera_frame: str
    planner: PlannerParams
    gait: GaitParams
    control: ControlParams | None = None
    online: OnlineSection = field(default_factory=OnlineSection)
    sha256: str = ""


def build_primitives(x: list[float], y: list[float], theta: list[float]) -> np.ndarray:
    """All combinations of the catalogue parameters, for right support.

    Args:
        x: Longitudinal displacements [m].
        y: Lateral displacements (positive: the left foot lands left of the right) [m].
        theta: Yaw displacements [rad].

    Returns:
        Array (n, 3) of rows (dx, dy, dtheta) in the support sole frame.
    """
    rows = [(a, b, c) for a, b, c in itertools.product(x, y, theta)]
    return np.asarray(rows, dtype=np.float64)


def planner_params(values: dict[str, Any]) -> PlannerParams:
    """The planner parameters from the validated values of the planner key table.

    Rows naming a field of :class:`PlannerParams` set it; the others go to ``extra``.
    """
    prim = values["primitives"]
    right = build_primitives(list(prim["x"]), list(prim["y"]), list(prim["theta"]))
    names = {f.name for f in fields(PlannerParams)}
    given = {k: v for k, v in values.items() if k != "primitives"}
    return PlannerParams(
        primitives_right_support=right,
        primitives_left_support=right * np.array([1.0, -1.0, -1.0]),
        extra={k: v for k, v in given.items() if k not in names},
        **{k: v for k, v in given.items() if k in names},
    )


#: Longest preview of IS-MPC, horizon * delta [s] (bounds the QP size).
MAX_MPC_HORIZON_S = 60.0
_G = GaitParams  # defaults below are the dataclass's

#: ``gait``: IS-MPC parameters (paper §3.3, §3.5).
GAIT_KEYS = (
    Key("eta", NUMBER, "the pendulum constant [1/s]", low=0.1, high=100.0),
    Key("gravity", NUMBER, "gravity [m/s^2]", low=0.0, above=True, high=100.0),
    Key("single_support", NUMBER, "T_ss [s]", low=0.01, high=60.0),
    Key("double_support", NUMBER, "T_ds [s]", low=0.01, high=60.0),
    Key("box_size", NUMBERS, "the moving box size [m]", length=3, low=0.0, above=True,
        high=1.0),
    Key("beta", NUMBER, "the ZMP weight", low=0.0, above=True, high=1e9),
    Key("horizon", INTEGER, "the control horizon C [samples]", low=1, high=2000),
    Key("delta", NUMBER, "the sampling time [s]", low=1e-3, high=1.0),
    Key("initial_rest", NUMBER, "rest before the first step [s]",
        default=_G.__dataclass_fields__["initial_rest"].default, low=0.0, high=600.0),
    Key("rest", NUMBER, "rest after the last step [s]",
        default=_G.__dataclass_fields__["rest"].default, low=0.0, high=600.0),
)


def gait_params(values: dict[str, Any]) -> GaitParams:
    """The gait parameters from the validated values of :data:`GAIT_KEYS`."""
    box = values["box_size"]
    return GaitParams(**{**values, "box_size": (box[0], box[1], box[2])})
