"""MuJoCo physics of the walk: simulation loop, contacts, falls, metrics, whole-walk runner."""

from stairkit.sim.metrics import SimulationResult, reached_goal
from stairkit.sim.run import WalkOutcome, run_walk
from stairkit.sim.simulate import MODES, SimOptions, WalkFall, simulate_walk

__all__ = [
    "MODES",
    "SimOptions",
    "SimulationResult",
    "WalkFall",
    "WalkOutcome",
    "reached_goal",
    "run_walk",
    "simulate_walk",
]
