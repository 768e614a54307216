"""World events in a walk: their queue, held back while their terrain would enter the robot.

A world event (``events`` of a world file) replaces the terrain at its time. In physics a
patch raised where the robot stands (a crate dropped onto its shank) would start inside
a robot geom, and MuJoCo's contact solver would push the two apart at once: the robot is
struck by the event itself, not by what it planned. An experimenter places obstacles
around the robot, never inside it, so the walk holds such an event back until the robot
has left the place (:class:`~stairkit.sim.simulator.WalkSimulator`). The test is MuJoCo's
own collision detection on the new scene at the robot's current configuration.
"""

from __future__ import annotations

from collections.abc import Callable

import mujoco
import numpy as np

from stairkit.sim.contacts import robot_geom_mask
from stairkit.sim.physics import PhysicsScene

__all__ = ["EVENT_DEPTH", "EVENT_RETRY_S", "WorldEvents", "terrain_inside_robot"]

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
    robot = robot_geom_mask(model, scene.root_body)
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


class WorldEvents:
    """The world events of one walk: when each is due, which were applied, which held back.

    Attributes:
        applied: Scheduled times of the events applied so far [s].
    """

    def __init__(self) -> None:
        """An empty queue."""
        # (time due, build the scene, scheduled time); a held-back event is due again later
        self._due: list[tuple[float, Callable[[], PhysicsScene], float]] = []
        self.applied: list[float] = []
        self._held: dict[float, tuple[str, float | None]] = {}  # robot geom, applied at

    def schedule(self, time: float, scene: Callable[[], PhysicsScene]) -> None:
        """The terrain becomes ``scene()`` at simulated ``time`` [s]."""
        self._due.append((float(time), scene, float(time)))
        self._due.sort(key=lambda e: e[0])

    @property
    def held(self) -> tuple[tuple[float, float | None, str], ...]:
        """``(scheduled, applied, robot geom)`` of each held-back event [s] (None: not yet)."""
        return tuple((at, self._held[at][1], self._held[at][0]) for at in sorted(self._held))

    def due(self, t: float, qpos: np.ndarray | None) -> list[PhysicsScene]:
        """The scenes to switch to at ``t`` [s], in order.

        An event whose terrain would enter the robot at ``qpos`` (None: no test) is held
        back, with the ones after it, and tried again :data:`EVENT_RETRY_S` later, its
        scene built once.
        """
        scenes = []
        while self._due and self._due[0][0] <= t + 1e-9:
            _, build, at = self._due.pop(0)
            scene = build()
            inside = terrain_inside_robot(scene, qpos) if qpos is not None else None
            if inside is not None:
                self._held.setdefault(at, (inside, None))
                self._due.insert(0, (t + EVENT_RETRY_S, _built(scene), at))
                break
            if at in self._held:
                self._held[at] = (self._held[at][0], t)
            self.applied.append(at)
            scenes.append(scene)
        return scenes


def _built(scene: PhysicsScene) -> Callable[[], PhysicsScene]:
    """A scene builder that returns ``scene`` (a held-back event's scene, built once)."""
    return lambda: scene
