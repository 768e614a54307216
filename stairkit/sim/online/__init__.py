"""The on-line walk of §4: camera, mapping, sensor-based planning during the step, gait.

One concept per module:

* :mod:`~stairkit.sim.online.walk`: the walk loop (:func:`run_online_walk`);
* :mod:`~stairkit.sim.online.timing`: the planner's worker thread and its invocations;
* :mod:`~stairkit.sim.online.gait`: IS-MPC of one step and the previews of a plan;
* :mod:`~stairkit.sim.online.stop`: the step that stops the walking robot;
* :mod:`~stairkit.sim.online.checks`: R1-R3 of executed steps on the true map;
* :mod:`~stairkit.sim.online.physics`: the physics walker (MuJoCo, the off-line simulator);
* :mod:`~stairkit.sim.online.scene`: the kinematic walker and its scene;
* :mod:`~stairkit.sim.online.reach`: the robot's measured horizontal reach;
* :mod:`~stairkit.sim.online.result`: the walk's result (:class:`OnlineWalk`).
"""

from stairkit.sim.online.checks import LandingCheck, check_landing
from stairkit.sim.online.reach import MEASURED_REACH, body_reach
from stairkit.sim.online.result import MapFrame, OnlineWalk
from stairkit.sim.online.timing import Invocation
from stairkit.sim.online.walk import ONLINE_MODES, run_online_walk

__all__ = [
    "MEASURED_REACH",
    "ONLINE_MODES",
    "Invocation",
    "LandingCheck",
    "MapFrame",
    "OnlineWalk",
    "body_reach",
    "check_landing",
    "run_online_walk",
]
