"""Planar shapes of world patches, with vectorized point-membership tests.

Both world validation (start feet on finite ground) and the rasterizer of
:mod:`stairkit.maps` evaluate patches through these classes, so a cell is painted exactly
where validation believes it is. Every ``contains`` takes broadcastable arrays of world
coordinates [m] and returns a boolean array; points on the boundary, or within
:data:`BOUNDARY_TOLERANCE` of it, count as inside.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "BOUNDARY_TOLERANCE",
    "TREAD_HEIGHT_DECIMALS",
    "RectShape",
    "PolygonShape",
    "CircleShape",
    "StairsShape",
    "Shape",
    "polygon_defect",
]

#: Points this close to a shape's boundary count as inside [m].
BOUNDARY_TOLERANCE = 1e-9

#: Decimal places (of a metre) that a tread's height ``from + k*rise`` is rounded to, so that
#: a flight written in decimal metres lands on the decimal height: a flight of three 0.15 m
#: steps down from 0.45 m ends at 0.0 m, not at 5.6e-17 m (a height of its own on the map,
#: in the plots' colour scales and in R1's one-patch test).
TREAD_HEIGHT_DECIMALS = 9

Point = tuple[float, float]
Bounds = tuple[float, float, float, float]


@dataclass(frozen=True)
class RectShape:
    """Rectangle of any yaw.

    Attributes:
        center: Centre (x, y) in the world frame [m].
        size: Side lengths (sx, sy) along the rectangle's own x and y axes [m].
        yaw: Rotation of the rectangle's x axis from world +x [rad].
    """

    center: Point
    size: Point
    yaw: float = 0.0

    def contains(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Whether the points (x, y) [m] lie in the rectangle (boundary included)."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        dx = np.asarray(x, dtype=np.float64) - self.center[0]
        dy = np.asarray(y, dtype=np.float64) - self.center[1]
        half_x = 0.5 * self.size[0] + BOUNDARY_TOLERANCE
        half_y = 0.5 * self.size[1] + BOUNDARY_TOLERANCE
        inside: np.ndarray = np.abs(dx * c + dy * s) <= half_x
        inside &= np.abs(dy * c - dx * s) <= half_y
        return inside

    def corners(self) -> np.ndarray:
        """The four corners, counter-clockwise, as an array (4, 2) [m]."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        hx, hy = 0.5 * self.size[0], 0.5 * self.size[1]
        local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
        rotation = np.array([[c, -s], [s, c]])
        return local @ rotation.T + np.asarray(self.center)

    def bounds(self) -> Bounds:
        """Axis-aligned bounding box (xmin, ymin, xmax, ymax) [m]."""
        corners = self.corners()
        lo, hi = corners.min(axis=0), corners.max(axis=0)
        return (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))

    def translated(self, dx: float, dy: float) -> RectShape:
        """The same rectangle moved by (dx, dy) [m]."""
        return RectShape((self.center[0] + dx, self.center[1] + dy), self.size, self.yaw)


@dataclass(frozen=True)
class PolygonShape:
    """Simple polygon (no self-intersection), either orientation.

    Attributes:
        vertices: Vertices (x, y) [m] in order, the closing edge implied.
    """

    vertices: tuple[Point, ...]

    def contains(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Whether the points (x, y) [m] lie in the polygon (boundary included).

        Even-odd ray casting towards +x, plus a distance test to every edge so that points
        on the boundary are inside whatever the rounding. When ``x`` is a row (1, w) and
        ``y`` a column (h, 1), as for a block of grid cells, each edge only touches the
        rows it spans.
        """
        px = np.asarray(x, dtype=np.float64)
        py = np.asarray(y, dtype=np.float64)
        grid = px.ndim == 2 and py.ndim == 2 and px.shape[0] == 1 and py.shape[1] == 1
        if not grid:
            px, py = np.broadcast_arrays(px, py)
        shape = np.broadcast_shapes(px.shape, py.shape)
        inside = np.zeros(shape, dtype=bool)
        on_edge = np.zeros(shape, dtype=bool)
        verts = self.vertices
        tol = BOUNDARY_TOLERANCE
        column = py[:, 0] if grid else None
        for i in range(len(verts)):
            (ax, ay), (bx, by) = verts[i], verts[(i + 1) % len(verts)]
            if column is not None:
                # Rows whose y lies within the edge's span (widened by the tolerance).
                lo, hi = min(ay, by) - tol, max(ay, by) + tol
                rows = np.flatnonzero((column >= lo) & (column <= hi))
                if rows.size == 0:
                    continue
                sel = (slice(int(rows[0]), int(rows[-1]) + 1), slice(None))
                _edge_update(inside[sel], on_edge[sel], px, py[sel], ax, ay, bx, by)
            else:
                _edge_update(inside, on_edge, px, py, ax, ay, bx, by)
        inside |= on_edge
        return inside

    def bounds(self) -> Bounds:
        """Axis-aligned bounding box (xmin, ymin, xmax, ymax) [m]."""
        v = np.asarray(self.vertices)
        return (float(v[:, 0].min()), float(v[:, 1].min()),
                float(v[:, 0].max()), float(v[:, 1].max()))

    def area(self) -> float:
        """Unsigned area (shoelace formula) [m^2]."""
        v = np.asarray(self.vertices)
        x, y = v[:, 0], v[:, 1]
        return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))

    def translated(self, dx: float, dy: float) -> PolygonShape:
        """The same polygon moved by (dx, dy) [m]."""
        return PolygonShape(tuple((vx + dx, vy + dy) for vx, vy in self.vertices))


def _edge_update(inside: np.ndarray, on_edge: np.ndarray, px: np.ndarray, py: np.ndarray,
                 ax: float, ay: float, bx: float, by: float) -> None:
    """Apply polygon edge (a, b): flip ``inside`` where the +x ray crosses it, set ``on_edge``."""
    # Half-open rule on y so that a vertex is crossed once.
    straddles = (ay > py) != (by > py)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_cross = ax + (py - ay) * (bx - ax) / (by - ay)
    inside ^= straddles & (px < x_cross)
    ex, ey = bx - ax, by - ay
    t = np.clip(((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey), 0.0, 1.0)
    dist_sq = (px - ax - t * ex) ** 2 + (py - ay - t * ey) ** 2
    on_edge |= dist_sq <= BOUNDARY_TOLERANCE**2


@dataclass(frozen=True)
class CircleShape:
    """Disc.

    Attributes:
        center: Centre (x, y) [m].
        radius: Radius [m].
    """

    center: Point
    radius: float

    def contains(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Whether the points (x, y) [m] lie in the disc (boundary included)."""
        dx = np.asarray(x, dtype=np.float64) - self.center[0]
        dy = np.asarray(y, dtype=np.float64) - self.center[1]
        inside: np.ndarray = dx * dx + dy * dy <= (self.radius + BOUNDARY_TOLERANCE) ** 2
        return inside

    def bounds(self) -> Bounds:
        """Axis-aligned bounding box (xmin, ymin, xmax, ymax) [m]."""
        cx, cy, r = self.center[0], self.center[1], self.radius
        return (cx - r, cy - r, cx + r, cy + r)

    def translated(self, dx: float, dy: float) -> CircleShape:
        """The same disc moved by (dx, dy) [m]."""
        return CircleShape((self.center[0] + dx, self.center[1] + dy), self.radius)


@dataclass(frozen=True)
class StairsShape:
    """Straight staircase of ``steps`` treads, each a horizontal rectangle.

    Tread k (k = 1..steps) covers, along the travel direction measured from ``start``,
    [(k-1)*tread, k*tread] and, across it, [-width/2, width/2]; its height is
    ``from_height + k*rise``. Where two treads share an edge the later one (higher k) wins,
    as for patches painted in order.

    Attributes:
        start: Middle of the leading edge of the first tread (x, y) [m].
        yaw: Direction of travel from world +x [rad].
        width: Width across the direction of travel [m].
        tread: Depth of each tread along the direction of travel [m].
        rise: Height change per tread (negative: descending) [m].
        steps: Number of treads.
        from_height: Height before the first tread [m].
    """

    start: Point
    yaw: float
    width: float
    tread: float
    rise: float
    steps: int
    from_height: float

    def _local(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        dx = np.asarray(x, dtype=np.float64) - self.start[0]
        dy = np.asarray(y, dtype=np.float64) - self.start[1]
        return dx * c + dy * s, dy * c - dx * s

    def contains(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Whether the points (x, y) [m] lie on any tread (boundary included)."""
        along, across = self._local(x, y)
        inside: np.ndarray = (along >= -BOUNDARY_TOLERANCE) & (
            along <= self.length + BOUNDARY_TOLERANCE
        )
        inside &= np.abs(across) <= 0.5 * self.width + BOUNDARY_TOLERANCE
        return inside

    def tread_index(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Tread number k in 1..steps under each point (meaningful where ``contains``)."""
        along, _ = self._local(x, y)
        k = np.floor((along + BOUNDARY_TOLERANCE) / self.tread).astype(np.int64) + 1
        index: np.ndarray = np.clip(k, 1, self.steps)
        return index

    def heights_at(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Tread height under each point [m] (meaningful where ``contains``)."""
        heights: np.ndarray = np.round(self.from_height + self.tread_index(x, y) * self.rise,
                                       TREAD_HEIGHT_DECIMALS)
        return heights

    @property
    def length(self) -> float:
        """Total length along the direction of travel, steps * tread [m]."""
        return self.steps * self.tread

    def tread_height(self, k: int) -> float:
        """Height of tread k (1-based) [m], rounded to ``TREAD_HEIGHT_DECIMALS``."""
        return round(self.from_height + k * self.rise, TREAD_HEIGHT_DECIMALS)

    def treads(self) -> tuple[tuple[RectShape, float], ...]:
        """The treads as (rectangle, height) pairs, k = 1..steps, in painting order."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        out = []
        for k in range(1, self.steps + 1):
            along = (k - 0.5) * self.tread
            center = (self.start[0] + along * c, self.start[1] + along * s)
            rect = RectShape(center, (self.tread, self.width), self.yaw)
            out.append((rect, self.tread_height(k)))
        return tuple(out)

    def outline(self) -> RectShape:
        """The rectangle covered by all treads together."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        half = 0.5 * self.length
        center = (self.start[0] + half * c, self.start[1] + half * s)
        return RectShape(center, (self.length, self.width), self.yaw)

    def bounds(self) -> Bounds:
        """Axis-aligned bounding box (xmin, ymin, xmax, ymax) [m]."""
        return self.outline().bounds()

    def translated(self, dx: float, dy: float) -> StairsShape:
        """The same staircase moved by (dx, dy) [m]."""
        return StairsShape((self.start[0] + dx, self.start[1] + dy), self.yaw, self.width,
                           self.tread, self.rise, self.steps, self.from_height)


Shape = RectShape | PolygonShape | CircleShape | StairsShape


def _orientation(a: Point, b: Point, c: Point) -> float:
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def _on_segment(a: Point, b: Point, p: Point) -> bool:
    return (min(a[0], b[0]) <= p[0] <= max(a[0], b[0])
            and min(a[1], b[1]) <= p[1] <= max(a[1], b[1]))


def _segments_touch(a: Point, b: Point, c: Point, d: Point) -> bool:
    """Whether closed segments ab and cd share at least one point."""
    o1, o2 = _orientation(a, b, c), _orientation(a, b, d)
    o3, o4 = _orientation(c, d, a), _orientation(c, d, b)
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return ((o1 == 0 and _on_segment(a, b, c)) or (o2 == 0 and _on_segment(a, b, d))
            or (o3 == 0 and _on_segment(c, d, a)) or (o4 == 0 and _on_segment(c, d, b)))


def polygon_defect(vertices: tuple[Point, ...]) -> str | None:
    """Why ``vertices`` is not a simple polygon, or None if it is.

    Args:
        vertices: Vertices (x, y) [m], closing edge implied.

    Returns:
        A short description of the first defect found (repeated vertex, edges crossing,
        edge folding back, zero area), or None.
    """
    n = len(vertices)
    if n < 3:
        return f"at least 3 vertices, got {n}"
    for i in range(n):
        if vertices[i] == vertices[(i + 1) % n]:
            return f"distinct consecutive vertices (vertex {i} repeats)"
    for i in range(n):
        a, b, c = vertices[i - 1], vertices[i], vertices[(i + 1) % n]
        if _orientation(a, b, c) == 0 and (_on_segment(a, b, c) or _on_segment(b, c, a)):
            return f"a simple polygon (the edges at vertex {i} fold back on each other)"
    start = np.asarray(vertices, dtype=np.float64)
    end = np.roll(start, -1, axis=0)
    lo, hi = np.minimum(start, end), np.maximum(start, end)
    for i in range(n):
        # Only edges whose bounding boxes meet edge i's can touch it.
        near = (lo[:, 0] <= hi[i, 0]) & (hi[:, 0] >= lo[i, 0])
        near &= (lo[:, 1] <= hi[i, 1]) & (hi[:, 1] >= lo[i, 1])
        a, b = vertices[i], vertices[(i + 1) % n]
        for j in np.flatnonzero(near[i + 2:]) + i + 2:
            if i == 0 and j == n - 1:
                continue  # adjacent through the closing edge
            c, d = vertices[j], vertices[(j + 1) % n]
            if _segments_touch(a, b, c, d):
                return f"a simple polygon (edges {i} and {j} intersect)"
    if PolygonShape(vertices).area() <= 0.0:
        return "a polygon of non-zero area"
    return None
