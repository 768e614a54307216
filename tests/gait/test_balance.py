"""Propositions 1 and 2 and the balance condition of §3.3.4, checked on generated gaits."""

import numpy as np
import pytest

from stairkit.gait.balance import check_balance, cone_margin, pyramid_margins, sole_corners
from stairkit.gait.gait import generate_gait
from tests.fixtures.gait_plans import (
    catalogue_walk,
    stair_walk,
    standing,
    straight_walk,
    turning_walk,
    wide_walk,
)

PLANS = {
    "standing": standing,
    "straight": lambda: straight_walk(n_steps=5),
    "turn": lambda: turning_walk(n_steps=8, dyaw=0.4),
    "stairs-up-down": lambda: stair_walk(rise=0.08, n_up=3, n_down=3),
    "stairs-16cm": lambda: stair_walk(rise=0.16, tread=0.24, n_up=2, n_down=2),
    "wide": lambda: wide_walk(n_steps=5),
}


def test_cone_margin_of_a_pyramid():
    corners = sole_corners(np.zeros(3), 0.0, (0.2, 0.1))
    apex = np.array([0.0, 0.0, 1.0])
    inside = np.array([[0.0, 0.0, 0.0], [0.09, 0.0, 0.0], [0.0, 0.0, 0.5], [0.19, 0.0, -1.0]])
    outside = np.array([[0.11, 0.0, 0.0], [0.06, 0.0, 0.5], [0.0, 0.0, 1.5]])
    assert np.all(cone_margin(apex, corners, inside) > 0)
    assert np.all(cone_margin(apex, corners, outside) < 0)
    assert cone_margin(apex, corners, inside[:1])[0] == pytest.approx(0.05)


@pytest.mark.parametrize("name", list(PLANS))
def test_balance_theory_holds_on_hand_written_plans(robot, name):
    gait = generate_gait(PLANS[name](), robot)  # raises GaitError on any infeasible QP
    report = check_balance(gait, robot.foot_size)
    assert report.box_excess <= 1e-9          # ZMP in the moving box (19) at every sample
    assert report.bound_excess <= 0.0         # CoM-ZMP displacement bound (13)
    assert report.pyramid_margin > 0.0        # 3D balance: ZMP in the pyramid Z
    assert report.final_com_error < 1e-3      # at rest over the last stance
    assert report.final_com_speed < 1e-3
    assert report.friction_ratio < 0.2        # A4: the paper reports peaks around 0.1
    # Proposition 2: the whole moving box lies in the pyramid in single support.
    single = np.array([gait.timeline.phase(t).kind == "single" for t in gait.time])
    if single.any():
        assert pyramid_margins(gait, robot.foot_size, with_box=True)[single].min() > 0.0


def test_balance_theory_holds_on_random_catalogue_plans(robot):
    rng = np.random.default_rng(7)
    for _ in range(6):
        gait = generate_gait(catalogue_walk(robot, rng), robot)
        report = check_balance(gait, robot.foot_size)
        assert report.box_excess <= 1e-9 and report.bound_excess <= 0.0
        assert report.pyramid_margin > 0.0 and report.final_com_error < 1e-3
