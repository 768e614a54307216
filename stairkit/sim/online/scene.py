"""The kinematic on-line walker: the steppable simulator in ``kinematic`` mode.

:class:`Walker` is :class:`~stairkit.sim.online.physics.SimWalker` with the
:class:`~stairkit.sim.simulator.WalkSimulator` in ``kinematic`` mode (the robot's
configuration is the gaze controller's output, no physics): the same simulator, scene
compilation (:meth:`~stairkit.sim.physics.PhysicsScene.from_grid`), world events
(:meth:`~stairkit.sim.simulator.WalkSimulator.schedule_event`), footstep tracking and
recording as the physics on-line walk and the off-line walk. Each step's reference is
fed to the simulator as it is generated and walked tick by tick; standing still is a
fed double-support reference. Its recording's ZMP is the reference's (IS-MPC's) and its
forces are zero.
"""

from __future__ import annotations

from typing import Any

from stairkit.robot.online_params import OnlineSection
from stairkit.sim.online.physics import SimWalker

__all__ = ["Walker"]


class Walker(SimWalker):
    """The on-line walk's robot in ``kinematic`` mode (:class:`SimWalker`'s interface).

    Args:
        world: The world (map, start, events).
        robot: The robot.
        section: The robot's ``online`` block.
        seed: Seed of the camera noise.
    """

    def __init__(self, world: Any, robot: Any, section: OnlineSection, seed: int) -> None:
        super().__init__(world, robot, section, seed, mode="kinematic")
