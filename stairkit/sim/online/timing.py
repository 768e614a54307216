"""Planning during the step (paper §4.1): the planner invocation in a worker thread.

At t_s^j the walk submits invocation j (the stance reached at t_s^{j+1}, the snapshot
M_z^j, the budget) to a :class:`PlannerWorker`; its thread runs
:meth:`~stairkit.planner.online.OnlinePlanner.replan` while the main thread simulates the
ticks of step j (control, physics, camera, mapping). At t_s^{j+1} the walk collects the
plan (:meth:`PlannerWorker.collect`), which is used from step j+1. The simulated time
never stops for the planner: the plan is taken at the end of the step whatever it cost.

* With a wall-time budget equal to the step's duration the planner is done when the step
  is (up to its retrieval); an invocation that took longer than its budget is an
  *overrun* (counted; in a real-time system its plan would arrive late).
* With ``iterations`` (deterministic runs) the main thread waits at t_s^{j+1} for the
  exact count to finish: the simulated walk is the same whatever the machine's speed.

The planner keeps a reserve before the budget's end for what follows its expansion's
deadline (the last kernel chunk, the retrieval of eq. (8) / (24)), measured on its own
budgeted invocations (``OnlinePlanner.stop_latency``). A fresh planner has measured none:
its first invocation, the initial off-line phase, overran the budget (measured, paper
worlds at high priority: doorway 1.039 s of 1 s, the retrieval of a first tree of 6000
vertices taking longer than the 50 ms minimum reserve; Corridor 1.71 s, the first
walk of a fresh worktree, not reproduced later: kernel loading, assumed).
:func:`measure_stop_latency` runs one budgeted invocation of a twin planner on the same
stance and map before the walk, the robot standing, and the walk's planner starts from
its latency.

The compiled kernels run in chunks of at most about 10 ms (budget mode) between which
the interpreter lock passes to the simulation thread; kernels compiled with
``nogil=True`` (the mapper's) release it while they run.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from stairkit.planner.online import OnlinePlan, OnlinePlanner, Stance

__all__ = ["stand_while_planning", "Invocation", "PlannerWorker", "measure_stop_latency"]


@dataclass(frozen=True)
class Invocation:
    """One planner invocation as the walk saw it.

    Attributes:
        plan: The plan returned.
        budget: Wall-time budget [s] (None: standing still; see ``standstill``).
        standstill: Whether it was a search while standing still (§4.5).
        wall_s: Wall time of the invocation [s].
        sim_submitted: Simulated time at the call [s] (t_s^j).
        sim_collected: Simulated time when its plan was taken [s] (t_s^{j+1}).
        ticks_during: Simulation ticks run while the planner thread was alive.
    """

    plan: OnlinePlan
    budget: float | None
    standstill: bool
    wall_s: float
    sim_submitted: float
    sim_collected: float
    ticks_during: int

    @property
    def overrun(self) -> bool:
        """Whether the invocation took longer than its budget (budgeted calls only)."""
        return self.budget is not None and not self.standstill and self.wall_s > self.budget


class PlannerWorker:
    """Runs one invocation of an :class:`OnlinePlanner` at a time in a worker thread.

    Args:
        planner: The planner (its tree is only touched by the worker while a call runs).
    """

    def __init__(self, planner: OnlinePlanner) -> None:
        self.planner = planner
        self._thread: threading.Thread | None = None
        self._plan: OnlinePlan | None = None
        self._error: BaseException | None = None
        self._wall = 0.0
        self._call: tuple[float | None, bool, float] = (None, False, 0.0)
        self.ticks = 0

    @property
    def busy(self) -> bool:
        """Whether an invocation is running."""
        return self._thread is not None and self._thread.is_alive()

    def submit(self, stance: Stance, budget: float | None, snapshot: Any,
               iterations: int | None, sim_time: float, standstill: bool = False) -> None:
        """Start invocation j in the worker thread (one at a time).

        ``standstill``: a search standing still (§4.5), which stops as soon as a goal or
        frontier vertex exists.
        """
        if self._thread is not None:
            raise RuntimeError("planner worker: collect the running invocation first")
        self._plan, self._error, self.ticks = None, None, 0
        self._call = (budget, standstill, sim_time)

        def run() -> None:
            clock = time.perf_counter()
            try:
                self._plan = self.planner.replan(stance, budget, snapshot, iterations,
                                                 until_found=standstill, started=clock)
            except BaseException as exc:  # re-raised in the main thread by collect()
                self._error = exc
            self._wall = time.perf_counter() - clock

        self._thread = threading.Thread(target=run, name="online-planner", daemon=True)
        self._thread.start()

    def tick(self) -> None:
        """Count one simulation tick (call it from the main thread's loop)."""
        if self.busy:
            self.ticks += 1

    def collect(self, sim_time: float) -> Invocation:
        """Wait for the running invocation and return it (its error re-raised)."""
        if self._thread is None:
            raise RuntimeError("planner worker: nothing submitted")
        self._thread.join()
        self._thread = None
        if self._error is not None:
            raise self._error
        assert self._plan is not None
        budget, standstill, submitted = self._call
        return Invocation(plan=self._plan, budget=budget, standstill=standstill,
                          wall_s=self._wall, sim_submitted=submitted, sim_collected=sim_time,
                          ticks_during=self.ticks)


def measure_stop_latency(make_planner: Callable[[], OnlinePlanner], stance: Stance,
                         snapshot: Any, budget: float) -> float:
    """The stop latency [s] of one budgeted invocation of a fresh planner (see the module).

    Args:
        make_planner: Builds a planner like the walk's (same world, robot and seed).
        stance: The start stance.
        snapshot: The map at the start.
        budget: The invocation's wall-time budget [s].
    """
    probe = make_planner()
    probe.replan(stance, budget, snapshot)
    return float(probe.stop_latency)


def stand_while_planning(walker: Any, worker: PlannerWorker, duration: float,
                         deterministic: bool, tick_s: float, target: Any = None) -> None:
    """Stand ``duration`` [s], and on in real time while ``worker`` is busy.

    The one loop of both walkers (kinematic and physics): with ``deterministic`` the walker
    stands exactly ``duration`` (``--iterations`` runs, where the caller then waits for the
    planner); otherwise the simulated clock is kept at the wall clock until the planner is
    done, as a robot standing while it searches.

    Args:
        walker: Has ``t`` (simulated time [s]) and ``hold(duration, target)``.
        worker: The planner thread.
        duration: Least time to stand [s].
        deterministic: Stand exactly ``duration``.
        tick_s: Time of one ``hold`` call while waiting [s].
        target: Where the camera looks meanwhile (world, [m]); None: it stays still.
    """
    if deterministic:
        walker.hold(duration, target)
        return
    start_t, clock = walker.t, time.perf_counter()
    while walker.t - start_t < duration - 1e-9 or worker.busy:
        ahead = (walker.t - start_t) - (time.perf_counter() - clock)
        if ahead > 0:
            time.sleep(min(ahead, 0.02))
            continue
        walker.hold(tick_s, target)
