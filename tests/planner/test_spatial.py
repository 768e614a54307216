"""Grid hash: nearest vertex under mu and radius collection against brute force."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from stairkit.planner.kernels.metrics import mu_metric
from stairkit.planner.kernels.spatial import (
    grid_collect,
    grid_collect_disc,
    grid_collect_disc_reference,
    grid_insert,
    grid_remove,
    make_grid_geometry,
    nearest_by_mu,
)


def build(points: np.ndarray) -> tuple:
    geo = make_grid_geometry(0.0, 0.0, 4.0, 3.0, 0.2)
    head = np.full(int(geo[3] * geo[4]), -1, np.int32)
    nxt = np.full(len(points), -1, np.int32)
    cell = np.full(len(points), -1, np.int32)
    for v, (x, y) in enumerate(points[:, :2]):
        grid_insert(head, nxt, cell, geo, v, x, y)
    return geo, head, nxt, cell


@settings(max_examples=100, deadline=None)
@given(seed=st.integers(0, 10_000), n=st.integers(1, 60), k_mu=st.sampled_from([0.0, 1.0]))
def test_nearest_by_mu_is_exact(seed, n, k_mu) -> None:
    rng = np.random.default_rng(seed)
    yaw = rng.uniform(-3, 3, n)
    mid = np.column_stack([rng.uniform(0, 4, n), rng.uniform(0, 3, n), yaw, np.cos(yaw),
                           np.sin(yaw)])
    geo, head, nxt, cell = build(mid)
    removed = rng.random(n) < 0.3
    removed[0] = False
    for v in np.flatnonzero(removed):
        grid_remove(head, nxt, cell, int(v))
    for _ in range(10):
        px, py = rng.uniform(0, 4), rng.uniform(0, 3)
        found = nearest_by_mu(head, nxt, geo, mid, px, py, k_mu)
        mus = [np.inf if removed[v] else mu_metric(mid[v, 0], mid[v, 1], mid[v, 2], px, py, k_mu)
               for v in range(n)]
        assert found == int(np.argmin(mus))


def test_collect_returns_every_point_in_the_square() -> None:
    rng = np.random.default_rng(3)
    pts = np.column_stack([rng.uniform(0, 4, 300), rng.uniform(0, 3, 300), np.zeros(300)])
    geo, head, nxt, _ = build(pts)
    out = np.zeros(300, np.int32)
    count = grid_collect(head, nxt, geo, 2.0, 1.5, 0.45, out)
    got = set(out[:count].tolist())
    near = np.flatnonzero(np.max(np.abs(pts[:, :2] - [2.0, 1.5]), axis=1) <= 0.45)
    assert set(near.tolist()) <= got


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 10_000), radius=st.sampled_from([0.1, 0.25, 0.431, 0.9]))
def test_collect_disc_keeps_every_point_of_the_disc_in_grid_collect_order(seed, radius) -> None:
    rng = np.random.default_rng(seed)
    # Some points outside the grid: they are clamped into the border cells.
    pts = np.column_stack([rng.uniform(-0.3, 4.3, 200), rng.uniform(-0.3, 3.3, 200)])
    geo, head, nxt, _ = build(pts)
    square, disc = np.zeros(200, np.int32), np.zeros(200, np.int32)
    for _ in range(5):
        x, y = rng.uniform(-0.2, 4.2), rng.uniform(-0.2, 3.2)
        m = grid_collect(head, nxt, geo, x, y, radius, square)
        k = grid_collect_disc(head, nxt, geo, x, y, radius, disc)
        got = disc[:k].tolist()
        assert grid_collect_disc_reference(pts, x, y, radius) <= set(got)
        kept = set(got)
        assert got == [v for v in square[:m].tolist() if v in kept]  # same order, a subset
