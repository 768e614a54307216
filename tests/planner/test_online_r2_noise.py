"""On-line, R2's height bounds allow the map's noise on a footstep's z (planner.online.r2_noise)."""

from __future__ import annotations

import numpy as np

from stairkit.planner.kernels.requirements import r2_stance_ok
from stairkit.planner.online.planner import OnlinePlanner
from stairkit.planner.online.r2_noise import R2_HEIGHT_NOISE
from tests.planner.maps import FOOT, PARAMS, RES, ROBOT, flat


def test_a_climb_of_the_bound_on_noisy_tread_heights_is_admissible_on_line() -> None:
    """building_stairs (hrp4-long: dz bounds 0.16 m, risers 0.16 m), physics on-line: the
    tread heights of the map were 0.319972 and 0.479984-0.480007 m, and every climb onto
    the third tread broke the exact bound by 11-35 micrometres (the walk stalled)."""
    planner = OnlinePlanner(PARAMS, ROBOT.online.planner, FOOT, (0.0, 0.0), flat().shape,
                            RES, (2.4, 1.0), 0.3)
    exact = np.asarray(planner.problem.search.r2)
    online = np.asarray(planner.search.r2)
    np.testing.assert_allclose(online[4:6], exact[4:6] + R2_HEIGHT_NOISE)
    np.testing.assert_array_equal(np.delete(online, [4, 5]), np.delete(exact, [4, 5]))
    rise = float(exact[5])
    support = (2.042, 1.158, 0.319972, 0.017)
    ell = float(exact[8])
    x = support[0] + 0.20 * np.cos(support[3]) - ell * np.sin(support[3])
    y = support[1] + 0.20 * np.sin(support[3]) + ell * np.cos(support[3])
    noisy = support[2] + rise + 3.5e-5
    assert not r2_stance_ok(1, *support, x, y, noisy, support[3], exact)
    assert r2_stance_ok(1, *support, x, y, noisy, support[3], online)
    # A riser a few millimetres above the bound stays out of reach.
    assert not r2_stance_ok(1, *support, x, y, support[2] + rise + 0.002, support[3], online)
