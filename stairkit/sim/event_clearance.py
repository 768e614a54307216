"""World events in a walk: their queue, held back while their terrain would enter the robot.

A world event (``events`` of a world file) replaces the terrain at its time. In physics a
patch raised where the robot stands (a crate dropped onto its shank) would start inside
a robot geom, and MuJoCo's contact solver would push the two apart at once: the robot is
struck by the event itself, not by what it planned. An experimenter places obstacles
around the robot, never inside it, so the walk holds such an event back until the robot
has left the place (:class:`~stairkit.sim.simulator.WalkSimulator`). The test is MuJoCo's
own collision detection on the new scene at the robot's current configuration.

An event is due at its time (``at``) or, a progress event, when its
:class:`~stairkit.world.events.Trigger` is met: footsteps landed, the robot near a point,
a delay after the event before it, so that an obstacle lands on the robot's way whatever
its pace.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import numpy as np

from stairkit.sim.contacts import robot_geom_mask
from stairkit.sim.physics import PhysicsScene
from stairkit.world.events import Trigger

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


@dataclass
class _Entry:
    """One event of the queue (mutable: triggered, held back, built)."""

    time: float  # scheduled time [s]; inf for a progress event
    build: Callable[[], PhysicsScene]
    when: Trigger | None = None
    label: float | None = None  # scheduled time, or the time the trigger was met [s]
    retry: float = -math.inf  # a held-back event is tried again from this time [s]
    scene: PhysicsScene | None = None


class WorldEvents:
    """The world events of one walk: when each is due, which were applied, which held back.

    Events are applied in their order (timed ones by time, then the progress ones of
    :class:`~stairkit.world.events.Trigger` in file order); a progress event is armed once
    the event before it has been applied, and its scheduled time is the time its
    condition was first met.

    Attributes:
        applied: Scheduled times of the events applied so far [s] (a progress event's:
            when its condition was met).
    """

    def __init__(self) -> None:
        """An empty queue."""
        self._queue: list[_Entry] = []
        self.applied: list[float] = []
        self._held: dict[float, tuple[str, float | None]] = {}  # robot geom, applied at
        self._last = 0.0  # when the last event was applied [s]

    def schedule(self, time: float, scene: Callable[[], PhysicsScene],
                 when: Trigger | None = None) -> None:
        """The terrain becomes ``scene()`` at simulated ``time`` [s], or when ``when`` is met.

        A progress event (``when`` given) is queued after every timed event.
        """
        at = math.inf if when is not None else float(time)
        self._queue.append(_Entry(at, scene, when))
        self._queue.sort(key=lambda e: e.time)  # stable: progress events in their order

    @property
    def held(self) -> tuple[tuple[float, float | None, str], ...]:
        """``(scheduled, applied, robot geom)`` of each held-back event [s] (None: not yet)."""
        return tuple((at, self._held[at][1], self._held[at][0]) for at in sorted(self._held))

    @property
    def pending(self) -> int:
        """Events not applied yet (never triggered, not yet due, or held back)."""
        return len(self._queue)

    def due(self, t: float, qpos: np.ndarray | None, steps: int = 0,
            xy: tuple[float, float] | None = None) -> list[PhysicsScene]:
        """The scenes to switch to at ``t`` [s], in order.

        An event whose terrain would enter the robot at ``qpos`` (None: no test) is held
        back, with the ones after it, and tried again :data:`EVENT_RETRY_S` later, its
        scene built once.

        Args:
            t: Simulated time [s].
            qpos: The robot's MuJoCo configuration (None: no hold-back test).
            steps: Footsteps landed so far (progress events).
            xy: Midpoint of the soles (x, y) [m] (progress events; None: unknown).
        """
        scenes = []
        while self._queue:
            entry = self._queue[0]
            if entry.label is None:
                if entry.when is None:
                    if entry.time > t + 1e-9:
                        break
                    entry.label = entry.time
                elif entry.when.met(steps, xy, t, self._last):
                    entry.label = float(t)
                else:
                    break
            if entry.retry > t + 1e-9:
                break
            if entry.scene is None:
                entry.scene = entry.build()
            at = entry.label
            inside = terrain_inside_robot(entry.scene, qpos) if qpos is not None else None
            if inside is not None:
                self._held.setdefault(at, (inside, None))
                entry.retry = t + EVENT_RETRY_S
                break
            if at in self._held:
                self._held[at] = (self._held[at][0], t)
            self._queue.pop(0)
            self.applied.append(at)
            self._last = float(t)
            scenes.append(entry.scene)
        return scenes
