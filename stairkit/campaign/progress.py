"""Progress line with rate and ETA for a running campaign (stderr).

On a terminal the line is redrawn in place; otherwise (a log file under ``nohup``) one line
is printed every ``every_s`` seconds and at the end.
"""

from __future__ import annotations

import sys
import time
from typing import TextIO

__all__ = ["Progress", "format_duration"]


def format_duration(seconds: float) -> str:
    """``1h02m``, ``3m05s`` or ``42s``."""
    seconds = max(0, int(round(seconds)))
    hours, rest = divmod(seconds, 3600)
    minutes, secs = divmod(rest, 60)
    if hours:
        return f"{hours}h{minutes:02d}m"
    if minutes:
        return f"{minutes}m{secs:02d}s"
    return f"{secs}s"


class Progress:
    """Counts finished runs and prints a bar, the rate and the ETA.

    Args:
        name: Campaign name.
        total: Runs of the whole campaign.
        done: Runs already finished before this invocation (skipped).
        stream: Where to print (default stderr).
        every_s: Seconds between lines when ``stream`` is not a terminal.
    """

    def __init__(self, name: str, total: int, done: int, stream: TextIO | None = None,
                 every_s: float = 30.0) -> None:
        self.name, self.total, self.skipped = name, total, done
        self.finished = 0
        self.stream = stream if stream is not None else sys.stderr
        self.every_s = every_s
        self.t0 = time.monotonic()
        self._last = -float("inf")
        self._tty = bool(getattr(self.stream, "isatty", lambda: False)())

    def line(self) -> str:
        """The current progress text."""
        done = self.skipped + self.finished
        elapsed = time.monotonic() - self.t0
        rate = self.finished / elapsed * 60.0 if elapsed > 0 else 0.0
        left = self.total - done
        eta = format_duration(left / rate * 60.0) if rate > 0 else "?"
        width = 24
        filled = int(width * done / self.total) if self.total else width
        bar = "#" * filled + "." * (width - filled)
        return (f"campaign {self.name}: [{bar}] {done}/{self.total} runs "
                f"({self.skipped} done before), {rate:.1f} runs/min, "
                f"elapsed {format_duration(elapsed)}, ETA {eta}")

    def step(self, count: int = 1) -> None:
        """Record ``count`` finished runs and print if it is time."""
        self.finished += count
        now = time.monotonic()
        if self._tty:
            self.stream.write("\r" + self.line())
            self.stream.flush()
        elif now - self._last >= self.every_s:
            self._last = now
            print(self.line(), file=self.stream, flush=True)

    def close(self) -> None:
        """Print the final line."""
        if self._tty:
            self.stream.write("\r" + self.line() + "\n")
        else:
            print(self.line(), file=self.stream)
        self.stream.flush()
