"""One whole walk of a prepared world: gait, scene, control and physics, with stage times.

World ``events`` are applied to the physics scene during the walk, at their times (the
same schedule as the on-line walk): the terrain is rasterized after the event and the
scene rebuilt, the robot's state carried over; a plan made before the event meets the
new world.
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from stairkit.errors import InputError, SimulationError
from stairkit.sim.metrics import reached_goal
from stairkit.sim.mpc_loop import MAX_ITER
from stairkit.sim.options import SimOptions, WalkFall, WalkResult
from stairkit.sim.physics import PhysicsScene
from stairkit.sim.scene_walk import Walk, prepare_walk, start_mismatch
from stairkit.sim.simulate import simulate_walk

__all__ = ["WalkOutcome", "event_scenes", "run_walk"]

_START_TOLERANCE = 0.01  # [m] plan's first stance vs the world's start stance


@dataclass(frozen=True)
class WalkOutcome:
    """A finished walk (fallen or not).

    Attributes:
        result: The recorded walk, its metrics and timing.
        walk: The scene and reference it ran in (``walk.mjcf`` goes into replay.npz).
        gait: The IS-MPC gait of the plan.
        fall: The fall message (time, cause, last footstep), or ``None``.
        reached_goal: A sole centre ends inside the goal disc (and no fall).
        stage_time: Wall time of each stage [s]: ``gait``, ``scene``, ``simulate``,
            ``simulate_control``, ``simulate_physics``, ``simulate_mpc``.
        error: The :class:`~stairkit.sim.options.WalkFall` raised, or ``None``.
    """

    result: WalkResult
    walk: Walk
    gait: Any
    fall: str | None
    reached_goal: bool
    stage_time: dict[str, float] = field(default_factory=dict)
    error: WalkFall | None = None


def event_scenes(world: Any, robot: Any, control: Any
                 ) -> tuple[tuple[float, Callable[[], PhysicsScene], Any], ...]:
    """``(time, build scene, trigger)`` of every world event, in the order they apply.

    Scene i is the terrain after the first i + 1 events; ``trigger`` is a progress
    event's :class:`~stairkit.world.events.Trigger` (its time inf), else None.
    """
    from stairkit.maps.rasterize import rasterize, rasterize_patches

    @functools.cache
    def first_terrain() -> Any:
        # the start stance of the first terrain: an event may cover the start since
        return rasterize(world)

    def builder(count: int) -> Callable[[], PhysicsScene]:
        return lambda: PhysicsScene.from_grid(
            rasterize_patches(world.map, world.patches_after(count)), robot, world.start,
            control, name=world.name, stance_map=first_terrain())

    events = tuple(getattr(world, "events", ()))
    return tuple((float(e.at), builder(i + 1), e.when) for i, e in enumerate(events))


def run_walk(prepared: Any, plan: Any, mode: str = "physics", base_noise: float = 0.0,
             progress: Callable[[float, float], None] | None = None,
             options: SimOptions | None = None,
             on_gait: Callable[[Any], None] | None = None) -> WalkOutcome:
    """Generate the gait of ``plan`` and walk it in the world's scene.

    Args:
        prepared: A :class:`stairkit.maps.prepared.Prepared`-like object (``world``,
            ``robot``, ``emap``).
        plan: The footstep plan; its first stance must be the world's start stance. Its
            swings are reshaped to the terrain under them (``options.shape_swings``).
        mode: ``physics`` or ``kinematic`` (ignored when ``options`` is given).
        base_noise: Noise on the measured base pose [m, rad] (idem).
        progress: Called as ``progress(t, duration)`` during the walk.
        options: Every simulation option (pushes, noise, closed-loop IS-MPC).
        on_gait: Called with the gait as soon as it is generated, before the walk
            (``simulate`` starts drawing ``gait.png`` there).

    Returns:
        The outcome; a fall is reported in it, not raised.

    Raises:
        InputError: If the plan does not start at the world's start stance.
        GaitError: If IS-MPC cannot realize the plan.
        SimulationError: If the physics diverges.
    """
    from stairkit.gait import generate_gait
    from stairkit.gait.ismpc import IsMpc

    opts = options or SimOptions(mode=mode, base_noise=base_noise)
    world, robot = prepared.world, prepared.robot
    times: dict[str, float] = {}
    clock = time.perf_counter()
    floors: tuple[np.ndarray, ...] = ()
    if opts.shape_swings:
        from stairkit.control.swing_shape import shape_plan_swings

        shaped = shape_plan_swings(plan, prepared.emap, robot)
        plan, floors = shaped.plan, shaped.floors
    gait = generate_gait(plan, robot)
    times["gait"] = time.perf_counter() - clock
    if on_gait is not None:
        on_gait(gait)
    clock = time.perf_counter()
    walk = prepare_walk(prepared.emap, robot, world, gait, floors)
    events = event_scenes(world, robot, walk.rmodel.control)
    times["scene"] = time.perf_counter() - clock
    mismatch = start_mismatch(walk.reference, walk.scene.start_feet)
    if mismatch > _START_TOLERANCE:
        raise InputError(f"plan of {world.name}: its first stance is {mismatch:.3f} m from the "
                         "world's start stance (expected the same feet)")
    mpc = None
    if opts.mpc_loop == "closed":
        if abs(gait.delta - walk.reference.period) > 1e-9:
            raise SimulationError(f"closed-loop IS-MPC: the gait's delta ({gait.delta:g} s) "
                                  f"differs from the control period ({walk.reference.period:g} s)")
        mpc = IsMpc(plan, robot, max_iter=MAX_ITER)
    error: WalkFall | None = None
    try:
        result = simulate_walk(walk.scene, walk.rmodel, walk.reference, opts, mpc=mpc,
                               progress=progress, events=events)
    except WalkFall as exc:
        error, result = exc, exc.result
    times["simulate"] = result.wall_time
    times["simulate_control"] = result.control_time
    times["simulate_physics"] = result.physics_time
    times["simulate_mpc"] = result.mpc_time
    goal = np.asarray(world.goal.center, dtype=np.float64)
    reached = error is None and reached_goal(result.recording, goal, float(world.goal.radius))
    return WalkOutcome(result=result, walk=walk, gait=gait,
                       fall=str(error) if error is not None else None, reached_goal=reached,
                       stage_time=times, error=error)
