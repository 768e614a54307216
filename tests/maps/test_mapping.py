"""Elevation mapper (§4.2): seeding, per-cell median, Kalman fusion, outliers, holes."""

from __future__ import annotations

import numpy as np
import pytest

from stairkit.errors import MapError
from stairkit.maps import ElevationMap
from stairkit.maps.free_space import carve_rays, carve_rays_reference
from stairkit.maps.fusion import fuse_cells, fuse_cells_reference
from stairkit.maps.mapping import ElevationMapper, MappingParams, map_quality

RES = 0.02


def mapper(**params: float) -> ElevationMapper:
    return ElevationMapper((0.0, 0.0), (50, 50), RES, MappingParams(**params))  # type: ignore[arg-type]


def cell_points(ix: int, iy: int, z: list[float], rng: np.random.Generator) -> np.ndarray:
    """Points at heights ``z`` scattered inside cell (iy, ix)."""
    heights = np.asarray(z, dtype=np.float64)
    xy = (np.array([ix, iy]) + rng.uniform(0.05, 0.95, size=(heights.size, 2))) * RES
    return np.column_stack([xy, heights])


def test_starts_unknown_and_seed_copies_the_truth_around_the_feet() -> None:
    m = mapper()
    assert np.isnan(m.heights).all() and m.known_fraction == 0.0
    truth = ElevationMap(np.full((50, 50), 0.3, dtype=np.float32), np.zeros(2), RES)
    m.seed(truth, np.array([[0.5, 0.5]]), radius=0.2)
    xs, ys = truth.cell_centers()
    inside = (xs[None, :] - 0.5) ** 2 + (ys[:, None] - 0.5) ** 2 <= 0.2**2
    assert (m.heights[inside] == np.float32(0.3)).all()
    assert np.isnan(m.heights[~inside]).all()
    with pytest.raises(MapError, match="shape"):
        m.seed(ElevationMap(np.zeros((3, 3)), np.zeros(2), RES), np.zeros((1, 2)), 0.1)


def test_cell_height_is_the_median_of_its_points() -> None:
    rng = np.random.default_rng(0)
    m = mapper()
    # A tread cell with a few points spilled from the ground below its edge.
    points = cell_points(10, 10, [0.16] * 7 + [0.0] * 3, rng)
    points = np.vstack([points, cell_points(11, 10, [0.0] * 6 + [0.16] * 2, rng)])
    assert m.integrate(points) == 2
    assert m.heights[10, 10] == pytest.approx(0.16)
    assert m.heights[10, 11] == pytest.approx(0.0)
    assert np.isnan(m.heights[10, 12])


def test_cells_with_too_few_points_are_not_updated() -> None:
    rng = np.random.default_rng(1)
    m = mapper(min_points=3)
    m.integrate(np.vstack([cell_points(5, 5, [0.1, 0.1], rng), cell_points(6, 5, [0.2] * 3, rng)]))
    assert np.isnan(m.heights[5, 5]) and m.heights[5, 6] == pytest.approx(0.2)


def test_agreeing_measurements_are_kalman_fused_and_the_variance_shrinks() -> None:
    rng = np.random.default_rng(2)
    m = mapper(process_sigma=0.0, measurement_sigma=0.0, default_sigma=0.004)
    values = [0.100, 0.104, 0.096, 0.102]
    for v in values:
        m.integrate(cell_points(3, 3, [v] * 5, rng))
    # Equal measurement variances: the Kalman filter is the running mean, P = R / n.
    assert m.heights[3, 3] == pytest.approx(np.mean(values), abs=1e-6)
    r = np.pi / 2 * 0.004**2 / 5
    assert m.variance[3, 3] == pytest.approx(r / 4, rel=1e-4)


def test_higher_outliers_replace_at_once_lower_ones_after_evidence() -> None:
    rng = np.random.default_rng(2)
    m = mapper(outlier_count=2)
    m.integrate(cell_points(3, 3, [0.1] * 5, rng))
    # An obstacle appears (higher): mapped at its first sight.
    m.integrate(cell_points(3, 3, [0.5] * 5, rng))
    assert m.heights[3, 3] == pytest.approx(0.5)
    # It is removed (lower): one image is an outlier, the second replaces.
    m.integrate(cell_points(3, 3, [0.1] * 5, rng))
    assert m.heights[3, 3] == pytest.approx(0.5) and m.rejected == 1
    m.integrate(cell_points(3, 3, [0.1] * 5, rng))
    assert m.heights[3, 3] == pytest.approx(0.1)


def test_only_confident_cells_are_known_in_the_snapshot() -> None:
    rng = np.random.default_rng(7)
    m = mapper(known_sigma=0.01, measurement_sigma=0.0)
    pts = [cell_points(1, 1, [0.2] * 4, rng), cell_points(2, 1, [0.3] * 4, rng)]
    var = np.concatenate([np.full(4, 0.005**2), np.full(4, 0.05**2)])
    m.integrate(np.vstack(pts), var)
    snap = m.snapshot()
    assert snap.heights[1, 1] == pytest.approx(0.2)
    assert np.isnan(snap.heights[1, 2]) and np.isfinite(m.heights[1, 2])
    assert snap.variance is not None and snap.variance[1, 2] > 0.01**2


def test_fusion_kernel_matches_its_twin() -> None:
    rng = np.random.default_rng(8)
    for _ in range(30):
        size = 200
        h = rng.choice(np.array([0.0, 0.1, 0.5, np.nan, -np.inf], dtype=np.float32), size)
        p = rng.choice(np.array([1e-6, 1e-4, np.inf], dtype=np.float32), size)
        h[np.isnan(h)] = np.nan
        miss = rng.integers(0, 2, size).astype(np.int32)
        cells = rng.choice(size, 80, replace=False).astype(np.int64)
        z = h[cells].astype(np.float64) + rng.normal(0.0, 0.02, 80)
        z[~np.isfinite(z)] = 0.2
        r = rng.uniform(1e-6, 1e-4, 80)
        args = (cells, z, r, 3.0, 1e-7, 2)
        h2, p2, m2 = h.copy(), p.copy(), miss.copy()
        a = fuse_cells(h, p, miss, *args)
        b = fuse_cells_reference(h2, p2, m2, *args)
        assert a == b
        np.testing.assert_allclose(h, h2, rtol=1e-6, atol=1e-7)
        np.testing.assert_allclose(p, p2, rtol=1e-5)
        np.testing.assert_array_equal(miss, m2)


def test_fused_flat_ground_is_consistent_with_its_variance() -> None:
    """The noise model's statistics: the normalized errors of fused cells are ~N(0, 1)."""
    rng = np.random.default_rng(9)
    m = mapper(measurement_sigma=0.0, process_sigma=0.0)
    sigma = 0.004
    for _ in range(5):
        xy = rng.uniform(0.0, 50 * RES, size=(20000, 2))
        z = 0.1 + rng.normal(0.0, sigma, len(xy))
        m.integrate(np.column_stack([xy, z]), np.full(len(xy), sigma**2))
    known = np.isfinite(m.heights)
    normalized = (m.heights[known] - 0.1) / np.sqrt(m.variance[known])
    assert known.mean() > 0.99
    # The median's variance is pi/2 sigma^2 / n (asymptotically): a std of ~1, not 0.5 or 2.
    assert 0.8 < normalized.std() < 1.25
    assert abs(normalized.mean()) < 0.1


def test_map_quality_counts_known_cells_wrong_by_more_than_the_tolerance() -> None:
    truth = np.zeros((4, 4))
    truth[0, 0] = -np.inf
    heights = np.full((4, 4), np.nan)
    heights[0, :3] = [-np.inf, 0.01, 0.05]
    heights[1, 0] = -np.inf
    q = map_quality(heights, truth)
    assert (q.cells, q.known, q.wrong) == (16, 4, 2)
    assert q.max_error == pytest.approx(0.05) and q.known_fraction == 0.25


def test_deep_floor_points_mark_holes_unless_a_surface_is_seen() -> None:
    rng = np.random.default_rng(3)
    m = mapper(hole_z=-1.0)
    deep = np.vstack([cell_points(7, 7, [-6.0] * 3, rng), cell_points(8, 7, [-6.0] * 3, rng),
                      cell_points(8, 7, [0.0] * 3, rng)])
    m.integrate(deep)
    assert m.heights[7, 7] == -np.inf
    assert m.heights[7, 8] == pytest.approx(0.0)


def test_points_outside_the_grid_or_not_finite_are_ignored() -> None:
    m = mapper()
    assert m.integrate(np.array([[-0.5, 0.1, 0.0], [0.1, 5.0, 0.0], [np.nan, 0.1, 0.0]])) == 0
    assert np.isnan(m.heights).all()


def test_snapshot_is_an_immutable_copy() -> None:
    rng = np.random.default_rng(4)
    m = mapper()
    m.integrate(cell_points(1, 1, [0.2] * 3, rng))
    snap = m.snapshot()
    with pytest.raises(ValueError):
        snap.heights[1, 1] = 0.0
    m.integrate(cell_points(1, 1, [0.6] * 3, rng))
    assert snap.heights[1, 1] == pytest.approx(0.2) and m.heights[1, 1] == pytest.approx(0.6)


def test_carve_rays_matches_its_twin() -> None:
    rng = np.random.default_rng(5)
    for _ in range(20):
        heights = rng.choice(np.array([0.0, 0.3, np.nan, -np.inf], dtype=np.float32),
                             size=(50, 50))
        ceiling = np.full((50, 50), np.inf, dtype=np.float32)
        origin = np.array([rng.uniform(0, 1), rng.uniform(0, 1), 1.4])
        ends = np.column_stack([rng.uniform(-0.2, 1.2, (30, 2)), rng.uniform(-0.5, 0.5, 30)])
        lengths = rng.uniform(0.0, 2.0, 30)
        h2, c2 = heights.copy(), ceiling.copy()
        a = carve_rays(ceiling, heights, 0.0, 0.0, RES, origin, ends, lengths, 0.02)
        b = carve_rays_reference(c2, h2, 0.0, 0.0, RES, origin, ends, lengths, 0.02)
        assert a == b
        np.testing.assert_array_equal(ceiling, c2)
        np.testing.assert_array_equal(heights, h2)


def test_free_rays_bound_unseen_cells_and_forget_removed_obstacles() -> None:
    m = mapper(forget_tolerance=0.02)
    m.heights[:, :] = 0.0
    m.variance[:, :] = 1e-6
    m.heights[10, 20] = np.nan  # unseen
    m.heights[10, 30] = 0.5  # an obstacle that is gone
    origin = np.array([0.01, 0.21, 0.4])
    end = np.array([0.99, 0.21, 0.0])  # a ray descending along row 10
    m.carve(origin, end[None, :], np.array([0.9 * np.linalg.norm(end - origin)]))
    ray_z = 0.4 - 0.4 * (0.41 - 0.01) / 0.98  # at the centre of cell (10, 20)
    assert m.ceiling[10, 20] == pytest.approx(ray_z, abs=0.01)
    assert np.isnan(m.heights[10, 30]) and m.forgotten == 1
    assert m.variance[10, 30] == np.inf and m.variance[10, 29] < 1
    assert (m.heights[10, :20] == 0.0).all()  # ground under the ray is kept
    snap = m.snapshot()
    assert snap.ceiling is not None and snap.ceiling[10, 20] == m.ceiling[10, 20]


def test_points_on_steep_faces_bound_their_cells_from_below_until_a_ray_passes_below() -> None:
    """A wall seen only from the side is in the map: the second highest face point of a
    cell bounds its height from below (one stray point does not), the bound only grows,
    and a free ray below it (the wall moved away) clears it."""
    rng = np.random.default_rng(6)
    m = mapper(forget_tolerance=0.02)
    face = np.vstack([cell_points(30, 10, [0.2, 0.5, 0.9], rng), cell_points(31, 10, [1.5], rng)])
    assert m.integrate_faces(face) == 1
    assert m.faces[10, 30] == pytest.approx(0.5) and np.isnan(m.faces[10, 31])
    m.integrate_faces(cell_points(30, 10, [0.1, 0.3], rng))  # lower: the bound stays
    assert m.faces[10, 30] == pytest.approx(0.5)
    assert np.isnan(m.heights).all()  # the heights are the top surfaces only
    snap = m.snapshot()
    assert snap.faces is not None and snap.faces[10, 30] == pytest.approx(0.5)
    origin = np.array([0.01, 0.21, 0.4])
    end = np.array([0.99, 0.21, 0.3])  # a ray along row 10 at about 0.37 m
    m.carve(origin, end[None, :], np.array([np.linalg.norm(end - origin)]))
    assert np.isnan(m.faces[10, 30])
