"""Writers of the ``plan`` command: ``footsteps.json``, ``plan.png`` and ``tree.ply``.

Each writer takes a plain path (a staging path of :class:`~stairkit.export.AtomicOutput`
in the commands) and raises :class:`~stairkit.errors.ExportError` when it cannot write.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from stairkit.errors import ExportError
from stairkit.planner.footsteps import FootstepPlan
from stairkit.planner.outcome import PlanOutcome, TreeDrawing

__all__ = ["write_footsteps_json", "write_plan_png", "write_proof_png", "write_tree_ply"]

_LEFT_RGB, _RIGHT_RGB = (31, 95, 214), (214, 39, 40)


def write_footsteps_json(path: Path | str, plan: FootstepPlan) -> None:
    """Write ``footsteps.json`` (contract §3)."""
    try:
        Path(path).write_text(plan.to_json() + "\n", encoding="utf-8")
    except OSError as exc:
        raise ExportError(f"{path}: cannot write footsteps: {exc.strerror}") from exc


def write_plan_png(path: Path | str, outcome: PlanOutcome, emap: Any,
                   foot_size: tuple[float, float], goal_center: tuple[float, float],
                   goal_radius: float,
                   start: list[tuple[str, float, float, float]], title: str = "") -> None:
    """Write ``plan.png``: the plan (or the tree alone) over the elevation map.

    Args:
        path: PNG path.
        outcome: The planner outcome.
        emap: Elevation map (``.heights``, ``.origin``, ``.resolution``).
        foot_size: Sole (length, width) [m].
        goal_center: Goal centre [m].
        goal_radius: Goal radius [m].
        start: Initial stance as (foot, x, y, yaw) entries.
        title: Figure title (default: the outcome's summary line).
    """
    from stairkit.export.plot_plan import draw_plan  # matplotlib: only when a search ran

    draw_plan(path, np.asarray(emap.heights), (float(emap.origin[0]), float(emap.origin[1])),
              float(emap.resolution), foot_size, outcome.plan, outcome.tree, goal_center,
              goal_radius, start, title or outcome.summary())


def write_proof_png(path: Path | str, reached: np.ndarray, emap: Any,
                    foot_size: tuple[float, float], goal_center: tuple[float, float],
                    goal_radius: float, start: list[tuple[str, float, float, float]],
                    title: str = "") -> None:
    """Write ``plan.png`` of a goal the R2 field proves unreachable (its reachable region).

    Args:
        path: PNG path.
        reached: (ny, nx) bool cells of the field's reachable region.
        emap: Elevation map (``.heights``, ``.origin``, ``.resolution``).
        foot_size: Sole (length, width) [m].
        goal_center: Goal centre [m].
        goal_radius: Goal radius [m].
        start: Initial stance as (foot, x, y, yaw) entries.
        title: The PNG's title text.
    """
    from stairkit.export.plot_reach import draw_reach

    draw_reach(path, np.asarray(emap.heights), (float(emap.origin[0]), float(emap.origin[1])),
               float(emap.resolution), reached, foot_size, start, goal_center, goal_radius,
               title)


def write_tree_ply(path: Path | str, tree: TreeDrawing) -> None:
    """Write the search tree as an ASCII PLY: one vertex per support footstep, one edge each.

    Vertices are coloured by foot (left blue, right red); edges join a vertex to its parent.
    """
    n = len(tree.support)
    edges = [(int(p), i) for i, p in enumerate(tree.parent) if p >= 0]
    lines = ["ply", "format ascii 1.0", "comment stairkit footstep planner tree",
             f"element vertex {n}", "property float x", "property float y", "property float z",
             "property uchar red", "property uchar green", "property uchar blue",
             f"element edge {len(edges)}", "property int vertex1", "property int vertex2",
             "end_header"]
    for (x, y, z), foot in zip(tree.support, tree.foot):
        r, g, b = _LEFT_RGB if foot == 0 else _RIGHT_RGB
        lines.append(f"{x:.5f} {y:.5f} {z:.5f} {r} {g} {b}")
    lines.extend(f"{a} {b}" for a, b in edges)
    try:
        Path(path).write_text("\n".join(lines) + "\n", encoding="ascii")
    except OSError as exc:
        raise ExportError(f"{path}: cannot write tree: {exc.strerror}") from exc
