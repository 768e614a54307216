"""Greedy rectangle decomposition of equal-height cells into terrain boxes."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.scene.boxes import (
    Boxes,
    cell_cover_count,
    decompose_boxes,
    decompose_boxes_reference,
)

HOLE = -np.inf


def as_set(boxes: Boxes) -> set[tuple[int, int, int, int, float]]:
    return {
        (int(a), int(b), int(c), int(d), round(float(z), 6))
        for a, b, c, d, z in zip(boxes.ix0, boxes.ix1, boxes.iy0, boxes.iy1, boxes.top)
    }


def painted(boxes: Boxes, shape: tuple[int, int]) -> np.ndarray:
    out = np.full(shape, HOLE)
    for k in range(len(boxes)):
        out[boxes.iy0[k]:boxes.iy1[k], boxes.ix0[k]:boxes.ix1[k]] = boxes.top[k]
    return out


def test_hand_computed_case() -> None:
    heights = np.array(
        [
            [0.0, 0.0, 0.1, 0.1],
            [0.0, 0.0, 0.1, HOLE],
            [0.2, 0.2, 0.2, HOLE],
        ],
        dtype=np.float32,
    )
    boxes = decompose_boxes(heights)
    assert as_set(boxes) == {
        (0, 2, 0, 2, 0.0),  # the 2x2 block of zeros
        (2, 4, 0, 1, 0.1),  # the first row's run of 0.1
        (2, 3, 1, 2, 0.1),
        (0, 3, 2, 3, 0.2),
    }


def test_staircase_is_one_box_per_tread() -> None:
    heights = np.zeros((50, 40), dtype=np.float32)
    for k in range(1, 4):
        heights[:, 10 * k:] = 0.08 * k
    boxes = decompose_boxes(heights)
    assert len(boxes) == 4
    assert sorted(boxes.top.round(6)) == pytest.approx([0.0, 0.08, 0.16, 0.24])


@pytest.mark.parametrize("seed", range(30))
def test_matches_reference_twin_and_covers_every_finite_cell_once(seed: int) -> None:
    rng = np.random.default_rng(seed)
    ny, nx = rng.integers(1, 25, size=2)
    # blocky random maps: few levels, holes and unknown cells
    coarse = rng.choice([0.0, 0.08, 0.16, 1.2, HOLE, np.nan], size=(ny // 3 + 1, nx // 3 + 1))
    heights = np.repeat(np.repeat(coarse, 3, axis=0), 3, axis=1)[:ny, :nx].astype(np.float32)
    flip = rng.random(heights.shape) < 0.1
    heights[flip] = 0.5
    boxes = decompose_boxes(heights)
    assert as_set(boxes) == as_set(decompose_boxes_reference(heights))
    finite = np.isfinite(heights)
    np.testing.assert_array_equal(cell_cover_count(boxes, heights.shape), finite.astype(int))
    np.testing.assert_array_equal(painted(boxes, heights.shape)[finite], heights[finite])
    assert np.all(boxes.ix1 > boxes.ix0) and np.all(boxes.iy1 > boxes.iy0)


def test_no_finite_cell_gives_no_box() -> None:
    assert len(decompose_boxes(np.full((4, 5), HOLE))) == 0
    assert len(decompose_boxes(np.full((4, 5), np.nan))) == 0
    assert len(decompose_boxes(np.zeros((0, 3)))) == 0


def test_rejects_non_2d_input() -> None:
    with pytest.raises(ValueError, match="2-D"):
        decompose_boxes(np.zeros(5))


def test_bounds_in_world_frame() -> None:
    heights = np.zeros((2, 3), dtype=np.float32)
    heights[1, 2] = 0.3
    boxes = decompose_boxes(heights)
    lo, hi = boxes.bounds_world((-1.0, 2.0), 0.5)
    k = int(np.argmax(boxes.top))
    np.testing.assert_allclose(lo[k], [0.0, 2.5])
    np.testing.assert_allclose(hi[k], [0.5, 3.0])


def test_large_map_stays_few_boxes() -> None:
    heights = np.zeros((1000, 1200), dtype=np.float32)
    heights[200:400, :] = 0.08
    heights[:, 600:610] = 1.2
    heights[700:800, 100:300] = HOLE
    boxes = decompose_boxes(heights)
    np.testing.assert_array_equal(cell_cover_count(boxes, heights.shape),
                                  np.isfinite(heights).astype(int))
    assert len(boxes) <= 12
