"""How far the walking robot reaches beyond R3's body cylinder (the on-line body margin).

R3's body cylinder B has radius r_b around the midpoint of the stance's footsteps, from
z_b above them. The walking robot is not inside it: the CoM sways over the support foot,
the swing thigh swings forward and back, the arms hang outside the hips. The on-line
planner keeps known obstacles ``online.body_reach - r_b`` farther than B does
(:attr:`~stairkit.planner.online.OnlinePlanner.body_margin`); the reach is measured by
:func:`body_reach` on a recorded walk (:data:`MEASURED_REACH`; the CI physics walk checks
that its robot stays within it: ``tests/sim/test_online.py``).

:func:`body_reach` gives, at each recorded sample, the largest horizontal distance from the
midpoint of the two soles to a point of a robot collision geom above ``z_b`` over the
lower sole: cylinders and capsules by their axis end points (the axis cut at the band's floor)
plus their radius, spheres by
their centre plus radius, boxes by their corners, other geoms by their bounding sphere.
"""

from __future__ import annotations

import mujoco
import numpy as np

__all__ = ["MEASURED_REACH", "body_reach"]

#: The bundled HRP-4's largest reach measured while walking [m] (0.338 m over
#: ``online_block``, kinematic and physics; 0.329 m over ``online_event`` physics, 0.345 m
#: there with the eighth session's retrieval: other footsteps), rounded up to the
#: centimetre: ``online.body_reach`` to keep obstacles beyond it.
MEASURED_REACH = 0.35


def _geom_points(model: mujoco.MjModel, data: mujoco.MjData, g: int
                 ) -> tuple[np.ndarray, float]:
    """Points (K, 3) of geom ``g`` [m] and the radius around them [m]."""
    pos = data.geom_xpos[g]
    mat = data.geom_xmat[g].reshape(3, 3)
    size = model.geom_size[g]
    kind = int(model.geom_type[g])
    if kind in (int(mujoco.mjtGeom.mjGEOM_CYLINDER), int(mujoco.mjtGeom.mjGEOM_CAPSULE)):
        axis = mat[:, 2] * size[1]
        return np.array([pos + axis, pos - axis]), float(size[0])
    if kind == int(mujoco.mjtGeom.mjGEOM_SPHERE):
        return pos[None, :], float(size[0])
    if kind == int(mujoco.mjtGeom.mjGEOM_BOX):
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        return pos + (signs * size[:3]) @ mat.T, 0.0
    return pos[None, :], float(model.geom_rbound[g])


def body_reach(mjcf: str, qpos: np.ndarray, soles: np.ndarray, z_b: float,
               every: int = 1) -> np.ndarray:
    """The robot's horizontal reach from its soles' midpoint at each sample [m].

    Args:
        mjcf: Scene XML of the walk (the robot's bodies are those not welded to the world).
        qpos: (T, nq) configurations.
        soles: (T, 2, >=3) measured soles (x, y, z, ...) [m].
        z_b: Height of B's lower face above the lower sole [m].
        every: Use one sample in this many.

    Returns:
        (ceil(T / every),) the largest horizontal distance of a robot collision geom point
        above the band's floor from the soles' midpoint [m] (0 where none is above it).
    """
    model = mujoco.MjModel.from_xml_string(mjcf)
    data = mujoco.MjData(model)
    geoms = [g for g in range(model.ngeom)
             if model.geom_bodyid[g] != 0 and (model.geom_contype[g] or model.geom_conaffinity[g])]
    rows = range(0, len(qpos), max(int(every), 1))
    out = np.zeros(len(rows))
    for k, t in enumerate(rows):
        data.qpos[:] = qpos[t]
        mujoco.mj_kinematics(model, data)
        mid = 0.5 * (soles[t, 0, :3] + soles[t, 1, :3])
        floor = float(min(soles[t, 0, 2], soles[t, 1, 2])) + z_b
        best = 0.0
        for g in geoms:
            points, radius = _geom_points(model, data, g)
            low = floor - radius
            if len(points) == 2 and (points[:, 2] < low).sum() == 1:
                # A segment crossing the band's floor: only its part above counts.
                a, b = points if points[0, 2] >= low else points[::-1]
                points = np.array([a, a + (b - a) * (a[2] - low) / (a[2] - b[2])])
            above = points[:, 2] + radius >= floor
            if above.any():
                d = np.hypot(points[above, 0] - mid[0], points[above, 1] - mid[1]) + radius
                best = max(best, float(d.max()))
        out[k] = best
    return out
