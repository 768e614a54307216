"""Pictures drawn in a background process while the command goes on.

A command that knows what to draw before its work is done (``simulate`` knows the plan
before the gait, and the gait before the physics) hands each picture to
:class:`BackgroundPictures`: one child process draws them, on the machine's other core,
into a private temporary folder, while the command computes. When the command writes its
files, :meth:`BackgroundPictures.collect` waits for the pictures and moves them into the
command's :class:`~stairkit.export.atomic.AtomicOutput`, so they are committed with the
data files, as one set, or not at all. A picture that fails raises its error in the
command (an :class:`~stairkit.errors.ExportError` stays one). Leaving the context by an
exception (a fall, Ctrl-C) stops the process and removes the temporary folder.

The child is forked on Linux: it starts at once, and it does not import the program's
``__main__`` again, as a spawned one would (a user's script calling the command without an
``if __name__ == "__main__"`` guard would run a second time). Elsewhere (macOS, Windows,
where forking a process with threads is unsafe) it is spawned. It only draws: Ctrl-C is
left to the command, and it is stopped by SIGKILL, which no signal handler it inherited
from the command can catch (a SIGTERM sent before it reset the command's handler was
caught there, and a pool's terminate then waited for it forever).

With ``background=False`` the pictures are drawn by the command's own process when they
are collected (the same files, drawn at the end; for machines where a second process is
not wanted).

Example:
    >>> with BackgroundPictures() as pictures:  # doctest: +SKIP
    ...     pictures.draw("plan.png", draw_world_plan, plan, emap, world, foot_size)
    ...     gait = generate_gait(plan, robot)          # drawn meanwhile
    ...     with AtomicOutput(folder) as out:
    ...         write_footsteps_json(out.path("footsteps.json"), plan)
    ...         pictures.collect(out)
"""

from __future__ import annotations

import functools
import multiprocessing
import shutil
import signal
import sys
import tempfile
from collections.abc import Callable
from multiprocessing.connection import Connection
from multiprocessing.process import BaseProcess
from pathlib import Path
from types import TracebackType
from typing import Any

from stairkit.errors import ExportError

__all__ = ["START_METHOD", "BackgroundPictures"]


#: How the drawing process starts (see the module docstring).
START_METHOD = "fork" if sys.platform.startswith("linux") else "spawn"


def _serve(conn: Connection) -> None:
    """The drawing process: draw each task received, reply (True, path) or (False, error)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the command's to handle
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    while True:
        try:
            func, path, args, kwargs = conn.recv()
        except EOFError:  # the command closed its end
            return
        try:
            conn.send((True, _draw(func, path, args, kwargs)))
        except Exception as exc:  # the drawing function's error, for the command to raise
            try:
                conn.send((False, exc))
            except Exception:  # an error that does not pickle: its text
                conn.send((False, RuntimeError(f"{type(exc).__name__}: {exc}")))


def _draw(func: Callable[..., Any], path: str, args: tuple[Any, ...],
          kwargs: dict[str, Any]) -> str:
    """Run one drawing function; return the path it wrote."""
    func(path, *args, **kwargs)
    return path


class BackgroundPictures:
    """Pictures drawn by one background process, collected into an atomic output.

    Args:
        background: Draw in a child process as soon as handed over (True), or in this
            process when collected (False).
    """

    def __init__(self, background: bool = True) -> None:
        self.background = background
        self._folder: Path | None = None
        self._process: BaseProcess | None = None
        self._conn: Connection | None = None
        self._pending: dict[str, Callable[[], str]] = {}  # name -> the path, once drawn
        self._drawn: dict[str, Path] = {}

    def __enter__(self) -> BackgroundPictures:
        self._folder = Path(tempfile.mkdtemp(prefix="stairkit-pictures-"))
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()

    @property
    def folder(self) -> Path | None:
        """The private temporary folder the pictures are drawn into (None when closed)."""
        return self._folder

    @property
    def names(self) -> list[str]:
        """File names of the pictures handed over so far, in order."""
        return [*self._drawn, *self._pending]

    def draw(self, name: str, func: Callable[..., Any], *args: Any, **kwargs: Any) -> None:
        """Draw a picture: ``func(path, *args, **kwargs)`` writes ``name``.

        Args:
            name: File name in the command's output folder (``plan.png``).
            func: A module-level drawing function (the drawing process imports it by name).
            *args: Its arguments after the path (pickled for the drawing process).
            **kwargs: Its keyword arguments.
        """
        if self._folder is None:
            raise RuntimeError("BackgroundPictures.draw outside its context")
        if name in self.names:
            raise ValueError(f"picture {name!r} is already being drawn")
        path = str(self._folder / name)
        if not self.background:
            self._pending[name] = functools.partial(_draw, func, path, args, kwargs)
            return
        if self._conn is None:
            context: Any = multiprocessing.get_context(START_METHOD)  # Fork or Spawn
            self._conn, theirs = context.Pipe()
            self._process = context.Process(target=_serve, args=(theirs,), daemon=True,
                                            name="stairkit-pictures")
            self._process.start()
            theirs.close()
        self._conn.send((func, path, args, kwargs))
        self._pending[name] = self._receive  # replies come in the order of the tasks

    def _receive(self) -> str:
        """The drawing process's reply to the oldest task not yet answered (its path)."""
        assert self._conn is not None
        try:
            ok, value = self._conn.recv()
        except (EOFError, OSError) as exc:
            raise ExportError("the drawing process died before it drew the picture") from exc
        if not ok:
            raise value
        return str(value)

    def wait(self) -> dict[str, Path]:
        """Wait for every picture; returns the temporary path of each by name.

        Raises:
            ExportError: A picture could not be drawn (the drawing function's error, or
                the drawing process died).
        """
        for name in list(self._pending):
            drawn = self._pending.pop(name)
            try:
                self._drawn[name] = Path(drawn())
            except ExportError:
                raise
            except Exception as exc:  # the drawing function's own error (pickled back)
                raise ExportError(f"{name}: cannot draw the picture: {exc}") from exc
        return dict(self._drawn)

    def collect(self, out: Any) -> list[str]:
        """Wait for the pictures and move each to ``out.path(name)``; returns the names.

        Args:
            out: The command's :class:`~stairkit.export.atomic.AtomicOutput` (any object
                with a ``path(name)`` method naming where the file goes).
        """
        drawn = self.wait()
        for name, path in drawn.items():
            shutil.move(str(path), str(out.path(name)))
        self._drawn.clear()
        return list(drawn)

    def close(self) -> None:
        """Stop the drawing process (pictures not collected are dropped) and clean up."""
        if self._process is not None:  # collected pictures are done: nothing is lost here
            self._process.kill()
            self._process.join()
            self._process = None
        if self._conn is not None:
            self._conn.close()
            self._conn = None
        self._pending.clear()
        self._drawn.clear()
        if self._folder is not None:
            shutil.rmtree(self._folder, ignore_errors=True)
            self._folder = None
