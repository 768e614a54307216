"""ControllerOptions from a robot file: the closed-loop stabilizer gain, the climb heel lift."""

from __future__ import annotations

import pytest

from stairkit.control.options import ControllerOptions
from stairkit.robot import load_robot


@pytest.mark.parametrize("name, scale, climb", [("hrp4", 1.0, False), ("hrp4-long", 0.4, True)])
def test_closed_loop_stabilizer_gain_and_climb_heel_lift_come_from_the_robot(name, scale,
                                                                               climb):
    control = load_robot(name).control
    assert control.feedback.closed_zmp_scale == scale
    assert control.toe_off.climb is climb
    open_loop = ControllerOptions.from_control(control)
    closed = ControllerOptions.from_control(control, closed_mpc=True)
    assert open_loop.zmp_feedback == control.feedback.zmp_gain
    assert closed.zmp_feedback == control.feedback.zmp_gain * scale
    assert open_loop.climb_heel_lift is closed.climb_heel_lift is climb
    # hrp4's walks are unchanged by either key (its gains are the same in both loops).
    if name == "hrp4":
        assert closed == open_loop
