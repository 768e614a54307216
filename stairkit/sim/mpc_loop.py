"""Closed-loop IS-MPC (paper Fig. 2): one QP per control tick from the estimated CoM state.

The walk's :class:`~stairkit.gait.ismpc.IsMpc` (the fast path, ``gait/mpc_fast.py``) is
re-solved at every tick from the CoM state estimated as IS-MPC's own prediction corrected
by ``feedback`` times the measured error, horizontally (the measured CoM height of the
servoed robot sits millimetres off the LIP's and would make the vertical constraints
infeasible); the ZMP state is IS-MPC's own. Its first input gives the CoM reference of
the tick. When the estimated state has no feasible plan within the moving box, the tick
goes on from the prediction (recursively feasible, §3.3) and is counted.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from stairkit.errors import GaitError

__all__ = ["MAX_ITER", "MpcLoop"]

#: Active-set iteration limit of a closed-loop tick. A measured state without a feasible
#: plan is then given up in milliseconds: measured on a 4-step flat walk, 130-504 of 700
#: ticks fell back; at 200 iterations IS-MPC took 480 s of the walk, at 30 iterations
#: 12 s, with the same landings (``docs/simulation.md``, closed-loop IS-MPC).
MAX_ITER = 30


class MpcLoop:
    """The IS-MPC solvers of the fed references and the state they carry between ticks.

    Args:
        feedback: Weight in [0, 1] of the measured CoM error in the estimated state.
    """

    def __init__(self, feedback: float) -> None:
        self.feedback = float(feedback)
        self.fallbacks = 0
        self._segments: list[tuple[int, int, Any, int]] = []
        self._predicted: Any | None = None

    def add(self, start: int, end: int, mpc: Any, mpc_tick: int) -> None:
        """Ticks ``start .. end - 1`` of the walk are IS-MPC ticks ``mpc_tick ..`` of ``mpc``."""
        self._segments.append((start, end, mpc, mpc_tick))

    def tick(self, k: int, com: np.ndarray, com_vel: np.ndarray, controller: Any) -> None:
        """Re-solve at walk tick ``k`` and set the controller's CoM reference of that tick.

        Args:
            k: Walk tick.
            com: (3,) measured CoM [m].
            com_vel: (3,) measured CoM velocity [m/s].
            controller: The :class:`~stairkit.control.controller.KinematicController`.
        """
        from stairkit.gait.ismpc import MpcState

        ref = controller.reference
        segment = next((s for s in self._segments if s[0] <= k < s[1]), None)
        if segment is None:
            self._predicted = None
            return
        start, _, mpc, tick0 = segment
        predicted = self._predicted
        if predicted is None:
            predicted = MpcState(ref.com[k].copy(), ref.com_vel[k].copy(), ref.zmp[k].copy())
        est_com = np.array(predicted.com, dtype=np.float64)
        est_vel = np.array(predicted.com_vel, dtype=np.float64)
        est_com[:2] += self.feedback * (com[:2] - est_com[:2])
        est_vel[:2] += self.feedback * (com_vel[:2] - est_vel[:2])
        now = MpcState(est_com, est_vel, np.asarray(predicted.zmp, dtype=np.float64))
        try:
            try:
                out = mpc.step(now, tick0 + k - start)
            except GaitError:
                self.fallbacks += 1
                now = predicted
                out = mpc.step(now, tick0 + k - start)
        except GaitError:
            self._predicted = None
            return
        controller.set_com_reference(k, now.com, (out.next_state.com - now.com) / ref.period)
        ref.zmp[k] = now.zmp
        self._predicted = out.next_state
