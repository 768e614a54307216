"""Chunk sizes of planner runs: exact counts, and budget-bounded chunks."""

from __future__ import annotations

import time

from stairkit.planner.offline.budget import CHUNK_MAX, IterationChunks


def test_iteration_mode_adds_up_to_the_count_exactly() -> None:
    chunks = IterationChunks(None, 2 * CHUNK_MAX + 5, time.perf_counter(), 64)
    sizes = []
    while (todo := chunks.next_size()) > 0:
        sizes.append(todo)
        chunks.record(todo, 1.0)
    assert sizes == [CHUNK_MAX, CHUNK_MAX, 5]
    assert chunks.done == 2 * CHUNK_MAX + 5


def test_a_short_call_is_repeated_until_the_count_is_reached() -> None:
    chunks = IterationChunks(None, 100, time.perf_counter(), 64)
    chunks.record(30, 1.0)  # the kernel stopped early (tree full)
    assert chunks.next_size() == 70


def test_budget_mode_sizes_chunks_from_the_slowest_rate_and_stops() -> None:
    chunks = IterationChunks(10.0, None, time.perf_counter(), 64, budget_fraction=0.001)
    assert chunks.next_size() == 64
    chunks.record(64, 64 * 1e-4)  # 0.1 ms per iteration: 10 ms -> 100, fraction 10 ms
    assert chunks.next_size() == 100
    chunks.record(100, 100 * 1e-5)  # faster calls do not grow the chunk
    assert chunks.next_size() == 100
    expired = IterationChunks(0.001, None, time.perf_counter() - 1.0, 64)
    assert expired.next_size() == 0
