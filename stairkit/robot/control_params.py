"""The ``control:`` section of ``robot.yaml``: posture, actuators, contact, controller gains.

Parsed once into frozen dataclasses and validated here, so that the MuJoCo model builder,
the kinematic controller and the simulator read the same numbers.
"""

from __future__ import annotations

import fnmatch
import math
from dataclasses import dataclass
from typing import Any

from stairkit.errors import RobotError
from stairkit.robot.params import Robot

__all__ = [
    "ActuatorGroup",
    "ContactParams",
    "TaskWeights",
    "FeedbackParams",
    "FallParams",
    "ControlParams",
    "load_control_params",
]


@dataclass(frozen=True)
class ActuatorGroup:
    """Position-servo parameters of the joints whose name matches ``pattern``.

    Attributes:
        pattern: fnmatch pattern on the joint name (``*_knee``).
        kp: Position gain [N m/rad].
        kv: Velocity damping of the servo [N m s/rad].
        armature: Reflected rotor inertia added to the joint [kg m^2].
    """

    pattern: str
    kp: float
    kv: float
    armature: float


@dataclass(frozen=True)
class ContactParams:
    """Sole-terrain contact parameters (MuJoCo ``friction``, ``solref``, ``solimp``)."""

    friction: float
    solref: tuple[float, float]
    solimp: tuple[float, float, float]


@dataclass(frozen=True)
class TaskWeights:
    """Weights and feedback gains of the kinematic controller's tasks.

    Attributes:
        com: CoM position task weight.
        feet: Swing and support foot pose task weight.
        torso: Torso orientation task weight (upright, yaw of the feet).
        head: Head camera orientation task weight.
        posture: Regularization toward the nominal posture.
        posture_arms: Same, for the arm joints (shoulders, elbows): keeps the arms still
            and close to the body instead of using them to move the CoM.
        damping: Levenberg-Marquardt damping of the least squares.
        gain: Task error feedback gain [1/s].
    """

    com: float
    feet: float
    torso: float
    head: float
    posture: float
    posture_arms: float
    damping: float
    gain: float


@dataclass(frozen=True)
class FeedbackParams:
    """Closed-loop gains of the kinematic controller (see ``stairkit.control``).

    Attributes:
        zmp_gain: Measured ZMP error to CoM velocity [1/s] (stabilizer).
        zmp_filter: Time constant of the low-pass filter on the ZMP error [s].
        com_gain: Weight of the measured CoM error, 0..1.
        swing_gain: Weight of the measured swing sole error, 0..1.
        head_pitch: Downward pitch of the head camera [rad].
        swing_clearance: Extra apex added to every swing (margin for servo lag) [m].
    """

    zmp_gain: float
    zmp_filter: float
    com_gain: float
    swing_gain: float
    head_pitch: float
    swing_clearance: float


@dataclass(frozen=True)
class FallParams:
    """Fall detector thresholds.

    Attributes:
        base_drop: Fall when the base is this much below its reference height [m].
        max_tilt: Fall when the torso tilts more than this from vertical [rad].
        landing_tolerance: Fall when a landed sole's centre is farther than this from its
            planned footstep (the sole is on the wrong patch) [m].
        contact_force: Fall when a robot geom other than a sole bears on the terrain with
            more than this force [N]; lighter touches (an arm brushing a wall) are counted
            in the metrics, not as falls.
    """

    base_drop: float
    max_tilt: float
    landing_tolerance: float
    contact_force: float


@dataclass(frozen=True)
class ControlParams:
    """Everything of ``robot.yaml``'s ``control`` section.

    Attributes:
        rate: Controller rate [Hz].
        physics_timestep: MuJoCo time step [s].
        nominal_posture: Joint name -> angle of the nominal walking posture [rad]
            (full joint names, both sides expanded).
        actuators: Servo groups, the first match wins.
        contact: Sole contact parameters.
        weights: Controller task weights and gains.
        feedback: Closed-loop gains of the controller.
        fall: Fall detector thresholds.
    """

    rate: float
    physics_timestep: float
    nominal_posture: dict[str, float]
    actuators: tuple[ActuatorGroup, ...]
    contact: ContactParams
    weights: TaskWeights
    feedback: FeedbackParams
    fall: FallParams

    @property
    def control_period(self) -> float:
        """Controller period [s]."""
        return 1.0 / self.rate

    @property
    def substeps(self) -> int:
        """Physics steps per control period."""
        return max(1, round(self.control_period / self.physics_timestep))

    def actuator_for(self, joint: str) -> ActuatorGroup:
        """The servo group of a joint (first matching pattern).

        Raises:
            RobotError: If no pattern matches the joint.
        """
        for group in self.actuators:
            if fnmatch.fnmatchcase(joint, group.pattern):
                return group
        patterns = ", ".join(g.pattern for g in self.actuators)
        raise RobotError(f"control.actuators: no pattern matches joint {joint!r} ({patterns})")


_MIRRORED = ("_r", "_y")  # roll and yaw joints flip sign on the right side
_UNSIDED = ("l_", "r_", "waist", "neck")  # names used as they are (not expanded to l_/r_)

_DEFAULT_WEIGHTS = {"com": 10.0, "feet": 10.0, "torso": 1.0, "head": 0.1, "posture": 1e-3,
                    "posture_arms": 1.0, "damping": 1e-4, "gain": 20.0}
_DEFAULT_FEEDBACK = {"zmp_gain": 5.0, "zmp_filter": 0.1, "com_gain": 0.0, "swing_gain": 1.0,
                     "head_pitch": 0.35, "swing_clearance": 0.03}
_DEFAULT_FALL = {"base_drop": 0.25, "max_tilt": 0.8, "landing_tolerance": 0.06,
                 "contact_force": 40.0}


def _finite(source: str, key: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise RobotError(f"{source}: control.{key}: expected a finite number, got {value!r}")
    return float(value)


def _num(source: str, key: str, value: Any, positive: bool = True) -> float:
    number = _finite(source, key, value)
    if number < 0 or (positive and number == 0):
        kind = "positive" if positive else "non-negative"
        raise RobotError(f"{source}: control.{key}: expected a {kind} number, got {value!r}")
    return number


def _mapping(source: str, key: str, value: Any) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise RobotError(f"{source}: control.{key}: expected a mapping, got {value!r}")
    return value


def _expand_posture(source: str, data: dict[str, Any]) -> dict[str, float]:
    posture: dict[str, float] = {}
    for name, value in data.items():
        angle = _finite(source, f"nominal_posture.{name}", value)
        if name.startswith(_UNSIDED):
            posture[name] = angle
            continue
        sign = -1.0 if name.endswith(_MIRRORED) else 1.0
        posture[f"l_{name}"] = angle
        posture[f"r_{name}"] = sign * angle
    return posture


def load_control_params(robot: Robot) -> ControlParams:
    """Parse and validate the ``control`` section of a robot.

    Args:
        robot: The loaded robot.

    Returns:
        The validated parameters (defaults for absent weights and fall thresholds).

    Raises:
        RobotError: On a missing section or a value of the wrong type.
    """
    source = str(robot.folder / "robot.yaml")
    data = robot.section("control")
    if not data:
        raise RobotError(f"{source}: control: missing section (rate, physics_timestep, ...)")
    rate = _num(source, "rate", data.get("rate"))
    timestep = _num(source, "physics_timestep", data.get("physics_timestep"))
    if timestep > 1.0 / rate:
        raise RobotError(f"{source}: control.physics_timestep: expected at most 1/rate")
    posture = _expand_posture(source, _mapping(source, "nominal_posture",
                                               data.get("nominal_posture", {})))
    groups_raw = data.get("actuators")
    if not isinstance(groups_raw, list) or not groups_raw:
        raise RobotError(f"{source}: control.actuators: expected a list of "
                         "{joints, kp, kv, armature}")
    groups = []
    for i, g in enumerate(groups_raw):
        g = _mapping(source, f"actuators[{i}]", g)
        if not isinstance(g.get("joints"), str):
            raise RobotError(f"{source}: control.actuators[{i}].joints: expected a pattern")
        groups.append(ActuatorGroup(
            pattern=g["joints"],
            kp=_num(source, f"actuators[{i}].kp", g.get("kp")),
            kv=_num(source, f"actuators[{i}].kv", g.get("kv", 0.0), positive=False),
            armature=_num(source, f"actuators[{i}].armature", g.get("armature", 0.0),
                          positive=False),
        ))
    c = _mapping(source, "contact", data.get("contact", {}))
    solref = c.get("solref", [0.01, 1.0])
    solimp = c.get("solimp", [0.95, 0.99, 0.001])
    if not (isinstance(solref, list) and len(solref) == 2):
        raise RobotError(f"{source}: control.contact.solref: expected 2 numbers")
    if not (isinstance(solimp, list) and len(solimp) == 3):
        raise RobotError(f"{source}: control.contact.solimp: expected 3 numbers")
    contact = ContactParams(
        friction=_num(source, "contact.friction", c.get("friction", 1.0)),
        solref=(_num(source, "contact.solref", solref[0]), _num(source, "contact.solref",
                                                                   solref[1])),
        solimp=(float(solimp[0]), float(solimp[1]), float(solimp[2])),
    )
    w = {**_DEFAULT_WEIGHTS, **_mapping(source, "weights", data.get("weights", {}))}
    weights = TaskWeights(**{k: _num(source, f"weights.{k}", w[k]) for k in _DEFAULT_WEIGHTS})
    b = {**_DEFAULT_FEEDBACK, **_mapping(source, "feedback", data.get("feedback", {}))}
    feedback = FeedbackParams(**{k: _num(source, f"feedback.{k}", b[k], positive=False)
                                 for k in _DEFAULT_FEEDBACK})
    f = {**_DEFAULT_FALL, **_mapping(source, "fall", data.get("fall", {}))}
    fall = FallParams(**{k: _num(source, f"fall.{k}", f[k]) for k in _DEFAULT_FALL})
    return ControlParams(rate=rate, physics_timestep=timestep, nominal_posture=posture,
                         actuators=tuple(groups), contact=contact, weights=weights,
                         feedback=feedback, fall=fall)
