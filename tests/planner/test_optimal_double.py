"""The double-step fine field (fine_double, double_edges, swing_relax): kernels vs twins."""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.double_edges import double_edges
from stairkit.planner.kernels.fine_double import (
    double_bfs,
    double_bfs_reference,
    double_exit_candidates,
    double_exit_candidates_reference,
)
from stairkit.planner.kernels.fine_footing import fine_walk
from stairkit.planner.kernels.fine_lattice import EMPTY
from stairkit.planner.kernels.requirements import HEIGHT_TOL
from stairkit.planner.kernels.swing import swing_min_apex_reference
from stairkit.planner.kernels.swing_relax import (
    NO_SWING_TEST,
    swing_blocked,
    swing_blocked_reference,
    swing_relax,
)
from stairkit.planner.offline.optimal_checks import build_shortcuts
from stairkit.planner.offline.presets import apply_catalogue
from tests.planner.maps import HALF_LENGTH as HL
from tests.planner.maps import HALF_WIDTH as HW
from tests.planner.maps import PARAMS, RES

#: Three point yaws and a small catalogue keep the Python twins short.
POINTS = np.array([-0.4, 0.0, 0.4])
SMALL = apply_catalogue(PARAMS, {"x": [0.0, 0.16], "y": [0.2], "theta": [0.0, 0.4]})


def _map() -> np.ndarray:
    """0.8 x 0.6 m: floor, a 0.1 m block, a 0.5 m wall no swing clears."""
    h = np.zeros((30, 40))
    h[:, 22:26] = 0.10
    h[12:18, 10:12] = 0.50
    return h


def _cells(h: np.ndarray):
    cuts = build_shortcuts(h, RES, HL, HW, float(PARAMS.r_b), float(PARAMS.longest_step),
                           np.ones((2 * len(POINTS),) + h.shape, dtype=bool), POINTS)
    walk = fine_walk(h, np.ones(h.shape, dtype=bool), cuts.flat, 0.0, 0.0, RES, 2, POINTS,
                     HL, HW, 2)
    hz = np.repeat(np.repeat(h, 2, axis=0), 2, axis=1)
    return cuts, walk, hz


def test_double_edges_compose_two_primitives_exactly() -> None:
    right = np.ascontiguousarray(SMALL.primitives_right_support)
    left = np.ascontiguousarray(SMALL.primitives_left_support)
    rows, starts, mids, mid_starts, exits = double_edges(POINTS, right, left, 0.01, POINTS)
    # every pair (p, q) from point 0 (right support, yaw 0) that stays on the points must
    # appear with its composed displacement's cells
    n = len(POINTS)
    for dx, dy, dth in right:
        j1 = int(np.argmin(np.abs(POINTS - dth)))
        for ex, ey, eth in left:
            yaw2 = dth + eth
            if np.min(np.abs(POINTS - yaw2)) > 1e-9:
                continue
            j2 = int(np.argmin(np.abs(POINTS - yaw2)))
            wx = dx + math.cos(dth) * ex - math.sin(dth) * ey
            wy = dy + math.sin(dth) * ex + math.cos(dth) * ey
            block = rows[starts[1 * n + j2]:starts[1 * n + j2 + 1]]
            want = (1, math.floor(wy / 0.01), math.floor(wx / 0.01))
            hit = [r for r in range(len(block)) if tuple(block[r]) == want]
            assert hit, (dx, dy, dth, ex, ey, eth)
            r = starts[1 * n + j2] + hit[0]
            assert j1 in mids[mid_starts[r]:mid_starts[r + 1], 0]
    # a turn of 0.4 from the last point leaves the points: an exit of the intermediate
    assert ((exits[:, 1] == n - 1) & (exits[:, 2] == 0)).any()


def test_swing_test_never_drops_a_swing_that_procedure_2_accepts() -> None:
    h = _map()
    cuts, _, _ = _cells(h)
    sw = swing_relax(h, (0.0, 0.0), RES, 0.01, (HL, HW), PARAMS.h_max, cuts.sweep_top)
    rng = np.random.default_rng(3)
    accepted = blocked = 0
    for _ in range(1000):
        a = np.array([rng.uniform(0.1, 0.7), rng.uniform(0.1, 0.5), 0.0,
                      float(rng.choice(POINTS))])
        b = np.array([a[0] + rng.uniform(-0.3, 0.3), a[1] + rng.uniform(-0.3, 0.3), 0.0,
                      float(rng.choice(POINTS))])
        if not (0.0 < b[0] < 0.8 and 0.0 < b[1] < 0.6):
            continue
        for p in (a, b):
            p[2] = h[int(p[1] / RES), int(p[0] / RES)]
        centre = [(math.floor(p[0] / 0.01) + 0.5) * 0.01 for p in (a, b)], \
            [(math.floor(p[1] / 0.01) + 0.5) * 0.01 for p in (a, b)]
        ca = (centre[0][0], centre[1][0], float(a[2]), float(a[3]))
        cb = (centre[0][1], centre[1][1], float(b[2]), float(b[3]))
        out = swing_blocked(sw, *ca, *cb)
        assert out == swing_blocked_reference(sw, ca, cb)
        apex = swing_min_apex_reference(h, 0.0, 0.0, RES, a, b, HL, HW, PARAMS.h_min,
                                        PARAMS.h_max, PARAMS.dh)
        if apex >= 0.0:
            accepted += 1
            assert not out, (a, b, apex)
        blocked += out
    # both cases met: the wall blocks some swings
    assert accepted > 50 and blocked > 10, (accepted, blocked)
    assert not swing_blocked(NO_SWING_TEST, 0.1, 0.1, 0.0, 0.0, 0.3, 0.3, 0.0, 0.0)


def test_double_bfs_and_exits_match_their_twins() -> None:
    h = _map()
    cuts, walk, hz = _cells(h)
    right = np.ascontiguousarray(SMALL.primitives_right_support)
    left = np.ascontiguousarray(SMALL.primitives_left_support)
    rows, starts, mids, mid_starts, exits = double_edges(POINTS, right, left, 0.01, POINTS)
    rng = np.random.default_rng(5)
    cdist = rng.integers(-1, 9, size=(2, 2 * len(POINTS), 8, 10)).astype(np.int16)
    cand = double_exit_candidates(walk, exits, cdist, 0.0, 0.0, 0.08, 0.0, 0.0, 0.01)
    assert np.array_equal(cand, double_exit_candidates_reference(walk, exits, cdist, 0.0, 0.0,
                                                                 0.08, 0.0, 0.0, 0.01))
    assert (cand < EMPTY).any()
    seeds = np.zeros(hz.shape, dtype=bool)
    seeds[25:35, 65:75] = True  # on the far side of the block, beyond the wall's rows
    sw = swing_relax(h, (0.0, 0.0), RES, 0.01, (HL, HW), PARAMS.h_max, cuts.sweep_top)
    up = float(PARAMS.dz_plus) + HEIGHT_TOL
    down = float(PARAMS.dz_minus) + HEIGHT_TOL
    for test in (sw, NO_SWING_TEST):
        got = double_bfs(walk, hz, seeds, rows, starts, mids, mid_starts, up, down, cand,
                         POINTS, test)
        want = double_bfs_reference(walk, hz, seeds, rows, starts, mids, mid_starts, up,
                                    down, cand, POINTS, test)
        assert np.array_equal(got, want)
        assert (got > 1).any()
    # no exits: the goal's own double steps; the swing test only raises them
    none = np.full(cand.shape, EMPTY, dtype=np.int16)
    free = double_bfs(walk, hz, seeds, rows, starts, mids, mid_starts, up, down, none,
                      POINTS, NO_SWING_TEST)
    tested = double_bfs(walk, hz, seeds, rows, starts, mids, mid_starts, up, down, none,
                        POINTS, sw)
    both = (free >= 0) & (tested >= 0)
    assert (tested[both] >= free[both]).all() and ((tested >= 0) <= (free >= 0)).all()
