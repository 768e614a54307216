"""Elevation and clearance maps of a world (contract §3 ``elevation.npz``, ``clearance.npz``).

Example:
    >>> from stairkit.maps import rasterize, compute_clearance  # doctest: +SKIP
    >>> emap = rasterize(world)  # doctest: +SKIP
    >>> cmap = compute_clearance(emap, robot.planner.clearance_threshold)  # doctest: +SKIP
"""

from stairkit.maps.clearance import HEIGHT_TOLERANCE, ClearanceMap, compute_clearance
from stairkit.maps.elevation import OVERLAP_TOLERANCE, ElevationMap
from stairkit.maps.rasterize import patch_cell_window, rasterize, rasterize_patches
from stairkit.maps.regions import height_groups, height_levels

__all__ = [
    "HEIGHT_TOLERANCE",
    "OVERLAP_TOLERANCE",
    "ClearanceMap",
    "ElevationMap",
    "compute_clearance",
    "height_groups",
    "height_levels",
    "patch_cell_window",
    "rasterize",
    "rasterize_patches",
]
