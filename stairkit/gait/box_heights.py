"""Box heights of a walk's steps: where the moving box (17)-(18) stands vertically.

The 3D IS-MPC's box (and with it the CoM, ``g / eta^2`` above it) has a height at each
step's lift-off, touchdown and end of double support; :class:`~stairkit.gait.timeline.
Timeline` interpolates the box between them.
"""

from __future__ import annotations

import numpy as np

__all__ = ["vertical_box"]


def vertical_box(poses: np.ndarray, final_z: float, lift_z: float | None = None,
                  touch_z: float | None = None) -> list[tuple[float, float, float]]:
    """Box heights of every step: at lift-off, at touchdown and at the end of its double support.

    The box (and with it the CoM, ``g / eta^2`` above it) follows the footstep heights,
    but across a height change it stands at the *mean* height of the two footsteps where
    the lower leg would otherwise have to reach from a CoM over the upper one: at the
    touchdown of a step down (the box descends already during the single support) and at
    the lift-off after a step up (it finishes rising during the next single support),
    unless that next swing climbs again (on stairs the swing leg then folds to its joint
    limits under a CoM held low: measured on ``worlds/hard/building_stairs.yaml``).
    That is the height of the double-support stance that the stance IK reaches
    (``benchmarks/ik_reach.py``); with the box at the upper footstep, a 0.16 m step down
    was out of the swing leg's reach and landed 5 cm short (``benchmarks/bench_landing.py``).

    Args:
        poses: (n, 4) footsteps.
        final_z: Box height at rest after the last step [m].
        lift_z: Box height at the first lift-off [m] (default ``poses[1].z``): a walk
            that goes on from a step of another plan starts where that step left the box
            (after a step up, at the mean height when the previewed next footstep did not
            climb; a new plan starting at its upper footstep's height is a jump of half
            the riser, more than the box's vertical size: the QP is infeasible).
        touch_z: Box height at the first touchdown [m] (default as above): a walk that
            goes on from a state whose CoM already moves vertically for another plan
            (:mod:`~stairkit.gait.vertical`).

    Returns:
        ``(z_lift, z_touch, z_end)`` per step [m].
    """
    out = []
    z_lift = float(poses[1, 2]) if lift_z is None else float(lift_z)
    n = len(poses) - 2
    for j in range(n):
        high, low = float(poses[j + 1, 2]), float(poses[j + 2, 2])
        mean = 0.5 * (high + low)
        z_touch = mean if low < high else high
        if j == 0 and touch_z is not None:
            z_touch = float(touch_z)
        after = float(poses[j + 3, 2]) if j + 3 < len(poses) else low
        if j == n - 1:
            z_end = final_z
        else:
            z_end = mean if high < low and after <= low else low
        out.append((z_lift, z_touch, z_end))
        z_lift = z_end
    return out
