"""Bundled worlds and robots are found by name, in a checkout as in an installed wheel."""

from __future__ import annotations

from pathlib import Path

import pytest

from stairkit.errors import InputError
from stairkit.maps.prepared import resolve_world_path
from stairkit.resources import bundled_dir, bundled_world
from stairkit.robot import ROBOTS_DIR

ROOT = Path(__file__).resolve().parents[1]


def test_a_checkout_uses_its_root_folders() -> None:
    assert bundled_dir("worlds") == ROOT / "worlds"
    assert bundled_dir("robots") == ROOT / "robots" == ROBOTS_DIR
    with pytest.raises(ValueError):
        bundled_dir("meshes")


def test_world_names_resolve_to_bundled_files(tmp_path: Path) -> None:
    assert bundled_world("maze") == bundled_world("maze.yaml") == ROOT / "worlds" / "maze.yaml"
    assert bundled_world("no-such-world") is None and bundled_world("a/maze") is None
    local = tmp_path / "maze"
    local.write_text("")
    assert resolve_world_path(local) == local  # an existing file wins over the name
    assert resolve_world_path("maze") == ROOT / "worlds" / "maze.yaml"
    with pytest.raises(InputError, match=r"no-such-world: world file not found \(bundled "
                                         r"worlds: .*maze"):
        resolve_world_path("no-such-world")
