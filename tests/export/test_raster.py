"""Raster pictures without matplotlib (the picture of a proof): PNG bytes, colours, shapes."""

from __future__ import annotations

import io

import numpy as np
import pytest

from stairkit.export.raster import (
    VIRIDIS_ANCHORS,
    fill_convex,
    height_rgb,
    png_bytes,
    ramp,
    ring,
)


def test_png_bytes_decode_to_the_same_pixels_and_title() -> None:
    from PIL import Image

    rng = np.random.default_rng(3)
    rgb = rng.integers(0, 256, size=(7, 11, 3), dtype=np.uint8)
    data = png_bytes(rgb, {"Title": "gap_unsolvable: rrtstar: no plan ±"})
    with Image.open(io.BytesIO(data)) as image:
        image.load()
        assert image.mode == "RGB" and image.size == (11, 7)
        assert np.array_equal(np.asarray(image), rgb)
        assert image.info["Title"] == "gap_unsolvable: rrtstar: no plan ±"


def test_png_bytes_refuse_what_is_not_an_rgb_image() -> None:
    for bad in (np.zeros((4, 4), np.uint8), np.zeros((4, 4, 3), np.float32),
                np.zeros((0, 4, 3), np.uint8)):
        with pytest.raises(ValueError, match="uint8 image"):
            png_bytes(bad)


def test_the_ramp_is_matplotlibs_viridis() -> None:
    from matplotlib import colormaps

    t = np.linspace(0.0, 1.0, 101)
    ours = ramp(t).astype(float)
    theirs = colormaps["viridis"](t)[:, :3] * 255.0
    assert np.abs(ours - theirs).max() <= 3.5  # linear between 33 anchors (of 255)
    anchors = colormaps["viridis"](np.linspace(0.0, 1.0, len(VIRIDIS_ANCHORS)))[:, :3]
    assert np.array_equal(np.round(anchors * 255.0), VIRIDIS_ANCHORS)


def test_heights_take_the_map_pictures_colours_and_holes_are_white() -> None:
    from stairkit.scene.colors import HeightColors

    heights = np.array([[0.0, 0.15, -np.inf], [0.3, np.nan, 0.0]])
    rgb = height_rgb(heights)
    assert (rgb[0, 2] == 255).all() and (rgb[1, 1] == 255).all()
    expected = HeightColors.from_heights(heights).rgb_uint8(np.array([0.0, 0.15, 0.3]))
    assert np.abs(rgb[[0, 0, 1], [0, 1, 0]].astype(int) - expected.astype(int)).max() <= 3


def test_a_filled_square_and_a_ring_cover_the_pixels_they_should() -> None:
    image = np.zeros((20, 20, 3), np.uint8)
    fill_convex(image, np.array([[5.0, 5.0], [15.0, 5.0], [15.0, 15.0], [5.0, 15.0]]),
                (255, 0, 0))
    red = (image[..., 0] == 255)
    assert red.sum() == 100 and red[5:15, 5:15].all()
    fill_convex(image, np.array([[30.0, 30.0], [40.0, 30.0], [40.0, 40.0]]), (0, 255, 0))
    assert not (image[..., 1] == 255).any()  # off the image: nothing drawn
    ring(image, (10.0, 10.0), 8.0, 1.0, (0, 0, 255))
    rows, cols = np.nonzero(image[..., 2] == 255)
    d = np.hypot(cols + 0.5 - 10.0, rows + 0.5 - 10.0)
    assert len(d) > 30 and np.abs(d - 8.0).max() <= 0.5
