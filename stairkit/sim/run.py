"""One whole walk of a prepared world: gait, scene, control and physics, with stage times."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from stairkit.errors import InputError
from stairkit.sim.metrics import SimulationResult, reached_goal
from stairkit.sim.scene_walk import Walk, prepare_walk, start_mismatch
from stairkit.sim.simulate import SimOptions, WalkFall, simulate_walk

__all__ = ["WalkOutcome", "run_walk"]

_START_TOLERANCE = 0.01  # [m] plan's first stance vs the world's start stance


@dataclass(frozen=True)
class WalkOutcome:
    """A finished walk (fallen or not).

    Attributes:
        result: The recorded walk and its metrics.
        walk: The scene and reference it ran in (``walk.mjcf`` goes into replay.npz).
        gait: The IS-MPC gait of the plan.
        fall: The fall message (time and cause), or ``None``.
        reached_goal: A sole centre ends inside the goal disc (and no fall).
        stage_time: Wall time of each stage [s]: ``gait``, ``scene``, ``simulate``,
            ``simulate_control``, ``simulate_physics``.
        error: The :class:`~stairkit.sim.simulate.WalkFall` raised, or ``None``.
    """

    result: SimulationResult
    walk: Walk
    gait: Any
    fall: str | None
    reached_goal: bool
    stage_time: dict[str, float] = field(default_factory=dict)
    error: WalkFall | None = None


def run_walk(prepared: Any, plan: Any, mode: str = "physics", base_noise: float = 0.0,
             progress: Callable[[float, float], None] | None = None) -> WalkOutcome:
    """Generate the gait of ``plan`` and walk it in the world's scene.

    Args:
        prepared: A :class:`stairkit.maps.prepared.Prepared`-like object (``world``,
            ``robot``, ``emap``).
        plan: The footstep plan; its first stance must be the world's start stance.
        mode: ``physics`` or ``kinematic``.
        base_noise: Noise on the measured base pose [m, rad].
        progress: Called as ``progress(t, duration)`` during the walk.

    Returns:
        The outcome; a fall is reported in it, not raised.

    Raises:
        InputError: If the plan does not start at the world's start stance.
        GaitError: If IS-MPC cannot realize the plan.
        SimulationError: If the physics diverges.
    """
    from stairkit.gait import generate_gait

    world, robot = prepared.world, prepared.robot
    times: dict[str, float] = {}
    clock = time.perf_counter()
    gait = generate_gait(plan, robot)
    times["gait"] = time.perf_counter() - clock
    clock = time.perf_counter()
    walk = prepare_walk(prepared.emap, robot, world, gait)
    times["scene"] = time.perf_counter() - clock
    mismatch = start_mismatch(walk.reference, walk.start_feet)
    if mismatch > _START_TOLERANCE:
        raise InputError(f"plan of {world.name}: its first stance is {mismatch:.3f} m from the "
                         "world's start stance (expected the same feet)")
    error: WalkFall | None = None
    try:
        result = simulate_walk(walk.model, walk.qpos_start, walk.rmodel, walk.reference,
                               gait.timeline, walk.root_body,
                               SimOptions(mode=mode, base_noise=base_noise), progress=progress)
    except WalkFall as exc:
        error, result = exc, exc.result
    times["simulate"] = result.wall_time
    times["simulate_control"] = result.control_time
    times["simulate_physics"] = result.physics_time
    goal = np.asarray(world.goal.center, dtype=np.float64)
    reached = error is None and reached_goal(result, goal, float(world.goal.radius))
    return WalkOutcome(result=result, walk=walk, gait=gait,
                       fall=str(error) if error is not None else None, reached_goal=reached,
                       stage_time=times, error=error)
