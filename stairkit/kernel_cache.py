"""numba's on-disk kernel cache, in a folder keyed by the sources of every kernel package.

numba invalidates a cached kernel when the source file that defines it changes, not when a
kernel it calls changes in another file, although the callee's code is compiled into the
caller's: after an edit or a ``git pull`` that touches only the callee's file, the caller
would go on running the old callee from the cache. So stairkit puts numba's cache in a
folder named by a digest of the path, size and modification time of every module of the
packages that hold kernels (:data:`KERNEL_PACKAGES`): any change there starts a fresh
cache, compiled once on the next run (a cold cache). A folder is touched whenever it is
used; those unused for :data:`MAX_AGE_DAYS` are removed, beyond the newest :data:`KEEP`
(several checkouts in use keep their own caches).

``NUMBA_CACHE_DIR`` set by the user is left alone (numba's own rule then applies). The
folder is ``$STAIRKIT_CACHE_DIR``, else ``$XDG_CACHE_HOME/stairkit``, else
``~/.cache/stairkit``; if it cannot be written, numba's default (``__pycache__`` beside
the modules) is kept.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import sys
import time
from pathlib import Path

__all__ = ["KEEP", "KERNEL_PACKAGES", "MAX_AGE_DAYS", "cache_root", "configure", "source_digest"]

#: Subpackages of stairkit whose modules define or call numba kernels.
KERNEL_PACKAGES = ("maps", "planner", "gait", "sim")
#: How many keyed cache folders are always kept (the most recently used).
KEEP = 4
#: A keyed cache folder unused this long is removed (beyond the newest :data:`KEEP`) [days].
MAX_AGE_DAYS = 14.0

_PACKAGE = Path(__file__).resolve().parent


def source_digest(package: Path = _PACKAGE) -> str:
    """Digest (16 hex digits) of the path, size and mtime of each kernel package's module."""
    entries = []
    for sub in KERNEL_PACKAGES:
        for folder, dirs, files in os.walk(package / sub):
            dirs[:] = [d for d in dirs if d != "__pycache__"]
            for name in files:
                if name.endswith(".py"):
                    path = os.path.join(folder, name)
                    stat = os.stat(path)
                    entries.append(f"{os.path.relpath(path, package)}\0{stat.st_size}\0"
                                   f"{stat.st_mtime_ns}\n")
    digest = hashlib.sha256("".join(sorted(entries)).encode())
    return digest.hexdigest()[:16]


def cache_root() -> Path:
    """The folder that holds the keyed cache folders."""
    explicit = os.environ.get("STAIRKIT_CACHE_DIR")
    if explicit:
        return Path(explicit)
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "stairkit"


def _prune(root: Path, current: Path) -> None:
    """Remove the keyed folders unused for :data:`MAX_AGE_DAYS` beyond the newest :data:`KEEP`."""
    try:
        folders = sorted((p for p in root.glob("numba-*") if p.is_dir() and p != current),
                         key=lambda p: p.stat().st_mtime, reverse=True)
        cutoff = time.time() - MAX_AGE_DAYS * 86400.0
        stale = [p for p in folders[KEEP - 1:] if p.stat().st_mtime < cutoff]
    except OSError:
        return
    for old in stale:
        shutil.rmtree(old, ignore_errors=True)


def configure() -> Path | None:
    """Point numba's cache at the keyed folder; return it (None: numba's default is kept).

    Sets ``NUMBA_CACHE_DIR`` for this process and the processes it starts, and numba's
    config too when numba is already imported (its kernels read it when they are defined).
    """
    if os.environ.get("NUMBA_CACHE_DIR"):
        return None
    root = cache_root()
    folder = root / f"numba-{source_digest()}"
    try:
        fresh = not folder.is_dir()
        folder.mkdir(parents=True, exist_ok=True)
        if not os.access(folder, os.W_OK | os.X_OK):
            return None
        os.utime(folder)  # last use: what the pruning goes by
    except OSError:
        return None
    if fresh:
        _prune(root, folder)
    os.environ["NUMBA_CACHE_DIR"] = str(folder)
    config = sys.modules.get("numba.core.config")
    if config is not None:
        config.CACHE_DIR = str(folder)  # type: ignore[attr-defined]
    return folder
