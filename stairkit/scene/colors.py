"""Height colours shared by the scene boxes, the map pictures and the point clouds.

A world of stairs has few distinct heights, and tall walls would squeeze the 8 cm steps
into one colour on a linear scale. So when a map has at most :data:`MAX_DISCRETE_LEVELS`
distinct heights, each height gets its own colour by rank (still monotone in height);
otherwise colours are linear in height between the lowest and highest finite height.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["HEIGHT_COLORMAP", "MAX_DISCRETE_LEVELS", "HeightColors"]

#: Matplotlib colormap used for heights everywhere (scene boxes, elevation.png, PLY).
HEIGHT_COLORMAP = "viridis"
#: Up to this many distinct heights, colours go by rank; above it, linearly by height.
MAX_DISCRETE_LEVELS = 16


@dataclass(frozen=True)
class HeightColors:
    """Colour scale of one map.

    Attributes:
        levels: Distinct finite heights of the map, sorted ascending [m] (may be empty).
    """

    levels: np.ndarray

    @classmethod
    def from_heights(cls, heights: np.ndarray) -> HeightColors:
        """The scale of a height array (``-inf`` and ``NaN`` ignored)."""
        heights = np.asarray(heights)
        return cls(np.unique(heights[np.isfinite(heights)]).astype(np.float64))

    @property
    def discrete(self) -> bool:
        """Whether colours go by rank of the distinct heights."""
        return 0 < self.levels.size <= MAX_DISCRETE_LEVELS

    @property
    def zrange(self) -> tuple[float, float]:
        """Lowest and highest finite height, ``zmax > zmin`` (``(0, 1)`` if none) [m]."""
        if self.levels.size == 0:
            return 0.0, 1.0
        zmin, zmax = float(self.levels[0]), float(self.levels[-1])
        return (zmin, zmax) if zmax - zmin > 1e-9 else (zmin, zmin + 1.0)

    def unit(self, heights: np.ndarray) -> np.ndarray:
        """Position of each height on the colormap, in [0, 1].

        Args:
            heights: Finite heights [m], any shape.

        Returns:
            float64 array of the same shape.
        """
        z = np.asarray(heights, dtype=np.float64)
        if self.discrete:
            n = self.levels.size
            rank = np.clip(np.searchsorted(self.levels, z), 0, n - 1)
            return rank / (n - 1) if n > 1 else np.full(z.shape, 0.5)
        zmin, zmax = self.zrange
        return np.clip((z - zmin) / (zmax - zmin), 0.0, 1.0)

    def rgba(self, heights: np.ndarray) -> np.ndarray:
        """RGBA in [0, 1] of each height, shape ``heights.shape + (4,)``."""
        from matplotlib import colormaps

        return np.asarray(colormaps[HEIGHT_COLORMAP](self.unit(heights)), dtype=np.float64)

    def rgb_uint8(self, heights: np.ndarray) -> np.ndarray:
        """RGB bytes of each height, shape ``heights.shape + (3,)``."""
        return np.round(self.rgba(heights)[..., :3] * 255.0).astype(np.uint8)

    def matplotlib_scale(self) -> tuple[Any, Any, np.ndarray | None]:
        """``(cmap, norm, ticks)`` drawing heights with these colours in matplotlib.

        Holes and unknown cells (masked) are drawn white. ``ticks`` are the levels when
        discrete, else ``None``.
        """
        from matplotlib import colormaps
        from matplotlib.colors import BoundaryNorm, ListedColormap, Normalize

        if not self.discrete:
            cmap = colormaps[HEIGHT_COLORMAP].with_extremes(bad="white")
            return cmap, Normalize(*self.zrange), None
        colours = self.rgba(self.levels)
        cmap = ListedColormap(colours).with_extremes(bad="white")
        mids = 0.5 * (self.levels[1:] + self.levels[:-1])
        lo = self.levels[0] - 0.05 if self.levels.size == 1 else 2 * self.levels[0] - mids[0]
        hi = self.levels[-1] + 0.05 if self.levels.size == 1 else 2 * self.levels[-1] - mids[-1]
        bounds = np.concatenate([[lo], mids, [hi]])
        return cmap, BoundaryNorm(bounds, cmap.N), self.levels
