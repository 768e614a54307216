"""Terrain as exact boxes: a greedy rectangle decomposition of equal-height cells.

A world of stairs is a set of horizontal patches whose underlying volume is full (paper §2,
footnote 1). We render it as axis-aligned boxes, one per rectangle of equal-height cells,
each reaching from its top down to a common floor: risers are exactly vertical and a
vertical ray at any cell centre hits that cell's height.

The decomposition runs in two vectorized passes, linear in the number of cells:

1. every row is cut into maximal runs of equal height (``np.diff`` along x);
2. runs with the same ``(ix0, ix1, height)`` in consecutive rows are merged into one
   rectangle (a lexicographic sort, then a cumulative sum over "starts a new box").

Holes (``-inf``) and unknown cells (``NaN``) get no box. A reference twin,
:func:`decompose_boxes_reference`, follows the same greedy rule with plain Python loops
and is used by the tests.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Boxes", "decompose_boxes", "decompose_boxes_reference", "cell_cover_count"]


@dataclass(frozen=True)
class Boxes:
    """Axis-aligned boxes in cell indices, one per rectangle of equal-height cells.

    Box ``k`` covers cells ``iy0[k] <= iy < iy1[k]`` and ``ix0[k] <= ix < ix1[k]`` (end
    indices exclusive) and its top is at ``top[k]``.

    Attributes:
        ix0: First column of each box, int64 (n,).
        ix1: One past the last column, int64 (n,).
        iy0: First row of each box, int64 (n,).
        iy1: One past the last row, int64 (n,).
        top: Height of each box's top face [m], float64 (n,).
    """

    ix0: np.ndarray
    ix1: np.ndarray
    iy0: np.ndarray
    iy1: np.ndarray
    top: np.ndarray

    def __len__(self) -> int:
        return int(self.top.shape[0])

    def bounds_world(
        self, origin: tuple[float, float], resolution: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """Corners of the boxes' footprints in the world frame.

        Args:
            origin: ``(xmin, ymin)`` of the map [m].
            resolution: Cell size [m].

        Returns:
            ``(xy_min, xy_max)``, each float64 (n, 2) [m].
        """
        x0, y0 = float(origin[0]), float(origin[1])
        xy_min = np.stack([x0 + self.ix0 * resolution, y0 + self.iy0 * resolution], axis=1)
        xy_max = np.stack([x0 + self.ix1 * resolution, y0 + self.iy1 * resolution], axis=1)
        return xy_min, xy_max


def _row_runs(heights: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Maximal runs of equal height along each row, finite runs only.

    Returns:
        ``(iy, ix0, ix1, top)`` of every finite run, in row-major order.
    """
    ny, nx = heights.shape
    # NaN != NaN would cut every unknown cell into its own run; they are dropped anyway.
    h = np.where(np.isnan(heights), -np.inf, heights)
    change = np.empty((ny, nx), dtype=bool)
    change[:, 0] = True
    np.not_equal(h[:, 1:], h[:, :-1], out=change[:, 1:])
    starts = np.flatnonzero(change)
    del change
    ends = np.empty_like(starts)
    ends[:-1] = starts[1:]
    ends[-1] = ny * nx
    top = h.reshape(-1)[starts]
    keep = np.isfinite(top)
    starts, ends, top = starts[keep], ends[keep], top[keep]
    iy = starts // nx
    ix0 = starts - iy * nx
    ix1 = ix0 + (ends - starts)
    return iy, ix0, ix1, top.astype(np.float64)


def decompose_boxes(heights: np.ndarray) -> Boxes:
    """Decompose a height grid into few axis-aligned boxes of equal-height cells.

    Args:
        heights: Elevation grid (ny, nx), row ``iy`` is y, column ``ix`` is x [m];
            ``-inf`` holes and ``NaN`` unknown cells get no box.

    Returns:
        The boxes; every finite cell lies in exactly one box whose top is its height.
    """
    heights = np.asarray(heights)
    if heights.ndim != 2:
        raise ValueError(f"heights: expected a 2-D array, got shape {heights.shape}")
    empty = np.zeros(0, dtype=np.int64)
    if heights.size == 0:
        return Boxes(empty, empty, empty, empty, np.zeros(0))
    iy, ix0, ix1, top = _row_runs(heights)
    if iy.size == 0:
        return Boxes(empty, empty, empty, empty, np.zeros(0))
    # Group identical runs; within a group rows ascend. lexsort: last key is primary.
    order = np.lexsort((iy, top, ix1, ix0))
    iy, ix0, ix1, top = iy[order], ix0[order], ix1[order], top[order]
    same = np.zeros(iy.size, dtype=bool)
    same[1:] = (
        (ix0[1:] == ix0[:-1])
        & (ix1[1:] == ix1[:-1])
        & (top[1:] == top[:-1])
        & (iy[1:] == iy[:-1] + 1)
    )
    first = np.flatnonzero(~same)
    last = np.empty_like(first)
    last[:-1] = first[1:] - 1
    last[-1] = iy.size - 1
    return Boxes(
        ix0=ix0[first].astype(np.int64),
        ix1=ix1[first].astype(np.int64),
        iy0=iy[first].astype(np.int64),
        iy1=(iy[last] + 1).astype(np.int64),
        top=top[first],
    )


def decompose_boxes_reference(heights: np.ndarray) -> Boxes:
    """Readable twin of :func:`decompose_boxes` (same greedy rule, Python loops).

    Args:
        heights: Elevation grid (ny, nx) [m].

    Returns:
        The same boxes as :func:`decompose_boxes`, up to order.
    """
    heights = np.asarray(heights, dtype=np.float64)
    ny, nx = heights.shape
    open_boxes: dict[tuple[int, int, float], list[int]] = {}  # key -> [iy0, last row]
    done: list[tuple[int, int, int, int, float]] = []
    for iy in range(ny):
        ix = 0
        while ix < nx:
            z = heights[iy, ix]
            end = ix + 1
            while end < nx and (heights[iy, end] == z):
                end += 1
            if np.isfinite(z):
                key = (ix, end, float(z))
                box = open_boxes.get(key)
                if box is not None and box[1] == iy - 1:
                    box[1] = iy
                else:
                    if box is not None:
                        done.append((ix, end, box[0], box[1] + 1, float(z)))
                    open_boxes[key] = [iy, iy]
            ix = end
    for (ix0, ix1, z), (iy0, iy_last) in open_boxes.items():
        done.append((ix0, ix1, iy0, iy_last + 1, z))
    arr = np.array(done, dtype=np.float64).reshape(-1, 5)
    return Boxes(
        ix0=arr[:, 0].astype(np.int64),
        ix1=arr[:, 1].astype(np.int64),
        iy0=arr[:, 2].astype(np.int64),
        iy1=arr[:, 3].astype(np.int64),
        top=arr[:, 4],
    )


def cell_cover_count(boxes: Boxes, shape: tuple[int, int]) -> np.ndarray:
    """How many boxes cover each cell (a 2-D difference array, then cumulative sums).

    Args:
        boxes: The boxes.
        shape: Grid shape ``(ny, nx)``.

    Returns:
        int32 (ny, nx) cover counts.
    """
    ny, nx = shape
    diff = np.zeros((ny + 1, nx + 1), dtype=np.int32)
    np.add.at(diff, (boxes.iy0, boxes.ix0), 1)
    np.add.at(diff, (boxes.iy0, boxes.ix1), -1)
    np.add.at(diff, (boxes.iy1, boxes.ix0), -1)
    np.add.at(diff, (boxes.iy1, boxes.ix1), 1)
    return np.cumsum(np.cumsum(diff, axis=0), axis=1)[:ny, :nx]
