"""Frozen dataclasses of a world's ``events`` (contract §1), and the patches at a time.

Patches are moved, added or removed at a time of the walk.

Built only by :mod:`stairkit.world.patches`, which validates every value once.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from stairkit.world.schema import Patch

__all__ = ["MoveEvent", "AddEvent", "RemoveEvent", "Event", "apply_events"]


@dataclass(frozen=True)
class MoveEvent:
    """Translate a named patch at time ``at`` [s] by ``by`` (dx, dy) [m]."""

    at: float
    patch: str
    by: tuple[float, float]
    line: int = 0


@dataclass(frozen=True)
class AddEvent:
    """Add ``patch`` (painted last) at time ``at`` [s]."""

    at: float
    patch: Patch
    line: int = 0


@dataclass(frozen=True)
class RemoveEvent:
    """Remove the named patch at time ``at`` [s]."""

    at: float
    patch: str
    line: int = 0


Event = MoveEvent | AddEvent | RemoveEvent


def apply_events(patches: tuple[Patch, ...], events: tuple[Event, ...],
                 until: float) -> tuple[Patch, ...]:
    """The patch list after every event with ``at <= until`` [s], applied in order.

    A moved patch keeps its place in the painting order; an added one is painted last.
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
