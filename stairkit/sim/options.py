"""Options and results of a simulated walk (the records :class:`WalkSimulator` uses)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from stairkit.errors import FallError, SimulationError
from stairkit.sim.metrics import WalkMetrics
from stairkit.sim.recording import WalkRecording

__all__ = ["MODES", "MPC_LOOPS", "Push", "SimOptions", "SimState", "WalkFall", "WalkResult"]

#: Simulation modes.
MODES = ("physics", "kinematic")
#: How IS-MPC runs during the walk: ``open`` (the gait computed before the walk is the
#: CoM reference) or ``closed`` (re-solved every tick from the measured CoM).
MPC_LOOPS = ("open", "closed")


@dataclass(frozen=True)
class Push:
    """An external force on a robot body for a while (world frame).

    Attributes:
        time: Start [s].
        duration: Duration [s].
        force: (fx, fy, fz) [N].
        body: MuJoCo body name; ``None`` for the robot's torso.
    """

    time: float
    duration: float
    force: tuple[float, float, float]
    body: str | None = None

    def active(self, t: float) -> bool:
        """Whether the push acts at time ``t``."""
        return self.time <= t < self.time + self.duration


@dataclass(frozen=True)
class SimOptions:
    """Options of a simulated walk.

    Attributes:
        mode: ``physics`` or ``kinematic``.
        base_noise: Standard deviation of the noise on the measured base position [m]
            and orientation [rad] (localization error); 0 for ground truth.
        joint_noise: Standard deviation of the joint encoder noise [rad].
        seed: Seed of the noise.
        detect_falls: Stop on a fall (physics mode).
        pushes: External pushes (tests of the fall detector, robustness suite).
        mpc_loop: ``open`` or ``closed`` (see :data:`MPC_LOOPS`; closed needs the IS-MPC
            handed to :meth:`WalkSimulator.feed`).
        mpc_feedback: Weight in [0, 1] of the measured CoM position and velocity against
            IS-MPC's own prediction in the closed-loop initial state, per control tick;
            ``None``: the robot's, from the lag of its measured CoM
            (:func:`stairkit.sim.mpc_loop.estimate_gain`, ``control.feedback.com_lag``).
        shape_swings: Off-line walks follow terrain-shaped swing heights instead of the
            plan's fixed-apex ones (:mod:`stairkit.control.swing_shape`).
    """

    mode: str = "physics"
    base_noise: float = 0.0
    joint_noise: float = 0.0
    seed: int = 0
    detect_falls: bool = True
    pushes: tuple[Push, ...] = ()
    mpc_loop: str = "open"
    mpc_feedback: float | None = None
    shape_swings: bool = True

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise SimulationError(f"mode {self.mode!r}: expected one of {', '.join(MODES)}")
        if self.mpc_loop not in MPC_LOOPS:
            raise SimulationError(f"mpc_loop {self.mpc_loop!r}: expected one of "
                                  f"{', '.join(MPC_LOOPS)}")
        if self.mpc_feedback is not None and not 0.0 <= self.mpc_feedback <= 1.0:
            raise SimulationError(f"mpc_feedback {self.mpc_feedback!r}: expected a weight "
                                  "in [0, 1]")
        if self.base_noise < 0 or self.joint_noise < 0:
            raise SimulationError("base_noise, joint_noise: expected non-negative numbers")


@dataclass(frozen=True)
class SimState:
    """The simulated robot after a tick's read-out (world frame).

    Attributes:
        tick: Control tick index.
        time: Simulated time [s].
        qpos: (nq,) MuJoCo configuration (a copy).
        q: (nq_pin,) Pinocchio configuration (free flyer first: x, y, z, qx, qy, qz, qw).
        base_position: (3,) floating-base position [m].
        base_rotation: (3, 3) floating-base orientation.
        com: (3,) CoM [m].
        com_vel: (3,) CoM velocity [m/s].
        zmp: (3,) centre of pressure of the sole contacts, NaN without contact [m].
        soles: (2, 4) left and right sole (x, y, z, yaw) [m, rad].
        foot_force: (2, 3) ground force on the left and right soles [N].
        loaded: (2,) bool, each sole bears at least 10 % of the weight.
        footstep: (2,) footstep index each sole stands on (reference), -1 swinging.
        other_force: Largest force on a non-sole robot geom touching the terrain [N].
    """

    tick: int
    time: float
    qpos: np.ndarray
    q: np.ndarray
    base_position: np.ndarray
    base_rotation: np.ndarray
    com: np.ndarray
    com_vel: np.ndarray
    zmp: np.ndarray
    soles: np.ndarray
    foot_force: np.ndarray
    loaded: np.ndarray
    footstep: np.ndarray
    other_force: float


@dataclass(frozen=True)
class WalkResult:
    """A finished (or stopped) walk: its recording, metrics and timing.

    Attributes:
        recording: Every sampled quantity.
        metrics: Its metrics (:func:`stairkit.sim.metrics.walk_metrics`).
        fall: The fall message (time, cause, last footstep and its landing error), or
            ``None``.
        fall_cause: One of :data:`stairkit.sim.falls.FALL_CAUSES`, or ``None``.
        wall_time: Wall time of the loop [s].
        control_time: Of which in the controller [s].
        physics_time: Of which stepping MuJoCo [s].
        mpc_time: Of which re-solving IS-MPC (closed loop) [s].
        mpc_loop: ``open`` or ``closed``.
        mpc_fallbacks: Closed-loop ticks whose QP failed (the open-loop reference was
            used for them).
        events: Times of the world events applied to the scene [s].
        events_held: ``(scheduled, applied (None: never), robot geom)`` of each event held
            back because its terrain would have appeared inside the robot [s].
    """

    recording: WalkRecording
    metrics: WalkMetrics
    fall: str | None = None
    fall_cause: str | None = None
    wall_time: float = 0.0
    control_time: float = 0.0
    physics_time: float = 0.0
    mpc_time: float = 0.0
    mpc_loop: str = "open"
    mpc_fallbacks: int = 0
    events: tuple[float, ...] = field(default_factory=tuple)
    events_held: tuple[tuple[float, float | None, str], ...] = field(default_factory=tuple)

    @property
    def real_time_factor(self) -> float:
        """Simulated time over wall time."""
        sim = self.recording.sim_time
        return sim / self.wall_time if self.wall_time > 0 else float("inf")

    def summary(self) -> dict[str, Any]:
        """Metrics, timing and fall as JSON-ready numbers (``replay.npz``'s ``metrics``)."""
        return self.metrics.as_dict() | {
            "wall_time_s": self.wall_time, "real_time_factor": self.real_time_factor,
            "control_time_s": self.control_time, "physics_time_s": self.physics_time,
            "mpc_time_s": self.mpc_time, "mpc_loop": self.mpc_loop,
            "mpc_fallbacks": self.mpc_fallbacks, "events_applied_s": list(self.events),
            "events_held": [{"scheduled_s": a, "applied_s": b, "robot_geom": g}
                            for a, b, g in self.events_held],
            "fall": self.fall, "fall_cause": self.fall_cause,
        }


class WalkFall(FallError):
    """A fall, with the walk recorded up to it (``result``)."""

    def __init__(self, message: str, result: WalkResult) -> None:
        super().__init__(message)
        self.result = result
