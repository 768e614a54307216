"""Where the bundled worlds and robots live, in a source checkout and in an installed wheel.

A source checkout keeps them at the repository root (``worlds/``, ``robots/``); a wheel
carries copies of both as package data under ``stairkit/data/`` (the build hook of
``setup.py``), found through :mod:`importlib.resources`. :func:`bundled_dir` returns the
installed copy when there is one, else the checkout's folder.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

__all__ = ["BUNDLED_KINDS", "bundled_dir", "bundled_world"]

#: Folders of bundled files.
BUNDLED_KINDS = ("worlds", "robots")


def bundled_dir(kind: str) -> Path:
    """Folder of the bundled ``worlds`` or ``robots``.

    Raises:
        ValueError: On another kind (a programming error).
    """
    if kind not in BUNDLED_KINDS:
        raise ValueError(f"bundled folder {kind!r}: expected one of {', '.join(BUNDLED_KINDS)}")
    installed = Path(str(files("stairkit").joinpath("data", kind)))
    if installed.is_dir():
        return installed
    return Path(__file__).resolve().parents[1] / kind


def bundled_world(name: str) -> Path | None:
    """The bundled world file called ``name`` (``maze`` or ``maze.yaml``), or None."""
    if not name or "/" in name or "\\" in name:
        return None
    stem = name[:-5] if name.endswith(".yaml") else name
    path = bundled_dir("worlds") / f"{stem}.yaml"
    return path if path.is_file() else None
