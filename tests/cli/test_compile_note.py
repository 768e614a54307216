"""The first run says once that it compiles kernels, and how long it took (issue 13 item 1);
a warm cache says nothing."""

from __future__ import annotations

import io
from pathlib import Path
from types import SimpleNamespace

from stairkit.progress import Reporter, cold_kernels, compiling, use_reporter


def _dispatcher(name: str, index: Path, compiled: bool = False) -> SimpleNamespace:
    """A stand-in of a numba dispatcher with an on-disk cache index at ``index``."""
    cache = SimpleNamespace(_cache_file=SimpleNamespace(_index_path=str(index)))
    return SimpleNamespace(__name__=name, signatures=["(f8,)"] if compiled else [],
                           _cache=cache)


def test_a_cold_cache_is_announced_once_with_its_time(tmp_path: Path) -> None:
    cached = tmp_path / "warm.nbi"
    cached.write_text("")
    kernels = [_dispatcher("cold_one", tmp_path / "cold.nbi"), _dispatcher("warm", cached),
               _dispatcher("in_memory", tmp_path / "x.nbi", compiled=True)]
    assert cold_kernels(kernels) == ["cold_one"]
    stream = io.StringIO()
    reporter = Reporter(level="normal", stream=stream, bars=False, label="t", announce=False)
    with use_reporter(reporter):
        with compiling("planner", kernels):
            pass
        with compiling("planner", kernels[1:]):  # warm: silent
            pass
    lines = stream.getvalue().splitlines()
    assert lines[0] == "t: compiling the planner kernels: first run only, cached afterwards ..."
    assert lines[1].startswith("t: planner kernels compiled in ") and lines[1].endswith(" s")
    assert len(lines) == 2
    assert [s.name for s in reporter.stages] == ["compile"]
    assert set(reporter.data["compile_s"]) == {"planner"}
