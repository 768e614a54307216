"""Frozen dataclasses of a validated world (contract §1).

Instances are built only by :mod:`stairkit.world.loader`, which validates every value
once; downstream stages trust them. Heights use ``-inf`` for a hole.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Literal

import numpy as np

from stairkit.world.events import Event, apply_events
from stairkit.world.expectations import Expect
from stairkit.world.geometry import Shape, StairsShape

__all__ = [
    "HOLE",
    "CELL_INDEX_TOLERANCE",
    "MapSpec",
    "Patch",
    "Pose2D",
    "StartSpec",
    "GoalSpec",
    "PlannerOverrides",
    "World",
    "paint_patches",
]

#: Height of a hole [m].
HOLE = -math.inf
#: A point within this fraction of a cell below a cell edge belongs to the upper cell, so
#: that coordinates computed as ``xmin + k*r`` land in cell k despite rounding.
CELL_INDEX_TOLERANCE = 1e-9

Pose2D = tuple[float, float, float]
FootName = Literal["left", "right"]


@dataclass(frozen=True)
class MapSpec:
    """Grid of the elevation map.

    Attributes:
        resolution: Cell side [m].
        extent: (xmin, ymin, xmax, ymax) [m]; each span is a whole number of cells.
        base: Height of cells that no patch covers [m] (``-inf``: hole).
    """

    resolution: float
    extent: tuple[float, float, float, float]
    base: float = HOLE

    @property
    def nx(self) -> int:
        """Number of cells along x."""
        return int(round((self.extent[2] - self.extent[0]) / self.resolution))

    @property
    def ny(self) -> int:
        """Number of cells along y."""
        return int(round((self.extent[3] - self.extent[1]) / self.resolution))

    @property
    def n_cells(self) -> int:
        """Total number of cells, nx * ny."""
        return self.nx * self.ny

    @property
    def origin(self) -> tuple[float, float]:
        """World coordinates of the grid corner (xmin, ymin) [m]."""
        return (self.extent[0], self.extent[1])

    def contains(self, x: float, y: float) -> bool:
        """Whether (x, y) [m] lies in a cell: xmin <= x < xmax and ymin <= y < ymax."""
        xmin, ymin, xmax, ymax = self.extent
        return xmin <= x < xmax and ymin <= y < ymax

    def cell_center(self, x: float, y: float) -> tuple[float, float]:
        """Centre [m] of the cell holding (x, y) (which must lie in the extent)."""
        r = self.resolution
        ix = math.floor((x - self.extent[0]) / r + CELL_INDEX_TOLERANCE)
        iy = math.floor((y - self.extent[1]) / r + CELL_INDEX_TOLERANCE)
        ix, iy = min(max(ix, 0), self.nx - 1), min(max(iy, 0), self.ny - 1)
        return (self.extent[0] + (ix + 0.5) * r, self.extent[1] + (iy + 0.5) * r)


@dataclass(frozen=True)
class Patch:
    """A horizontal patch (or a staircase of them).

    Attributes:
        name: Unique name, or None.
        height: Height [m] (``-inf``: hole); None for a staircase, whose treads carry it.
        shape: Its planar shape.
        line: Line of the patch in the world file (0 when built in code).
    """

    name: str | None
    height: float | None
    shape: Shape
    line: int = 0

    def paint(self, x: np.ndarray, y: np.ndarray, heights: np.ndarray) -> None:
        """Write this patch's height into ``heights`` wherever it contains (x, y).

        Args:
            x: World x [m] of the points, broadcastable against ``y`` to ``heights.shape``.
            y: World y [m] of the points.
            heights: Array to overwrite in place [m].
        """
        mask = self.shape.contains(x, y)
        if isinstance(self.shape, StairsShape):
            values = np.broadcast_to(self.shape.heights_at(x, y), mask.shape)
            heights[mask] = values[mask]
        elif self.height is not None:
            heights[mask] = self.height

    def translated(self, dx: float, dy: float) -> Patch:
        """The same patch moved by (dx, dy) [m]."""
        return replace(self, shape=self.shape.translated(dx, dy))


def paint_patches(patches: tuple[Patch, ...], base: float, x: np.ndarray,
                  y: np.ndarray) -> np.ndarray:
    """Heights [m] at points by the rasterization rule: last containing patch, else base.

    Args:
        patches: Patches in painting order.
        base: Height where no patch contains the point [m].
        x: World x [m] (broadcastable against y).
        y: World y [m].

    Returns:
        float64 array of the broadcast shape.
    """
    shape = np.broadcast_shapes(np.shape(x), np.shape(y))
    heights = np.full(shape, base, dtype=np.float64)
    for patch in patches:
        patch.paint(np.asarray(x), np.asarray(y), heights)
    return heights


@dataclass(frozen=True)
class StartSpec:
    """Initial stance.

    Attributes:
        left: Left sole pose (x, y, yaw) [m, m, rad].
        right: Right sole pose (x, y, yaw).
        support: The initial support foot; the other one makes the first step.
    """

    left: Pose2D
    right: Pose2D
    support: FootName

    def soles(self) -> list[tuple[str, float, float, float]]:
        """Both soles as ``(foot, x, y, yaw)`` rows, left first [m, m, rad]."""
        return [("left", *self.left), ("right", *self.right)]

    @property
    def swing_foot(self) -> FootName:
        """The foot that makes the first step."""
        return "right" if self.support == "left" else "left"

    @property
    def support_foot(self) -> FootName:
        """The initial support foot (same as ``support``)."""
        return self.support

    @property
    def support_pose(self) -> Pose2D:
        """Pose of the initial support foot."""
        return self.left if self.support == "left" else self.right

    @property
    def swing_pose(self) -> Pose2D:
        """Pose of the foot that makes the first step."""
        return self.right if self.support == "left" else self.left


@dataclass(frozen=True)
class GoalSpec:
    """Goal region: reached when a support footstep's point lies inside.

    Attributes:
        center: Centre (x, y) [m].
        radius: Radius [m].
    """

    center: tuple[float, float]
    radius: float = 0.5

    def contains(self, x: float, y: float) -> bool:
        """Whether the point (x, y) [m] lies in the goal disc (boundary included)."""
        return math.hypot(x - self.center[0], y - self.center[1]) <= self.radius


@dataclass(frozen=True)
class PlannerOverrides:
    """World-level overrides of the robot's planner defaults (None: keep the robot's).

    Attributes:
        criterion: ``steps``, ``height``, ``clearance`` or a weighted sum such as
            ``steps+0.5*clearance`` (see :func:`stairkit.world.parse_criterion`).
        budget: Time budget [s].
        seed: Random seed.
        extra: Other overridden planner parameters (numbers named as in robot.yaml).
    """

    criterion: str | None = None
    budget: float | None = None
    seed: int | None = None
    extra: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class World:
    """A validated world file.

    Attributes:
        source: Path of the world file (None when parsed from a string).
        sha256: Hex SHA-256 of the file's bytes.
        name: Identifier ``[a-z0-9_-]+``.
        description: Free text ("" when absent).
        map: Grid specification.
        patches: Patches in painting order.
        start: Initial stance.
        goal: Goal region.
        robot: Robot name or path, as written (resolve relative paths against base_dir).
        planner: Planner overrides.
        events: Scheduled changes, sorted by time (stable; progress events, ``at = inf``,
            last in file order).
        expect: Regression expectations, or None.
        base_dir: Folder the world's relative paths are resolved against.
    """

    source: Path | None
    sha256: str
    name: str
    description: str
    map: MapSpec
    patches: tuple[Patch, ...]
    start: StartSpec
    goal: GoalSpec
    robot: str = "hrp4"
    planner: PlannerOverrides = field(default_factory=PlannerOverrides)
    events: tuple[Event, ...] = ()
    expect: Expect | None = None
    base_dir: Path | None = None

    def patch(self, name: str) -> Patch:
        """The initial patch called ``name`` (KeyError if none)."""
        for patch in self.patches:
            if patch.name == name:
                return patch
        raise KeyError(name)

    def patches_at(self, time: float) -> tuple[Patch, ...]:
        """The patches after applying every event up to ``time`` [s] included."""
        return apply_events(self.patches, self.events, time)

    def patches_after(self, count: int) -> tuple[Patch, ...]:
        """The patches after the first ``count`` events (in order, timed or progress)."""
        return apply_events(self.patches, self.events[:count], math.inf)
