"""Shape membership, boundaries, staircase treads and polygon simplicity."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stairkit.world import CircleShape, PolygonShape, RectShape, Shape, StairsShape
from stairkit.world.geometry import polygon_defect


def test_yawed_rectangle_contains_its_corners_and_nothing_beyond() -> None:
    rect = RectShape((1.0, 2.0), (2.0, 1.0), math.pi / 6)
    corners = rect.corners()
    assert rect.contains(corners[:, 0], corners[:, 1]).all()
    outward = corners + 1e-6 * (corners - np.array([1.0, 2.0]))
    assert not rect.contains(outward[:, 0], outward[:, 1]).any()
    # A point 0.9 m along the rectangle's x axis is inside, 1.1 m is not.
    c, s = math.cos(math.pi / 6), math.sin(math.pi / 6)
    assert rect.contains(np.array([1 + 0.9 * c, 1 + 1.1 * c]),
                         np.array([2 + 0.9 * s, 2 + 1.1 * s])).tolist() == [True, False]
    xmin, ymin, xmax, ymax = rect.bounds()
    assert xmin == pytest.approx(corners[:, 0].min()) and ymax == pytest.approx(corners[:, 1].max())


def test_concave_polygon_either_orientation() -> None:
    ell = ((0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (1.0, 1.0), (1.0, 2.0), (0.0, 2.0))
    x = np.array([0.5, 1.5, 1.5, 0.5, 1.0, 2.0, 1.5, 2.0 + 1e-6])
    y = np.array([0.5, 0.5, 1.5, 1.5, 1.5, 0.5, 1.0, 0.5])
    expected = [True, True, False, True, True, True, True, False]
    for vertices in (ell, ell[::-1]):
        assert PolygonShape(vertices).contains(x, y).tolist() == expected
    assert PolygonShape(ell).area() == pytest.approx(3.0)


def test_polygon_vertices_count_as_inside() -> None:
    tri = PolygonShape(((0.0, 0.0), (1.0, 0.0), (0.0, 1.0)))
    v = np.array(tri.vertices)
    assert tri.contains(v[:, 0], v[:, 1]).all()
    assert tri.contains(np.array([0.5]), np.array([0.5])).all()  # on the hypotenuse


def test_point_on_an_early_edge_stays_inside_after_later_crossings() -> None:
    # Edge 0 is the left side; the ray from (0, 0.5) towards +x crosses edge 2 later.
    square = PolygonShape(((0.0, 1.0), (0.0, 0.0), (1.0, 0.0), (1.0, 1.0)))
    assert square.contains(np.array([0.0, -1e-6]), np.array([0.5, 0.5])).tolist() == [
        True, False]
    grid = square.contains(np.array([[0.0, 0.5, 1.0, 1.1]]), np.array([[0.5], [1.0], [1.2]]))
    assert grid.tolist() == [[True, True, True, False], [True, True, True, False],
                             [False, False, False, False]]


def test_grid_fast_path_matches_the_generic_path() -> None:
    rng = np.random.default_rng(11)
    x, y = np.linspace(-1.0, 3.0, 81)[None, :], np.linspace(-1.0, 3.0, 77)[:, None]
    for _ in range(10):
        angles = np.sort(rng.uniform(0, 2 * np.pi, 12))
        radii = rng.uniform(0.3, 1.5, 12)
        polygon = PolygonShape(tuple(zip(1 + radii * np.cos(angles), 1 + radii * np.sin(angles),
                                         strict=True)))
        xx, yy = np.broadcast_arrays(x, y)
        np.testing.assert_array_equal(polygon.contains(x, y), polygon.contains(xx, yy))


def test_circle_boundary() -> None:
    disc = CircleShape((1.0, -1.0), 0.5)
    assert disc.contains(np.array([1.5, 1.0, 1.5 + 1e-6]),
                         np.array([-1.0, -0.5, -1.0])).tolist() == [True, True, False]


def test_stairs_treads_heights_and_shared_edges() -> None:
    stairs = StairsShape((0.0, 0.0), math.pi / 2, width=1.0, tread=0.25, rise=0.2, steps=3,
                         from_height=0.5)
    # Travel is +y; tread k covers y in [(k-1)*0.25, k*0.25].
    y = np.array([0.0, 0.1, 0.25, 0.3, 0.5, 0.75, 0.76])
    x = np.zeros_like(y)
    assert stairs.contains(x, y).tolist() == [True] * 6 + [False]
    assert stairs.tread_index(x, y)[:6].tolist() == [1, 1, 2, 2, 3, 3]
    assert stairs.heights_at(x, y)[:6] == pytest.approx([0.7, 0.7, 0.9, 0.9, 1.1, 1.1])
    assert not stairs.contains(np.array([0.51]), np.array([0.1])).any()
    assert stairs.contains(np.array([0.5]), np.array([0.1])).all()


def test_stairs_treads_agree_with_heights_at() -> None:
    stairs = StairsShape((1.0, 2.0), 2.3, width=0.7, tread=0.3, rise=-0.15, steps=5,
                         from_height=1.0)
    rng = np.random.default_rng(4)
    x, y = rng.uniform(-1.0, 3.0, 4000), rng.uniform(0.0, 4.0, 4000)
    painted = np.full(x.shape, np.nan)
    for rect, height in stairs.treads():
        painted[rect.contains(x, y)] = height
    inside = stairs.contains(x, y)
    assert np.array_equal(inside, ~np.isnan(painted))
    assert np.allclose(painted[inside], stairs.heights_at(x, y)[inside])
    assert stairs.outline().contains(x, y).tolist() == inside.tolist()


def test_a_flight_written_in_decimal_metres_ends_at_its_decimal_height() -> None:
    # 0.45 + 3 * -0.15 is 5.6e-17 in floating point: a height of its own beside the floor's
    # 0.0 on the map (R1's one-patch test, the plots' colour scales); 0.1 * 3 is
    # 0.30000000000000004. Tread heights are rounded to TREAD_HEIGHT_DECIMALS.
    down = StairsShape((0.0, 0.0), 0.0, width=1.0, tread=0.31, rise=-0.15, steps=3,
                       from_height=0.45)
    assert [down.tread_height(k) for k in (1, 2, 3)] == [0.3, 0.15, 0.0]
    along = np.array([0.1, 0.4, 0.8])
    assert down.heights_at(along, np.zeros(3)).tolist() == [0.3, 0.15, 0.0]
    up = StairsShape((0.0, 0.0), 0.0, width=1.0, tread=0.3, rise=0.1, steps=3, from_height=0.0)
    assert [r[1] for r in up.treads()] == [0.1, 0.2, 0.3]


def test_translated_shapes() -> None:
    shapes: list[Shape] = [
        RectShape((0.0, 0.0), (1.0, 1.0), 0.3), PolygonShape(((0, 0), (1, 0), (0, 1))),
        CircleShape((0.0, 0.0), 1.0), StairsShape((0, 0), 0.0, 1.0, 0.2, 0.1, 2, 0.0)]
    for shape in shapes:
        moved = shape.translated(2.0, -1.0)
        b0, b1 = shape.bounds(), moved.bounds()
        assert b1 == pytest.approx((b0[0] + 2, b0[1] - 1, b0[2] + 2, b0[3] - 1))


@pytest.mark.parametrize(("vertices", "defect"), [
    (((0, 0), (1, 1), (1, 0), (0, 1)), "intersect"),  # bow tie
    (((0, 0), (1, 0), (1, 0), (0, 1)), "repeats"),
    (((0, 0), (2, 0), (1, 0), (1, 1)), "fold back"),  # spike back along an edge
    (((0, 0), (1, 0), (2, 0)), "fold back"),  # collinear, zero area
    (((0, 0), (2, 0), (2, 2), (1, 0), (0, 2)), "intersect"),  # vertex touching an edge
    (((0, 0), (1, 0)), "at least 3"),
])
def test_polygon_defects(vertices: tuple[tuple[float, float], ...], defect: str) -> None:
    message = polygon_defect(vertices)
    assert message is not None and defect in message


def test_simple_polygons_have_no_defect() -> None:
    assert polygon_defect(((0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2))) is None
    assert polygon_defect(((0, 0), (1, 0), (2, 0), (2, 1))) is None  # straight-through vertex
