"""Terrain as few boxes: rotated boxes over flat areas, exact cell boxes for the rest.

The greedy decomposition of :mod:`stairkit.scene.boxes` is exact but follows the grid: a
patch rotated against it (a tread at a yaw, a stepping stone) is rasterized with a jagged
border, every row of it has its own extent, and it becomes one box per row of cells. A
sole standing on it then touches some 20 boxes and MuJoCo makes some 50 contacts where a
sole on one box makes 4 to 8 (walk4 measured 152 us a physics step against 57 on flat
ground).

The cover keeps the rule that matters, a vertical ray at every cell centre hits that
cell's height, with fewer boxes:

* every box reaches from its top down to the common floor, so a box of top ``h`` may lie
  under cells higher than ``h`` (their own boxes hide it) but never contain the centre of
  a lower cell or of a hole or unknown cell;
* per height level ``h`` (lowest first), rotated rectangles are grown from the cell
  farthest from any lower cell: at each of :data:`ANGLES` orientations (then refined) the
  largest empty square around the seed is stretched along one axis and then the other to
  the nearest forbidden centre, and the orientation covering most of the level's cells
  not yet covered wins;
* cells not covered by a rotated box (narrow borders, jagged edges, small patches) get the
  exact greedy boxes of :func:`~stairkit.scene.boxes.decompose_boxes`.

A rotated rectangle is kept only after an exact check of every cell centre in it (with a
margin of :data:`EDGE_MARGIN` cells): that check, not the growth heuristic, is what makes
the cover match the map. :func:`cover_heights` is the readable twin the tests use: it
evaluates the height a ray from above finds at every cell centre.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from stairkit.scene.boxes import Boxes, cell_cover_count, decompose_boxes
from stairkit.scene.rotated_boxes import RotatedBoxes

__all__ = [
    "ANGLES",
    "EDGE_MARGIN",
    "MIN_CLEARANCE",
    "MIN_CELLS",
    "RotatedBoxes",
    "TerrainCover",
    "cover_terrain",
    "cover_heights",
]

#: Orientations tried for every rotated rectangle [rad], then refined around the best.
ANGLES = np.deg2rad(np.arange(0.0, 90.0, 3.0))
#: Distance kept between a rectangle's edge and the nearest forbidden cell centre, and
#: between the edge and a centre it counts as covered [cells].
EDGE_MARGIN = 0.1
#: A seed cell needs at least this distance to the nearest forbidden centre [cells].
MIN_CLEARANCE = 2.5
#: A rotated rectangle must cover at least this many cells not yet covered.
MIN_CELLS = 12
#: Half side of the window of cells a rectangle is grown in [cells].
WINDOW = 100
#: Largest half extent of a rotated rectangle along its axes [cells]: it stays in the
#: window of forbidden centres it was grown among.
_REACH = WINDOW / math.sqrt(2.0) - 1.0
#: Axis-aligned exact boxes at least this many cells on each side are kept as they are.
AXIS_SIDE = 8
#: Orientations are compared by the cells they cover within this many times the seed's
#: clearance of it (the seed's own flat area), then by all cells they cover.
LOCAL = 1.5
#: Cells counted per half side of the seed's area when orientations are compared (a
#: larger area is sampled with a stride).
SCORE_POINTS = 16
#: Seeds grown at a time, the cells of highest clearance, each outside the others' reach.
SEEDS = 8


@dataclass(frozen=True)
class TerrainCover:
    """The terrain's boxes: rotated boxes and exact cell boxes.

    Attributes:
        rotated: Rotated boxes over flat areas.
        cells: Axis-aligned boxes (cell indices) of the cells no rotated box covers.
    """

    rotated: RotatedBoxes
    cells: Boxes

    def __len__(self) -> int:
        return len(self.rotated) + len(self.cells)

    @property
    def tops(self) -> np.ndarray:
        """Top of every box, rotated ones first [m], float64 (n,)."""
        return np.concatenate([self.rotated.top, self.cells.top])


def _grow(qx: np.ndarray, qy: np.ndarray, angles: np.ndarray) -> np.ndarray:
    """Rectangles around the origin that keep clear of the points ``q``, per angle.

    From the largest empty square around the origin, one axis is stretched to the nearest
    points in the square's slab, then the other to the nearest points in the new band;
    both orders are tried.

    Args:
        qx: Forbidden points' x relative to the seed [cells], (m,).
        qy: Their y [cells], (m,).
        angles: Orientations [rad], (a,).

    Returns:
        (2a, 4) ``u0, u1, v0, v1`` of each rectangle in its own frame [cells]: rows ``k``
        and ``a + k`` belong to ``angles[k]``.
    """
    c, s = np.cos(angles)[:, None], np.sin(angles)[:, None]
    u = c * qx + s * qy
    v = -s * qx + c * qy
    far = _REACH  # no rectangle reaches past the seed's window
    m = EDGE_MARGIN
    cheb = np.maximum(np.abs(u), np.abs(v))
    s0 = np.clip(cheb.min(axis=1, initial=far) - m, 0.0, far)
    out = []
    for first, second in ((u, v), (v, u)):
        slab = np.abs(second) < s0[:, None] + m
        a1 = np.where(slab & (first > 0), first - m, far).min(axis=1, initial=far)
        a0 = -np.where(slab & (first < 0), -first - m, far).min(axis=1, initial=far)
        a0, a1 = np.minimum(a0, -s0), np.maximum(a1, s0)
        band = (first > a0[:, None] - m) & (first < a1[:, None] + m)
        b1 = np.where(band & (second > 0), second - m, far).min(axis=1, initial=far)
        b0 = -np.where(band & (second < 0), -second - m, far).min(axis=1, initial=far)
        out.append(np.stack([a0, a1, b0, b1] if first is u else [b0, b1, a0, a1], axis=1))
    return np.concatenate(out)


def _local_score(bounds: np.ndarray, angles: np.ndarray, rx: np.ndarray,
                 ry: np.ndarray) -> np.ndarray:
    """How many of the points ``r`` (relative to the seed [cells]) each rectangle covers."""
    c, s = np.cos(angles)[:, None], np.sin(angles)[:, None]
    ru = c * rx + s * ry
    rv = -s * rx + c * ry
    m = EDGE_MARGIN
    inside = ((ru >= bounds[:, 0:1] + m) & (ru <= bounds[:, 1:2] - m)
              & (rv >= bounds[:, 2:3] + m) & (rv <= bounds[:, 3:4] - m))
    return inside.sum(axis=1)


def _boundary(forbidden: np.ndarray) -> np.ndarray:
    """Forbidden cells with an allowed 4-neighbour (the only ones a grown rectangle meets)."""
    allowed = ~forbidden
    near = np.zeros_like(forbidden)
    near[1:, :] |= allowed[:-1, :]
    near[:-1, :] |= allowed[1:, :]
    near[:, 1:] |= allowed[:, :-1]
    near[:, :-1] |= allowed[:, 1:]
    return forbidden & near


_Rect = tuple[float, float, float, float, float]
#: A valid rectangle, its cell window and the mask of the level's cells it covers there.
_Candidate = tuple[_Rect, tuple[slice, slice], np.ndarray]


class _Level:
    """The search for rotated rectangles over one height level (cell frame)."""

    def __init__(self, heights: np.ndarray, finite: np.ndarray, h: float,
                 uncovered: np.ndarray) -> None:
        self.heights, self.finite, self.h, self.uncovered = heights, finite, h, uncovered
        self.level = uncovered.copy()  # the level's cells still to cover at the start
        ny, nx = heights.shape
        rows, cols = np.nonzero(uncovered)
        # the window of the level, one ring of forbidden cells around it
        y0, y1 = max(int(rows.min()) - WINDOW, 0), min(int(rows.max()) + WINDOW + 1, ny)
        x0, x1 = max(int(cols.min()) - WINDOW, 0), min(int(cols.max()) + WINDOW + 1, nx)
        self.x0, self.y0 = x0, y0
        forbidden = np.ones((y1 - y0 + 2, x1 - x0 + 2), dtype=bool)
        forbidden[1:-1, 1:-1] = ~(finite[y0:y1, x0:x1] & (heights[y0:y1, x0:x1] >= h))
        self.clearance = ndimage.distance_transform_edt(~forbidden)[1:-1, 1:-1]
        fy, fx = np.nonzero(_boundary(forbidden))
        self.fx = fx.astype(np.float64) - 1 + x0 + 0.5  # cell-frame centres
        self.fy = fy.astype(np.float64) - 1 + y0 + 0.5
        self.todo = uncovered[y0:y1, x0:x1]  # a view: clearing it clears ``uncovered``

    def seeds(self, tried: np.ndarray) -> list[tuple[int, int]]:
        """Up to :data:`SEEDS` uncovered cells of high clearance, each outside the others'."""
        score = np.where(self.todo & ~tried & (self.clearance >= MIN_CLEARANCE),
                         self.clearance, 0.0)
        out: list[tuple[int, int]] = []
        ny, nx = score.shape
        for _ in range(SEEDS):
            k = int(np.argmax(score))
            if score.flat[k] <= 0.0:
                break
            sy, sx = divmod(k, nx)
            out.append((sy, sx))
            r = int(math.ceil(self.clearance[sy, sx]))
            score[max(sy - r, 0):sy + r + 1, max(sx - r, 0):sx + r + 1] = 0.0
        return out

    def rectangle(self, sy: int, sx: int) -> _Rect:
        """The best rotated rectangle grown from the seed cell ``(sy, sx)`` of the window."""
        cx, cy = self.x0 + sx + 0.5, self.y0 + sy + 0.5
        near = (np.abs(self.fx - cx) <= WINDOW) & (np.abs(self.fy - cy) <= WINDOW)
        qx, qy = self.fx[near] - cx, self.fy[near] - cy
        radius = LOCAL * float(self.clearance[sy, sx])
        r = int(math.ceil(radius))
        st = max(1, r // SCORE_POINTS)  # about (2 SCORE_POINTS)^2 cells counted at most
        ylo, xlo = max(sy - r, 0), max(sx - r, 0)
        iy, ix = np.nonzero(self.todo[ylo:sy + r + 1:st, xlo:sx + r + 1:st])
        rx = ix * st + (xlo - sx + 0.0)
        ry = iy * st + (ylo - sy + 0.0)
        disc = rx * rx + ry * ry <= radius * radius
        rx, ry = rx[disc], ry[disc]
        angles = ANGLES
        bounds = _grow(qx, qy, angles)
        both = np.concatenate([angles, angles])
        score = _local_score(bounds, both, rx, ry)
        best = int(np.argmax(score))
        u0, u1, v0, v1 = bounds[best]
        yaw, top = float(both[best]), int(score[best])
        for step in np.deg2rad([1.5, 0.75, 0.375]):  # refine the orientation
            around = np.array([yaw - step, yaw + step])
            b2 = _grow(qx, qy, around)
            a2 = np.concatenate([around, around])
            s2 = _local_score(b2, a2, rx, ry)
            j = int(np.argmax(s2))
            if s2[j] > top:
                (u0, u1, v0, v1), yaw, top = b2[j], float(a2[j]), int(s2[j])
        c, s = math.cos(yaw), math.sin(yaw)
        uc, vc = 0.5 * (u0 + u1), 0.5 * (v0 + v1)
        return (cx + c * uc - s * vc, cy + s * uc + c * vc, 0.5 * (u1 - u0),
                0.5 * (v1 - v0), yaw)

    def candidate(self, rect: _Rect) -> _Candidate | None:
        """``rect`` with the window and mask of the level's cells it covers, if valid.

        ``None`` if a forbidden cell centre lies in the rectangle or within half of
        :data:`EDGE_MARGIN` of it (the exact check that makes the cover match the map).
        """
        box = RotatedBoxes(np.array([rect[:2]]), np.array([rect[2:4]]),
                           np.array([rect[4]]), np.array([self.h]))
        wy, wx = box.cell_window(0, self.heights.shape)
        gy, gx = np.mgrid[wy, wx]
        px, py = gx + 0.5, gy + 0.5
        reach = box.contains(0, px, py, margin=0.5 * EDGE_MARGIN)
        ok = self.finite[wy, wx] & (self.heights[wy, wx] >= self.h)
        if not np.all(ok[reach]):
            return None
        inside = box.contains(0, px, py, margin=-0.5 * EDGE_MARGIN) & self.level[wy, wx]
        return rect, (wy, wx), inside

    def covers(self, cand: _Candidate) -> int:
        """How many cells of the level not yet covered ``cand`` covers."""
        _, (wy, wx), inside = cand
        return int(np.count_nonzero(inside & self.uncovered[wy, wx]))

    def prune(self, cands: list[_Candidate]) -> list[_Rect]:
        """Drop rectangles whose every cell another kept rectangle covers, smallest first."""
        count = np.zeros(self.heights.shape, dtype=np.int32)
        for _, (wy, wx), mask in cands:
            count[wy, wx] += mask
        keep = [True] * len(cands)
        for k in sorted(range(len(cands)), key=lambda k: int(cands[k][2].sum())):
            _, (wy, wx), mask = cands[k]
            if np.all(count[wy, wx][mask] >= 2):
                count[wy, wx] -= mask
                keep[k] = False
        return [cand[0] for cand, kept in zip(cands, keep) if kept]

    def rectangles(self) -> list[_Rect]:
        """Greedy cover (most uncovered cells first, lazy re-check), then pruned."""
        return self.prune(self._greedy())

    def _greedy(self) -> list[_Candidate]:
        """Greedy cover: the candidate covering most uncovered cells first (lazy re-check)."""
        tried = np.zeros_like(self.todo)
        heap: list[tuple[int, int, _Candidate]] = []
        out: list[_Candidate] = []
        serial = 0
        while True:
            if not heap:
                for sy, sx in self.seeds(tried):
                    tried[sy, sx] = True
                    cand = self.candidate(self.rectangle(sy, sx))
                    n = -1 if cand is None else self.covers(cand)
                    if cand is not None and n >= MIN_CELLS:
                        heapq.heappush(heap, (-n, serial, cand))
                        serial += 1
                if not heap:
                    return out
            _, _, cand = heapq.heappop(heap)
            n = self.covers(cand)
            if n < MIN_CELLS:
                continue
            if heap and n < -heap[0][0]:  # others may cover more now: re-queue
                heapq.heappush(heap, (-n, serial, cand))
                serial += 1
                continue
            _, (wy, wx), inside = cand
            self.uncovered[wy, wx][inside] = False
            out.append(cand)


def cover_terrain(heights: np.ndarray) -> TerrainCover:
    """Cover a height grid with rotated boxes over flat areas and exact boxes elsewhere.

    Args:
        heights: Elevation grid (ny, nx), row ``iy`` is y, column ``ix`` is x [m];
            ``-inf`` holes and ``NaN`` unknown cells get no box.

    Returns:
        The cover: a ray from above at every finite cell centre meets a box whose top is
        that cell's height and no higher box; at a hole or unknown cell it meets none.
    """
    heights = np.asarray(heights)
    if heights.ndim != 2:
        raise ValueError(f"heights: expected a 2-D array, got shape {heights.shape}")
    finite = np.isfinite(heights)
    exact = decompose_boxes(heights)
    big = (exact.ix1 - exact.ix0 >= AXIS_SIDE) & (exact.iy1 - exact.iy0 >= AXIS_SIDE)
    kept = _subset(exact, big)
    taken = cell_cover_count(kept, heights.shape) > 0
    left = np.zeros(heights.shape, dtype=bool)
    centres, halves, yaws, tops = [], [], [], []
    for h in np.unique(heights[finite & ~taken]):
        level = finite & (heights == h) & ~taken
        for cx, cy, hu, hv, yaw in _Level(heights, finite, float(h), level).rectangles():
            centres.append((cx, cy))
            halves.append((hu, hv))
            yaws.append(yaw)
            tops.append(float(h))
        left |= level
    rotated = RotatedBoxes(np.array(centres, dtype=np.float64).reshape(-1, 2),
                           np.array(halves, dtype=np.float64).reshape(-1, 2),
                           np.array(yaws, dtype=np.float64), np.array(tops, dtype=np.float64))
    rest = decompose_boxes(np.where(left, heights, np.nan))
    cells = Boxes(*(np.concatenate([getattr(kept, f), getattr(rest, f)])
                    for f in ("ix0", "ix1", "iy0", "iy1", "top")))
    return TerrainCover(rotated, cells)


def _subset(boxes: Boxes, keep: np.ndarray) -> Boxes:
    """The boxes selected by the boolean mask ``keep``."""
    return Boxes(boxes.ix0[keep], boxes.ix1[keep], boxes.iy0[keep], boxes.iy1[keep],
                 boxes.top[keep])


def cover_heights(cover: TerrainCover, shape: tuple[int, int]) -> np.ndarray:
    """Readable twin: the height a ray from above meets at every cell centre.

    Args:
        cover: The cover.
        shape: Grid shape ``(ny, nx)``.

    Returns:
        float64 (ny, nx): the highest box top over each cell centre, ``-inf`` where none.
    """
    out = np.full(shape, -np.inf)
    cells = cover.cells
    for k in range(len(cells)):
        window = out[cells.iy0[k]:cells.iy1[k], cells.ix0[k]:cells.ix1[k]]
        np.maximum(window, cells.top[k], out=window)
    rot = cover.rotated
    for k in range(len(rot)):
        wy, wx = rot.cell_window(k, shape)
        gy, gx = np.mgrid[wy, wx]
        inside = rot.contains(k, gx + 0.5, gy + 0.5)
        window = out[wy, wx]
        window[inside] = np.maximum(window[inside], rot.top[k])
        out[wy, wx] = window
    return out
