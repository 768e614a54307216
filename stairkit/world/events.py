"""Frozen dataclasses of a world's ``events`` (contract §1), and the patches at a time.

Patches are moved, added or removed at a time of the walk (``at``), or when the walk has
made some progress (``when``, a :class:`Trigger`: a number of footsteps landed, the robot
near a point, or a delay after the event before it). A progress event has ``at = inf``
until a walk fires it: the events are sorted by ``at`` (the progress events last, in file
order), and a walk applies them in that order, each progress event armed once the one
before it has been applied.

Built only by :mod:`stairkit.world.patches`, which validates every value once.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from stairkit.world.schema import Patch

__all__ = ["MoveEvent", "AddEvent", "RemoveEvent", "Event", "Trigger", "apply_events"]


@dataclass(frozen=True)
class Trigger:
    """When a progress event fires (exactly one condition is set).

    Attributes:
        steps: Fire once this many footsteps have landed since the walk started.
        near: Fire once the midpoint of the two soles is within ``radius`` of this
            point (x, y) [m].
        radius: Radius of ``near`` [m].
        after: Fire this long after the event before it was applied (after t = 0 for
            the first event) [s].
    """

    steps: int | None = None
    near: tuple[float, float] | None = None
    radius: float = 0.0
    after: float | None = None

    def met(self, steps: int, xy: tuple[float, float] | None, t: float,
            previous: float) -> bool:
        """Whether the condition holds.

        Args:
            steps: Footsteps landed so far.
            xy: Midpoint of the soles (x, y) [m] (None: unknown, ``near`` never met).
            t: Simulated time [s].
            previous: Time the event before it was applied (0 for the first) [s].
        """
        if self.steps is not None:
            return steps >= self.steps
        if self.near is not None:
            return xy is not None and math.hypot(xy[0] - self.near[0],
                                                 xy[1] - self.near[1]) <= self.radius
        return self.after is not None and t >= previous + self.after - 1e-9


@dataclass(frozen=True)
class MoveEvent:
    """Translate a named patch at time ``at`` [s] (or ``when``) by ``by`` (dx, dy) [m]."""

    at: float
    patch: str
    by: tuple[float, float]
    line: int = 0
    when: Trigger | None = None


@dataclass(frozen=True)
class AddEvent:
    """Add ``patch`` (painted last) at time ``at`` [s] (or ``when``)."""

    at: float
    patch: Patch
    line: int = 0
    when: Trigger | None = None


@dataclass(frozen=True)
class RemoveEvent:
    """Remove the named patch at time ``at`` [s] (or ``when``)."""

    at: float
    patch: str
    line: int = 0
    when: Trigger | None = None


Event = MoveEvent | AddEvent | RemoveEvent


def apply_events(patches: tuple[Patch, ...], events: tuple[Event, ...],
                 until: float) -> tuple[Patch, ...]:
    """The patch list after every event with ``at <= until`` [s], applied in order.

    A moved patch keeps its place in the painting order; an added one is painted last.
    Progress events (``at = inf``) count only for ``until = inf`` (every event applied).
    """
    current = list(patches)
    for event in events:
        if event.at > until:
            break
        if isinstance(event, AddEvent):
            current.append(event.patch)
            continue
        index = next(i for i, p in enumerate(current) if p.name == event.patch)
        if isinstance(event, MoveEvent):
            current[index] = current[index].translated(*event.by)
        else:
            del current[index]
    return tuple(current)
