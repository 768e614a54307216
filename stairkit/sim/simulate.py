"""Whole-reference walks in one call (a :class:`WalkSimulator` fed once and run).

:func:`simulate_walk` is what the off-line walk and the tests call when the whole
reference is known before the walk; the on-line walk drives the simulator itself.
"""

from __future__ import annotations

from collections.abc import Callable

from stairkit.control.reference import WalkReference
from stairkit.robot.model import RobotModel
from stairkit.sim.options import SimOptions, WalkResult
from stairkit.sim.physics import PhysicsScene
from stairkit.sim.simulator import WalkSimulator
from stairkit.world.events import Trigger

__all__ = ["simulate_walk"]


def simulate_walk(scene: PhysicsScene, rmodel: RobotModel, reference: WalkReference,
                  options: SimOptions | None = None, mpc: object | None = None,
                  progress: Callable[[float, float], None] | None = None,
                  events: tuple[tuple[float, Callable[[], PhysicsScene], Trigger | None], ...] = ()
                  ) -> WalkResult:
    """Walk ``reference`` in ``scene`` from its start configuration.

    Args:
        scene: The compiled scene (physics options applied).
        rmodel: The robot model.
        reference: Controller reference of the whole walk.
        options: Simulation options.
        mpc: The walk's :class:`stairkit.gait.ismpc.IsMpc` (its tick k is the
            reference's sample k), re-solved every tick when ``options.mpc_loop`` is
            ``closed``.
        progress: Called as ``progress(t, duration)`` every simulated second.
        events: ``(time, build scene, trigger)``: the terrain changes at those times (or
            when a progress event's trigger is met; trigger None: a timed event).

    Returns:
        The recorded walk, its metrics and timing.

    Raises:
        WalkFall: The robot fell (the message names the time, the cause and the last
            footstep; ``result`` holds the walk up to the fall).
        SimulationError: The physics diverged or the model lacks the robot.
    """
    sim = WalkSimulator(scene, rmodel, options)
    for at, build, when in events:
        sim.schedule_event(at, build, when)
    sim.feed(reference, mpc=mpc)
    return sim.run(progress)
