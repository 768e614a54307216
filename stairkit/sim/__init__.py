"""MuJoCo physics of the walk: the steppable simulator, its recording, metrics and runners."""

from stairkit.sim.metrics import Landings, WalkMetrics, landings, reached_goal, walk_metrics
from stairkit.sim.options import MODES, MPC_LOOPS, Push, SimOptions, SimState, WalkFall, WalkResult
from stairkit.sim.physics import PhysicsScene, compile_scene
from stairkit.sim.recording import Recorder, WalkRecording
from stairkit.sim.run import WalkOutcome, run_walk
from stairkit.sim.simulate import simulate_walk
from stairkit.sim.simulator import WalkSimulator

__all__ = [
    "MODES",
    "MPC_LOOPS",
    "Landings",
    "PhysicsScene",
    "Push",
    "Recorder",
    "SimOptions",
    "SimState",
    "WalkFall",
    "WalkMetrics",
    "WalkOutcome",
    "WalkRecording",
    "WalkResult",
    "WalkSimulator",
    "compile_scene",
    "landings",
    "reached_goal",
    "run_walk",
    "simulate_walk",
    "walk_metrics",
]
