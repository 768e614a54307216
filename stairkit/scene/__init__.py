"""MJCF scene building (no physics): terrain boxes, floor, cameras, robot at its start.

The names below are loaded on first use: the height colours (:mod:`~stairkit.scene.colors`)
serve pictures that must not load MuJoCo (``stairkit plan``'s early exit).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from stairkit.scene.boxes import Boxes, cell_cover_count, decompose_boxes
    from stairkit.scene.colors import HEIGHT_COLORMAP, MAX_DISCRETE_LEVELS, HeightColors
    from stairkit.scene.cover import RotatedBoxes, TerrainCover, cover_heights, cover_terrain
    from stairkit.scene.mjcf import (
        HOLE_DEPTH,
        TERRAIN_CHUNK,
        TERRAIN_GROUP,
        Scene,
        build_scene,
        build_scene_spec,
    )
    from stairkit.scene.raycast import cast_terrain_heights
    from stairkit.scene.start import START_KEY, StanceFeet, feet_on_map, height_at

__all__ = [
    "Boxes",
    "cell_cover_count",
    "decompose_boxes",
    "RotatedBoxes",
    "TerrainCover",
    "cover_heights",
    "cover_terrain",
    "HEIGHT_COLORMAP",
    "MAX_DISCRETE_LEVELS",
    "HeightColors",
    "HOLE_DEPTH",
    "TERRAIN_CHUNK",
    "TERRAIN_GROUP",
    "START_KEY",
    "Scene",
    "StanceFeet",
    "build_scene",
    "build_scene_spec",
    "cast_terrain_heights",
    "feet_on_map",
    "height_at",
]

_WHERE = {
    "Boxes": "boxes", "cell_cover_count": "boxes", "decompose_boxes": "boxes",
    "HEIGHT_COLORMAP": "colors", "MAX_DISCRETE_LEVELS": "colors", "HeightColors": "colors",
    "RotatedBoxes": "cover", "TerrainCover": "cover", "cover_heights": "cover",
    "cover_terrain": "cover", "HOLE_DEPTH": "mjcf", "TERRAIN_CHUNK": "mjcf",
    "TERRAIN_GROUP": "mjcf", "Scene": "mjcf", "build_scene": "mjcf",
    "build_scene_spec": "mjcf", "cast_terrain_heights": "raycast", "START_KEY": "start",
    "StanceFeet": "start", "feet_on_map": "start", "height_at": "start",
}


def __getattr__(name: str) -> Any:
    """The public names of :data:`__all__`, each imported from its module on first use."""
    if name not in _WHERE:
        raise AttributeError(f"module 'stairkit.scene' has no attribute {name!r}")
    return getattr(importlib.import_module(f"stairkit.scene.{_WHERE[name]}"), name)
