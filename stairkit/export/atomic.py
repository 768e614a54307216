"""Atomic output: nothing half-written is ever left on disk.

Files are written into a hidden staging folder inside the output folder and moved into
place with :func:`os.replace` (atomic on POSIX) only when the whole command succeeded.
On any exception, including ``KeyboardInterrupt``, the staging folder is removed.

Example:
    >>> with AtomicOutput(Path("build/maze")) as out:  # doctest: +SKIP
    ...     np.savez(out.path("elevation.npz"), heights=h)
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path
from types import TracebackType

from stairkit.errors import ExportError

__all__ = ["AtomicOutput", "atomic_write_text", "atomic_write_bytes"]


class AtomicOutput:
    """Stage files and commit them into ``directory`` all at once.

    Args:
        directory: Final output folder; created on commit if missing.
    """

    def __init__(self, directory: Path | str) -> None:
        self.directory = Path(directory)
        self._staging: Path | None = None
        self._names: list[str] = []

    def __enter__(self) -> AtomicOutput:
        try:
            self.directory.mkdir(parents=True, exist_ok=True)
            self._staging = Path(tempfile.mkdtemp(prefix=".stairkit-tmp-", dir=self.directory))
        except OSError as exc:
            raise ExportError(f"{self.directory}: cannot create output folder: {exc}") from exc
        return self

    def path(self, name: str) -> Path:
        """Return the staging path for output file ``name`` (a plain file name)."""
        if self._staging is None:
            raise ExportError("AtomicOutput.path() called outside its 'with' block")
        if Path(name).name != name:
            raise ExportError(f"output name must be a plain file name, got {name!r}")
        if name not in self._names:
            self._names.append(name)
        return self._staging / name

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
                for name in self._names:
                    src = staging / name
                    if not src.exists():
                        raise ExportError(f"{self.directory / name}: was announced but not written")
                for name in self._names:
                    os.replace(staging / name, self.directory / name)
        finally:
            shutil.rmtree(staging, ignore_errors=True)


def atomic_write_bytes(path: Path | str, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically (temporary file in the same folder, then rename)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_text(path: Path | str, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    atomic_write_bytes(path, text.encode("utf-8"))
