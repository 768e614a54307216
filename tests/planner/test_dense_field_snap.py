"""The snapped-plan field: a lower bound on the steps of every checker-valid plan (planner19)."""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner import load_plan
from stairkit.planner.api import solve_problem
from stairkit.planner.checker import check_plan
from stairkit.planner.kernels.dense_field_edges import grid_yaws
from stairkit.planner.kernels.dense_field_points import point_footing
from stairkit.planner.kernels.dense_field_snap import snap_slack, widened_r2
from stairkit.planner.kernels.requirements import (
    HEIGHT_TOL,
    r1_footstep_ok_reference,
    r2_stance_ok,
)
from stairkit.planner.offline.optimal_dense_kernel import POS_QUANTUM, YAW_QUANTUM, snap_pose
from stairkit.planner.offline.optimal_snap import continuous_bound
from tests.planner.maps import (
    BOUNDS,
    FOOT,
    HALF_LENGTH,
    HALF_WIDTH,
    PARAMS,
    flat,
    problem,
    staircase,
)
from tests.planner.test_optimal_grid import FIXTURE

HALF = (HALF_LENGTH, HALF_WIDTH)
ERR = 0.5 * YAW_QUANTUM


def _snap(heights, pose):
    return np.array(snap_pose(heights, 0.0, 0.0, 0.02, pose[0], pose[1], pose[3]))


def test_snapping_an_r2_step_keeps_it_in_the_widened_bounds() -> None:
    # random continuous steps R2 admits, both footsteps snapped to the lattice: the
    # snapped step passes R2 widened by the slack (and only just: a tenth less fails some)
    rng = np.random.default_rng(7)
    slack = snap_slack(POS_QUANTUM, ERR, BOUNDS, HALF)
    wide = widened_r2(BOUNDS, slack.position, slack.turn, 0.0)
    tight = widened_r2(BOUNDS, 0.5 * slack.position, slack.turn, 0.0)
    heights = np.zeros((200, 200))
    fails = 0
    for _ in range(20000):
        foot = int(rng.integers(2))
        sup = np.array([rng.uniform(1, 3), rng.uniform(1, 3), 0.0, rng.uniform(-3, 3)])
        mirror = -1.0 if foot == 0 else 1.0
        dx = rng.uniform(-BOUNDS[0], BOUNDS[1])
        dy = mirror * (BOUNDS[8] + rng.uniform(-BOUNDS[2], BOUNDS[3]))
        turn = mirror * rng.uniform(-BOUNDS[6], BOUNDS[7])
        c, s = math.cos(sup[3]), math.sin(sup[3])
        new = np.array([sup[0] + c * dx - s * dy, sup[1] + s * dx + c * dy, 0.0,
                        sup[3] + turn])
        assert r2_stance_ok(foot, *sup, *new, BOUNDS)
        a, b = _snap(heights, sup), _snap(heights, new)
        assert r2_stance_ok(foot, *a, *b, wide)
        fails += not r2_stance_ok(foot, *a, *b, tight)
    assert fails > 0


def test_r1_at_a_continuous_pose_holds_the_shrunk_sole_at_its_snapped_pose() -> None:
    heights = staircase(3.0, 2.0, 1.0, 0.30, 0.15, 3).astype(np.float64)
    slack = snap_slack(POS_QUANTUM, ERR, BOUNDS, HALF)
    shrunk = (HALF_LENGTH - slack.sole, HALF_WIDTH - slack.sole)
    px, py = np.arange(0, 151) * POS_QUANTUM, np.arange(0, 101) * POS_QUANTUM
    level = point_footing(heights, (0.0, 0.0), 0.02, POS_QUANTUM, grid_yaws(YAW_QUANTUM),
                          shrunk, px, py)
    rng = np.random.default_rng(11)
    held = 0
    for _ in range(20000):
        x, y, yaw = rng.uniform(0.3, 2.7), rng.uniform(0.3, 1.7), rng.uniform(-3.1, 3.1)
        z = float(heights[int(y / 0.02), int(x / 0.02)])
        if not r1_footstep_ok_reference(heights, 0.0, 0.0, 0.02, x, y, z, yaw, *HALF):
            continue
        held += 1
        sx, sy, _, sa = _snap(heights, (x, y, 0.0, yaw))
        b = round(sa / YAW_QUANTUM) + 31
        assert level[b, round(sy / POS_QUANTUM), round(sx / POS_QUANTUM)]
        assert abs(heights[int(sy / 0.02), int(sx / 0.02)] - z) <= HEIGHT_TOL
    assert held > 3000


def test_the_continuous_bound_is_below_checker_valid_plans_off_the_lattice() -> None:
    # RRT*'s plans lie off the lattice; the bound holds for them, and for the fixture
    pb = problem(staircase(3.0, 2.0, 0.9, 0.30, 0.15, 3), (2.1, 1.0), radius=0.15,
                 start_x=0.6, start_y=1.0)
    bound = continuous_bound(pb)
    assert 0 < bound <= continuous_bound(pb, 0.005)
    for seed in range(2):
        out = solve_problem(pb, iterations=3000, seed=seed)
        assert out.success
        emap = (pb.heights, pb.origin, pb.resolution)
        assert check_plan(out.plan, emap, PARAMS, pb.goal_center, pb.goal_radius + pb.goal_margin,
                          FOOT).ok
        assert bound <= out.n_steps
    turn = problem(flat(3.0, 2.4), (1.4, 1.9), radius=0.15, start_x=1.0, start_y=1.2)
    assert 0 < continuous_bound(turn) <= load_plan(FIXTURE).n_steps
