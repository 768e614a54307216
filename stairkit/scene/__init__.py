"""MJCF scene building (no physics): terrain boxes, floor, cameras, robot at its start."""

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
