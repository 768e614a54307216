"""Files of an on-line walk: the map at each replan, a summary picture, a video panel.

* :func:`write_map_sequence_npz`: ``map_sequence.npz``, the snapshot M_z given to every
  planner invocation with its time and returned plan (``time`` (K,), ``heights``
  (K, ny, nx) float32 NaN unknown, ``plan`` (P, 4) all plans' footsteps one after the
  other, ``plan_start`` (K + 1,) offsets into it, ``kind`` (K,), ``origin``,
  ``resolution``) and, where the walk recorded them, what else the planner read: the
  snapshots' free-space ``ceiling`` (K, ny, nx) (NaN: none) and ``faces`` (K, ny, nx)
  (NaN: none), the ``stance`` (K, 2, 4) planned from (swing, support), its
  ``support_foot`` (K,) and ``standstill`` (K,) (a §4.5 search): an invocation can be
  replayed offline from the file (:meth:`MapSequence.frame`,
  :func:`stairkit.sim.online.replay.replay_frame`).
* :func:`read_map_sequence` reads it back; :meth:`MapSequence.at` is the frame in force
  at a time.
* :func:`draw_map_panel`: one frame drawn on a matplotlib axes (the growing map, the plan
  in force, the goal): the picture-in-picture panel of an on-line replay video.
* :class:`MapOverlay`: that panel as an RGB picture pasted into a video frame (the
  on-line replay video, :func:`stairkit.export.replay_files.render_video`'s ``overlay``).
* :func:`draw_online_summary`: ``online.png``, the true map, the reconstructed map with
  the executed footsteps, and the replan times against the budget.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.patches import Circle, Polygon

from stairkit.errors import DataFileError
from stairkit.export.figure import new_figure, save_figure
from stairkit.maps.npzfile import ArraySpec, read_arrays
from stairkit.sim.online.result import MapFrame

__all__ = ["MapOverlay", "MapSequence", "draw_map_panel", "draw_online_summary",
           "read_map_sequence", "write_map_sequence_npz"]

_KIND_COLOURS = {"goal": "tab:green", "frontier": "tab:blue", "view": "tab:purple",
                 "fallback": "tab:orange",
                 "stance": "tab:red"}


@dataclass(frozen=True)
class MapSequence:
    """The maps and plans of an on-line walk's invocations (``map_sequence.npz``).

    Attributes:
        time: (K,) simulated time of each invocation [s].
        heights: (K, ny, nx) float32 snapshots [m] (NaN unknown).
        plans: K arrays (n, 4) of footsteps [m, rad].
        kinds: K plan kinds.
        origin: (2,) grid corner [m].
        resolution: Cell side [m].
        goal: (x, y, radius) of the goal disc [m].
        foot_size: Sole (length, width) [m].
        ceiling: (K, ny, nx) free-space ceilings [m] (inf: none), or None (not recorded).
        faces: (K, ny, nx) face bounds [m] (NaN: none), or None.
        stances: (K, 2, 4) stance of each invocation (swing, support) [m, rad], or None.
        support_feet: (K,) foot of each stance's support (0 left, 1 right), or None.
        standstill: (K,) whether each invocation searched standing still, or None.
    """

    time: np.ndarray
    heights: np.ndarray
    plans: tuple[np.ndarray, ...]
    kinds: tuple[str, ...]
    origin: np.ndarray
    resolution: float
    goal: np.ndarray
    foot_size: tuple[float, float]
    ceiling: np.ndarray | None = None
    faces: np.ndarray | None = None
    stances: np.ndarray | None = None
    support_feet: np.ndarray | None = None
    standstill: np.ndarray | None = None

    def frame(self, i: int) -> MapFrame:
        """Invocation ``i`` as the walk recorded it (its ceiling, faces, stance if kept)."""
        return MapFrame(
            float(self.time[i]), self.heights[i], self.plans[i], self.kinds[i],
            None if self.ceiling is None else self.ceiling[i],
            None if self.faces is None else self.faces[i],
            None if self.stances is None else self.stances[i],
            -1 if self.support_feet is None else int(self.support_feet[i]),
            False if self.standstill is None else bool(self.standstill[i]))

    def at(self, t: float) -> int:
        """Index of the last invocation made at or before ``t`` [s] (0 before the first)."""
        return max(int(np.searchsorted(self.time, t + 1e-9, side="right")) - 1, 0)

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """(xmin, xmax, ymin, ymax) [m] for ``imshow``."""
        ny, nx = self.heights.shape[1:]
        x0, y0 = float(self.origin[0]), float(self.origin[1])
        return (x0, x0 + nx * self.resolution, y0, y0 + ny * self.resolution)


def write_map_sequence_npz(path: str | Path, walk: Any, goal: tuple[Any, float],
                           foot_size: tuple[float, float]) -> None:
    """Write the frames of ``walk`` (:class:`~stairkit.sim.online.OnlineWalk`) to ``path``.

    Args:
        path: Output ``.npz``.
        walk: The on-line walk.
        goal: (centre (x, y), radius) of the goal disc [m].
        foot_size: Sole (length, width) [m].
    """
    frames = walk.frames
    final = walk.final_map
    plans = [np.asarray(f.plan, dtype=np.float64).reshape(-1, 4) for f in frames]
    starts = np.concatenate(([0], np.cumsum([len(p) for p in plans]))).astype(np.int64)
    ny, nx = final.heights.shape
    # What else the planner read, where every frame has it (for an offline replay).
    extra: dict[str, np.ndarray] = {}
    if frames and all(f.ceiling is not None and f.stance is not None for f in frames):
        ceiling = np.stack([np.asarray(f.ceiling, dtype=np.float32) for f in frames])
        extra["ceiling"] = np.where(np.isinf(ceiling), np.float32(np.nan), ceiling)
        extra["faces"] = np.stack([np.full((ny, nx), np.nan, dtype=np.float32)
                                   if f.faces is None else np.asarray(f.faces, np.float32)
                                   for f in frames])
        extra["stance"] = np.stack([np.asarray(f.stance, dtype=np.float64) for f in frames])
        extra["support_foot"] = np.array([f.support_foot for f in frames], dtype=np.int64)
        extra["standstill"] = np.array([f.standstill for f in frames], dtype=bool)
    arrays: dict[str, np.ndarray] = dict(
        time=np.array([f.time for f in frames], dtype=np.float64),
        heights=(np.stack([f.heights for f in frames]).astype(np.float32) if frames
                 else np.zeros((0, ny, nx), dtype=np.float32)),
        plan=np.concatenate(plans) if plans else np.zeros((0, 4)), plan_start=starts,
        kind=np.array([f.kind for f in frames], dtype="U8"),
        origin=np.asarray(final.origin, dtype=np.float64),
        resolution=np.array(final.resolution),
        goal=np.array([goal[0][0], goal[0][1], goal[1]], dtype=np.float64),
        foot_size=np.asarray(foot_size, dtype=np.float64))
    np.savez_compressed(path, allow_pickle=False, **arrays, **extra)


#: The arrays of ``map_sequence.npz`` (K invocations; ``kind`` is checked apart: K words).
MAP_SEQUENCE_ARRAYS = (
    ArraySpec("time", "float", ("K",), min_len=0),
    ArraySpec("heights", "float", ("K", "*", "*"), min_len=0, nan=True, neg_inf=True),
    ArraySpec("plan", "float", ("*", 4), min_len=0),
    ArraySpec("plan_start", "int", ("*",)),
    ArraySpec("origin", "float", (2,)),
    ArraySpec("resolution", "float", ()),
    ArraySpec("goal", "float", (3,)),
    ArraySpec("foot_size", "float", (2,)),
    ArraySpec("ceiling", "float", ("K", "*", "*"), min_len=0, nan=True, neg_inf=True,
              required=False),
    ArraySpec("faces", "float", ("K", "*", "*"), min_len=0, nan=True, neg_inf=True,
              required=False),
    ArraySpec("stance", "float", ("K", 2, 4), min_len=0, required=False),
    ArraySpec("support_foot", "int", ("K",), min_len=0, required=False),
    ArraySpec("standstill", "bool", ("K",), min_len=0, required=False),
)


def read_map_sequence(path: str | Path) -> MapSequence:
    """Read a ``map_sequence.npz`` strictly (the field of any problem named).

    Raises:
        DataFileError: On a missing, malformed or inconsistent array.
    """
    data = read_arrays(path, MAP_SEQUENCE_ARRAYS, "a map sequence file", keep_others=True)
    n = len(data["time"])
    starts, plan, kind = data["plan_start"], data["plan"], data.get("kind")
    problems = []
    if kind is None or kind.ndim != 1 or kind.dtype.kind != "U" or len(kind) != n:
        problems.append(f"{path}: kind: expected {n} words, one per invocation")
    if len(starts) != n + 1 or starts[0] != 0 or starts[-1] != len(plan) or \
            np.any(np.diff(starts) < 0):
        problems.append(f"{path}: plan_start: expected {n + 1} increasing offsets from 0 to "
                        f"{len(plan)}")
    if not data["resolution"] > 0:
        problems.append(f"{path}: resolution: expected a positive cell size")
    grids = [name for name in ("ceiling", "faces")
             if name in data and data[name].shape != data["heights"].shape]
    problems += [f"{path}: {name}: expected the shape of heights" for name in grids]
    if problems:
        raise DataFileError(problems)
    ceiling = data.get("ceiling")
    return MapSequence(
        time=data["time"], heights=data["heights"],
        plans=tuple(plan[a:b] for a, b in zip(starts[:-1], starts[1:])),
        kinds=tuple(str(k) for k in kind), origin=data["origin"],  # type: ignore[union-attr]
        resolution=float(data["resolution"]), goal=data["goal"],
        foot_size=(float(data["foot_size"][0]), float(data["foot_size"][1])),
        ceiling=None if ceiling is None else np.where(np.isnan(ceiling), np.inf, ceiling),
        faces=data.get("faces"), stances=data.get("stance"),
        support_feet=data.get("support_foot"), standstill=data.get("standstill"))


def _sole(ax: Any, pose: np.ndarray, size: tuple[float, float], colour: str,
          width: float = 0.8) -> None:
    c, s = np.cos(pose[3]), np.sin(pose[3])
    half = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]]) * np.array(size) / 2
    corners = pose[:2] + half @ np.array([[c, s], [-s, c]])
    ax.add_patch(Polygon(corners, closed=True, fill=False, edgecolor=colour, linewidth=width))


def draw_map_panel(ax: Any, sequence: MapSequence, t: float, vmax: float | None = None) -> Any:
    """Draw the map in force at ``t`` [s], its plan and the goal on ``ax``.

    For a replay video's picture-in-picture: call it on a small axes of each video frame.

    Returns:
        The image artist (for a colour bar).
    """
    i = sequence.at(t)
    grid = sequence.heights[i]
    top = vmax if vmax is not None else float(np.nanmax(sequence.heights[-1])) \
        if np.isfinite(sequence.heights[-1]).any() else 0.1
    ax.set_facecolor("#9a9a9a")
    image = ax.imshow(np.ma.masked_invalid(np.where(np.isinf(grid), np.nan, grid)),
                      origin="lower", extent=sequence.extent, cmap="viridis", vmin=0.0,
                      vmax=max(top, 0.05), interpolation="nearest")
    gx, gy, radius = (float(v) for v in sequence.goal)
    ax.add_patch(Circle((gx, gy), radius, fill=False, edgecolor="gold", linewidth=1.5))
    plan = sequence.plans[i]
    colour = _KIND_COLOURS.get(sequence.kinds[i], "white")
    for pose in plan[2:]:
        _sole(ax, pose, sequence.foot_size, colour)
    if len(plan):
        ax.plot(plan[:, 0], plan[:, 1], color=colour, linewidth=0.6)
    ax.set_title(f"map at t = {sequence.time[i]:.1f} s ({sequence.kinds[i]} plan)", fontsize=8)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    return image


class MapOverlay:
    """The map panel of an on-line walk as an RGB picture for each video time.

    Args:
        sequence: The walk's map sequence.
        width: Panel width [px].
        height: Panel height [px].

    Pictures are drawn once per invocation (the map changes only there) and cached.
    """

    def __init__(self, sequence: MapSequence, width: int, height: int) -> None:
        self.sequence = sequence
        self.width, self.height = int(width), int(height)
        self._cache: dict[int, np.ndarray] = {}
        finite = sequence.heights[np.isfinite(sequence.heights)]
        self._vmax = float(finite.max()) if finite.size else 0.1

    def __call__(self, t: float) -> np.ndarray:
        """(height, width, 3) uint8 picture of the map in force at ``t`` [s]."""
        i = self.sequence.at(t)
        if i not in self._cache:
            dpi = 100
            fig = new_figure(figsize=(self.width / dpi, self.height / dpi), dpi=dpi,
                             layout="constrained")
            canvas: Any = fig.canvas  # the Agg canvas of new_figure
            draw_map_panel(fig.add_subplot(), self.sequence, float(self.sequence.time[i]),
                           self._vmax)
            canvas.draw()
            rgba = np.asarray(canvas.buffer_rgba())
            self._cache[i] = np.ascontiguousarray(rgba[:self.height, :self.width, :3])
        return self._cache[i]

    @staticmethod
    def paste(frame: np.ndarray, panel: np.ndarray, margin: int = 8) -> np.ndarray:
        """``frame`` (H, W, 3) with ``panel`` in its bottom-right corner (a copy)."""
        out = np.array(frame, copy=True)
        h = min(panel.shape[0], out.shape[0] - margin)
        w = min(panel.shape[1], out.shape[1] - margin)
        if h > 0 and w > 0:
            out[-h - margin:-margin, -w - margin:-margin] = panel[:h, :w]
        return out


def draw_online_summary(path: str | Path, walk: Any, truth: np.ndarray, world: Any,
                        foot_size: tuple[float, float]) -> None:
    """Write ``online.png``: true map, reconstructed map and walk, replan times.

    Args:
        path: Output PNG.
        walk: The :class:`~stairkit.sim.online.OnlineWalk`.
        truth: (ny, nx) true heights at the end of the walk (events applied) [m].
        world: The world (name, goal).
        foot_size: Sole (length, width) [m].
    """
    fig = new_figure(figsize=(15, 4.8), dpi=100, layout="constrained")
    axes = fig.subplots(1, 3, width_ratios=(1, 1, 1.2))
    final = walk.final_map
    ny, nx = final.heights.shape
    x0, y0 = float(final.origin[0]), float(final.origin[1])
    extent = (x0, x0 + nx * final.resolution, y0, y0 + ny * final.resolution)
    finite = truth[np.isfinite(truth)]
    top = max(float(finite.max()) if finite.size else 0.0, 0.05)
    q = walk.map_quality
    for ax, grid, label in ((axes[0], truth, "true map at the end"),
                            (axes[1], final.heights, f"reconstructed: {q.known_fraction:.0%} "
                             f"known, {q.wrong} cells wrong > 2 cm")):
        ax.set_facecolor("#9a9a9a")
        image = ax.imshow(np.ma.masked_invalid(np.where(np.isinf(grid), np.nan, grid)),
                          origin="lower", extent=extent, cmap="viridis", vmin=0.0, vmax=top,
                          interpolation="nearest")
        ax.add_patch(Circle(tuple(world.goal.center), world.goal.radius, fill=False,
                            edgecolor="gold", linewidth=2.0))
        ax.set_title(f"{world.name}: {label}", fontsize=9)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
    for step in walk.executed.footsteps[2:]:
        _sole(axes[1], step.pose, foot_size, "tab:blue" if step.foot == "left" else "tab:red")
    fig.colorbar(image, ax=axes[1], label="height [m]", shrink=0.8)
    ax = axes[2]
    invs = walk.invocations
    t = np.array([i.sim_submitted for i in invs])
    wall = np.array([i.wall_s for i in invs])
    for kind, colour in _KIND_COLOURS.items():
        sel = np.array([i.plan.kind == kind for i in invs], dtype=bool)
        if sel.any():
            ax.scatter(t[sel], wall[sel], s=12, color=colour, label=kind)
    still = np.array([i.standstill for i in invs], dtype=bool)
    if still.any():
        ax.scatter(t[still], wall[still], s=40, facecolors="none", edgecolors="black",
                   label="standing still (§4.5)")
    budgets = [i.budget for i in invs if i.budget is not None and not i.standstill]
    if budgets:
        ax.axhline(max(budgets), color="grey", linestyle="--", linewidth=0.8, label="budget")
    status = "goal reached" if walk.reached_goal else walk.reason
    ax.set_title(f"{walk.executed.n_steps} steps, {walk.replans} replans, {walk.overruns} "
                 f"overruns; {status}", fontsize=9)
    ax.set_xlabel("simulated time of the invocation [s]")
    ax.set_ylabel("replan wall time [s]")
    ax.legend(fontsize=7, loc="upper right")
    save_figure(fig, path, "on-line summary")
