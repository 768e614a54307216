"""Boxes rotated about z, in a grid's cell frame: the rotated part of the terrain cover.

Built by :func:`~stairkit.scene.cover.cover_terrain`; written as MuJoCo box geoms by
:mod:`~stairkit.scene.mjcf`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["RotatedBoxes"]


@dataclass(frozen=True)
class RotatedBoxes:
    """Boxes rotated about z, in the grid's cell frame.

    Cell ``(iy, ix)`` has its centre at ``(ix + 0.5, iy + 0.5)`` in this frame; the world
    frame is ``origin + resolution * (x, y)``.

    Attributes:
        centre: Box centres ``(x, y)`` [cells], float64 (n, 2).
        half: Half extents ``(along, across)`` the box's own axes [cells], float64 (n, 2).
        yaw: Rotation of the box's first axis from the grid's x axis [rad], float64 (n,).
        top: Height of each box's top face [m], float64 (n,).
    """

    centre: np.ndarray
    half: np.ndarray
    yaw: np.ndarray
    top: np.ndarray

    def __post_init__(self) -> None:
        n = self.top.shape[0]
        if self.centre.shape != (n, 2) or self.half.shape != (n, 2) or self.yaw.shape != (n,):
            raise ValueError("RotatedBoxes: centre (n, 2), half (n, 2), yaw (n,), top (n,)")

    def __len__(self) -> int:
        return int(self.top.shape[0])

    def contains(self, k: int, x: np.ndarray, y: np.ndarray, margin: float = 0.0) -> np.ndarray:
        """Whether points lie in box ``k`` grown by ``margin`` [cells] (shrunk if < 0)."""
        c, s = math.cos(float(self.yaw[k])), math.sin(float(self.yaw[k]))
        dx, dy = x - self.centre[k, 0], y - self.centre[k, 1]
        u, v = c * dx + s * dy, -s * dx + c * dy
        return (np.abs(u) <= self.half[k, 0] + margin) & (np.abs(v) <= self.half[k, 1] + margin)

    def cell_window(self, k: int, shape: tuple[int, int], margin: float = 1.0
                    ) -> tuple[slice, slice]:
        """Rows and columns of the cells whose centres may lie in box ``k``."""
        c, s = abs(math.cos(float(self.yaw[k]))), abs(math.sin(float(self.yaw[k])))
        ex = c * self.half[k, 0] + s * self.half[k, 1] + margin
        ey = s * self.half[k, 0] + c * self.half[k, 1] + margin
        cx, cy = self.centre[k]
        ny, nx = shape
        ix0, ix1 = max(int(math.floor(cx - ex - 0.5)), 0), min(int(math.ceil(cx + ex)), nx)
        iy0, iy1 = max(int(math.floor(cy - ey - 0.5)), 0), min(int(math.ceil(cy + ey)), ny)
        return slice(iy0, max(iy1, iy0)), slice(ix0, max(ix1, ix0))
