"""Closed-loop IS-MPC (paper Fig. 2): one QP per control tick from the estimated CoM state.

The walk's :class:`~stairkit.gait.ismpc.IsMpc` (the fast path, ``gait/mpc_fast.py``) is
re-solved at every tick from the CoM state estimated as IS-MPC's own prediction corrected
by ``feedback`` times the measured error, horizontally (the measured CoM height of the
servoed robot sits millimetres off the LIP's and would make the vertical constraints
infeasible); the ZMP state is IS-MPC's own. Its first input gives the CoM reference of
the tick.

Exactly one QP per tick. The stability constraint (14) ties the state to the future ZMPs
through the divergent component ``p_u = c + c_dot / eta`` only, and the future ZMPs stay
in the moving boxes, so a measured ``p_u`` farther from the prediction than the boxes
can absorb has no feasible plan (the measured CoM of the position-servoed robot lags by
1-2 cm, its velocity is noisy). Before the solve, the measured correction is therefore
scaled down to what the boxes can absorb (:func:`feasible_fraction`, a closed-form bound
from the boxes' support functions, shrunk by ``BOX_MARGIN`` for the ZMP velocity bound
(16)). When the QP still fails, the tick goes on from the prediction with the next input
of the last optimal plan (recursively feasible, §3.3) instead of a second solve; such
ticks are counted (``fallbacks``).

The measured state is trusted with the time constant of the robot's own tracking lag
(:func:`estimate_gain`): the servoed robot's CoM trails its reference by about 40 ms
(``control.feedback.com_lag``), so a measurement taken at face value every tick reads
that lag as a state error. The re-solved plan then moved back towards the trailing
robot, which trailed the moved plan again: on worlds/hard/building_stairs.yaml the
closed-loop reference ran 1.5-4 cm behind the open-loop one and the robot 6-8 cm behind
it on the descent, where the late feet tipped it (``docs/simulation.md``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from stairkit.errors import GaitError

__all__ = ["BOX_MARGIN", "MAX_ITER", "MpcLoop", "estimate_gain", "feasible_fraction"]

#: Active-set iteration limit of a closed-loop tick. A measured state without a feasible
#: plan is then given up in milliseconds: measured on a 4-step flat walk, 130-504 of 700
#: ticks fell back; at 200 iterations IS-MPC took 480 s of the walk, at 30 iterations
#: 12 s, with the same landings (``docs/simulation.md``, closed-loop IS-MPC).
MAX_ITER = 30

#: Fraction of the moving box's half sizes the measured correction may use in
#: :func:`feasible_fraction` (the rest is left to the ZMP velocity bound and the start of
#: the ZMP at the prediction's).
BOX_MARGIN = 0.3


def estimate_gain(lag: float, period: float) -> float:
    """Per-tick weight of the measured state: a first-order filter with the robot's lag.

    ``period / (period + lag)``: the estimate moves towards the measured CoM state with
    the time constant ``lag`` by which the measured CoM trails the reference it is
    servoed to (no lag: the measurement as is).

    Args:
        lag: The robot's CoM tracking lag ``control.feedback.com_lag`` [s].
        period: Control period [s].

    Returns:
        The weight in (0, 1].

    Raises:
        ValueError: If ``period`` is not positive or ``lag`` is negative.
    """
    if not period > 0.0 or not lag >= 0.0:
        raise ValueError(f"estimate_gain: period {period!r} must be > 0 and lag {lag!r} >= 0")
    return float(period / (period + lag))


def feasible_fraction(error: np.ndarray, predicted: np.ndarray, row: np.ndarray,
                      zmp: np.ndarray, center: np.ndarray, yaw: np.ndarray,
                      tail: np.ndarray, half: np.ndarray, margin: float = BOX_MARGIN,
                      trig: tuple[np.ndarray, np.ndarray] | None = None) -> float:
    """Largest ``s`` in [0, 1] with ``predicted + s error`` inside the boxes' reach (x, y).

    (14) reads ``p_u = tail + row[0] zmp + sum_i row[i] p_z^{k+i}`` with every future ZMP
    ``p_z^{k+i}`` in its moving box (centre ``center[i-1]``, yaw ``yaw[i-1]``, half sizes
    ``margin * half``). The reach of ``p_u`` along ``error`` is the support function of
    that sum of rectangles: ``s`` keeps ``error . p_u`` under it.

    Args:
        error: (2,) measured minus predicted divergent component ``p_u`` [m].
        predicted: (2,) the prediction's ``p_u`` [m].
        row: (C + 1,) coefficients of (14) (``MpcSchedule.stability_row``).
        zmp: (2,) current ZMP [m].
        center: (C, 2) box centres at samples ``k + 1 .. k + C`` [m].
        yaw: (C,) box yaws [rad].
        tail: (2,) anticipative tail of (15) [m].
        half: (2,) half sizes of the box [m].
        margin: Fraction of the half sizes used.
        trig: ``(cos(yaw), sin(yaw))`` when the caller has them (the closed loop takes
            them once per walk from the schedule's box yaws).

    Returns:
        The fraction ``s`` (1 when ``error`` is zero).
    """
    norm2 = float(error @ error)
    if norm2 <= 0.0:
        return 1.0
    cos, sin = (np.cos(yaw), np.sin(yaw)) if trig is None else trig
    along_x = np.abs(error[0] * cos + error[1] * sin)   # |error . local x|
    along_y = np.abs(-error[0] * sin + error[1] * cos)  # |error . local y|
    weights = row[1:]
    reach = (float(error @ tail) + row[0] * float(error @ zmp)
             + float(weights @ (center @ error))
             + margin * float(weights @ (along_x * half[0] + along_y * half[1])))
    return float(min(1.0, max(0.0, (reach - float(error @ predicted)) / norm2)))


class MpcLoop:
    """The IS-MPC solvers of the fed references and the state they carry between ticks.

    Args:
        feedback: Weight in [0, 1] of the measured CoM error in the estimated state.
    """

    def __init__(self, feedback: float) -> None:
        self.feedback = float(feedback)
        self.fallbacks = 0
        self.solves = 0
        self.scaled = 0
        self._segments: list[tuple[int, int, Any, int]] = []
        self._predicted: Any | None = None
        self._plan: np.ndarray | None = None
        self._plan_age = 0
        # Per IS-MPC (by id): cos and sin of every box yaw of its schedule, the box half
        # sizes (x, y): computed once, sliced per tick.
        self._constants: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        from stairkit.gait.ismpc import MpcState

        self._state = MpcState

    def add(self, start: int, end: int, mpc: Any, mpc_tick: int) -> None:
        """Ticks ``start .. end - 1`` of the walk are IS-MPC ticks ``mpc_tick ..`` of ``mpc``."""
        self._segments.append((start, end, mpc, mpc_tick))

    def _estimate(self, mpc: Any, tick: int, predicted: Any, com: np.ndarray,
                  com_vel: np.ndarray) -> Any:
        """The prediction corrected by the measured error, scaled to a feasible one."""
        sched = mpc.schedule
        eta = sched.model.eta
        pred_com = np.asarray(predicted.com, dtype=np.float64)
        pred_vel = np.asarray(predicted.com_vel, dtype=np.float64)
        zmp = np.asarray(predicted.zmp, dtype=np.float64)
        d_com = self.feedback * (com[:2] - pred_com[:2])
        d_vel = self.feedback * (com_vel[:2] - pred_vel[:2])
        data = sched.tick(tick)
        constants = self._constants.get(id(mpc))
        if constants is None:
            constants = self._constants[id(mpc)] = (
                np.cos(sched.box_yaw), np.sin(sched.box_yaw),
                0.5 * np.asarray(sched.box_size[:2], dtype=np.float64))
        cos, sin, half = constants
        # (the samples of data.box_yaw: k + 1 .. k + C of the clamped tick)
        first = data.k + 1
        c = len(data.box_yaw)
        fraction = feasible_fraction(
            d_com + d_vel / eta, pred_com[:2] + pred_vel[:2] / eta, sched.stability_row,
            zmp[:2], data.box_center[:, :2], data.box_yaw, data.tail[:2], half,
            trig=(cos[first:first + c], sin[first:first + c]))
        if fraction < 1.0:
            self.scaled += 1
        est_com, est_vel = pred_com.copy(), pred_vel.copy()
        est_com[:2] += fraction * d_com
        est_vel[:2] += fraction * d_vel
        return self._state(est_com, est_vel, zmp)

    def tick(self, k: int, com: np.ndarray, com_vel: np.ndarray, controller: Any) -> None:
        """Re-solve at walk tick ``k`` and set the controller's CoM reference of that tick.

        Args:
            k: Walk tick.
            com: (3,) measured CoM [m].
            com_vel: (3,) measured CoM velocity [m/s].
            controller: The :class:`~stairkit.control.controller.KinematicController`.
        """
        MpcState = self._state
        ref = controller.reference
        segment = next((s for s in self._segments if s[0] <= k < s[1]), None)
        if segment is None:
            self._predicted = None
            self._plan = None
            return
        start, _, mpc, tick0 = segment
        tick = tick0 + k - start
        predicted = self._predicted
        if predicted is None:
            predicted = MpcState(ref.com[k].copy(), ref.com_vel[k].copy(), ref.zmp[k].copy())
        now = self._estimate(mpc, tick, predicted, com, com_vel)
        self.solves += 1
        try:
            out = mpc.step(now, tick)
            nxt = out.next_state
            self._plan, self._plan_age = out.zmp_vel_plan, 0
        except GaitError:
            self.fallbacks += 1
            now = predicted
            self._plan_age += 1
            if self._plan is None or self._plan_age >= len(self._plan):
                self._predicted = None
                self._plan = None
                return
            # The last optimal plan's next input from the prediction: no second solve.
            nxt = MpcState(*mpc.schedule.model.integrate(
                np.asarray(now.com, dtype=np.float64), np.asarray(now.com_vel, dtype=np.float64),
                np.asarray(now.zmp, dtype=np.float64), self._plan[self._plan_age]))
        controller.set_com_reference(k, now.com, (nxt.com - now.com) / ref.period)
        ref.zmp[k] = now.zmp
        self._predicted = nxt
