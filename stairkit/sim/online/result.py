"""The result of an on-line walk: :class:`OnlineWalk`, its map frames, and its assembly.

:func:`assemble` turns the state a finished walk loop leaves (:mod:`stairkit.sim.online.walk`)
into the :class:`OnlineWalk`: the executed footsteps as a plan (``footsteps.json``), every
planner invocation, the landing checks, the map given to every invocation
(``map_sequence.npz``), the final map and its error against the true map, and the
recording of the walk (the :class:`~stairkit.sim.recording.WalkRecording` every walk
result embeds, written by ``write_replay_npz``; its metrics by
:func:`stairkit.sim.metrics.walk_metrics`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from stairkit.maps.mapping import MapQuality, MapSnapshot, map_quality
from stairkit.planner.footsteps import FootstepPlan
from stairkit.planner.online.planner import OnlinePlanner
from stairkit.planner.outcome import build_plan
from stairkit.sim.online.checks import LandingCheck
from stairkit.sim.online.timing import Invocation
from stairkit.sim.recording import WalkRecording

__all__ = ["MapFrame", "OnlineWalk", "assemble"]


@dataclass(frozen=True)
class MapFrame:
    """The map given to one planner invocation, and what it returned (map_sequence.npz).

    With ``ceiling``, ``faces`` and the stance the frame holds everything the planner
    read from the walk (the snapshot's arrays and the stance it planned from): an
    invocation can be replayed offline from it
    (:func:`~stairkit.sim.online.replay.replay_frame`).

    Attributes:
        time: Simulated time of the invocation [s].
        heights: (ny, nx) float32 snapshot M_z (NaN unknown).
        plan: (n, 4) footsteps of the returned plan [m, rad].
        kind: The plan's kind.
        ceiling: (ny, nx) float32 free-space ceilings of the snapshot [m] (inf: none), or
            None (not recorded).
        faces: (ny, nx) float32 face bounds of the snapshot [m] (NaN: none), or None.
        stance: (2, 4) the stance planned from: swing then support footstep [m, rad], or
            None.
        support_foot: Foot of the stance's support footstep (0 left, 1 right; -1: none).
        standstill: The invocation was a search standing still (§4.5).
    """

    time: float
    heights: np.ndarray
    plan: np.ndarray
    kind: str
    ceiling: np.ndarray | None = None
    faces: np.ndarray | None = None
    stance: np.ndarray | None = None
    support_foot: int = -1
    standstill: bool = False


@dataclass(frozen=True)
class OnlineWalk:
    """Result of an on-line walk.

    Attributes:
        executed: The footsteps actually walked, as a plan (footsteps.json), each with the
            foot that stepped there (a foot may step twice in a row: ``Swing.from_index``)
            and z the true map's height at its landing (the ground it stood on; the
            plan's z was the robot's map), the swings resampled between them with their
            apexes: the footsteps and swings each landing check judged.
        reached_goal: A support footstep ended in the goal disc.
        reason: Why the walk ended (one line).
        invocations: Every planner invocation (timing, kind, simulated times).
        landings: R1-R3 of every executed step on the true map at its landing.
        frames: The map and plan of every invocation.
        final_map: The reconstructed map at the end.
        map_quality: The final map against the true map at the end (events applied).
        mjcf: Scene XML at the start (replay.npz).
        mode: ``physics`` or ``kinematic``.
        fall: The fall that ended the walk (physics mode), or None.
        recording: The walk at every control tick (time, qpos, CoM, ZMP and their
            references, soles, footsteps, forces; kinematic mode: the ZMP is IS-MPC's,
            no forces).
        landing_errors: (steps,) distance from each landed sole to its footstep [m].
        gait_stops: Steps after which the robot stopped because IS-MPC could not realize
            the preview of the next plan.
        rests: Stops with no valid stopping step: the robot came to rest in the double
            support of its stance (:func:`~stairkit.sim.online.gait.resting`).
        events_held: ``(scheduled, applied (None: never), robot geom)`` of each world
            event held back because its terrain would have appeared inside the robot [s]
            (physics mode; :mod:`~stairkit.sim.event_clearance`).
        events_applied: Scheduled time of each world event applied [s] (a progress
            event's: when its trigger was met).
        events_pending: World events never applied (trigger not met, time not reached,
            or held back to the end).

    ``write_replay_npz`` and ``write_trajectory_ply`` of :mod:`stairkit.export.replay_files`
    take it as any walk result (they read ``recording``).
    """

    executed: FootstepPlan
    reached_goal: bool
    reason: str
    invocations: tuple[Invocation, ...]
    landings: tuple[LandingCheck, ...]
    frames: tuple[MapFrame, ...]
    final_map: MapSnapshot
    map_quality: MapQuality
    mjcf: str
    mode: str
    recording: WalkRecording
    landing_errors: np.ndarray
    gait_stops: int = 0
    fall: str | None = None
    rests: int = 0
    events_held: tuple[tuple[float, float | None, str], ...] = ()
    events_applied: tuple[float, ...] = ()
    events_pending: int = 0

    @property
    def sim_time(self) -> float:
        """Simulated duration [s]."""
        return self.recording.sim_time

    @property
    def replans(self) -> int:
        """Planner invocations."""
        return len(self.invocations)

    @property
    def replan_time_s(self) -> np.ndarray:
        """(replans,) wall time of each invocation [s]."""
        return np.array([i.wall_s for i in self.invocations])

    @property
    def plan_kinds(self) -> tuple[str, ...]:
        """Kind of each invocation's plan (goal, frontier, fallback, stance)."""
        return tuple(i.plan.kind for i in self.invocations)

    @property
    def standstill(self) -> tuple[bool, ...]:
        """Whether each invocation was a search standing still (§4.5)."""
        return tuple(i.standstill for i in self.invocations)

    @property
    def overruns(self) -> int:
        """Budgeted invocations that took longer than their budget."""
        return sum(i.overrun for i in self.invocations)

    @property
    def stalled(self) -> bool:
        """Whether the §4.5 fallback stopped the robot for a search standing still."""
        return any(self.standstill)

    @property
    def landings_ok(self) -> bool:
        """Whether every executed step satisfied R1-R3 on the true map at its landing."""
        return all(c.ok for c in self.landings)


def assemble(world: Any, robot: Any, planner: OnlinePlanner, walker: Any,
             invocations: list[Invocation], frames: list[MapFrame], gait_stops: int,
             walked: list[tuple[int, np.ndarray]], apexes: list[float],
             timing: tuple[float, float], reached: bool, reason: str,
             checks: list[LandingCheck], landing: list[float], mode: str, budget: float,
             seed: int, fall: str | None) -> OnlineWalk:
    """Assemble the :class:`OnlineWalk` of a finished walk loop.

    Args:
        world: The world walked.
        robot: The robot.
        planner: The on-line planner (its problem builds the executed plan).
        walker: The walker (recording, mapper, true map, scene XML).
        invocations: Every planner invocation.
        frames: The map and plan of every invocation.
        gait_stops: Steps after which the robot stopped because IS-MPC could not
            realize the next plan.
        walked: Executed footsteps (foot 0 left / 1 right, pose [m, rad], z on the true
            map at the landing), the two start
            footsteps first; a foot may step twice in a row (after a rest in double
            support): ``footsteps.json`` gives each footstep its own foot.
        apexes: Swing apex of each executed step [m].
        timing: (T_ss, T_ds) [s].
        reached: Whether the goal was reached.
        reason: Why the walk ended.
        checks: R1-R3 of every landing on the true map.
        landing: Distance of each landed sole to its footstep [m].
        mode: ``physics`` or ``kinematic``.
        budget: Planner budget per step [s].
        seed: The walk's seed.
        fall: The fall that ended the walk, or None.
    """
    invs = invocations
    meta = {"world": world.name, "world_sha256": world.sha256, "robot": robot.name,
            "planner": {"name": "online", "criterion": planner.problem.criterion,
                        "budget_s": budget, "seed": seed}}
    result = {"success": reached, "cost": float(len(apexes)), "steps": len(apexes),
              "iterations": int(sum(i.plan.iterations for i in invs)),
              "tree_size": int(max((i.plan.tree_size for i in invs), default=0)),
              "time_s": float(sum(i.wall_s for i in invs)), "replans": len(invs),
              "gait_stops": gait_stops, "reason": reason}
    feet = [foot for foot, _ in walked]
    executed = build_plan(planner.problem, [pose for _, pose in walked], feet[0], apexes,
                          timing, meta, result, feet=feet)
    rec = walker.recording()
    final = walker.mapper.snapshot()
    sim = walker.sim
    return OnlineWalk(
        executed=executed, reached_goal=reached, reason=reason, invocations=tuple(invs),
        landings=tuple(checks), frames=tuple(frames), final_map=final,
        map_quality=map_quality(final.heights, walker.truth.heights), mjcf=walker.mjcf,
        mode=mode, recording=rec, landing_errors=np.array(landing), gait_stops=gait_stops,
        fall=fall, events_held=sim.events_held, events_applied=sim.applied_events,
        events_pending=sim.pending_events)
