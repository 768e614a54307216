"""``runs.jsonl``: the append-only, resumable result file of a campaign.

One JSON object per finished run, one line each. Only the driver writes: each row is
encoded whole, written with a single ``os.write`` on a file opened ``O_APPEND`` and
``fsync``'d before the next run is counted as done, so a crash or Ctrl-C loses at most the
runs in flight. A power cut in the middle of a write can leave a torn last line (no
newline): :func:`read_rows` ignores it, and :class:`RunLog` cuts it off before appending,
so a later row is never glued to it. One driver at a time: :class:`RunLog` holds an
exclusive lock on ``runs.lock`` beside the file for as long as it is open (released by the
kernel if the driver dies), so a second campaign started into the same folder is refused
instead of interleaving its rows and its torn-tail repair with the first one's writes.
"""

from __future__ import annotations

import fcntl
import json
import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from stairkit.campaign.spec import CampaignError

__all__ = ["LOCK_FILE", "RUNS_FILE", "RunLog", "read_rows"]

#: Name of the result file inside a campaign folder.
RUNS_FILE = "runs.jsonl"
#: Name of the lock file held by the one driver writing a campaign folder.
LOCK_FILE = "runs.lock"


def read_rows(path: Path) -> list[dict[str, Any]]:
    """Every complete row of a ``runs.jsonl`` (a torn last line is skipped).

    Raises:
        CampaignError: If a line other than the last is not a JSON object (the file was
            edited or is not a results file).
    """
    if not path.is_file():
        return []
    data = path.read_bytes()
    lines = data.split(b"\n")
    complete, torn = lines[:-1], lines[-1]
    del torn  # no trailing newline: a write that never finished
    rows = []
    for number, line in enumerate(complete, start=1):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except (json.JSONDecodeError, UnicodeDecodeError) as exc:
            raise CampaignError(f"{path}:{number}: expected one JSON object per line") from exc
        if not isinstance(row, dict):
            raise CampaignError(f"{path}:{number}: expected one JSON object per line")
        rows.append(row)
    return rows


def _hold_lock(path: Path) -> int:
    """Open ``path`` and take its exclusive lock, or refuse: another driver holds it."""
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as exc:
        raise CampaignError(f"{path}: cannot create the lock file: {exc.strerror}") from exc
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError as exc:
        os.close(fd)
        raise CampaignError(f"{path.parent}: another campaign is writing its results "
                            f"({path.name} is held); wait for it to finish or choose another "
                            "folder") from exc
    return fd


class RunLog:
    """Appends rows to ``DIR/runs.jsonl`` durably.

    Args:
        folder: The campaign output folder (created if missing).
    """

    def __init__(self, folder: Path) -> None:
        self.path = Path(folder) / RUNS_FILE
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise CampaignError(f"{folder}: cannot create the output folder: {exc}") from exc
        self._lock = _hold_lock(Path(folder) / LOCK_FILE)
        try:
            self.rows = read_rows(self.path)
            self._cut_torn_tail()
            self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        except BaseException:  # nothing opened here outlives a failed open
            os.close(self._lock)
            raise

    def _cut_torn_tail(self) -> None:
        if not self.path.is_file():
            return
        data = self.path.read_bytes()
        keep = data.rfind(b"\n") + 1
        if keep != len(data):
            with self.path.open("r+b") as handle:
                handle.truncate(keep)
                os.fsync(handle.fileno())

    def done(self) -> set[str]:
        """Config hashes of the runs already recorded."""
        return {str(r.get("config_hash")) for r in self.rows}

    def append(self, row: dict[str, Any]) -> None:
        """Write one row and flush it to disk."""
        line = (json.dumps(row, sort_keys=True, allow_nan=False) + "\n").encode("utf-8")
        written = os.write(self._fd, line)
        if written != len(line):  # pragma: no cover - regular files write whole
            raise CampaignError(f"{self.path}: short write ({written} of {len(line)} bytes)")
        os.fsync(self._fd)
        self.rows.append(row)

    def close(self) -> None:
        """Close the file."""
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1
        if self._lock >= 0:
            os.close(self._lock)  # closing the descriptor releases the lock
            self._lock = -1

    def __enter__(self) -> RunLog:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __iter__(self) -> Iterator[dict[str, Any]]:
        return iter(self.rows)
