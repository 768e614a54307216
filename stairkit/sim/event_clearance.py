"""Whether a world event's new terrain would appear inside the robot.

A world event (``events`` of a world file) replaces the terrain at its time. In physics a
patch raised where the robot stands (a crate dropped onto its shank) would start inside
a robot geom, and MuJoCo's contact solver would push the two apart at once: the robot is
struck by the event itself, not by what it planned. An experimenter places obstacles
around the robot, never inside it, so the walk holds such an event back until the robot
has left the place (:class:`~stairkit.sim.simulator.WalkSimulator`). The test is MuJoCo's
own collision detection on the new scene at the robot's current configuration.
"""

from __future__ import annotations

import mujoco
import numpy as np

from stairkit.sim.physics import PhysicsScene

__all__ = ["EVENT_DEPTH", "EVENT_RETRY_S", "terrain_inside_robot"]

#: Penetration of a robot geom into the new terrain that holds an event back [m] (a sole
#: resting on the ground penetrates it by about a millimetre).
EVENT_DEPTH = 0.005

#: Simulated time between two tries of a held-back event [s].
EVENT_RETRY_S = 0.1


def terrain_inside_robot(scene: PhysicsScene, qpos: np.ndarray, depth: float = EVENT_DEPTH
                         ) -> str | None:
    """The robot geom that the terrain of ``scene`` would penetrate at ``qpos``, if any.

    Args:
        scene: The scene after the event (same robot, so the same ``nq``).
        qpos: The robot's current MuJoCo configuration.
        depth: Penetration that counts [m].

    Returns:
        The name of the robot geom penetrated deepest (or ``"geom <id>"`` when unnamed);
        ``None`` when every robot geom is at most ``depth`` into the terrain.
    """
    model = scene.model
    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    mujoco.mj_forward(model, data)
    root = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, scene.root_body)
    robot = model.body_rootid[model.geom_bodyid] == root
    worst, name = -depth, None
    for i in range(data.ncon):
        contact = data.contact[i]
        g1, g2 = int(contact.geom1), int(contact.geom2)
        if robot[g1] == robot[g2] or contact.dist >= worst:
            continue
        g = g1 if robot[g1] else g2
        worst = float(contact.dist)
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or f"geom {g}"
    return name
