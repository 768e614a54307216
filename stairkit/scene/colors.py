"""Height colours shared by the scene, the map pictures and the point clouds."""

from __future__ import annotations

import numpy as np

__all__ = ["HEIGHT_COLORMAP", "height_range", "height_rgba"]

#: Matplotlib colormap used for heights everywhere (scene boxes, elevation.png, PLY).
HEIGHT_COLORMAP = "viridis"


def height_range(heights: np.ndarray) -> tuple[float, float]:
    """Lowest and highest finite height of a map (``(0, 1)`` when none is finite) [m].

    Args:
        heights: Any array of heights [m]; ``-inf`` and ``NaN`` are ignored.

    Returns:
        ``(zmin, zmax)`` with ``zmax > zmin``.
    """
    finite = np.asarray(heights)[np.isfinite(heights)]
    if finite.size == 0:
        return 0.0, 1.0
    zmin, zmax = float(finite.min()), float(finite.max())
    if zmax - zmin < 1e-9:
        zmax = zmin + 1.0
    return zmin, zmax


def height_rgba(heights: np.ndarray, zmin: float, zmax: float) -> np.ndarray:
    """Colour of each height by :data:`HEIGHT_COLORMAP`, clipped to ``[zmin, zmax]``.

    Args:
        heights: Heights [m], any shape, finite.
        zmin: Height mapped to the bottom of the colormap [m].
        zmax: Height mapped to the top of the colormap [m].

    Returns:
        float64 array ``heights.shape + (4,)`` of RGBA in [0, 1].
    """
    from matplotlib import colormaps

    t = (np.asarray(heights, dtype=np.float64) - zmin) / max(zmax - zmin, 1e-9)
    return np.asarray(colormaps[HEIGHT_COLORMAP](np.clip(t, 0.0, 1.0)), dtype=np.float64)
