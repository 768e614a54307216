"""Which footstep each sole stands on during a walk, and the last landing (fall messages).

Footstep indices count the walk's footsteps: the first swing foot's start footstep is 0,
the support foot's 1, and every touchdown takes the next index (the plan's numbering for
an off-line walk, the executed footsteps' for an on-line one). A sole swinging has -1.
"""

from __future__ import annotations

import numpy as np

from stairkit.control.reference import SUPPORT_LEFT, SUPPORT_RIGHT, WalkReference
from stairkit.sim.falls import LastLanding
from stairkit.sim.metrics import SETTLE

__all__ = ["FootstepTracker"]


class FootstepTracker:
    """Footstep indices from the reference's support, tick by tick.

    Attributes:
        ids: (2,) footstep index of the left and right sole, -1 swinging.
        last_landing: The last footstep landed on, measured ``SETTLE`` after its
            touchdown (``None`` before the first).
    """

    def __init__(self) -> None:
        self.ids = np.array([0, 1], dtype=np.int64)
        self.last_landing: LastLanding | None = None
        self._lifted_once = False
        self._next_id = 2
        self._touchdown = np.full(2, -1, dtype=np.int64)

    def update(self, k: int, soles: np.ndarray, ref: WalkReference) -> None:
        """Advance to tick ``k`` with the measured ``soles`` (2, 4) (x, y, z, yaw)."""
        ids = self.ids
        support = int(ref.support[k])
        contact = (support != SUPPORT_RIGHT, support != SUPPORT_LEFT)
        for foot in range(2):
            if not contact[foot] and ids[foot] >= 0:
                if not self._lifted_once:  # the first swing foot stood on footstep 0
                    ids[:] = (0, 1) if foot == 0 else (1, 0)
                    self._lifted_once = True
                ids[foot] = -1
            elif contact[foot] and ids[foot] < 0:
                ids[foot] = self._next_id
                self._next_id += 1
                self._touchdown[foot] = k
        settle = max(1, int(round(SETTLE / ref.period)))
        for foot in range(2):
            if ids[foot] >= 2 and k - self._touchdown[foot] == settle:
                planned = (ref.left if foot == 0 else ref.right)[k]
                self.last_landing = LastLanding(
                    int(ids[foot]), ("left", "right")[foot],
                    float(np.hypot(*(soles[foot, :2] - planned[:2]))),
                    float(soles[foot, 2] - planned[2]))
