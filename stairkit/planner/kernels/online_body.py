"""R3's body test on-line: B on the strict map, the volume beyond B with unknown cells free.

Off-line R3's body is the volume V (:mod:`~stairkit.planner.kernels.body_volume`: the
paper's cylinder B, radius ``r_b`` around the stance midpoint, stretched ``ahead`` and
``behind`` along the stance heading), tested on the one known map. On-line the test of a
stance whose z is known reads the *strict* map, where an unknown cell is an obstacle. The
camera never images the ground within about 0.45 m of the feet (its blind zone:
docs/online.md, "Body cylinder"), and V reaches 0.40 m ahead of the midpoint, so unseen
ground there blocked every forward stance whose strip ahead the robot had not yet seen
(measured on main 6c63ee1, physics, 1500 iterations: maze_dynamic 185 steps with V
against 104 with B).

The on-line rule (:func:`split_body_clear`): **B** reads the map the step's test reads
(``collision``: strict for a known z, unknown cells obstacles: the paper's R3 holds on the
robot's map as before); **V** reads ``free``, the map of the frontier stances (unknown
cells free, ``-inf``; known cells, face bounds and the grown obstacles as in strict).
Every *known* obstacle therefore keeps V's distance, only unseen cells beyond B are
given the benefit of the doubt. It is sound for the walk because the planner checks
every vertex within kappa of the root again at every invocation on the newer map, so a
stance whose V meets a cell seen high before the robot gets there is removed, and the
landing check (:func:`~stairkit.sim.online.checks.check_landing`) judges V on the true
map at the landing. With ``collision is free`` (a stance of unspecified z) the rule is V
on that map, as before.

:func:`split_body_clear` is the numba kernel, :func:`split_body_clear_reference` its
numpy twin.
"""

from __future__ import annotations

import numpy as np

from stairkit.planner.kernels.jit import inner_kernel
from stairkit.planner.kernels.requirements import body_clear, body_clear_reference

__all__ = ["split_body_clear", "split_body_clear_reference"]


@inner_kernel
def split_body_clear(collision: np.ndarray, free: np.ndarray, x0: float, y0: float,
                     res: float, ax: float, ay: float, az: float, ayaw: float, bx: float,
                     by: float, bz: float, byaw: float, z_b: float, r_b: float,
                     ahead: float, behind: float) -> bool:
    """R3 (ii) on-line: B clear on ``collision`` and the volume V clear on ``free``.

    Args:
        collision: Map of B's test (ny, nx) [m] (NaN: unknown, an obstacle).
        free: Map of V's test, on the same grid (unknown cells ``-inf``) [m].
        x0: Grid corner x [m].
        y0: Grid corner y [m].
        res: Cell side [m].
        ax: Footstep a x [m].
        ay: Footstep a y [m].
        az: Footstep a z [m].
        ayaw: Footstep a yaw [rad].
        bx: Footstep b x [m].
        by: Footstep b y [m].
        bz: Footstep b z [m].
        byaw: Footstep b yaw [rad].
        z_b: Height of the body's base above the footsteps' mean [m].
        r_b: Radius of B [m].
        ahead: Length of V's axis ahead of the midpoint [m].
        behind: Length of V's axis behind the midpoint [m].
    """
    if not body_clear(collision, x0, y0, res, ax, ay, az, ayaw, bx, by, bz, byaw, z_b, r_b,
                      0.0, 0.0):
        return False
    if ahead + behind <= 0.0:
        return True
    return body_clear(free, x0, y0, res, ax, ay, az, ayaw, bx, by, bz, byaw, z_b, r_b, ahead,
                      behind)


def split_body_clear_reference(collision: np.ndarray, free: np.ndarray, x0: float,
                               y0: float, res: float, a: np.ndarray, b: np.ndarray,
                               z_b: float, r_b: float, ahead: float, behind: float) -> bool:
    """Numpy twin of :func:`split_body_clear` (footsteps as (x, y, z, yaw) arrays)."""
    if not body_clear_reference(collision, x0, y0, res, a, b, z_b, r_b, 0.0, 0.0):
        return False
    return (ahead + behind <= 0.0
            or body_clear_reference(free, x0, y0, res, a, b, z_b, r_b, ahead, behind))
