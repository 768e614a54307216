"""Robot parameter files: ``robots/<name>/robot.yaml`` parsed into frozen dataclasses.

Every robot-specific number (foot size, kinematic bounds of R2, the catalogue of
primitives, gait parameters) is read from that file and validated once here.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from stairkit.errors import RobotError
from stairkit.resources import bundled_dir

__all__ = [
    "PlannerParams",
    "GaitParams",
    "Robot",
    "ROBOTS_DIR",
    "load_robot",
    "resolve_robot_folder",
    "available_robots",
]

#: Folder holding the bundled robots (``<repo>/robots``, or the installed package data).
ROBOTS_DIR = bundled_dir("robots")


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
        extra: Any further keys of the planner block, untouched.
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
        extra: Any further keys of the gait block, untouched.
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
        raw: The whole parsed ``robot.yaml`` (sections such as ``control`` are read by
            the stages that own them).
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
    raw: dict[str, Any] = field(default_factory=dict, repr=False)

    def section(self, key: str) -> dict[str, Any]:
        """Return a top-level section of ``robot.yaml`` (empty dict if absent)."""
        value = self.raw.get(key, {})
        if not isinstance(value, dict):
            raise RobotError(f"{self.folder / 'robot.yaml'}: {key}: expected a mapping")
        return value


def available_robots() -> list[str]:
    """Names of the bundled robots (folders of ``robots/`` holding a ``robot.yaml``)."""
    if not ROBOTS_DIR.is_dir():
        return []
    return sorted(p.name for p in ROBOTS_DIR.iterdir() if (p / "robot.yaml").is_file())


def resolve_robot_folder(name_or_path: str | Path, relative_to: Path | None = None) -> Path:
    """Find a robot folder from a bundled name or a path.

    Args:
        name_or_path: A bundled robot name (``hrp4``) or a path to a robot folder.
        relative_to: Folder against which a relative path is resolved (the world's folder).

    Returns:
        The absolute folder path.

    Raises:
        RobotError: If no such robot exists; the message lists the bundled robots.
    """
    text = str(name_or_path)
    candidates: list[Path] = []
    if "/" in text or text.startswith("."):
        path = Path(text).expanduser()
        if not path.is_absolute() and relative_to is not None:
            candidates.append((relative_to / path).resolve())
        candidates.append(path.resolve())
    else:
        candidates.append(ROBOTS_DIR / text)
    for folder in candidates:
        if (folder / "robot.yaml").is_file():
            return folder
    choices = ", ".join(available_robots()) or "none"
    raise RobotError(
        f"robot {text!r}: no robot folder with a robot.yaml found; bundled robots: {choices}"
    )


def _number(source: str, section: str, data: dict[str, Any], key: str, positive: bool) -> float:
    if key not in data:
        raise RobotError(f"{source}: {section}.{key}: missing (expected a number)")
    value = data[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise RobotError(f"{source}: {section}.{key}: expected a finite number, got {value!r}")
    if positive and value <= 0:
        raise RobotError(f"{source}: {section}.{key}: expected a positive number, got {value!r}")
    if not positive and value < 0:
        raise RobotError(
            f"{source}: {section}.{key}: expected a non-negative number, got {value!r}"
        )
    return float(value)


def _number_list(source: str, where: str, value: Any, length: int | None = None) -> list[float]:
    ok = isinstance(value, list) and all(
        isinstance(v, (int, float)) and not isinstance(v, bool) for v in value
    )
    if not ok or (length is not None and len(value) != length) or not value:
        size = f"{length} numbers" if length else "a non-empty list of numbers"
        raise RobotError(f"{source}: {where}: expected {size}, got {value!r}")
    return [float(v) for v in value]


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


_PLANNER_NUMBERS = [
    ("k_mu", False), ("k_gamma", False), ("h_min", True), ("h_max", True), ("dh", True),
    ("dx_minus", False), ("dx_plus", False), ("dy_minus", False), ("dy_plus", False),
    ("dz_minus", False), ("dz_plus", False), ("dtheta_minus", False), ("dtheta_plus", False),
    ("ell", True), ("z_b", True), ("h_b", True), ("r_b", True), ("footprint_margin", False),
]
CRITERIA = ("steps", "height", "clearance")


def _planner_params(source: str, data: Any) -> PlannerParams:
    if not isinstance(data, dict):
        raise RobotError(f"{source}: planner: expected a mapping")
    values: dict[str, Any] = {
        k: _number(source, "planner", data, k, pos) for k, pos in _PLANNER_NUMBERS
    }
    criterion = data.get("criterion", "steps")
    if criterion not in CRITERIA:
        raise RobotError(
            f"{source}: planner.criterion: expected one of {', '.join(CRITERIA)}, got {criterion!r}"
        )
    budget = _number(source, "planner", {"budget": data.get("budget", 5.0)}, "budget", True)
    seed = data.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise RobotError(f"{source}: planner.seed: expected a non-negative integer, got {seed!r}")
    if values["h_min"] > values["h_max"]:
        raise RobotError(f"{source}: planner.h_min: expected at most h_max ({values['h_max']})")
    prim = data.get("primitives")
    if not isinstance(prim, dict):
        raise RobotError(f"{source}: planner.primitives: expected a mapping with x, y, theta")
    px = _number_list(source, "planner.primitives.x", prim.get("x"))
    py = _number_list(source, "planner.primitives.y", prim.get("y"))
    pt = _number_list(source, "planner.primitives.theta", prim.get("theta"))
    right = build_primitives(px, py, pt)
    left = right * np.array([1.0, -1.0, -1.0])
    # Default neighbourhood radius: see docs/planner.md (a few primitive spacings).
    r_neigh = float(data.get("r_neigh", 0.15))
    known = {k for k, _ in _PLANNER_NUMBERS}
    known |= {"criterion", "budget", "seed", "primitives", "r_neigh"}
    extra = {k: v for k, v in data.items() if k not in known}
    return PlannerParams(
        criterion=criterion,
        budget=budget,
        seed=seed,
        r_neigh=r_neigh,
        primitives_right_support=right,
        primitives_left_support=left,
        extra=extra,
        **values,
    )


def _gait_params(source: str, data: Any) -> GaitParams:
    if not isinstance(data, dict):
        raise RobotError(f"{source}: gait: expected a mapping")
    nums = {k: _number(source, "gait", data, k, True) for k in
            ("eta", "gravity", "single_support", "double_support", "beta", "delta")}
    for key, default in (("initial_rest", 0.6), ("rest", 2.0)):
        nums[key] = _number(source, "gait", {key: data.get(key, default)}, key, False)
    box = _number_list(source, "gait.box_size", data.get("box_size"), 3)
    if min(box) <= 0:
        raise RobotError(f"{source}: gait.box_size: expected positive sizes, got {box}")
    horizon = data.get("horizon")
    if isinstance(horizon, bool) or not isinstance(horizon, int) or horizon <= 0:
        raise RobotError(f"{source}: gait.horizon: expected a positive integer, got {horizon!r}")
    known = set(nums) | {"box_size", "horizon"}
    extra = {k: v for k, v in data.items() if k not in known}
    return GaitParams(box_size=(box[0], box[1], box[2]), horizon=horizon, extra=extra, **nums)


def load_robot(name_or_path: str | Path = "hrp4", relative_to: Path | None = None) -> Robot:
    """Load a robot folder (``robot.yaml`` plus the URDF it names).

    Args:
        name_or_path: Bundled robot name or path to a robot folder of the same layout.
        relative_to: Folder against which a relative path is resolved.

    Returns:
        The validated :class:`Robot`.

    Raises:
        RobotError: On a missing folder, file or key, or a value of the wrong type.
    """
    folder = resolve_robot_folder(name_or_path, relative_to)
    source = str(folder / "robot.yaml")
    try:
        raw = yaml.safe_load((folder / "robot.yaml").read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise RobotError(f"{source}: cannot read robot file: {exc}".splitlines()[0]) from exc
    if not isinstance(raw, dict):
        raise RobotError(f"{source}: expected a mapping at the top level")
    urdf = folder / str(raw.get("urdf", ""))
    if not raw.get("urdf") or not urdf.is_file():
        raise RobotError(f"{source}: urdf: expected the name of a URDF file in {folder}")
    feet = raw.get("feet")
    if not isinstance(feet, dict):
        raise RobotError(f"{source}: feet: expected a mapping with size, left_frame, right_frame")
    size = _number_list(source, "feet.size", feet.get("size"), 2)
    camera = raw.get("camera") or {}
    return Robot(
        name=str(raw.get("name", folder.name)),
        folder=folder,
        urdf_path=urdf,
        foot_size=(size[0], size[1]),
        left_sole_frame=str(feet.get("left_frame", "l_sole")),
        right_sole_frame=str(feet.get("right_frame", "r_sole")),
        camera_frame=(
            str(camera.get("frame", "head_camera")) if isinstance(camera, dict) else "head_camera"
        ),
        planner=_planner_params(source, raw.get("planner")),
        gait=_gait_params(source, raw.get("gait")),
        raw=raw,
    )


