"""Off-line footstep planners on a fully known map: RRT* (paper §3.2) and weighted A* (§5)."""

from stairkit.planner.offline.astar import run_astar
from stairkit.planner.offline.rrtstar import run_rrtstar

__all__ = ["run_astar", "run_rrtstar"]
