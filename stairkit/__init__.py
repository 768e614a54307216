"""stairkit: humanoid motion generation in a world of stairs.

Pipeline (one package per stage, imports flow one way)::

    world -> robot -> maps -> scene -> planner -> gait -> control -> sim -> export -> cli
"""

from stairkit import kernel_cache
from stairkit.errors import StairkitError

kernel_cache.configure()  # numba's cache keyed by the kernel sources (stale callees otherwise)

__all__ = ["StairkitError", "__version__"]
__version__ = "0.1.0"
