"""The one random-number generator of the planners: xorshift64*, seeded by splitmix64.

Every random number of a search (sample point, goal-bias draw, primitive choice) comes
from :func:`random_unit` on a one-element ``uint64`` state made by :func:`seed_state`, so
a run of a given iteration count is deterministic and the same in the off-line and
on-line planners.
"""

from __future__ import annotations

import numpy as np

from stairkit.planner.kernels.jit import inner_kernel

__all__ = ["random_unit", "seed_state"]


def seed_state(seed: int) -> np.ndarray:
    """xorshift64* state for ``seed``: one splitmix64 step, never zero."""
    z = (int(seed) + 0x9E3779B97F4A7C15) & 0xFFFFFFFFFFFFFFFF
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & 0xFFFFFFFFFFFFFFFF
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & 0xFFFFFFFFFFFFFFFF
    z ^= z >> 31
    return np.array([z or 1], dtype=np.uint64)


@inner_kernel
def random_unit(rng: np.ndarray) -> float:
    """Next number in [0, 1) of the xorshift64* generator held in ``rng[0]`` (uint64)."""
    x = rng[0]
    x ^= x >> np.uint64(12)
    x ^= x << np.uint64(25)
    x ^= x >> np.uint64(27)
    rng[0] = x
    out = x * np.uint64(0x2545F4914F6CDD1D)
    return float(out >> np.uint64(11)) * (1.0 / 9007199254740992.0)
