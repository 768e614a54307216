"""gait.vertical: the first touchdown's box height that holds the CoM's vertical motion."""

from __future__ import annotations

import pytest

from stairkit.gait.timeline import Timeline
from stairkit.gait.vertical import catching_touch_z, discounted_box_z
from tests.fixtures.gait_plans import straight_walk


def test_a_com_at_its_standing_height_keeps_the_footsteps_box(robot) -> None:
    plan = straight_walk(n_steps=2)
    gait = robot.gait
    z = float(plan.footsteps[1].z)
    # At rest over the box (xi_z = z + g / eta^2): the footsteps' own box holds it.
    assert catching_touch_z(plan, gait, z, z + gait.com_height, 0.0) is None
    # Moving a little (within half the box's height): still nothing changes.
    assert catching_touch_z(plan, gait, z, z + gait.com_height, -0.03) is None


@pytest.mark.parametrize("vz", [-0.3, 0.3])
def test_a_com_moving_vertically_gets_a_box_that_holds_it(robot, vz: float) -> None:
    plan = straight_walk(n_steps=2)
    gait = robot.gait
    z = float(plan.footsteps[1].z)
    touch = catching_touch_z(plan, gait, z, z + gait.com_height, vz)
    assert touch is not None and (touch < z if vz < 0 else touch > z)
    held = z + vz / gait.eta
    own = discounted_box_z(Timeline.from_plan(plan, gait, z), gait)
    caught = discounted_box_z(Timeline.from_plan(plan, gait, z, touch), gait)
    # Outside the own box's half height, a quarter of the box's height from it with the dip.
    assert abs(held - own) > 0.5 * gait.box_size[2]
    assert abs(held - caught) == pytest.approx(0.25 * gait.box_size[2], abs=1e-9)
    # Only the first touchdown moves: the box ends at the footsteps' height.
    tl = Timeline.from_plan(plan, gait, z, touch)
    assert tl.final_point[2] == pytest.approx(Timeline.from_plan(plan, gait, z).final_point[2])
