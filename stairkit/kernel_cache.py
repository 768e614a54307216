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

Data computed by the kernel packages' code alone (tables such as the R2 field's) may be
kept beside the kernels: :func:`data_folder` is a subfolder of the keyed folder, so it is
dropped with it when that code changes.

numba's first kernel (compiled or loaded from the cache) initializes its CPU target, which
probes for a BLAS by importing ``scipy.linalg.cython_blas``, and that import runs the
whole ``scipy.linalg`` package (0.3-0.5 s on these machines, mostly scipy's array-API
set-up). :func:`preload_blas` loads that one extension module by itself instead (about
10 ms); the probe then finds it. The package is imported as usual by whoever uses it.

``NUMBA_CACHE_DIR`` set by the user is left alone (numba's own rule then applies). The
folder is ``$STAIRKIT_CACHE_DIR``, else ``$XDG_CACHE_HOME/stairkit``, else
``~/.cache/stairkit``; if it cannot be written, numba's default (``__pycache__`` beside
the modules) is kept.
"""

from __future__ import annotations

import glob
import hashlib
import importlib.machinery
import importlib.util
import os
import shutil
import sys
import time
from pathlib import Path

__all__ = ["KEEP", "KERNEL_PACKAGES", "MAX_AGE_DAYS", "cache_root", "configure", "data_folder",
           "preload_blas", "source_digest"]

#: Subpackages of stairkit whose modules define or call numba kernels.
KERNEL_PACKAGES = ("maps", "planner", "gait", "sim")
#: How many keyed cache folders are always kept (the most recently used).
KEEP = 4
#: A keyed cache folder unused this long is removed (beyond the newest :data:`KEEP`) [days].
MAX_AGE_DAYS = 14.0

_PACKAGE = Path(__file__).resolve().parent
#: The keyed folder :func:`configure` chose (None: not configured, or numba's default).
_FOLDER: list[Path] = []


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
    _FOLDER[:] = [folder]
    config = sys.modules.get("numba.core.config")
    if config is not None:
        config.CACHE_DIR = str(folder)  # type: ignore[attr-defined]
    return folder



def data_folder(name: str) -> Path | None:
    """``name`` inside the keyed cache folder (created), or None without one.

    None when :func:`configure` kept numba's default or the user's ``NUMBA_CACHE_DIR`` (no
    folder keyed by the sources: data there could outlive the code that computed it), or
    when the folder cannot be created.
    """
    if not _FOLDER or os.environ.get("NUMBA_CACHE_DIR") != str(_FOLDER[0]):
        return None
    folder = _FOLDER[0] / name
    try:
        folder.mkdir(exist_ok=True)
    except OSError:
        return None
    return folder


def preload_blas() -> bool:
    """Load ``scipy.linalg.cython_blas`` alone, before numba's target probes for it.

    Does nothing when it (or ``scipy.linalg``) is already loaded, or when scipy is not
    installed or not laid out as expected: numba's own probe then imports the package.

    Returns:
        Whether the module was loaded here.
    """
    name = "scipy.linalg.cython_blas"
    if name in sys.modules or "scipy.linalg" in sys.modules:
        return False
    try:
        import scipy

        folder = os.path.join(os.path.dirname(scipy.__file__), "linalg")
        found = sorted(glob.glob(os.path.join(folder, "cython_blas.*.so"))
                       + glob.glob(os.path.join(folder, "cython_blas.*.pyd")))
        if not found:
            return False
        loader = importlib.machinery.ExtensionFileLoader(name, found[0])
        spec = importlib.util.spec_from_file_location(name, found[0], loader=loader)
        if spec is None:
            return False
        module = importlib.util.module_from_spec(spec)
        loader.exec_module(module)
    except Exception:  # noqa: BLE001 - any failure: numba's probe imports the package
        return False
    sys.modules[name] = module
    return True
