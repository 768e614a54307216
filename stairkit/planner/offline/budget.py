"""Sizes of the compiled-kernel calls of a planner run: a wall-time budget or a fixed count.

The expansion kernels run a chunk of iterations per call. With ``iterations`` the chunks
add up to exactly that count (deterministic runs); with a budget each chunk is sized from
the slowest iteration rate seen so far (iterations get dearer as the tree grows) to last
at most 10 ms and half the time left, so the run ends close to its budget.
:func:`cpu_rate` says how much CPU a budgeted run got per wall second (a shared machine
may give it less than a core), for the phases whose need is in CPU seconds.
:data:`LOOP_SHARE` is the part of a wall-time budget kept for RRT*'s own iterations
(docs/planner.md, "Budgets and determinism": the split of a run's budget).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

__all__ = ["CHUNK_MAX", "LOOP_SHARE", "RATE_MIN_WALL_S", "IterationChunks", "cpu_rate"]

#: Largest number of iterations in one kernel call.
CHUNK_MAX = 65536
#: Wall time below which :func:`cpu_rate` takes the process to get a whole core [s] (the
#: clocks' resolution and the first chunk's start-up make shorter rates noise).
RATE_MIN_WALL_S = 0.2
#: Share of a wall-time budget kept for RRT*'s loop (choose-parent and rewire on the seeded
#: tree, §3.2): the plan refinement after the seed searches ends by ``1 - LOOP_SHARE`` of
#: the budget (rrt24). Until then the w = 2 seed search and the tube could take the whole
#: budget, and the loop ran 0 iterations on most seeds of the stair worlds at 5 s (rrt23's
#: table), though where it ran it shortened their plans (docs/planner.md).
LOOP_SHARE = 0.2


@dataclass
class IterationChunks:
    """Successive chunk sizes of one run.

    Attributes:
        budget: Wall-time budget [s] (used when ``iterations`` is None).
        iterations: Exact iteration count, or None.
        start: ``time.perf_counter()`` at the start of the budget [s].
        chunk: Size of the next chunk in budget mode (the first one: a small probe).
        budget_fraction: If positive, a chunk also lasts at most this fraction of the
            budget.
        done: Iterations run so far.
    """

    budget: float | None
    iterations: int | None
    start: float
    chunk: int
    budget_fraction: float = 0.0
    done: int = 0
    _per_iter: float = 0.0

    def left(self) -> float:
        """Budget time left [s] (budget mode)."""
        return float(self.budget or 0.0) - (time.perf_counter() - self.start)

    def next_size(self) -> int:
        """Iterations of the next call; 0 when the run is over."""
        if self.iterations is not None:
            return max(min(self.iterations - self.done, CHUNK_MAX), 0)
        return self.chunk if self.left() > 0 else 0

    def record(self, ran: int, seconds: float) -> None:
        """Account for a call that ran ``ran`` iterations in ``seconds`` [s]."""
        self.done += ran
        if self.iterations is not None or ran <= 0:
            return
        self._per_iter = max(self._per_iter, seconds / ran)
        target = min(0.01, 0.5 * max(self.left(), 0.0))
        if self.budget_fraction > 0.0:
            target = min(target, float(self.budget or 0.0) * self.budget_fraction)
        self.chunk = int(min(max(target / max(self._per_iter, 1e-9), 1), CHUNK_MAX))


def cpu_rate(start: float, cpu_start: float) -> float:
    """CPU seconds the process got per wall second since ``start`` (at most 1; 1 at once).

    Args:
        start: ``time.perf_counter()`` then [s].
        cpu_start: ``time.process_time()`` then [s].
    """
    wall = time.perf_counter() - start
    if wall < RATE_MIN_WALL_S:
        return 1.0
    return min(max((time.process_time() - cpu_start) / wall, 0.0), 1.0)
