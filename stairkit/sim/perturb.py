"""Perturbations of a simulated walk: sensor noise on the measured state, external pushes."""

from __future__ import annotations

from collections.abc import Sequence

import mujoco
import numpy as np
import pinocchio as pin

from stairkit.sim.options import Push, SimOptions

__all__ = ["apply_pushes", "measured_configuration"]


def measured_configuration(q: np.ndarray, base_rotation: np.ndarray, options: SimOptions,
                           rng: np.random.Generator, q_index: np.ndarray) -> np.ndarray:
    """The configuration the controller measures: the true one with sensor noise.

    Args:
        q: True Pinocchio configuration (free-flyer base first).
        base_rotation: (3, 3) true base orientation in the world.
        options: ``base_noise`` (localization: position [m] and orientation [rad] standard
            deviations) and ``joint_noise`` (encoders [rad]).
        rng: Noise generator.
        q_index: Indices of the actuated joints in ``q``.

    Returns:
        ``q`` itself when there is no noise, else a noisy copy.
    """
    if options.base_noise <= 0.0 and options.joint_noise <= 0.0:
        return q
    noisy = q.copy()
    if options.base_noise > 0.0:
        noisy[:3] += rng.normal(0.0, options.base_noise, 3)
        rot = base_rotation @ pin.exp3(rng.normal(0.0, options.base_noise, 3))
        noisy[3:7] = pin.Quaternion(rot).coeffs()
    if options.joint_noise > 0.0:
        noisy[q_index] += rng.normal(0.0, options.joint_noise, len(q_index))
    return noisy


def apply_pushes(model: mujoco.MjModel, data: mujoco.MjData, pushes: Sequence[Push],
                 default_body: int) -> None:
    """Set ``data.xfrc_applied`` to the pushes active at ``data.time`` (others cleared).

    Args:
        model: The compiled scene.
        data: Its state (``xfrc_applied`` is overwritten).
        pushes: The walk's pushes.
        default_body: Body pushed by a :class:`Push` without a body name (the torso).
    """
    data.xfrc_applied[:] = 0.0
    for push in pushes:
        if push.active(data.time):
            body = default_body if push.body is None else mujoco.mj_name2id(
                model, mujoco.mjtObj.mjOBJ_BODY, push.body)
            data.xfrc_applied[body, :3] += push.force
