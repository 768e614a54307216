"""Informed sampling while a goal plan exists (planner.online.informed)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from stairkit.planner.online import informed
from stairkit.planner.online.informed import informed_cells, informed_mask
from tests.planner.maps import PARAMS
from tests.planner.test_online import START, flat, next_stance, planner, snapshot

RES = 0.02
ORIGIN = (0.0, 0.0)
SHAPE = (100, 150)  # 3.0 m x 2.0 m
GOAL_FAR = ((2.5, 1.0), 0.3)
(GX, GY), GR = GOAL_FAR
LONGEST = 0.361


def _centres(flat: np.ndarray) -> np.ndarray:
    iy, ix = np.divmod(flat, SHAPE[1])
    return np.column_stack([ORIGIN[0] + (ix + 0.5) * RES, ORIGIN[1] + (iy + 0.5) * RES])


def test_every_support_of_a_plan_of_n_steps_lies_in_the_set() -> None:
    """Supports at most L apart, ending in the goal disc: each inside the set of n L."""
    rng = np.random.default_rng(0)
    root = np.array([0.4, 1.0])
    for _ in range(50):
        n = int(rng.integers(7, 12))
        # A random walk of n steps of at most L from the root that ends in the goal disc.
        end = np.array(GOAL_FAR[0]) + rng.uniform(-0.2, 0.2, 2)
        line = root + np.linspace(0.0, 1.0, n + 1)[:, None] * (end - root)
        wiggle = rng.uniform(-0.05, 0.05, (n + 1, 2))
        wiggle[[0, -1]] = 0.0
        supports = line + wiggle
        if np.hypot(*np.diff(supports, axis=0).T).max() > LONGEST:
            continue
        mask = informed_mask(ORIGIN, SHAPE, RES, tuple(root), GOAL_FAR, n * LONGEST)
        iy = (supports[:, 1] / RES).astype(int)
        ix = (supports[:, 0] / RES).astype(int)
        # The cell centre is within half a cell diagonal of the support: the set of
        # n L + one cell diagonal holds every support's cell.
        grown = informed_mask(ORIGIN, SHAPE, RES, tuple(root), GOAL_FAR,
                              n * LONGEST + 2 * RES)
        assert grown[iy, ix].all()
        assert mask[iy[0], ix[0]]  # the root's own cell


def test_the_set_is_the_ellipse_between_root_and_goal_disc() -> None:
    """Cells beyond the reach are left out; the root's and the goal's cells are in."""
    root = (0.4, 1.0)
    reach = 2.4  # the root is 1.8 m from the goal disc
    cells = informed_cells(ORIGIN, SHAPE, RES, root, GOAL_FAR, reach)
    xy = _centres(cells)
    total = (np.hypot(xy[:, 0] - root[0], xy[:, 1] - root[1])
             + np.maximum(np.hypot(xy[:, 0] - GX, xy[:, 1] - GY) - GR, 0))
    assert (total <= reach).all()
    assert 0 < len(cells) < SHAPE[0] * SHAPE[1]
    inside = {int(v) for v in cells}
    for x, y in (root, GOAL_FAR[0], (1.5, 1.0)):
        assert int(y / RES) * SHAPE[1] + int(x / RES) in inside
    for x, y in ((0.02, 0.02), (2.98, 0.02), (0.1, 1.98)):  # far corners: out
        assert int(y / RES) * SHAPE[1] + int(x / RES) not in inside
    # A shorter plan bound, a smaller set.
    assert len(informed_cells(ORIGIN, SHAPE, RES, root, GOAL_FAR, 2.0)) < len(cells)


def test_allowed_cells_limit_the_set() -> None:
    """With ``allowed`` (the walkable draw) only those cells of the set remain."""
    root = (0.4, 1.0)
    every = informed_cells(ORIGIN, SHAPE, RES, root, GOAL_FAR, 3.0)
    allowed = every[::3]
    assert np.array_equal(informed_cells(ORIGIN, SHAPE, RES, root, GOAL_FAR, 3.0, allowed),
                          np.sort(allowed))
    assert np.array_equal(informed_cells(ORIGIN, SHAPE, RES, root, GOAL_FAR, 3.0,
                                         np.zeros(0, np.int64)), every)


def _drawn_cells(monkeypatch: pytest.MonkeyPatch, on: bool) -> tuple[list[np.ndarray], Any]:
    """Run two invocations on a known flat map; the cells each expansion drew from."""
    monkeypatch.setattr(informed, "INFORMED_SAMPLING", on)
    heights = flat()
    p = planner(heights)
    drawn: list[np.ndarray] = []
    expand = p._expand

    def spy(maps, *args):  # type: ignore[no-untyped-def]
        drawn.append(np.asarray(maps.cells).copy())
        return expand(maps, *args)

    monkeypatch.setattr(p, "_expand", spy)
    first = p.replan(START, None, snapshot(heights), iterations=3000)
    assert first.kind == "goal"
    second = p.replan(next_stance(first), None, snapshot(heights), iterations=500)
    assert second.kind == "goal" and second.n_steps <= first.n_steps - 1
    return drawn, (first, p)


def test_with_a_goal_plan_p_rand_is_drawn_over_the_informed_set(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """No goal plan yet: the extent; with one of n steps: the set of (n - 1) L, exactly."""
    drawn, (first, p) = _drawn_cells(monkeypatch, True)
    assert len(drawn[0]) == 0  # the first invocation had no goal plan before expanding
    cells = drawn[1]
    ny, nx = p.clearance.shape
    assert 0 < len(cells) < 0.8 * ny * nx
    root = first.poses[2, :2]  # the second invocation's root support
    reach = (first.n_steps - 1 - 1) * float(PARAMS.longest_step)
    # p.goal: the goal disc less the goal margin, as the planner's goal test
    expected = informed_cells((0.0, 0.0), (ny, nx), RES, (float(root[0]), float(root[1])),
                              p.goal, reach)
    np.testing.assert_array_equal(cells, expected)


def test_without_the_rule_the_extent_is_drawn(monkeypatch: pytest.MonkeyPatch) -> None:
    """``INFORMED_SAMPLING`` off: every expansion draws over the map extent (no cells)."""
    drawn, _ = _drawn_cells(monkeypatch, False)
    assert all(len(c) == 0 for c in drawn)
