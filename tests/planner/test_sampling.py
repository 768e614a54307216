"""Sampling and selection refinements: sample point vs its twin, walkable cells, retirement."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stairkit.planner.kernels.rng import random_unit, seed_state
from stairkit.planner.kernels.sampling import sample_point, sample_point_reference
from stairkit.planner.offline.rrtstar import run_rrtstar
from stairkit.planner.problem import walkable_cells
from tests.planner.maps import HALF_WIDTH, PARAMS, RES, flat, problem, with_band

FLAT_WORLD = Path(__file__).parents[1] / "data" / "flat_small.yaml"
#: 3 x 2 m: a hole column, a 1.2 m wall with a 0.6 m gap.
MAP = with_band(with_band(flat(), 1.0, 1.3, -np.inf), 2.0, 2.1, 1.2, 0.0, 0.7)


def _extra(**keys: object) -> dict[str, object]:
    return {**PARAMS.extra, **keys}


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32), bias=st.sampled_from([0.0, 0.3]),
       sampling=st.sampled_from(["extent", "walkable"]))
def test_sample_point_matches_its_twin_draw_for_draw(seed, bias, sampling) -> None:
    pb = problem(MAP, goal=(2.6, 1.4), extra=_extra(goal_bias=bias, sampling=sampling))
    rng = seed_state(seed)
    twin_rng = rng.copy()
    for _ in range(20):
        got = sample_point(rng, pb.search, pb.terrain())
        goal = (2.6, 1.4, pb.goal_radius)
        want = sample_point_reference(lambda: random_unit(twin_rng), goal, bias,
                                      pb.extent, pb.sample_cells, MAP.shape[1], (0.0, 0.0),
                                      RES)
        assert got == (*want, False)
        assert rng[0] == twin_rng[0]


def test_paper_sampling_draws_two_numbers_uniformly_over_the_extent() -> None:
    pb = problem(MAP, goal=(2.6, 1.4), extra=_extra(goal_bias=0.0, sampling="extent"))
    rng = seed_state(5)
    copy = rng.copy()
    px, py, _ = sample_point(rng, pb.search, pb.terrain())
    assert (px, py) == (random_unit(copy) * 3.0, random_unit(copy) * 2.0)
    assert rng[0] == copy[0]


def test_goal_bias_lands_in_the_goal_disc_about_as_often_as_asked() -> None:
    pb = problem(MAP, goal=(2.6, 1.4), radius=0.3, extra=_extra(goal_bias=0.3))
    rng = seed_state(1)
    points = np.array([sample_point(rng, pb.search, pb.terrain())[:2] for _ in range(4000)])
    inside = np.hypot(points[:, 0] - 2.6, points[:, 1] - 1.4) <= 0.3
    # 0.3 from the bias plus the disc's share of uniform samples (pi 0.09 / 6 m^2 of 0.7).
    assert 0.30 < inside.mean() < 0.36


def test_walkable_cells_leave_out_holes_walls_and_their_borders() -> None:
    clearance = np.full(MAP.shape, 1.0, np.float32)
    clearance[:, 45:55] = 0.04  # cells close to the hole's edge
    cells = walkable_cells(MAP, clearance, HALF_WIDTH)
    flat_ok = np.zeros(MAP.size, bool)
    flat_ok[cells] = True
    ok = flat_ok.reshape(MAP.shape)
    assert not ok[:, 50:65].any()  # the hole, and the cells within HALF_WIDTH of it
    assert ok[:, 10].all() and ok[:, 70].all()
    pb = problem(MAP, goal=(2.6, 1.4), clearance=clearance, extra=_extra(sampling="walkable"))
    rng = seed_state(2)
    for _ in range(500):
        px, py, _ = sample_point(rng, pb.search, pb.terrain())
        assert ok[int(py / RES), int(px / RES)]


@pytest.mark.parametrize("keys", [{"goal_bias": 1.0}, {"goal_bias": "high"},
                                  {"sampling": "grid"}, {"retire_after": -1},
                                  {"retire_after": 2.5}])
def test_bad_options_are_rejected_with_the_key_name(keys) -> None:
    # Validated once, by the planner key table of the world (and robot) loader.
    import yaml

    from stairkit.errors import WorldError
    from stairkit.world import parse_world

    doc = yaml.safe_load(FLAT_WORLD.read_text(encoding="utf-8"))
    doc["planner"] = keys
    with pytest.raises(WorldError, match=f":[0-9]+: planner.{next(iter(keys))}: expected"):
        parse_world(yaml.safe_dump(doc))


@pytest.mark.parametrize("retire", [0, 4])
def test_retired_vertices_leave_only_the_midpoint_grid(retire) -> None:
    pb = problem(MAP, goal=(2.6, 1.4), extra=_extra(retire_after=retire))
    tree = run_rrtstar(pb, iterations=1500, seed=4).tree
    n = tree.n
    alive = tree.alive[:n] == 1
    selectable = alive & ((tree.fails[:n] < retire) if retire else True)
    selectable[0] = True  # the root is never retired
    np.testing.assert_array_equal(tree.mid_cell[:n] >= 0, selectable)
    np.testing.assert_array_equal(tree.sup_cell[:n] >= 0, alive)
    if retire:
        assert (alive & ~selectable).any()
