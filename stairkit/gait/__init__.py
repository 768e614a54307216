"""3D IS-MPC gait generation (paper §3.3): timeline, moving box, MPC, gait."""

from stairkit.gait.timeline import DEFAULT_REST, Phase, Timeline, anglin

__all__ = ["DEFAULT_REST", "Phase", "Timeline", "anglin"]
