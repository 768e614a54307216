"""R3's body on-line: B reads unknown cells as obstacles, the volume beyond B as free."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from stairkit.maps import ElevationMap
from stairkit.planner.kernels.expand import FLAG_UNKNOWN
from stairkit.planner.kernels.online_body import split_body_clear, split_body_clear_reference
from stairkit.planner.kernels.requirements import body_clear
from stairkit.planner.online.planner import OnlinePlanner, Stance
from tests.planner.maps import FOOT, PARAMS, RES, ROBOT, flat, with_band

START = Stance(np.array([0.4, 1.125, 0.0, 0.0]), np.array([0.4, 0.875, 0.0, 0.0]), 1)
GOAL = ((2.4, 1.0), 0.3)
EDGE = 1.2  # the map is known for x < EDGE
AHEAD = float(PARAMS.body_ahead)


def _random_maps(seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    strict = rng.choice(np.array([0.0, 0.1, 0.35, 1.0], dtype=np.float32), size=(30, 40),
                        p=[0.7, 0.1, 0.1, 0.1])
    strict[rng.random(strict.shape) < 0.05] = np.nan
    free = np.where(np.isnan(strict), np.float32(-np.inf), strict).astype(np.float32)
    return strict, free


footsteps = st.tuples(st.floats(0.0, 0.8), st.floats(0.0, 0.6), st.sampled_from([0.0, 0.1]),
                      st.floats(-math.pi, math.pi))


@settings(max_examples=200, deadline=None)
@given(seed=st.integers(0, 7), a=footsteps, b=footsteps,
       ahead=st.sampled_from([0.0, 0.15]), behind=st.sampled_from([0.0, 0.09]))
def test_split_body_clear_matches_its_twin_and_lies_between_the_two_rules(
        seed, a, b, ahead, behind) -> None:
    strict, free = _random_maps(seed)
    got = split_body_clear(strict, free, 0.0, 0.0, RES, *a, *b, 0.3, 0.25, ahead, behind)
    assert got == split_body_clear_reference(strict, free, 0.0, 0.0, RES, np.array(a),
                                             np.array(b), 0.3, 0.25, ahead, behind)
    # Stricter than B alone on the strict map, looser than the volume on it.
    cylinder = body_clear(strict, 0.0, 0.0, RES, *a, *b, 0.3, 0.25, 0.0, 0.0)
    volume = body_clear(strict, 0.0, 0.0, RES, *a, *b, 0.3, 0.25, ahead, behind)
    assert (not got or cylinder) and (not volume or got)
    # With nothing unknown it is the volume.
    known = np.nan_to_num(strict, nan=1.0)
    assert split_body_clear(known, known, 0.0, 0.0, RES, *a, *b, 0.3, 0.25, ahead,
                            behind) == body_clear(known, 0.0, 0.0, RES, *a, *b, 0.3, 0.25,
                                                  ahead, behind)


def _known_stances(heights: np.ndarray, unknown_free: bool) -> tuple[np.ndarray, np.ndarray]:
    """(midpoint x, how far in x the body volume reaches) of the tree's known-z stances."""
    p = OnlinePlanner(PARAMS, ROBOT.online.planner, FOOT, (0.0, 0.0), heights.shape, RES,
                      GOAL[0], GOAL[1], seed=0)
    p.search = p.search._replace(volume_unknown_free=unknown_free)
    p.replan(START, None, ElevationMap(heights, np.zeros(2), RES), iterations=3000)
    tree = p.tree
    assert tree is not None
    n = tree.n
    known = np.flatnonzero((tree.alive[:n] != 0) & ((tree.flags[:n] & FLAG_UNKNOWN) == 0))
    mid = 0.5 * (tree.swg[known, 0] + tree.sup[known, 0])
    half_turn = (tree.sup[known, 3] - tree.swg[known, 3] + np.pi) % (2 * np.pi) - np.pi
    cos = np.cos(tree.swg[known, 3] + 0.5 * half_turn)
    reach = mid + PARAMS.r_b + np.maximum(AHEAD * cos, -float(PARAMS.body_behind) * cos)
    return mid, reach


def test_unknown_ground_beyond_the_cylinder_does_not_block_a_known_stance() -> None:
    """The camera's blind zone: ground ahead of the feet unseen. A stance of known z may
    have unknown cells in its body volume beyond B (the on-line rule), not in B itself;
    with the volume reading them as obstacles no known stance's volume reaches them."""
    assert AHEAD > 0.05  # the robot file's body volume
    partial = flat()
    partial[:, round(EDGE / RES):] = np.nan
    mid, reach = _known_stances(partial, True)
    # B's cells start beyond EDGE for a midpoint up to EDGE - r_b (half a cell of slack).
    assert mid.max() <= EDGE - PARAMS.r_b + 0.5 * RES
    assert reach.max() > EDGE + 0.05
    _, reach = _known_stances(partial, False)
    assert reach.max() <= EDGE + 0.5 * RES


def test_a_known_wall_still_keeps_the_whole_volume_away() -> None:
    wall = with_band(flat(), EDGE, EDGE + 0.2, 1.2)  # a known wall across the map
    _, reach = _known_stances(wall, True)
    assert EDGE - 0.1 < reach.max() <= EDGE + 0.5 * RES


def test_the_next_step_walked_keeps_the_whole_volume_strict() -> None:
    """The root's children (the step walked next) may not have unknown cells anywhere in
    their volume (planner.online.kernel.strict_first_steps); deeper stances may."""
    partial = flat()
    partial[:, round(0.75 / RES):] = np.nan  # unknown from 0.35 m ahead of the midpoint
    p = OnlinePlanner(PARAMS, ROBOT.online.planner, FOOT, (0.0, 0.0), partial.shape, RES,
                      GOAL[0], GOAL[1], seed=0)
    p.search = p.search._replace(volume_unknown_free=True)
    p.replan(START, None, ElevationMap(partial, np.zeros(2), RES), iterations=3000)
    tree = p.tree
    assert tree is not None
    n = tree.n
    alive = (tree.alive[:n] != 0) & ((tree.flags[:n] & FLAG_UNKNOWN) == 0)
    children = np.flatnonzero(alive & (tree.parent[:n] == 0))
    assert children.size > 0
    strict = partial.astype(np.float32)
    for v in children:
        assert body_clear(strict, 0.0, 0.0, RES, *tree.swg[v], *tree.sup[v], PARAMS.z_b,
                          PARAMS.r_b, AHEAD, float(PARAMS.body_behind))
    deeper = np.flatnonzero(alive & (tree.parent[:n] > 0))
    assert not all(body_clear(strict, 0.0, 0.0, RES, *tree.swg[v], *tree.sup[v], PARAMS.z_b,
                              PARAMS.r_b, AHEAD, float(PARAMS.body_behind)) for v in deeper)
