"""Fall detection: the checks that end a simulated walk with :class:`FallError`.

A fall is declared when (checked at every control tick):

* the CoM drops more than ``fall.base_drop`` below its reference (the robot sank or
  collapsed),
* the torso tilts more than ``fall.max_tilt`` from the vertical,
* a robot geom other than a sole touches the terrain,
* a foot that has landed rests farther than ``fall.landing_tolerance`` from its planned
  footstep, or its lowest sole corner is 2 cm off the footstep's height (it stands on the
  wrong patch; a lifting heel or toe keeps a corner down and does not count).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stairkit.errors import FallError
from stairkit.robot.control_params import FallParams

__all__ = ["FallCheck", "check_fall"]

_WRONG_PATCH_DZ = 0.02  # a landed sole this much off its footstep's height is on another patch


@dataclass(frozen=True)
class FallCheck:
    """What the fall detector reads at one tick.

    Attributes:
        time: Simulated time [s].
        com: Measured CoM [m].
        com_ref: Reference CoM [m].
        torso_z_axis: World z axis of the torso frame (unit vector).
        other_contact: Name of a non-sole robot geom touching the terrain, or ``None``.
        landed: For each foot settled on the ground: (foot name, measured sole position
            (3,), planned footstep position (3,), footstep index, height of the sole's
            lowest corner [m]).
    """

    time: float
    com: np.ndarray
    com_ref: np.ndarray
    torso_z_axis: np.ndarray
    other_contact: str | None
    landed: tuple[tuple[str, np.ndarray, np.ndarray, int, float], ...]


def check_fall(check: FallCheck, params: FallParams) -> None:
    """Raise :class:`FallError` if the robot fell.

    Raises:
        FallError: The message names the time and the cause.
    """
    t = check.time
    drop = float(check.com_ref[2] - check.com[2])
    if drop > params.base_drop:
        raise FallError(f"robot fell at t = {t:.2f} s: CoM {drop:.2f} m below its reference "
                        f"(limit {params.base_drop:.2f} m)")
    tilt = float(np.arccos(np.clip(check.torso_z_axis[2], -1.0, 1.0)))
    if tilt > params.max_tilt:
        raise FallError(f"robot fell at t = {t:.2f} s: torso tilted {tilt:.2f} rad from the "
                        f"vertical (limit {params.max_tilt:.2f} rad)")
    if check.other_contact is not None:
        raise FallError(f"robot fell at t = {t:.2f} s: {check.other_contact} touched the "
                        "terrain (only the soles may)")
    for foot, measured, planned, index, lowest in check.landed:
        off = float(np.hypot(*(measured[:2] - planned[:2])))
        # The lowest sole corner: a heel or toe lifting is not another patch.
        dz = float(lowest - planned[2])
        if off > params.landing_tolerance or abs(dz) > _WRONG_PATCH_DZ:
            raise FallError(
                f"robot fell at t = {t:.2f} s: {foot} sole on the wrong patch, {off:.3f} m "
                f"from footstep {index}, its lowest corner {dz:+.3f} m off its height (limits "
                f"{params.landing_tolerance:.3f} m, {_WRONG_PATCH_DZ:.3f} m)")
