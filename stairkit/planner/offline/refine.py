"""Plan refinement: an exact search of the dense lattice in a tube around RRT*'s plan.

Once an off-line RRT* run with field-guided sampling holds a plan, part of its effort goes
to :func:`refine_plan`: the optimal planner's dense lattice
(:mod:`~stairkit.planner.offline.optimal_dense`, R2-dense steps on a 2 cm / 0.1 rad grid
with the loop's footstep adjustment, A* with the dense stance field) searched on a copy of
the map cropped to the plan's surroundings, where every cell farther than ``radius`` from
the plan's footsteps (the polyline through them) is made a wall (:func:`tube_heights`).
A wall is stricter than any terrain for each test (R1 cannot stand on it, the body cylinder
and the swing must clear it), so a tube plan is a plan of the world too; RRT* inserts it
as a branch (:func:`~stairkit.planner.offline.seeding.seed_tree`: every step re-tested by
its own kernels on the real map) and keeps the better one by its criterion.

The search is bounded by the current plan: it stops as soon as the largest f it popped
(a lower bound on the tube's plans) is at least the plan's steps (no shorter plan in the
tube) or on a plan, which is then the tube's fewest steps (the heuristic is admissible).
Where the plan's detours are local (a doorway approached at an angle, stones taken in a
zig-zag) the tube holds the shorter route and the search is cheap: the tube's fields are
built over a few thousand cells (docs/planner.md, "Plan refinement").
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace

import numpy as np

from stairkit.planner.kernels.body_volume import volume_radius
from stairkit.planner.kernels.dense_field_edges import grid_yaws, offset_table
from stairkit.planner.kernels.distance_field import BLOCK_SIDE
from stairkit.planner.kernels.params import SearchParams, Terrain
from stairkit.planner.kernels.tree import TreeArrays
from stairkit.planner.offline.budget import IterationChunks
from stairkit.planner.offline.dense_cache import allocate_cache
from stairkit.planner.offline.optimal_dense import (
    allocate_dense,
    dense_bound_reference,
    dense_lattice,
)
from stairkit.planner.offline.optimal_dense_kernel import (
    D_FMAX,
    POS_QUANTUM,
    YAW_QUANTUM,
    dense_best_first,
)
from stairkit.planner.offline.stance_arrays import EXHAUSTED, FOUND, FULL, S_EXPANSIONS, S_STATUS
from stairkit.planner.problem import PlanningProblem, build_problem

__all__ = ["REFINE_AT", "REFINE_SHARE", "REFINE_MIN_S", "REFINE_RADII", "REFINE_RADIUS",
           "REFINE_GAP",
           "REFINE_STATES", "TUBE_WALL", "Refinement", "prepare_refinement", "tube_mask",
           "tube_heights", "tube_problem", "refine_plan", "refine_tree"]

#: Share of the budget (seconds, or an ``--iterations`` run's iterations) RRT* runs before
#: the refinement, when its tree holds a plan by then (else as soon as it does).
REFINE_AT = 0.3
#: Share of the budget the refinement may use (of the seconds, or one expansion per
#: iteration of an ``--iterations`` run), at most half the time left.
REFINE_SHARE = 0.35
#: Radii of the tubes around the plan's footsteps, searched in turn while each search
#: ends within the share [m]. Measured and not kept (5 s, hi-prio, load 6.5): 0.3 m
#: first, then 0.6 m: building_stairs 21/25/20 steps (seeds 0-2) but doorway 10/11/11
#: (0.3 m alone needs 1 550 expansions there, not done within the share; 0.6 m alone:
#: 9 on 17 of 20 seeds).
REFINE_RADII = (0.6,)
#: Default radius of :func:`refine_plan` [m].
REFINE_RADIUS = 0.6
#: Least time a budgeted run's refinement must have [s]: a tube's fields are built
#: before the search's clock can stop it (0.3-0.9 s on the hard worlds, hi-prio, load 5-7;
#: more on the bundled corridor, where a refinement at 1 s overran the budget by 0.65 s),
#: so shorter budgets (1 s: 0.35 s) are not refined.
REFINE_MIN_S = 1.0
#: Largest gap between the plan's steps and the tube's bound at the start worth a search:
#: where the bound is looser the search cannot end within the budget (measured on the 20
#: solvable hard worlds at 20 000 iterations: the tube held a shorter plan, found in at
#: most 4 300 expansions, on beam (gap 3), doorway (3) and stepping_stones (5); on the 17
#: others (gaps 6-22) 7 000 expansions ended neither with a plan nor a proof).
REFINE_GAP = 5
#: Most stances the tube search stores (its memory: about 110 bytes each).
REFINE_STATES = 1_000_000
#: Height given to the cells outside the tube [m]: a wall no step, body or swing clears.
TUBE_WALL = 10.0
_CHUNK_FIRST = 16
_ALIGN = 4  # the crop starts at a multiple of this many cells (the fields' 4 cm blocks)


@dataclass(frozen=True)
class Refinement:
    """Outcome of :func:`refine_plan`.

    Attributes:
        poses: Footsteps of the tube's plan (initial swing and support first), or None when
            the tube holds no plan shorter than the given one (or none was found in time).
        steps: Its steps (-1: none).
        expansions: Stances expanded.
        time_s: Wall time, the tube's fields included [s].
        proved: True when the search ended: ``poses`` is the tube's fewest-steps plan, or
            the tube holds none with fewer steps than the given plan.
        cells: Cells of the tube.
        h0: The dense lattice's bound at the start in the tube (-1: none).
        fields_s: Wall time of building the tube's problem and fields [s].
    """

    poses: list[np.ndarray] | None
    steps: int
    expansions: int
    time_s: float
    proved: bool
    cells: int
    h0: int = -1
    fields_s: float = 0.0


def prepare_refinement(problem: PlanningProblem) -> None:
    """Build what a tube's fields share for the problem's robot (its block-offset table).

    Map preprocessing: called before a budget starts, so that the first run of a process
    (or the first with other R2 bounds) does not spend its budget on it (1.6 CPU s).
    """
    res = problem.resolution
    side = max(int(round(BLOCK_SIDE / res)), 1) * res
    offset_table(grid_yaws(YAW_QUANTUM), np.asarray(problem.search.r2, dtype=np.float64),
                 side)


def _polyline(points: np.ndarray, spacing: float) -> np.ndarray:
    """The points of the polyline through ``points`` (k, 2), at most ``spacing`` apart [m]."""
    out = [points[:1]]
    for a, b in zip(points[:-1], points[1:]):
        n = max(1, int(math.ceil(float(np.hypot(*(b - a))) / spacing)))
        t = np.arange(1, n + 1, dtype=np.float64)[:, None] / n
        out.append(a + t * (b - a))
    return np.concatenate(out)


def tube_mask(heights: np.ndarray, origin: tuple[float, float], resolution: float,
              poses: list[np.ndarray], radius: float) -> np.ndarray:
    """Cells whose centre lies within ``radius`` [m] of the polyline through the footsteps.

    Args:
        heights: The map (ny, nx) (only its shape is read).
        origin: Its corner (x, y) [m].
        resolution: Its cell side [m].
        poses: Footsteps (x, y, z, yaw), in plan order.
        radius: Tube radius [m].

    Returns:
        (ny, nx) bool.
    """
    ny, nx = heights.shape
    x0, y0 = origin
    mask = np.zeros((ny, nx), dtype=bool)
    pts = _polyline(np.asarray([p[:2] for p in poses], dtype=np.float64), 0.5 * resolution)
    reach = int(math.ceil(radius / resolution)) + 1
    di = np.arange(-reach, reach + 1)
    for px, py in pts:
        ci, cj = int((py - y0) / resolution), int((px - x0) / resolution)
        rows, cols = ci + di, cj + di
        rows, cols = rows[(rows >= 0) & (rows < ny)], cols[(cols >= 0) & (cols < nx)]
        if rows.size == 0 or cols.size == 0:
            continue
        yc = y0 + (rows + 0.5) * resolution - py
        xc = x0 + (cols + 0.5) * resolution - px
        near = yc[:, None] ** 2 + xc[None, :] ** 2 <= radius * radius
        mask[rows[0]:rows[-1] + 1, cols[0]:cols[-1] + 1] |= near
    return mask


def tube_heights(heights: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """The map with every cell outside ``mask`` raised to :data:`TUBE_WALL` (a copy)."""
    out = np.array(heights, dtype=np.float32, copy=True)
    out[~mask] = TUBE_WALL
    return out


def tube_problem(problem: PlanningProblem, poses: list[np.ndarray], radius: float
                 ) -> tuple[PlanningProblem, int]:
    """The problem on the tube around ``poses``, cropped to it (walls outside).

    The crop keeps a ring of walls one body radius (R3's body volume: ``volume_radius``)
    wide around the tube and starts at a multiple of :data:`_ALIGN` cells; the copy's
    planner block has no field guide (the tube search reads none).

    Returns:
        (the tube's problem, its cell count).
    """
    res = problem.resolution
    mask = tube_mask(problem.heights, problem.origin, res, poses, radius)
    rows, cols = np.flatnonzero(mask.any(axis=1)), np.flatnonzero(mask.any(axis=0))
    body = volume_radius(problem.params.r_b, problem.params.body_ahead,
                         problem.params.body_behind)  # R3's body volume, B when 0 / 0
    ring = int(math.ceil(body / res)) + 2
    ny, nx = mask.shape
    i0 = max(0, (int(rows[0]) - ring) // _ALIGN * _ALIGN)
    j0 = max(0, (int(cols[0]) - ring) // _ALIGN * _ALIGN)
    i1, j1 = min(ny, int(rows[-1]) + ring + 1), min(nx, int(cols[-1]) + ring + 1)
    heights = tube_heights(problem.heights[i0:i1, j0:j1], mask[i0:i1, j0:j1])
    clearance = problem.clearance[i0:i1, j0:j1]
    origin = (problem.origin[0] + j0 * res, problem.origin[1] + i0 * res)
    params = replace(problem.params, extra={**problem.params.extra, "field_bias": 0.0,
                                            "max_states": REFINE_STATES})
    swing, support = problem.start_swing, problem.start_support
    tube = build_problem(heights, origin, res, clearance, tuple(swing), tuple(support),
                         "right" if problem.support_foot == 1 else "left",
                         problem.goal_center, problem.goal_radius + problem.goal_margin,
                         params, problem.foot_size, problem.criterion,
                         swing_samples=int(problem.search.swing_samples))
    return tube, int(mask.sum())


def _chain(arr) -> list[int]:
    chain = [int(arr.counts[3])]
    while arr.parent[chain[-1]] >= 0:
        chain.append(int(arr.parent[chain[-1]]))
    chain.reverse()
    return chain


def refine_plan(problem: PlanningProblem, poses: list[np.ndarray], budget: float | None,
                expansions: int, radius: float = REFINE_RADIUS, gap: int = REFINE_GAP
                ) -> Refinement:
    """The fewest-steps plan of the dense lattice in the tube around ``poses``, if shorter.

    Args:
        problem: The planning problem.
        poses: The current plan's footsteps (initial swing and support first).
        budget: Wall-time bound [s], the tube's fields included (None: ``expansions`` only,
            deterministic).
        expansions: Expansion bound.
        radius: Tube radius [m].
        gap: No search when the plan's steps exceed the tube's bound at the start by more
            (the fields are built, nothing is expanded).
    """
    start = time.perf_counter()
    bound = len(poses) - 2  # a plan must have fewer steps than this to be kept
    tube, cells = tube_problem(problem, poses, radius)
    lat = dense_lattice(tube)
    built = time.perf_counter() - start
    arr = allocate_dense(REFINE_STATES, tube.start_swing, tube.start_support,
                         tube.support_foot)
    h0 = dense_bound_reference(lat, tube.start_support, tube.support_foot, None)
    if h0 < 0 or h0 >= bound:
        return Refinement(None, -1, 0, time.perf_counter() - start, True, cells, h0, built)
    if bound - h0 > gap:
        return Refinement(None, -1, 0, time.perf_counter() - start, False, cells, h0, built)
    arr.heap_key[0] = float(h0)
    cache = allocate_cache(max(lat.prim_right.shape[0], lat.prim_left.shape[0]), POS_QUANTUM,
                           YAW_QUANTUM)
    left = None if budget is None else budget - (time.perf_counter() - start)
    chunks = IterationChunks(left, None if left is not None else expansions,
                             time.perf_counter(), _CHUNK_FIRST)
    proved = False
    while arr.counts[S_STATUS] not in (FOUND, EXHAUSTED, FULL):
        todo = min(chunks.next_size(), expansions - int(arr.counts[S_EXPANSIONS]))
        if todo <= 0:
            break
        t0 = time.perf_counter()
        ran = dense_best_first(todo, lat.terrain, lat.search, lat.prim_right, lat.prim_left,
                               lat.bounds, lat.dense, lat.cuts, 1.0, arr, cache)
        chunks.record(ran, time.perf_counter() - t0)
        if arr.counts[S_STATUS] != FOUND and arr.counts[D_FMAX] >= bound:
            proved = True
            break
    done = int(arr.counts[S_EXPANSIONS])
    status = int(arr.counts[S_STATUS])
    proved = proved or status in (FOUND, EXHAUSTED)
    if status != FOUND:
        return Refinement(None, -1, done, time.perf_counter() - start, proved, cells, h0,
                          built)
    found = [tube.start_swing.copy()] + [arr.sup[v].copy() for v in _chain(arr)]
    steps = len(found) - 2
    if steps >= bound:
        return Refinement(None, -1, done, time.perf_counter() - start, True, cells, h0, built)
    return Refinement(found, steps, done, time.perf_counter() - start, True, cells, h0, built)


def refine_tree(problem: PlanningProblem, inputs: tuple[Terrain, SearchParams],
                tree: TreeArrays, seconds: float | None, expansions: int,
                stats: dict[str, float]) -> bool:
    """Search the tubes around the tree's plan; insert each shorter plan as a branch.

    The tubes of :data:`REFINE_RADII` in turn, each around the tree's plan at that time
    (its goal vertex of least cost), while the searches end within the bounds; a plan found
    is inserted by :func:`~stairkit.planner.offline.seeding.seed_tree` (every step tested
    by the loop's kernels). Draws no random number.

    Args:
        problem: The planning problem.
        inputs: The run's terrain and search numbers (the loop's).
        tree: The RRT* tree, edited in place.
        seconds: Wall-time bound of all the searches [s] (None: ``expansions`` only).
        expansions: Expansion bound of all the searches.
        stats: The run's statistics, updated with the ``tube_*`` numbers.

    Returns:
        False when the tree holds no plan yet (nothing was done), else True.
    """
    from stairkit.planner.offline.rrtstar import goal_vertices
    from stairkit.planner.offline.seeding import seed_tree
    from stairkit.planner.search import tree_branch

    goal, _ = goal_vertices(problem, tree)
    if not goal.size:
        return False
    t0 = time.perf_counter()
    first = -1
    totals = {"tube_expansions": 0.0, "tube_fields_s": 0.0, "tube_rounds": 0.0}
    for radius in REFINE_RADII:
        goal, _ = goal_vertices(problem, tree)
        poses, _, _ = tree_branch(tree, int(goal[np.argmin(tree.cost[goal])]))
        first = len(poses) - 2 if first < 0 else first
        left = None if seconds is None else seconds - (time.perf_counter() - t0)
        todo = expansions - int(totals["tube_expansions"])
        if (left is not None and left <= 0.0) or todo <= 0:
            break
        found = refine_plan(problem, poses, left, todo, radius)
        totals["tube_expansions"] += found.expansions
        totals["tube_fields_s"] += found.fields_s
        totals["tube_rounds"] += 1
        stats.update({"tube_h0": found.h0, "tube_cells": found.cells,
                      "tube_proved": float(found.proved), "tube_radius": radius})
        if found.poses is not None:
            stats["tube_steps"] = found.steps
            stats["tube_inserted"] = seed_tree(tree, inputs[0], inputs[1], found.poses)
        if not found.proved:
            break
    stats.setdefault("tube_steps", -1)
    stats.setdefault("tube_inserted", -1)
    stats.update({"tube_from_steps": first, "tube_time_s": time.perf_counter() - t0,
                  **totals})
    return True
