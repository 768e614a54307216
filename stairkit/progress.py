"""Progress of long work: named stages, progress bars, per-stage times, kernel compile notes.

The bottom of the import order (it imports nothing from stairkit), so that any stage of the
pipeline may report progress without knowing who listens. The command line installs a
:class:`Reporter` for the duration of a command (:func:`use_reporter`); library code calls
:func:`current` and reports to it. Outside a command the current reporter is silent, so
the library prints nothing on its own.

Stage lines and bars go to standard error. On a terminal (or with ``verbose``) each stage
says when it starts, and a bar is drawn on a terminal (a background ticker redraws it twice
a second, so a stage with a known expected duration, such as a planner budget, shows a
moving bar even when nothing reports); into a pipe or a log file only the notes (kernel
compilation) and the command's final summary are written, so that an error stays the
first line there.
"""

from __future__ import annotations

import contextlib
import os
import sys
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any, TextIO

__all__ = [
    "LEVELS",
    "Reporter",
    "StageTime",
    "cold_kernels",
    "compiling",
    "current",
    "use_reporter",
]

#: Output levels, quietest first.
LEVELS = ("quiet", "normal", "verbose")
_BAR_WIDTH = 30
_TICK_S = 0.5


@dataclass
class StageTime:
    """Wall time of one stage.

    Attributes:
        name: Stage name (build, plan, gait, physics, writing, ...).
        seconds: Wall time spent in it [s] (summed when a stage runs several times).
    """

    name: str
    seconds: float = 0.0


@dataclass
class Reporter:
    """Where the stages of one command report.

    Args:
        level: One of :data:`LEVELS`.
        stream: Where stage lines and bars go (standard error by default).
        bars: Draw progress bars (default: when ``stream`` is a terminal).
        label: Prefix of every line (``stairkit build``).
        announce: Print a line when each stage starts (default: on a terminal, or
            verbose).
    """

    level: str = "normal"
    stream: TextIO | None = None
    bars: bool | None = None
    label: str = "stairkit"
    announce: bool | None = None
    stages: list[StageTime] = field(default_factory=list)
    data: dict[str, Any] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    _active: str | None = None
    _started: float = 0.0
    _expected: float | None = None
    _fraction: float | None = None
    _text: str = ""
    _drawn: bool = False
    _lock: threading.Lock = field(default_factory=threading.Lock)
    _ticker: threading.Thread | None = None
    _stop: threading.Event = field(default_factory=threading.Event)
    _t0: float = field(default_factory=time.perf_counter)

    def __post_init__(self) -> None:
        if self.level not in LEVELS:
            raise ValueError(f"level: expected one of {LEVELS}, got {self.level!r}")
        if self.stream is None:
            self.stream = sys.stderr
        isatty = getattr(self.stream, "isatty", None)
        terminal = bool(isatty and isatty())
        if self.bars is None:
            self.bars = terminal and self.level != "quiet"
        if self.announce is None:
            self.announce = (terminal and self.level != "quiet") or self.level == "verbose"

    # -- lines ----------------------------------------------------------------------------
    @property
    def silent(self) -> bool:
        """Whether nothing but errors is printed."""
        return self.level == "quiet"

    def _write(self, text: str) -> None:
        assert self.stream is not None
        with self._lock:
            if self._drawn:
                self.stream.write("\r\033[K")
                self._drawn = False
            self.stream.write(text + "\n")
            self.stream.flush()

    def note(self, text: str) -> None:
        """A line of normal output (stderr), kept for the JSON summary."""
        self.notes.append(text)
        if not self.silent:
            self._write(f"{self.label}: {text}")

    def echo(self, text: str) -> None:
        """Print ``text`` on standard output, erasing a drawn bar first (it is redrawn)."""
        with self._lock:
            if self._drawn and self.stream is not None:
                self.stream.write("\r\033[K")
                self.stream.flush()
                self._drawn = False
            print(text, flush=True)

    def detail(self, text: str) -> None:
        """A line shown with ``--verbose`` only."""
        if self.level == "verbose":
            self._write(f"{self.label}:   {text}")

    def record(self, **values: Any) -> None:
        """Add values to the summary (``--json`` prints them)."""
        self.data.update(values)

    # -- stages -----------------------------------------------------------------------------
    def begin(self, name: str, expected_s: float | None = None, what: str = "") -> None:
        """End the running stage (if any) and start stage ``name``.

        Args:
            name: Stage name.
            expected_s: Expected duration [s] (a budget): the bar fills with elapsed time.
            what: Free text shown after the stage name.
        """
        self.end()
        self._active = name
        self._started = time.perf_counter()
        self._expected = expected_s if expected_s and expected_s > 0 else None
        self._fraction = None
        self._text = ""
        if self.announce and not self.silent:
            self._write(f"{self.label}: {name}{' ' + what if what else ''} ...")
        if self.bars and self._ticker is None:
            self._stop.clear()
            self._ticker = threading.Thread(target=self._tick, daemon=True)
            self._ticker.start()

    def end(self) -> float:
        """End the running stage; return its duration [s] (0 if none was running)."""
        if self._active is None:
            return 0.0
        seconds = time.perf_counter() - self._started
        for stage in self.stages:
            if stage.name == self._active:
                stage.seconds += seconds
                break
        else:
            self.stages.append(StageTime(self._active, seconds))
        self.detail(f"{self._active}: {seconds:.2f} s")
        self._active = None
        with self._lock:
            if self._drawn and self.stream is not None:
                self.stream.write("\r\033[K")
                self.stream.flush()
                self._drawn = False
        return seconds

    @contextlib.contextmanager
    def stage(self, name: str, expected_s: float | None = None,
              what: str = "") -> Iterator[Reporter]:
        """Context manager running :meth:`begin` then :meth:`end`."""
        self.begin(name, expected_s, what)
        try:
            yield self
        finally:
            if self._active == name:
                self.end()

    def advance(self, done: float, total: float, text: str = "") -> None:
        """Report that ``done`` of ``total`` units of the running stage are done."""
        self._fraction = min(max(done / total, 0.0), 1.0) if total > 0 else 1.0
        self._text = text
        self._draw()

    def bar(self, unit: str = "") -> Callable[[float, float], None]:
        """A ``callback(done, total)`` advancing the running stage (``unit`` after numbers)."""
        def callback(done: float, total: float) -> None:
            self.advance(done, total, f"{done:.1f}/{total:.1f}{unit}" if unit else
                         f"{int(done)}/{int(total)}")
        return callback

    def _draw(self) -> None:
        if not self.bars or self._active is None or self.stream is None:
            return
        elapsed = time.perf_counter() - self._started
        fraction = self._fraction
        if fraction is None and self._expected is not None:
            fraction = min(elapsed / self._expected, 1.0)
        filled = "#" * int(_BAR_WIDTH * fraction) if fraction is not None else ""
        if fraction is None:
            spin = int(elapsed / _TICK_S) % _BAR_WIDTH
            filled = " " * spin + "<>"
        line = f"\r\033[K  {self._active} [{filled:<{_BAR_WIDTH}.{_BAR_WIDTH}}] "
        line += f"{self._text} " if self._text else ""
        line += f"{elapsed:.1f} s"
        with self._lock:
            self.stream.write(line)
            self.stream.flush()
            self._drawn = True

    def _tick(self) -> None:
        while not self._stop.wait(_TICK_S):
            self._draw()

    def close(self) -> None:
        """End the running stage and stop the ticker."""
        self.end()
        self._stop.set()
        if self._ticker is not None:
            self._ticker.join(timeout=1.0)
            self._ticker = None

    # -- summary ---------------------------------------------------------------------------
    @property
    def total_s(self) -> float:
        """Wall time since the reporter was created [s]."""
        return time.perf_counter() - self._t0

    def stage_times(self) -> dict[str, float]:
        """Seconds per stage, in the order the stages first ran."""
        return {s.name: round(s.seconds, 4) for s in self.stages}

    def summary_line(self) -> str:
        """``build 0.4 s, plan 3.1 s, writing 0.2 s; total 3.8 s``."""
        parts = ", ".join(f"{s.name} {s.seconds:.1f} s" for s in self.stages)
        return f"{parts}; total {self.total_s:.1f} s" if parts else f"total {self.total_s:.1f} s"


_SILENT = Reporter(level="quiet", bars=False)
_current: list[Reporter] = []


def current() -> Reporter:
    """The reporter of the running command, or a silent one outside commands."""
    return _current[-1] if _current else _SILENT


@contextlib.contextmanager
def use_reporter(reporter: Reporter) -> Iterator[Reporter]:
    """Make ``reporter`` the :func:`current` one inside the block, then close it."""
    _current.append(reporter)
    try:
        yield reporter
    finally:
        _current.pop()
        reporter.close()


def _cache_index(dispatcher: Any) -> str | None:
    """Path of a numba dispatcher's on-disk cache index, or None if it has no cache."""
    cache = getattr(dispatcher, "_cache", None)
    path = getattr(getattr(cache, "_cache_file", None), "_index_path", None)
    return str(path) if path else None


def cold_kernels(dispatchers: Sequence[Any]) -> list[str]:
    """Names of the numba kernels among ``dispatchers`` that have no compiled cache yet.

    A kernel is cold when it was not compiled in this process and its cache index file
    (``__pycache__`` beside the module, or under ``NUMBA_CACHE_DIR``) does not exist.
    """
    cold = []
    for dispatcher in dispatchers:
        if getattr(dispatcher, "signatures", None):
            continue
        index = _cache_index(dispatcher)
        if index is not None and not os.path.exists(index):
            cold.append(getattr(dispatcher, "__name__", str(dispatcher)))
    return cold


@contextlib.contextmanager
def compiling(what: str, dispatchers: Sequence[Any]) -> Iterator[None]:
    """Say once, before and after, that ``what`` kernels are being compiled (cold cache only).

    Args:
        what: Kernel family (``planner``, ``gait``, ``map``).
        dispatchers: Their numba dispatchers (checked with :func:`cold_kernels`).
    """
    reporter = current()
    cold = cold_kernels(dispatchers)
    if not cold:
        yield
        return
    reporter.note(f"compiling the {what} kernels: first run only, cached afterwards ...")
    reporter.begin("compile", what=f"({what})")
    yield
    seconds = reporter.end()
    reporter.data.setdefault("compile_s", {})[what] = round(seconds, 3)
    reporter.note(f"{what} kernels compiled in {seconds:.1f} s")
