"""The soles' force-level compliance applied in the kinematic controller (closed loop).

:class:`~stairkit.control.compliance.SoleCompliance` integrates offsets of the sole
targets from the measured ground wrenches; here they enter the controller's tick: the
offsets are updated from the soles the controller treats as on the ground
(:func:`update_from_ground`), added to each sole's target pose (:func:`offset_target`),
and their change over the tick is fed forward into the sole task's error
(:func:`add_offset_rates`, :func:`add_stance_rates`).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from stairkit.control.compliance import SoleCompliance
from stairkit.control.options import ControllerOptions
from stairkit.control.reference import WalkReference

__all__ = ["add_offset_rates", "add_stance_rates", "make_compliance", "offset_target",
           "update_from_ground"]


def make_compliance(options: ControllerOptions, foot_size: tuple[float, float] | np.ndarray,
                    period: float) -> SoleCompliance | None:
    """The compliance of a controller: ``None`` in open loop or with every gain 0.

    Args:
        options: The controller's options (``feedback``, ``compliance``).
        foot_size: Sole length and width [m].
        period: Control period [s].
    """
    if not (options.feedback and options.compliance.active):
        return None
    return SoleCompliance(options.compliance, 0.5 * np.asarray(foot_size, dtype=float), period)


def update_from_ground(comply: SoleCompliance, reference: WalkReference, k: int,
                       in_contact: np.ndarray, landed: np.ndarray, toe: np.ndarray,
                       loaded: np.ndarray | None, soles: np.ndarray, yaws: np.ndarray,
                       rotations: np.ndarray, foot_force: np.ndarray,
                       foot_cop: np.ndarray) -> None:
    """The offsets of tick ``k`` from the measured wrenches of the soles on the ground.

    A sole counts as on the ground where the reference puts it down, the controller has
    it landed and (when known) it bears weight; a sole whose heel lifts at this tick or
    the next is supported on its toe edge.

    Args:
        comply: The compliance to update.
        reference: The walk reference.
        k: Tick index.
        in_contact: (K, 2) bool, the reference's contact of each sole.
        landed: (2,) bool, the soles the controller treats as on the ground.
        toe: (K, 2) heel lift of each sole [rad].
        loaded: (2,) bool, each sole bearing weight, or ``None``.
        soles: (2, 3) measured sole positions [m].
        yaws: (2,) measured sole yaws [rad].
        rotations: (2, 3, 3) measured sole orientations.
        foot_force: (2, 3) ground force on each sole, world [N].
        foot_cop: (2, 3) each sole's centre of pressure, world [m].
    """
    k1 = min(k + 1, len(reference) - 1)
    contact = in_contact[k] & landed
    if loaded is not None:
        contact = contact & loaded
    heel = (toe[k] != 0.0) | (toe[k1] != 0.0)
    comply.update(reference.zmp[k], soles, yaws, rotations, contact, heel, foot_force,
                  foot_cop)


def offset_target(comply: SoleCompliance, foot: int, now: np.ndarray, nxt: np.ndarray,
                  target: np.ndarray) -> np.ndarray:
    """Add a sole's offsets to its target poses at this tick and the next.

    Args:
        comply: The compliance.
        foot: 0 left, 1 right.
        now: (4,) the sole's target (x, y, z, yaw) at this tick, changed in place [m, rad].
        nxt: (4,) the same at the next tick, changed in place.
        target: (3, 3) the sole's target orientation.

    Returns:
        The target orientation with the tilt offset (``target`` itself without one).
    """
    if comply.tilting:
        roll, pitch = comply.tilt[foot]
        target = target @ pin.rpy.rpyToMatrix(float(roll), float(pitch), 0.0)
    if comply.shifting:
        now[:2] += comply.shift[foot]
        nxt[:2] += comply.shift[foot]
    lift = float(comply.height[foot])
    now[2] += lift
    nxt[2] += lift
    return target


def add_offset_rates(comply: SoleCompliance, foot: int, err: np.ndarray) -> None:
    """Feed this tick's change of a sole's offsets forward into its position error.

    ``err``: the sole's position error rows (3 or more, changed in place) [m]; the height
    offset's change always, the horizontal one's when there is one.
    """
    err[2] += comply.rate[foot, 2]
    if comply.shifting:
        err[:2] += comply.rate[foot, :2]


def add_stance_rates(comply: SoleCompliance, foot: int, err: np.ndarray,
                     stance_scale: float) -> None:
    """Feed the horizontal offset's change of a sole on the ground into ``err`` [m].

    That sole's horizontal error rows are otherwise held; the change is scaled like those
    rows, by ``stance_scale``.
    """
    if comply.shifting:
        err[0:2] += stance_scale * comply.rate[foot, :2]
