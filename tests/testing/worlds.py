"""Fixture worlds of the regression-testing tests (copied into tmp folders)."""

from __future__ import annotations

from pathlib import Path

DATA = Path(__file__).resolve().parent / "data"
WALL = DATA / "wall_small.yaml"
#: The wall of wall_small.yaml beside the path, and moved onto it.
WALL_BESIDE = "min: [0.7, 0.55], max: [0.9, 0.8]"
WALL_ON_PATH = "min: [0.7, -0.3], max: [0.9, 0.8]"


def world_copy(folder: Path, name: str = "wall_small.yaml", expect: str | None = None,
               wall: str = WALL_BESIDE) -> Path:
    """wall_small.yaml written into ``folder`` as ``name``, with its wall and expect block."""
    text = WALL.read_text(encoding="utf-8")
    assert WALL_BESIDE in text
    text = text.replace(WALL_BESIDE, wall)
    if expect is not None:
        text = text.split("expect:")[0] + expect
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path
