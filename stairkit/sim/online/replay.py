"""One invocation of an on-line walk replayed offline from its recorded frame.

A walk's ``map_sequence.npz`` keeps, per invocation, what the planner read: the snapshot's
heights, free-space ceilings and face bounds and the stance it planned from
(:class:`~stairkit.sim.online.result.MapFrame`). :func:`replay_frame` gives that snapshot
and stance to a fresh :class:`~stairkit.planner.online.OnlinePlanner` of the walk's robot
and goal: a stall (no subgoal) can be studied without walking again. The walk's planner
also carried its tree and its frontier views from the invocations before; the replay
starts from the stance alone, as the first invocation of a walk does (a stall whose
known map has no subgoal from that stance has none for a fresh tree either, within the
iterations given).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from stairkit.errors import InputError
from stairkit.maps.mapping import MapSnapshot
from stairkit.planner.online import OnlinePlan, OnlinePlanner, Stance
from stairkit.sim.online.result import MapFrame

__all__ = ["frame_snapshot", "frame_stance", "replay_frame"]


def frame_snapshot(frame: MapFrame, origin: np.ndarray, resolution: float) -> MapSnapshot:
    """The snapshot the planner read at ``frame`` (heights, ceilings, face bounds)."""
    return MapSnapshot(heights=np.asarray(frame.heights, dtype=np.float32),
                       origin=np.asarray(origin, dtype=np.float64),
                       resolution=float(resolution),
                       ceiling=None if frame.ceiling is None
                       else np.asarray(frame.ceiling, dtype=np.float32),
                       faces=None if frame.faces is None
                       else np.asarray(frame.faces, dtype=np.float32))


def frame_stance(frame: MapFrame) -> Stance:
    """The stance the invocation of ``frame`` planned from.

    Raises:
        InputError: If the frame has no stance (a file written before it was recorded).
    """
    if frame.stance is None or frame.support_foot not in (0, 1):
        raise InputError(f"map frame at t = {frame.time:.2f} s has no stance recorded (a map "
                         "sequence written before stances were kept cannot be replayed)")
    stance = np.asarray(frame.stance, dtype=np.float64)
    return Stance(stance[0].copy(), stance[1].copy(), int(frame.support_foot))


def replay_frame(robot: Any, goal: tuple[Any, float], frame: MapFrame, origin: np.ndarray,
                 resolution: float, iterations: int, seed: int = 0,
                 until_found: bool | None = None) -> OnlinePlan:
    """Invocation ``frame`` of a walk, replayed by a fresh planner.

    Args:
        robot: The walk's robot (planner numbers, on-line parameters, sole).
        goal: (centre (x, y), radius) of the goal disc [m].
        frame: The recorded invocation (with its ceiling and stance).
        origin: (2,) grid corner of the walk's maps [m].
        resolution: Cell side [m].
        iterations: Expansion iterations.
        seed: Planner seed.
        until_found: As :meth:`OnlinePlanner.replan` (default: a §4.5 search when the
            frame was one).

    Raises:
        InputError: If the frame has no stance.
    """
    stance = frame_stance(frame)
    heights = np.asarray(frame.heights)
    planner = OnlinePlanner(robot.planner, robot.online.planner, robot.foot_size,
                            (float(origin[0]), float(origin[1])), heights.shape,
                            float(resolution), (float(goal[0][0]), float(goal[0][1])),
                            float(goal[1]), seed=seed)
    search = frame.standstill if until_found is None else until_found
    return planner.replan(stance, None, frame_snapshot(frame, origin, resolution),
                          iterations=int(iterations), until_found=bool(search))
