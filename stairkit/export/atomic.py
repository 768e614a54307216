"""Atomic output: a command's files appear all at once, or not at all.

Files are written into a hidden staging folder ``.stairkit-tmp-<pid>-<random>`` inside the
output folder, each verified (a regular, non-empty file; a readable zip directory for
``.npz``), flushed to disk, then committed as one set under an exclusive lock of the
output folder, with signals held off:

1. every file about to be replaced is first hard-linked (or copied) into the staging
   folder's ``.old/``;
2. a journal ``COMMIT`` listing the new names is written into the staging folder;
3. each new file replaces the old one with :func:`os.replace` (atomic per file);
4. if one replace fails, the files already replaced are put back from ``.old/`` (all old
   files), and the command fails with exit 2 naming the path;
5. the staging folder is removed.

A run killed with SIGKILL leaves its staging folder behind; the next command writing that
folder removes it once its owner process is gone (the folder records the owner's pid and
start time, so a reused pid is not mistaken for the owner), first completing a commit
whose journal was written (roll forward). SIGINT and SIGTERM raise inside the command
(:func:`install_signal_handlers`), so the staging folder is removed on the way out.
Two commands writing one folder at once commit one after the other; each set is whole.

Example:
    >>> with AtomicOutput(Path("build/maze")) as out:  # doctest: +SKIP
    ...     np.savez(out.path("elevation.npz"), heights=h)
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import os
import shutil
import signal
import sys
import tempfile
import time
import zipfile
from collections.abc import Callable, Iterator
from pathlib import Path
from types import TracebackType
from typing import Any

from stairkit.errors import ExportError

__all__ = ["AtomicOutput", "STAGING_PREFIX", "atomic_write_text", "atomic_write_bytes",
           "remove_stale_staging", "verify_file", "install_signal_handlers", "Interrupted",
           "raise_if_interrupted"]

#: Name prefix of staging folders.
STAGING_PREFIX = ".stairkit-tmp-"
_OWNER = "OWNER"
_JOURNAL = "COMMIT"
_OLD = ".old"
_DISCARD = "-"  # journal prefix of a file the commit removes
#: A staging folder without an owner record is stale after this long [s].
_ORPHAN_AGE_S = 120.0


class Interrupted(KeyboardInterrupt):
    """SIGINT or SIGTERM received; ``signum`` says which (exit code 128 + signum)."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


#: Signals received (SIGINT/SIGTERM) whose :class:`Interrupted` may have been swallowed.
_RECEIVED: list[int] = []
_QUIET_HOOKS: list[Callable[[Any], None]] = []


def _quiet_about_interrupted(previous: Callable[[Any], object]) -> Callable[[Any], None]:
    """An unraisable hook silent about an :class:`Interrupted` Python could not raise."""
    def hook(args: Any) -> None:
        if not isinstance(args.exc_value, Interrupted):
            previous(args)

    _QUIET_HOOKS.append(hook)
    return hook


def install_signal_handlers() -> None:
    """Make SIGTERM (and SIGINT) raise :class:`Interrupted` in the main thread.

    A signal that arrives while Python code runs inside a C callback (numba's LLVM object
    cache notifies the compiler through a ctypes callback) raises there, and Python drops
    the exception ("Exception ignored on calling ctypes callback function"). Such a signal
    is remembered and raised again by :func:`raise_if_interrupted`, which every commit of
    :class:`AtomicOutput` calls first, so the command still stops without writing.
    """
    def handler(signum: int, _frame: object) -> None:
        _RECEIVED.append(signum)
        raise Interrupted(signum)

    _RECEIVED.clear()  # a new command: what an earlier one received was handled
    if sys.unraisablehook not in _QUIET_HOOKS:
        sys.unraisablehook = _quiet_about_interrupted(sys.unraisablehook)
    for signum in (signal.SIGINT, signal.SIGTERM):
        with contextlib.suppress(ValueError, OSError):  # not the main thread
            signal.signal(signum, handler)


def raise_if_interrupted() -> None:
    """Raise :class:`Interrupted` for a signal received whose exception was dropped."""
    if _RECEIVED:
        raise Interrupted(_RECEIVED[-1])


def _start_time(pid: int) -> str:
    """The start time of process ``pid`` (clock ticks since boot), or "" if unknown."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return ""
    return stat.rsplit(")", 1)[-1].split()[19]


def _owner_alive(staging: Path) -> bool:
    try:
        pid_text, started = (staging / _OWNER).read_text().split()[:2]
        pid = int(pid_text)
    except (OSError, ValueError):
        try:
            return time.time() - staging.stat().st_mtime < _ORPHAN_AGE_S
        except OSError:
            return False
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return _start_time(pid) in ("", started)


@contextlib.contextmanager
def _locked(directory: Path) -> Iterator[None]:
    """Exclusive lock of ``directory`` (flock on the folder itself), signals held off."""
    try:
        fd = os.open(directory, os.O_RDONLY | os.O_DIRECTORY)
    except OSError as exc:
        raise ExportError(f"{directory}: cannot write in the output folder "
                          f"({exc.strerror or exc})") from exc
    blocked = {signal.SIGINT, signal.SIGTERM}
    old_mask = signal.pthread_sigmask(signal.SIG_BLOCK, blocked)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        fcntl.flock(fd, fcntl.LOCK_UN)
        os.close(fd)
        signal.pthread_sigmask(signal.SIG_SETMASK, old_mask)


def _roll_forward(staging: Path, directory: Path) -> None:
    """Finish a commit whose journal was written (its owner was killed mid-commit)."""
    journal = staging / _JOURNAL
    if not journal.is_file():
        return
    for name in journal.read_text().split("\n"):
        if name.startswith(_DISCARD):
            with contextlib.suppress(OSError):
                (directory / name[len(_DISCARD):]).unlink()
        elif name and (staging / name).is_file():
            with contextlib.suppress(OSError):
                os.replace(staging / name, directory / name)


def remove_stale_staging(directory: Path) -> list[Path]:
    """Remove the staging folders of dead runs in ``directory``; return those removed."""
    removed: list[Path] = []
    try:
        candidates = [p for p in directory.iterdir() if p.name.startswith(STAGING_PREFIX)]
    except OSError:
        return removed
    for staging in candidates:
        if not staging.is_dir() or staging.is_symlink() or _owner_alive(staging):
            continue
        _roll_forward(staging, directory)
        shutil.rmtree(staging, ignore_errors=True)
        removed.append(staging)
    return removed


def verify_file(path: Path) -> None:
    """Check a written file before it is committed: regular, non-empty, readable archive.

    Raises:
        ExportError: Naming the file and what is wrong.
    """
    try:
        size = path.stat().st_size if path.is_file() and not path.is_symlink() else -1
    except OSError:
        size = -1
    if size < 0:
        raise ExportError(f"{path.name}: was announced but not written as a regular file")
    if size == 0:
        raise ExportError(f"{path.name}: was written empty (disk full?)")
    if path.suffix == ".npz":
        try:
            with zipfile.ZipFile(path) as archive:
                archive.infolist()
        except (zipfile.BadZipFile, OSError) as exc:
            raise ExportError(f"{path.name}: the written archive does not read back ({exc})") \
                from exc


def _sync(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


class AtomicOutput:
    """Stage files and commit them into ``directory`` all at once.

    Args:
        directory: Final output folder; created if missing.
    """

    def __init__(self, directory: Path | str) -> None:
        self.directory = Path(directory)
        self._staging: Path | None = None
        self._names: list[str] = []
        self._discard: list[str] = []

    def __enter__(self) -> AtomicOutput:
        try:
            self.directory.mkdir(parents=True, exist_ok=True)
            with _locked(self.directory):
                remove_stale_staging(self.directory)
            self._staging = Path(tempfile.mkdtemp(prefix=f"{STAGING_PREFIX}{os.getpid()}-",
                                                  dir=self.directory))
            (self._staging / _OWNER).write_text(f"{os.getpid()} {_start_time(os.getpid())}\n")
        except OSError as exc:
            if self._staging is not None:
                shutil.rmtree(self._staging, ignore_errors=True)
                self._staging = None
            raise ExportError(f"{self.directory}: cannot write in the output folder "
                              f"({exc.strerror or exc})") from exc
        return self

    def path(self, name: str) -> Path:
        """Return the staging path for output file ``name`` (a plain file name)."""
        if self._staging is None:
            raise ExportError("AtomicOutput.path() called outside its 'with' block")
        if Path(name).name != name or name in (_OWNER, _JOURNAL, _OLD) or not name:
            raise ExportError(f"output name must be a plain file name, got {name!r}")
        if name not in self._names:
            self._names.append(name)
        if name in self._discard:
            self._discard.remove(name)
        return self._staging / name

    def discard(self, name: str) -> None:
        """Remove the folder's file ``name``, if any, in the same commit (a stale output).

        A failed command's folder must not keep, say, the ``footsteps.json`` of an earlier
        run beside the new ``plan.png``; the removal is undone with the rest if the commit
        fails.
        """
        if Path(name).name != name or not name or name in self._names:
            raise ExportError(f"cannot discard output {name!r}")
        if name not in self._discard:
            self._discard.append(name)

    def final_path(self, name: str) -> Path:
        """Return where ``name`` will be once committed."""
        return self.directory / name

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        staging = self._staging
        self._staging = None
        if staging is None:
            return
        try:
            if exc_type is None:
                self._commit(staging)
        finally:
            shutil.rmtree(staging, ignore_errors=True)

    def _commit(self, staging: Path) -> None:
        raise_if_interrupted()
        for name in self._names:
            verify_file(staging / name)
        try:
            for name in self._names:
                _sync(staging / name)
        except OSError as exc:
            raise ExportError(f"{self.directory / name}: cannot write "
                              f"({exc.strerror or exc})") from exc
        with _locked(self.directory):
            self._swap(staging)

    def _swap(self, staging: Path) -> None:
        old = staging / _OLD
        try:
            old.mkdir()
            for name in self._names + self._discard:
                final = self.directory / name
                if final.is_file() and not final.is_symlink():
                    try:
                        os.link(final, old / name)
                    except OSError:
                        shutil.copy2(final, old / name)
            journal = staging / f"{_JOURNAL}.part"
            journal.write_text("\n".join(self._names + [_DISCARD + name for name in
                                                          self._discard]) + "\n")
            os.replace(journal, staging / _JOURNAL)
        except OSError as exc:
            raise ExportError(f"{self.directory}: cannot write in the output folder "
                              f"({exc.strerror or exc})") from exc
        done: list[str] = []
        try:
            for name in self._names:
                os.replace(staging / name, self.directory / name)
                done.append(name)
            for name in self._discard:
                (self.directory / name).unlink(missing_ok=True)
                done.append(name)
        except OSError as exc:
            for name in done:  # put every old file back: all old or all new
                with contextlib.suppress(OSError):
                    if (old / name).exists():
                        os.replace(old / name, self.directory / name)
                    else:
                        (self.directory / name).unlink()
            (staging / _JOURNAL).unlink(missing_ok=True)
            failed = self.directory / (self._names + self._discard)[len(done)]
            raise ExportError(f"{failed}: cannot write ({exc.strerror or exc}); the folder "
                              "keeps its previous files") from exc


def atomic_write_bytes(path: Path | str, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically (temporary file in the same folder, then rename).

    Raises:
        ExportError: If the folder cannot be written (read-only, full), naming the path.
    """
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    except OSError as exc:
        raise ExportError(f"{path}: cannot write ({exc.strerror or exc})") from exc
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        code = errno.errorcode.get(exc.errno or 0, "")
        raise ExportError(f"{path}: cannot write ({exc.strerror or code or exc})") from exc
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_text(path: Path | str, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    atomic_write_bytes(path, text.encode("utf-8"))
