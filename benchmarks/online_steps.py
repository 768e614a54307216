"""Where an on-line walk's steps go: each executed step classified against the final map.

Issue 10 item 3 (executed steps within 1.3 x the off-line optimum). Every executed step
is classified by the change it makes to the *geodesic distance to the goal* of the stance
midpoint (the midpoint of the two soles after the step), on the world's final true map
(every event applied):

* ``forward``: the distance drops by more than ``--tol`` (default 0.05 m);
* ``backward``: it rises by more than ``--tol``;
* ``lateral``: it changes by at most ``--tol`` while the landed foot moved 2 cm or more;
* ``in place``: the landed foot moved less than 2 cm (a turn or a step in place).

The geodesic distance is a Dijkstra over 4 cm blocks (moves of up to 3 blocks, metric
lengths: the unfootable blocks astride a tread's edge are stepped over) between the
blocks that hold a footable cell (the enlarged footprint flat within 2 z-bar), whose body
disc is clear (the guide field's test: no cell of the disc above the block's
height plus ``z_b``) and whose heights differ by at most the catalogue's rise and descent.

The *pace*: the stance midpoint's advance along the geodesic per step outside the
excursions (below), ``(d_start - d_end) / steps outside``, against the optimum's
``d_start / steps``; ``pace_steps`` is the walk at that pace with no excursion. The
*step lengths*: each landed footstep's forward offset in its support's frame, binned
(``step_x``: back, in place, 0.08, 0.16, 0.20 m, the catalogue's x), and the stance
midpoint's path length. The *goal phase*: the steps walked from the first invocation
that returned a goal plan, from which geodesic distance.

Besides the steps: the *excursions* (maximal runs of steps after which the distance is
above the smallest reached so far, until it gets below it again: ground walked into and
then abandoned; each with its steps, its largest excess [m] and where it went), and the
*subgoal switches* (invocations made while walking whose subgoal is more than
``--switch`` (0.5 m) from the previous invocation's, with the plan kinds).

Usage:
    python benchmarks/online_steps.py worlds/online/corridor.yaml --seeds 0 1
    python benchmarks/online_steps.py worlds/online/maze_stall.yaml --mode physics
    python benchmarks/online_steps.py --iterations 1500 --out benchmarks/results/x.json W.yaml
    python benchmarks/online_steps.py worlds/online/doorway.yaml --refine  # branch refinement
Prints a table per walk and writes benchmarks/results/online_steps.json (``--out``).
"""

from __future__ import annotations

import argparse
import json
import math
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)
import numpy as np
import yaml
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from stairkit.cli.pipeline import prepare_world
from stairkit.maps.rasterize import rasterize
from stairkit.planner.kernels.distance_field import (
    BLOCK_SIDE,
    coarse_blocks,
    disc_offsets,
    footable_kernel,
)
from stairkit.planner.kernels.guide_field import body_top
from stairkit.planner.online import refine
from stairkit.planner.problem import build_problem
from stairkit.sim.online import run_online_walk

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results" / "online_steps.json"
MOVED = 0.02  # [m] a landed foot that moved less is a step in place
#: Bin edges [m] of a landed footstep's forward offset in its support's frame (``step_x``).
STEP_X_EDGES = (-np.inf, -0.04, 0.04, 0.12, 0.18, np.inf)
STEP_X_NAMES = ("back", "in place", "0.08", "0.16", "0.20")
#: Block moves of the graph (half of them; edges are undirected): up to 3 blocks (0.12 m),
#: so that the unfootable blocks astride a tread's edge are stepped over as a foot does.
HOPS = tuple((di, dj) for di in range(0, 4) for dj in range(-3, 4)
             if (di > 0 or dj > 0))


class Geodesic:
    """Geodesic distance to the goal disc over the final true map's walkable blocks."""

    def __init__(self, world: Any, robot: Any) -> None:
        """Build the graph on ``rasterize(world, at=inf)`` and run Dijkstra from the goal."""
        emap = rasterize(world, at=math.inf)
        heights = np.asarray(emap.heights, dtype=np.float32)
        res = float(emap.resolution)
        origin = (float(emap.origin[0]), float(emap.origin[1]))
        ny, nx = heights.shape  # the numbers only: a flat template map (as on-line)
        pose = (origin[0] + 0.5 * nx * res, origin[1] + 0.5 * ny * res, 0.0, 0.0)
        problem = build_problem(np.zeros_like(heights), origin, res, None, pose, pose, "right",
                                tuple(world.goal.center), float(world.goal.radius),
                                robot.planner, robot.foot_size)
        search, params = problem.search, problem.params
        tol = float(robot.online.planner.height_tolerance)
        k = max(int(round(BLOCK_SIDE / res)), 1)
        self.side, self.origin = k * res, origin
        footable = footable_kernel(heights, disc_offsets(res, float(search.half_width)),
                                   2.0 * tol)
        walk, _, zmax = coarse_blocks(heights, footable, k)
        top = body_top(heights, res, max(float(search.r_b) - self.side / math.sqrt(2.0)
                                         - res, 0.0))
        bny, bnx = walk.shape
        cy = np.minimum(np.arange(bny) * k + k // 2, heights.shape[0] - 1)
        cx = np.minimum(np.arange(bnx) * k + k // 2, heights.shape[1] - 1)
        clear = top[cy[:, None], cx[None, :]] < zmax + float(search.z_b)
        ok = walk & clear
        up, down = float(params.dz_plus) + 1e-6, float(params.dz_minus) + 1e-6
        index = np.arange(bny * bnx).reshape(bny, bnx)
        rows, cols, lengths = [], [], []
        iy, ix = np.nonzero(ok)
        for di, dj in HOPS:
            jy, jx = iy + di, ix + dj
            inside = (jy >= 0) & (jy < bny) & (jx >= 0) & (jx < bnx)
            a_y, a_x, b_y, b_x = iy[inside], ix[inside], jy[inside], jx[inside]
            rise = zmax[b_y, b_x] - zmax[a_y, a_x]
            edge = ok[b_y, b_x] & (rise <= up) & (rise >= -down) & (rise <= down) & (
                rise >= -up)  # both directions walkable: undirected
            a, b = index[a_y[edge], a_x[edge]], index[b_y[edge], b_x[edge]]
            rows.append(a)
            cols.append(b)
            lengths.append(np.full(len(a), self.side * math.hypot(di, dj)))
        graph = coo_matrix((np.concatenate(lengths), (np.concatenate(rows),
                                                     np.concatenate(cols))),
                           shape=(bny * bnx, bny * bnx)).tocsr()  # undirected below
        xs = origin[0] + self.side * (np.arange(bnx) + 0.5)
        ys = origin[1] + self.side * (np.arange(bny) + 0.5)
        gx, gy = world.goal.center
        goal = (np.hypot(xs[None, :] - gx, ys[:, None] - gy) <= float(world.goal.radius)) & ok
        seeds = index[goal]
        dist = dijkstra(graph, directed=False, indices=seeds, min_only=True)
        self.dist = np.asarray(dist).reshape(bny, bnx)
        self.ok = ok

    def at(self, xy: np.ndarray) -> np.ndarray:
        """(m,) distance [m] at points (m, 2), from the nearest reached block within 0.12 m."""
        bny, bnx = self.dist.shape
        out = np.full(len(xy), np.inf)
        for n, (x, y) in enumerate(xy):
            ix = int((x - self.origin[0]) // self.side)
            iy = int((y - self.origin[1]) // self.side)
            best = np.inf
            for r in range(0, 4):  # the stance midpoint may lie on an unwalkable block
                lo_y, hi_y = max(iy - r, 0), min(iy + r + 1, bny)
                lo_x, hi_x = max(ix - r, 0), min(ix + r + 1, bnx)
                window = self.dist[lo_y:hi_y, lo_x:hi_x]
                if window.size and np.isfinite(window).any():
                    best = float(np.nanmin(np.where(np.isfinite(window), window, np.inf)))
                    best += r * self.side
                    break
            out[n] = best
        return out


def classify_poses(poses: np.ndarray, geo: Geodesic, tol: float) -> tuple[list[str], np.ndarray,
                                                                          np.ndarray]:
    """Each step's class, the stance midpoints and their geodesic distances [m].

    Args:
        poses: (n, 4) footsteps, the two start footsteps first [m, rad].
        geo: The final map's geodesic distance.
        tol: Forward / backward threshold [m].
    """
    mids = 0.5 * (poses[1:, :2] + poses[:-1, :2])  # stance after each footstep from #1 on
    dist = geo.at(mids)
    kinds: list[str] = []
    for j in range(2, len(poses)):  # footstep j is the (j - 1)-th executed step
        moved = float(np.hypot(*(poses[j, :2] - poses[j - 2, :2])))
        change = dist[j - 1] - dist[j - 2]
        if moved < MOVED:
            kinds.append("in place")
        elif not np.isfinite(change):
            kinds.append("lateral")
        elif change < -tol:
            kinds.append("forward")
        elif change > tol:
            kinds.append("backward")
        else:
            kinds.append("lateral")
    return kinds, mids, dist


def step_lengths(poses: np.ndarray) -> dict[str, Any]:
    """Forward offsets of the footsteps in their support's frame, binned, and the path [m].

    Args:
        poses: (n, 4) footsteps, the two start footsteps first [m, rad].
    """
    support, landed = poses[1:-1], poses[2:]
    c, s = np.cos(support[:, 3]), np.sin(support[:, 3])
    forward = c * (landed[:, 0] - support[:, 0]) + s * (landed[:, 1] - support[:, 1])
    counts = np.histogram(forward, bins=np.asarray(STEP_X_EDGES))[0]
    mids = 0.5 * (poses[1:, :2] + poses[:-1, :2])
    return {"step_x": dict(zip(STEP_X_NAMES, (int(n) for n in counts), strict=True)),
            "path_m": float(np.hypot(*np.diff(mids, axis=0).T).sum())}


def pace(dist: np.ndarray, tol: float) -> dict[str, Any]:
    """Advance per step outside the excursions (module docstring) [m].

    Args:
        dist: (n + 1,) geodesic distance after each executed step, the start first [m].
        tol: The excursion threshold [m].
    """
    best, outside = float(dist[0]), 0
    for j in range(1, len(dist)):
        if dist[j] < best - 1e-9:
            best = float(dist[j])
        if dist[j] <= best + tol:
            outside += 1
    advance = float(dist[0] - dist[-1]) if np.isfinite(dist[[0, -1]]).all() else float("nan")
    return {"steps_outside": outside, "pace_m": advance / max(outside, 1)}


def optimal_counts(prepared: Any, geo: Geodesic, tol: float) -> dict[str, Any]:
    """The classes of the optimal plan's steps on the final true map (the reference)."""
    from stairkit.planner import PlanOptions, plan_world

    final = rasterize(prepared.world, at=math.inf)
    outcome = plan_world(prepared.world, prepared.robot, final, None,
                         PlanOptions(criterion="steps", planner="optimal"))
    if not outcome.success or outcome.plan is None:
        return {"steps": None}
    poses = outcome.plan.poses()
    kinds, _, dist = classify_poses(poses, geo, tol)
    return {"steps": len(kinds), "counts": {k: kinds.count(k) for k in
                                            ("forward", "lateral", "backward", "in place")},
            "pace_m": float(dist[1] / max(len(kinds), 1)), **step_lengths(poses)}


def classify(walk: Any, geo: Geodesic, tol: float, switch: float) -> dict[str, Any]:
    """The steps, excursions and subgoal switches of one walk (module docstring)."""
    poses = walk.executed.poses()
    kinds, mids, dist = classify_poses(poses, geo, tol)
    d = dist[1:]  # after each executed step (index 0: the start stance)
    excursions: list[dict[str, Any]] = []
    best, start, peak = (float(d[0]) if len(d) else np.inf), None, 0.0
    far = mids[0]
    for j in range(1, len(d)):
        if d[j] < best - 1e-9:
            if start is not None:
                excursions.append({"from_step": start, "to_step": j, "steps": j - start,
                                   "excess_m": peak, "at": [float(v) for v in far]})
                start = None
            best = float(d[j])
        elif d[j] > best + tol:
            if start is None:
                start, peak, far = j, 0.0, mids[j]
            if d[j] - best > peak:
                peak, far = float(d[j] - best), mids[j]
    if start is not None:
        excursions.append({"from_step": start, "to_step": len(d) - 1,
                           "steps": len(d) - 1 - start, "excess_m": peak,
                           "at": [float(v) for v in far], "open": True})
    walking = [inv for inv in walk.invocations if not inv.standstill]
    switches, previous = [], None
    for n, inv in enumerate(walking):
        plan = inv.plan
        if plan.n_steps == 0:
            continue
        sub = plan.poses[-1, :2]
        if previous is not None and float(np.hypot(*(sub - previous))) > switch:
            switches.append({"invocation": n, "t": inv.sim_submitted, "kind": plan.kind,
                             "jump_m": float(np.hypot(*(sub - previous))),
                             "subgoal": [float(v) for v in sub]})
        previous = sub
    counts = {k: kinds.count(k) for k in ("forward", "lateral", "backward", "in place")}
    goal_at = next((n for n, inv in enumerate(walk.invocations) if inv.plan.kind == "goal"),
                   None)
    goal_phase = None
    if goal_at is not None:  # about one step walked per invocation made while walking
        first = walk.invocations[goal_at].plan.poses
        start = geo.at((0.5 * (first[0, :2] + first[1, :2]))[None])[0]
        walked = sum(not inv.standstill for inv in walk.invocations[:goal_at])
        goal_phase = {"invocation": goal_at, "distance_m": float(start),
                      "steps": len(kinds) - walked, "planned": int(len(first) - 2)}
    steps_d = np.diff(d)
    return {"steps": len(kinds), "counts": counts, "kinds": kinds,
            "forward_m": float(-steps_d[steps_d < 0].sum()),
            "backward_m": float(steps_d[steps_d > 0].sum()),
            "start_distance_m": float(d[0]) if len(d) else None,
            "excursions": excursions,
            "excursion_steps": int(sum(e["steps"] for e in excursions)),
            "goal_phase": goal_phase, **pace(d, tol), **step_lengths(poses),
            "switches": switches, "plan_kinds": {k: sum(i.plan.kind == k for i in walking)
                                                 for k in sorted({i.plan.kind
                                                                  for i in walking})}}


def _write(out: Path, rows: list[dict[str, Any]]) -> None:
    """Write the rows measured so far."""
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"rows": rows}, indent=1, default=str) + "\n")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("worlds", nargs="+", type=Path)
    parser.add_argument("--seeds", type=int, nargs="*", default=[0])
    parser.add_argument("--iterations", type=int, default=1500)
    parser.add_argument("--mode", choices=("kinematic", "physics"), default="kinematic")
    parser.add_argument("--max-steps", type=int, default=200)
    parser.add_argument("--tol", type=float, default=0.05, help="[m] forward / backward")
    parser.add_argument("--switch", type=float, default=0.5, help="[m] subgoal switch")
    parser.add_argument("--optimal", action="store_true",
                        help="also classify the optimal plan's steps on the final map")
    parser.add_argument("--online", action="append", default=[], metavar="KEY=VALUE",
                        help="an online.KEY of robot.yaml for these walks (e.g. "
                             "cost_to_go=field); repeatable")
    parser.add_argument("--refine", action="store_true",
                        help="refine the branch to v* (planner.online.refine.REFINE_BRANCH)")
    parser.add_argument("--out", type=Path, default=RESULTS)
    args = parser.parse_args()
    refine.REFINE_BRANCH = bool(args.refine)
    overrides: dict[str, Any] = {}
    for item in args.online:
        key, _, value = item.partition("=")
        overrides[key] = yaml.safe_load(value)
    rows = []
    for path in args.worlds:
        prepared = prepare_world(path)
        robot = prepared.robot
        if overrides:
            robot = replace(robot, online=replace(robot.online, planner=replace(
                robot.online.planner, **overrides)))
            prepared = replace(prepared, robot=robot)
        geo = Geodesic(prepared.world, prepared.robot)
        if args.optimal:
            best = optimal_counts(prepared, geo, args.tol)
            rows.append({"world": prepared.world.name, "optimal": best})
            print(f"{prepared.world.name} optimal: {best}")
        for seed in args.seeds:
            clock = time.process_time()
            walk = run_online_walk(prepared, prepared.robot, mode=args.mode,
                                   iterations=args.iterations, seed=seed,
                                   max_steps=args.max_steps)
            row = classify(walk, geo, args.tol, args.switch)
            row.update(world=prepared.world.name, seed=seed, mode=args.mode, online=overrides,
                       refine=refine.REFINE_BRANCH,
                       iterations=args.iterations, reached_goal=walk.reached_goal,
                       reason=walk.reason, cpu_s=time.process_time() - clock,
                       events_applied=list(getattr(walk, "events_applied", ())),
                       events_pending=int(getattr(walk, "events_pending", 0)))
            rows.append(row)
            c = row["counts"]
            print(f"{row['world']} seed {seed}: goal {walk.reached_goal}, {row['steps']} steps: "
                  f"{c['forward']} forward, {c['lateral']} lateral, {c['backward']} backward, "
                  f"{c['in place']} in place; {row['forward_m']:.1f} m forward, "
                  f"{row['backward_m']:.1f} m back (start {row['start_distance_m']:.2f} m); "
                  f"{len(row['excursions'])} excursions, {row['excursion_steps']} steps; "
                  f"{len(row['switches'])} subgoal switches; kinds {row['plan_kinds']}; "
                  f"cpu {row['cpu_s']:.0f} s")
            paced = (row["start_distance_m"] / row["pace_m"] if row["pace_m"] > 0
                     else float("nan"))
            print(f"    pace {row['pace_m']:.3f} m/step over {row['steps_outside']} steps "
                  f"outside excursions ({paced:.0f} steps at that pace); step x "
                  f"{row['step_x']}; path {row['path_m']:.2f} m; goal phase "
                  f"{row['goal_phase']}")
            for e in row["excursions"]:
                print(f"    excursion steps {e['from_step']}-{e['to_step']} ({e['steps']}): "
                      f"+{e['excess_m']:.2f} m, farthest at ({e['at'][0]:.2f}, {e['at'][1]:.2f})")
            _write(args.out, rows)  # after every walk: a long run keeps what it measured
    _write(args.out, rows)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
