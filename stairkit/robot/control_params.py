"""The ``control:`` section of ``robot.yaml``: posture, actuators, contact, controller gains.

Described once by the key table :data:`CONTROL_KEYS` (ranges and defaults written there
only), read by :func:`stairkit.robot.load_robot` with the line of every key, and handed
to the MuJoCo model builder, the kinematic controller and the simulator as frozen
dataclasses.
"""

from __future__ import annotations

import fnmatch
import math
from collections.abc import Mapping
from dataclasses import dataclass, fields
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

from stairkit.errors import RobotError
from stairkit.world.keytable import (
    BOOL,
    NUMBER,
    NUMBER_MAP,
    NUMBERS,
    SECTION,
    SECTION_LIST,
    TEXT,
    Key,
)

if TYPE_CHECKING:
    from stairkit.robot.params import Robot

__all__ = [
    "ActuatorGroup",
    "ContactParams",
    "TaskWeights",
    "FeedbackParams",
    "ToeOffParams",
    "ComplianceParams",
    "FallParams",
    "ControlParams",
    "CONTROL_KEYS",
    "FEEDBACK_DEFAULTS",
    "TOE_OFF_DEFAULTS",
    "COMPLIANCE_DEFAULTS",
    "control_params",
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
        com_lag: Time by which the measured CoM of the servoed robot trails its reference
            (the delay that best fits one to the other on an open-loop walk) [s]; the
            closed-loop IS-MPC trusts the measured state with this time constant
            (:func:`stairkit.sim.mpc_loop.estimate_gain`).
        closed_zmp_scale: The stabilizer's gain when IS-MPC runs closed loop, as a
            fraction of ``zmp_gain``: the re-solved plan starts from the measured CoM, so
            the CoM the stabilizer moves is no longer pulled back to a fixed reference
            (docs/simulation.md, "Gain margin").
    """

    zmp_gain: float
    zmp_filter: float
    com_gain: float
    swing_gain: float
    head_pitch: float
    swing_clearance: float
    com_lag: float = 0.04
    closed_zmp_scale: float = 1.0


@dataclass(frozen=True)
class ToeOffParams:
    """Heel lift of the trailing sole after a long step down (``control.toe_off``).

    When the trailing footstep stands at least ``drop`` above the leading one and at least
    ``reach`` behind it along its own sole, the trailing heel rolls about the toe edge by
    ``pitch`` over the double support, so the rear ankle stays off its dorsiflexion limit
    while the weight moves down (docs/simulation.md, building stairs).

    Attributes:
        pitch: Heel lift [rad]; 0 turns it off.
        drop: Least height of the trailing footstep above the leading one [m].
        reach: Least distance of the trailing footstep behind the leading one [m].
        climb: Before a climbing swing, the trailing heel also lifts, by the least angle
            (at most ``pitch``) that brings its ankle within the leg's reach of the hip
            (:func:`stairkit.control.leg_reach.climb_heel_lift`).
    """

    pitch: float
    drop: float
    reach: float
    climb: bool = False


@dataclass(frozen=True)
class ComplianceParams:
    """Force-level compliance of the soles on the ground (``control.compliance``).

    Foot damping, foot force difference and horizontal admittance of
    :mod:`stairkit.control.compliance` (Kajita et al. 2010; Caron et al. 2019). A zero
    admittance turns its part off; all zero (the default): no compliance.

    Attributes:
        cop_admittance: Sole tilt rate per unit of ground-torque error [rad/(s N m)].
        dfz_admittance: Sole height-difference rate per unit of vertical-force-difference
            error [m/(s N)].
        horizontal_admittance: Sole horizontal rate per unit of internal force [m/(s N)].
        tilt_limit: Largest tilt offset [rad].
        height_limit: Largest height offset of a sole [m].
        horizontal_limit: Largest horizontal offset of a sole [m].
        leak: Time constant by which an offset returns to zero [s].
        swing_leak: The same while its sole is in the air [s].
    """

    cop_admittance: float = 0.0
    dfz_admittance: float = 0.0
    horizontal_admittance: float = 0.0
    tilt_limit: float = 0.1
    height_limit: float = 0.02
    horizontal_limit: float = 0.02
    leak: float = 0.5
    swing_leak: float = 0.05

    @property
    def active(self) -> bool:
        """Whether any part is on."""
        return (self.cop_admittance > 0.0 or self.dfz_admittance > 0.0
                or self.horizontal_admittance > 0.0)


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
        torso_link: URDF link whose orientation the torso task controls.
        toe_off: Heel lift of the trailing sole after a long step down.
        compliance: Force-level compliance of the soles on the ground (off by default).
    """

    rate: float
    physics_timestep: float
    nominal_posture: dict[str, float]
    actuators: tuple[ActuatorGroup, ...]
    contact: ContactParams
    weights: TaskWeights
    feedback: FeedbackParams
    fall: FallParams
    toe_off: ToeOffParams
    torso_link: str = "torso"
    compliance: ComplianceParams = ComplianceParams()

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
_BIG = 1.0e6  # largest gain, weight or force accepted


def _rows(names_defaults: Mapping[str, float], doc: str, low: float, above: bool,
          high: float = _BIG) -> tuple[Key, ...]:
    return tuple(Key(name, NUMBER, doc, default=value, low=low, above=above, high=high)
                 for name, value in names_defaults.items())


_ACTUATOR_KEYS = (
    Key("joints", TEXT, "an fnmatch pattern of joint names", max_len=200),
    Key("kp", NUMBER, "the position gain [N m/rad]", low=0.0, above=True, high=_BIG),
    Key("kv", NUMBER, "the damping [N m s/rad]", default=0.0, low=0.0, high=_BIG),
    Key("armature", NUMBER, "the rotor inertia [kg m^2]", default=0.0, low=0.0, high=_BIG),
)
_CONTACT_KEYS = (
    Key("friction", NUMBER, "the sole friction", default=1.0, low=0.0, above=True, high=100.0),
    Key("solref", NUMBERS, "[time constant, damping ratio]", default=(0.01, 1.0), length=2,
        low=0.0, above=True, high=100.0),
    Key("solimp", NUMBERS, "[d0, dwidth, width]", default=(0.95, 0.99, 0.001), length=3,
        low=0.0, high=1.0),
)
_WEIGHT_KEYS = _rows({"com": 10.0, "feet": 10.0, "torso": 1.0, "head": 0.1, "posture": 1e-3,
                      "posture_arms": 1.0, "damping": 1e-4, "gain": 20.0},
                     "a task weight or gain", 0.0, True)
#: Defaults of ``control.feedback`` (also :class:`stairkit.control.options.ControllerOptions`').
FEEDBACK_DEFAULTS = MappingProxyType({
    "zmp_gain": 5.0, "zmp_filter": 0.1, "com_gain": 0.0, "swing_gain": 1.0, "head_pitch": 0.35,
    "swing_clearance": 0.03, "com_lag": 0.04, "closed_zmp_scale": 1.0})
#: Defaults of ``control.toe_off`` (idem).
TOE_OFF_DEFAULTS = MappingProxyType({"pitch": 0.3, "drop": 0.10, "reach": 0.26})
_FEEDBACK_KEYS = _rows(FEEDBACK_DEFAULTS, "a feedback gain", 0.0, False)
_TOE_OFF_KEYS = (
    Key("pitch", NUMBER, "the heel lift [rad] (0: off)", default=TOE_OFF_DEFAULTS["pitch"],
        low=0.0, high=1.0),
    Key("drop", NUMBER, "the least height of the trailing footstep above the leading one [m]",
        default=TOE_OFF_DEFAULTS["drop"], low=0.0, high=1.0),
    Key("reach", NUMBER, "the least distance of the trailing footstep behind the leading one "
        "[m]", default=TOE_OFF_DEFAULTS["reach"], low=0.0, high=2.0),
    Key("climb", BOOL, "true or false: the trailing heel also lifts before a climbing swing, "
        "by the least angle (at most `pitch`) that brings its ankle within the leg's reach "
        "(docs/simulation.md, \"The reach at the trailing lift-off\")", default=False),
)
#: Defaults of ``control.compliance`` (:class:`ComplianceParams`' own).
COMPLIANCE_DEFAULTS = MappingProxyType({f.name: f.default for f in fields(ComplianceParams)})
_COMPLIANCE_KEYS = (
    Key("cop_admittance", NUMBER, "the foot damping admittance [rad/(s N m)] (0: off)",
        default=COMPLIANCE_DEFAULTS["cop_admittance"], low=0.0, high=1.0),
    Key("dfz_admittance", NUMBER, "the force difference admittance [m/(s N)] (0: off)",
        default=COMPLIANCE_DEFAULTS["dfz_admittance"], low=0.0, high=0.1),
    Key("horizontal_admittance", NUMBER, "the horizontal admittance [m/(s N)] (0: off)",
        default=COMPLIANCE_DEFAULTS["horizontal_admittance"], low=0.0, high=0.1),
    Key("tilt_limit", NUMBER, "the largest tilt offset [rad]",
        default=COMPLIANCE_DEFAULTS["tilt_limit"], low=0.0, high=0.5),
    Key("height_limit", NUMBER, "the largest height offset [m]",
        default=COMPLIANCE_DEFAULTS["height_limit"], low=0.0, high=0.1),
    Key("horizontal_limit", NUMBER, "the largest horizontal offset [m]",
        default=COMPLIANCE_DEFAULTS["horizontal_limit"], low=0.0, high=0.1),
    Key("leak", NUMBER, "the time constant back to zero [s]",
        default=COMPLIANCE_DEFAULTS["leak"], low=0.0, above=True, high=100.0),
    Key("swing_leak", NUMBER, "the time constant back to zero in the air [s]",
        default=COMPLIANCE_DEFAULTS["swing_leak"], low=0.0, above=True, high=100.0),
)
_FALL_KEYS = _rows({"base_drop": 0.25, "max_tilt": 0.8, "landing_tolerance": 0.06,
                    "contact_force": 40.0}, "a fall threshold", 0.0, True)

#: ``control``: every key of the section (robot.yaml).
CONTROL_KEYS = (
    Key("rate", NUMBER, "the controller rate [Hz]", low=1.0, high=10_000.0),
    Key("physics_timestep", NUMBER, "the MuJoCo step [s]", low=1e-5, high=0.1),
    Key("torso_link", TEXT, "the torso link of the URDF", default="torso", max_len=200),
    Key("nominal_posture", NUMBER_MAP, "joint angles [rad]", default={}, low=-2 * math.pi,
        high=2 * math.pi, max_len=1000),
    Key("actuators", SECTION_LIST, "a list of {joints, kp, kv, armature}", max_len=1000,
        table=_ACTUATOR_KEYS),
    Key("contact", SECTION, "a mapping", default={}, table=_CONTACT_KEYS),
    Key("weights", SECTION, "a mapping", default={}, table=_WEIGHT_KEYS),
    Key("feedback", SECTION, "a mapping", default={}, table=_FEEDBACK_KEYS),
    Key("fall", SECTION, "a mapping", default={}, table=_FALL_KEYS),
    Key("toe_off", SECTION, "a mapping", default={}, table=_TOE_OFF_KEYS),
    Key("compliance", SECTION, "a mapping", default={}, table=_COMPLIANCE_KEYS),
)


def _expand_posture(data: dict[str, float]) -> dict[str, float]:
    posture: dict[str, float] = {}
    for name, angle in data.items():
        if name.startswith(_UNSIDED):
            posture[name] = angle
            continue
        sign = -1.0 if name.endswith(_MIRRORED) else 1.0
        posture[f"l_{name}"] = angle
        posture[f"r_{name}"] = sign * angle
    return posture


def control_params(values: dict[str, Any]) -> ControlParams:
    """The section from the validated values of :data:`CONTROL_KEYS`."""
    contact = values["contact"]
    solref, solimp = contact["solref"], contact["solimp"]
    return ControlParams(
        rate=values["rate"], physics_timestep=values["physics_timestep"],
        nominal_posture=_expand_posture(values["nominal_posture"]),
        actuators=tuple(ActuatorGroup(pattern=g["joints"], kp=g["kp"], kv=g["kv"],
                                      armature=g["armature"]) for g in values["actuators"]),
        contact=ContactParams(friction=contact["friction"], solref=(solref[0], solref[1]),
                              solimp=(solimp[0], solimp[1], solimp[2])),
        weights=TaskWeights(**{f.name: values["weights"][f.name] for f in fields(TaskWeights)}),
        feedback=FeedbackParams(**{f.name: values["feedback"][f.name]
                                   for f in fields(FeedbackParams)}),
        fall=FallParams(**{f.name: values["fall"][f.name] for f in fields(FallParams)}),
        torso_link=values["torso_link"],
        toe_off=ToeOffParams(**values["toe_off"]),
        compliance=ComplianceParams(**values["compliance"]),
    )


def load_control_params(robot: Robot) -> ControlParams:
    """The ``control`` section of a loaded robot (validated by :func:`load_robot`).

    Raises:
        RobotError: If the robot folder has no ``control`` section (planning-only robots
            load without one; simulating needs it).
    """
    if robot.control is None:
        raise RobotError(f"{robot.folder / 'robot.yaml'}:1: control: missing section "
                         "(expected rate, physics_timestep, actuators, ...)")
    return robot.control
