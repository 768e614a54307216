"""Rasterization against hand-computed grids for every shape and the overlap order."""

from __future__ import annotations

import importlib
import math

import numpy as np
import pytest

from stairkit.errors import MapError
from stairkit.maps import rasterize, rasterize_patches
from stairkit.world import (
    HOLE,
    CircleShape,
    MapSpec,
    Patch,
    PolygonShape,
    RectShape,
    Shape,
    StairsShape,
    parse_world,
)

# The submodule (the package attribute of that name is the function).
rasterize_module = importlib.import_module("stairkit.maps.rasterize")

# 4 x 4 cells of 0.25 m over [0, 1]^2: centres at 0.125, 0.375, 0.625, 0.875.
SPEC = MapSpec(resolution=0.25, extent=(0.0, 0.0, 1.0, 1.0), base=0.0)
O, X = 0.0, 1.0  # noqa: E741 (O and X draw the expected grids)


def _grid(*patches: Patch, spec: MapSpec = SPEC) -> np.ndarray:
    emap = rasterize_patches(spec, tuple(patches))
    assert emap.heights.dtype == np.float32 and emap.shape == (spec.ny, spec.nx)
    return emap.heights


def test_axis_aligned_rect() -> None:
    got = _grid(Patch("r", 1.0, RectShape((0.5, 0.5), (0.5, 0.5))))
    expected = [[O, O, O, O], [O, X, X, O], [O, X, X, O], [O, O, O, O]]
    assert got.tolist() == expected


def test_rect_edges_through_cell_centres_count_as_inside() -> None:
    got = _grid(Patch("r", 1.0, RectShape((0.5, 0.5), (0.25, 1.0))))
    assert got.tolist() == [[O, X, X, O]] * 4


def test_yawed_rect_is_a_diamond() -> None:
    # A 0.8 m square turned by 45 deg: centres with |dx| + |dy| <= 0.4 * sqrt(2) are inside.
    got = _grid(Patch("r", 1.0, RectShape((0.5, 0.5), (0.8, 0.8), math.pi / 4)))
    expected = [[O, X, X, O], [X, X, X, X], [X, X, X, X], [O, X, X, O]]
    assert got.tolist() == expected


def test_circle_radius_through_centres() -> None:
    got = _grid(Patch("c", 1.0, CircleShape((0.5, 0.5), 0.3)))
    assert got.tolist() == [[O, O, O, O], [O, X, X, O], [O, X, X, O], [O, O, O, O]]
    # Radius exactly the distance to the edge-adjacent centres: they are inside.
    got = _grid(Patch("c", 1.0, CircleShape((0.5, 0.5), math.hypot(0.125, 0.375))))
    assert got.tolist() == [[O, X, X, O], [X, X, X, X], [X, X, X, X], [O, X, X, O]]


def test_polygon_triangle_includes_its_hypotenuse() -> None:
    got = _grid(Patch("p", 1.0, PolygonShape(((0.0, 0.0), (1.0, 0.0), (0.0, 1.0)))))
    # Centre (ix, iy) is inside iff x + y <= 1, i.e. ix + iy <= 3.
    expected = [[X if ix + iy <= 3 else O for ix in range(4)] for iy in range(4)]
    assert got.tolist() == expected


def test_stairs_heights_per_tread() -> None:
    stairs = StairsShape((0.0, 0.5), 0.0, width=0.5, tread=0.25, rise=0.1, steps=4,
                         from_height=0.0)
    got = _grid(Patch("s", None, stairs))
    row = np.array([0.1, 0.2, 0.3, 0.4], np.float32).tolist()
    assert got.tolist() == [[O] * 4, row, row, [O] * 4]


def test_descending_yawed_stairs() -> None:
    # Travel towards -x from x = 1: tread k covers x in [1 - 0.25 k, 1 - 0.25 (k - 1)].
    stairs = StairsShape((1.0, 0.5), math.pi, width=1.0, tread=0.25, rise=-0.2, steps=4,
                         from_height=1.0)
    got = _grid(Patch("s", None, stairs))
    assert got.tolist() == [np.array([0.2, 0.4, 0.6, 0.8], np.float32).tolist()] * 4


def test_overlap_order_last_patch_wins_and_holes() -> None:
    big = Patch("big", 0.5, RectShape((0.5, 0.5), (0.5, 0.5)))
    pit = Patch("pit", HOLE, RectShape((0.375, 0.375), (0.25, 0.25)))
    top = Patch("top", 2.0, CircleShape((0.375, 0.375), 0.01))
    h = _grid(big, pit)
    assert h[1, 1] == -np.inf and h[2, 2] == 0.5 and h[0, 0] == 0.0
    assert _grid(pit, big)[1, 1] == 0.5
    assert _grid(big, pit, top)[1, 1] == 2.0
    hole_base = MapSpec(0.25, (0.0, 0.0, 1.0, 1.0), base=HOLE)
    assert np.isneginf(_grid(big, spec=hole_base)[0, 0])


def test_memory_guard_refuses_oversized_grids() -> None:
    with pytest.raises(MapError, match="exceeds the limit of 15 cells"):
        rasterize_patches(SPEC, (), max_cells=15)
    assert rasterize_patches(SPEC, (), max_cells=16).shape == (4, 4)


def test_patches_beyond_the_extent_are_clipped_or_skipped() -> None:
    far = Patch("far", 3.0, CircleShape((10.0, 10.0), 1.0))
    half = Patch("half", 1.0, RectShape((1.0, 0.5), (0.5, 2.0)))
    got = _grid(far, half)
    assert got.tolist() == [[O, O, O, X]] * 4


def _reference(spec: MapSpec, patches: tuple[Patch, ...]) -> np.ndarray:
    """Cell by cell, patch by patch: the rule of the contract, written plainly."""
    out = np.full((spec.ny, spec.nx), spec.base)
    for iy in range(spec.ny):
        for ix in range(spec.nx):
            x = spec.extent[0] + (ix + 0.5) * spec.resolution
            y = spec.extent[1] + (iy + 0.5) * spec.resolution
            for patch in patches:
                px, py = np.array([x]), np.array([y])
                if patch.shape.contains(px, py)[0]:
                    if isinstance(patch.shape, StairsShape):
                        out[iy, ix] = patch.shape.heights_at(px, py)[0]
                    else:
                        assert patch.height is not None
                        out[iy, ix] = patch.height
    return out.astype(np.float32)


def test_random_worlds_match_the_cell_by_cell_rule(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(rasterize_module, "BLOCK_CELLS", 50)  # many row blocks per patch
    rng = np.random.default_rng(7)
    spec = MapSpec(0.1, (-1.0, 0.5, 2.0, 2.5), base=HOLE)
    for _ in range(5):
        patches = []
        for k in range(8):
            cx, cy = rng.uniform(-1.5, 2.5), rng.uniform(0.0, 3.0)
            kind = k % 4
            shape: Shape
            if kind == 0:
                shape = RectShape((cx, cy), tuple(rng.uniform(0.1, 1.5, 2)), rng.uniform(-3, 3))
            elif kind == 1:
                angles = np.sort(rng.uniform(0, 2 * np.pi, 6))
                radii = rng.uniform(0.2, 1.0, 6)
                shape = PolygonShape(tuple(zip(cx + radii * np.cos(angles),
                                               cy + radii * np.sin(angles), strict=True)))
            elif kind == 2:
                shape = CircleShape((cx, cy), rng.uniform(0.05, 0.8))
            else:
                shape = StairsShape((cx, cy), rng.uniform(-3, 3), rng.uniform(0.3, 1.0),
                                    rng.uniform(0.1, 0.3), rng.uniform(-0.2, 0.2),
                                    int(rng.integers(1, 6)), rng.uniform(0, 1))
            height = None if kind == 3 else float(rng.choice([0.0, 0.3, HOLE]))
            patches.append(Patch(f"p{k}", height, shape))  # type: ignore[arg-type]
        expected = _reference(spec, tuple(patches))
        np.testing.assert_array_equal(rasterize_patches(spec, tuple(patches)).heights, expected)


def test_rasterize_world_before_and_after_events() -> None:
    world = parse_world("""
stairkit: 1
name: ev
map: {resolution: 0.5, extent: [0, 0, 2, 1], base: 0}
patches:
  - {name: box, height: 0.3, rect: {min: [0, 0], max: [0.5, 1]}}
start: {left: [1.6, 0.7, 0], right: [1.6, 0.3, 0], support: left}
goal: {center: [1.5, 0.5]}
events:
  - {at: 1.0, move: box, by: [1.0, 0]}
  - {at: 2.0, add: {name: pit, height: hole, circle: {center: [0.25, 0.25], radius: 0.1}}}
""")
    box_left = np.array([[0.3, 0, 0, 0]] * 2, np.float32)
    np.testing.assert_array_equal(rasterize(world).heights, box_left)
    np.testing.assert_array_equal(rasterize(world, at=0.5).heights, box_left)
    np.testing.assert_array_equal(rasterize(world, at=1.0).heights, np.roll(box_left, 2, axis=1))
    after = rasterize(world, at=5.0).heights
    assert np.isneginf(after[0, 0]) and after[1, 0] == 0 and after[0, 2] == np.float32(0.3)
    assert rasterize(world).origin.tolist() == [0.0, 0.0] and rasterize(world).resolution == 0.5
