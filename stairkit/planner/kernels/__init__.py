"""Compiled kernels of the footstep planners (numba), each beside its readable twin.

The leaf layer of :mod:`stairkit.planner`: grid cells, requirements R1-R3, the swing
engine, edge costs, the metrics mu, gamma and zeta, the random-number generator and the
sample point, the spatial index, the tree storage, the tree edits and the one RRT*
expansion body shared by the off-line and on-line planners. Nothing here imports the
rest of the planner.
"""

__all__: list[str] = []
