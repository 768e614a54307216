"""Benchmark the on-line walk of §4 over the on-line worlds: goal, steps, replans, map.

Each world is walked with the planner's budget of one step (T_ss + T_ds = 1 s, the
paper's ΔT^j) or the budget given, the planner running in its worker thread while the
robot walks. Reported per world: goal reached, executed steps (next to the paper's count
where it has one: Corridor 54, dynamic Maze 106, stalled Maze 103), replans, replan
mean/max over the invocations made while walking, budget overruns (goal: none),
invocations standing still (§4.5), the executed steps that violate R1-R3 on the true map
at their landing, the known fraction of the final map and its known cells wrong by more
than 2 cm against the true map at the end (events applied), simulated and wall time and
their ratio (real-time factor), of the wrong cells those next to an edge of the true map
(``edge``: a cell straddling a wall's or tread's edge); with ``--optimal``, the optimal
plan's steps on the final true map (``--planner optimal`` of ``stairkit plan``, on the
world with every event applied) and the executed steps' ratio to it (goal: at most 1.3).

Usage:
    python benchmarks/bench_online.py                       # worlds/online/*.yaml
    python benchmarks/bench_online.py tests/data/online_block.yaml --budget 1.0
    python benchmarks/bench_online.py --mode kinematic --out benchmarks/results/x.json
    python benchmarks/bench_online.py --optimal    # + optimal steps on the final map
    python benchmarks/bench_online.py --iterations 1500   # deterministic, any machine
    python benchmarks/bench_online.py --adjust-shift 0.06  # on-line footstep adjustment on
    python benchmarks/bench_online.py --iterations 1500 --baseline /tmp/base  # side by side
    python benchmarks/bench_online.py --iterations 1500 --cylinder  # volume | cylinder
    python benchmarks/bench_online.py --edge-cells 0   # no edge margin (online.edge_cells)
    python benchmarks/bench_online.py --cost-to-go field   # online.cost_to_go
Prints a table and writes benchmarks/results/bench_online.json. ``--baseline DIR``: every
world is also walked by the tree at DIR (a checkout of an earlier commit, e.g. ``git -C
/work/main archive d0d0ad3 | tar -x -C /tmp/base``; this script run there as a
subprocess, the same options but ``--optimal``: the final map's optimum is the world's),
one world after the other in the same run, and the table gives both trees' steps, their
ratio (this tree over the baseline) and both CPU seconds. ``--cylinder``: the same with
this tree's R3 body set to the paper's cylinder as the baseline (``baseline`` of each row).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)

from stairkit.cli.online import online_metrics
from stairkit.cli.pipeline import prepare_world
from stairkit.sim.online import run_online_walk

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results" / "bench_online.json"
DEFAULT_WORLDS = sorted((ROOT / "worlds" / "online").glob("*.yaml"))
#: Executed steps of the paper's on-line runs (Figs. 15-17).
PAPER_STEPS = {"corridor_online": 54, "maze_dynamic": 106, "maze_stall": 103}


def optimal_steps(prepared: object) -> int | None:
    """Steps of the optimal plan on the world's final true map (every event applied)."""
    from stairkit.maps.rasterize import rasterize
    from stairkit.planner import PlanOptions, plan_world

    world = prepared.world  # type: ignore[attr-defined]
    final = rasterize(world, at=float("inf"))
    outcome = plan_world(world, prepared.robot, final, None,  # type: ignore[attr-defined]
                         PlanOptions(criterion="steps", planner="optimal"))
    return outcome.plan.n_steps if outcome.success and outcome.plan is not None else None


def bench(path: Path, budget: float | None, seed: int, max_steps: int,
          mode: str, optimal: bool = False, iterations: int | None = None,
          adjust_shift: float | None = None, edge_cells: int | None = None,
          cylinder: bool = False, cost_to_go: str | None = None,
          online: dict[str, object] | None = None) -> dict[str, object]:
    """One on-line walk of ``path``: its numbers (CPU seconds of the process included).

    ``adjust_shift``: the on-line footstep adjustment's largest shift [m] instead of the
    robot's ``online.adjust_shift``; ``edge_cells``: ``online.edge_cells`` instead of the
    robot's; ``cylinder``: R3's body the paper's cylinder (``planner.body_ahead`` and
    ``body_behind`` 0); ``cost_to_go``: ``online.cost_to_go`` instead of the robot's;
    ``online``: other ``online`` keys of the robot's planner block (name: value).
    """
    prepared = prepare_world(path)
    robot = prepared.robot
    section = robot.online
    if adjust_shift is not None:
        robot = replace(robot, online=replace(section, planner=replace(
            section.planner, adjust_shift=float(adjust_shift))))
    if edge_cells is not None:
        section = robot.online
        robot = replace(robot, online=replace(section, planner=replace(
            section.planner, edge_cells=int(edge_cells))))
    if cost_to_go is not None:
        section = robot.online
        robot = replace(robot, online=replace(section, planner=replace(
            section.planner, cost_to_go=str(cost_to_go))))
    if online:
        section = robot.online
        robot = replace(robot, online=replace(section, planner=replace(section.planner,
                                                                       **online)))
    if cylinder:
        robot = replace(robot, planner=replace(robot.planner, body_ahead=0.0, body_behind=0.0))
        prepared = replace(prepared, robot=robot)
    clock, cpu = time.perf_counter(), time.process_time()
    walk = run_online_walk(prepared, robot, mode=mode, budget=budget, seed=seed,
                           max_steps=max_steps, iterations=iterations)
    wall = time.perf_counter() - clock
    cpu = time.process_time() - cpu
    row = online_metrics(walk)
    row.update(world=prepared.world.name, wall_s=wall, cpu_s=cpu, iterations=iterations,
               adjust_shift=float(robot.online.planner.adjust_shift),
               edge_cells=int(getattr(robot.online.planner, "edge_cells", 0)),
               cost_to_go=str(getattr(robot.online.planner, "cost_to_go", "line")),
               online_keys=dict(online or {}),
               events_applied=list(getattr(walk, "events_applied", ())),
               events_pending=int(getattr(walk, "events_pending", 0)),
               body_ahead=float(robot.planner.body_ahead),
               body_behind=float(robot.planner.body_behind),
               paper_steps=PAPER_STEPS.get(prepared.world.name),
               real_time_factor=row["sim_time_s"] / wall if wall > 0 else 0.0,
               rests=int(getattr(walk, "rests", 0)),
               # The validator's "footstep 2" is the landing in its 3-footstep check plan;
               # here the walk's own footstep index and the landing time.
               landing_failures_at=[{"footstep": c.index, "t": c.time,
                                     "requirement": c.requirement}
                                    for c in walk.landings if not c.ok],
               # Landings with a cell of R1's footprint more than 2 cm from the planned z,
               # and the robot's map under that footprint at the landing
               # (sim.online.checks.footprint_errors).
               sole_wrong_at=[{"footstep": c.index, "t": c.time, "ok": c.ok,
                               "sole_error_m": c.sole_error,
                               "cells_wrong": c.sole_cells_wrong, "cells": len(c.footprint_errors),
                               "map_wrong": c.map_wrong, "map_unknown": c.map_unknown}
                              for c in walk.landings if getattr(c, "sole_cells_wrong", 0)],
               overrun_calls=[{"index": k, "wall_s": c.wall_s, "budget_s": c.budget,
                               "sim_submitted_s": c.sim_submitted,
                               "kind": c.plan.kind}
                              for k, c in enumerate(walk.invocations) if c.overrun],
               budget_wall_s=[c.wall_s for c in walk.invocations
                              if c.budget is not None and not c.standstill])
    best = optimal_steps(prepared) if optimal else None
    row.update(optimal_steps=best,
               optimal_ratio=(row["steps"] / best if best and row["reached_goal"] else None))
    return row


def baseline_row(baseline: Path, path: Path, args: argparse.Namespace) -> dict[str, object]:
    """The row of ``path`` walked by the tree at ``baseline`` (this script, its stairkit).

    A world of this tree is walked in the baseline's own copy when it has one (the same
    path under ``baseline``: a world file may use keys the baseline cannot read, e.g. the
    progress events of the tenth session), else this tree's file.
    """
    world = path.resolve()
    try:
        own = baseline / world.relative_to(ROOT)
    except ValueError:
        own = world
    world = own if own.is_file() else world
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "row.json"
        command = [sys.executable, str(Path(__file__).resolve()), str(world),
                   "--seed", str(args.seed), "--max-steps", str(args.max_steps), "--mode",
                   args.mode, "--out", str(out)]
        for flag, value in (("--budget", args.budget), ("--iterations", args.iterations),
                            ("--adjust-shift", args.adjust_shift)):
            if value is not None:
                command += [flag, str(value)]
        env = os.environ | {"PYTHONPATH": str(baseline)}
        done = subprocess.run(command, cwd=baseline, env=env, capture_output=True, text=True,
                              check=False)
        if done.returncode != 0:
            raise SystemExit(f"baseline {baseline} failed on {path}:\n{done.stderr[-2000:]}")
        return dict(json.loads(out.read_text())["rows"][0])


def _write(args: argparse.Namespace, rows: list[dict[str, object]]) -> None:
    """Write the rows measured so far to ``args.out``."""
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({
        "machine": platform.platform(), "python": platform.python_version(),
        "mode": args.mode, "budget_s": args.budget, "seed": args.seed, "rows": rows,
        "note": "raycast camera unless MUJOCO_GL set; shared machine",
    }, indent=2, default=str) + "\n")


def _print_baseline(rows: list[dict[str, object]], baseline: Path) -> None:
    """Both trees side by side: goal, steps, their ratio, violations, standstills, CPU s."""
    print(f"\nthis tree against the baseline {baseline}:")
    print(f"{'world':<17}{'goal':>6}{'base':>6}{'steps':>7}{'base':>6}{'ratio':>7}"
          f"{'R1-R3 x':>8}{'base':>6}{'still':>6}{'base':>6}{'known':>7}{'base':>6}"
          f"{'wrong':>7}{'base':>6}{'sole>2':>7}{'base':>6}{'cpu s':>8}{'base':>8}")
    for r in rows:
        b: dict[str, object] = r["baseline"]  # type: ignore[assignment]
        ratio = r["steps"] / b["steps"] if b["steps"] else float("nan")  # type: ignore[operator]
        print(f"{r['world']:<17}{str(r['reached_goal']):>6}{str(b['reached_goal']):>6}"
              f"{r['steps']:>7}{b['steps']:>6}{ratio:>7.2f}{r['landings_failed']:>8}"
              f"{b['landings_failed']:>6}{r['standstill_replans']:>6}"
              f"{b['standstill_replans']:>6}{r['map_known_fraction']:>7.2f}"
              f"{b['map_known_fraction']:>6.2f}{r['map_wrong_cells']:>7}{b['map_wrong_cells']:>6}"
              f"{r.get('landings_sole_wrong', '-')!s:>7}{b.get('landings_sole_wrong', '-')!s:>6}"
              f"{r['cpu_s']:>8.1f}{b['cpu_s']:>8.1f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("worlds", nargs="*", type=Path, default=DEFAULT_WORLDS)
    parser.add_argument("--budget", type=float, default=None, help="[s] per replan")
    parser.add_argument("--iterations", type=int, default=None,
                        help="expansion iterations per replan (deterministic walks)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--max-steps", type=int, default=200)
    parser.add_argument("--mode", choices=("physics", "kinematic"), default="physics")
    parser.add_argument("--optimal", action="store_true",
                        help="also plan the optimal plan on the final true map")
    parser.add_argument("--adjust-shift", type=float, default=None,
                        help="[m] on-line footstep adjustment (default: robot.yaml's)")
    parser.add_argument("--edge-cells", type=int, default=None,
                        help="online.edge_cells (default: robot.yaml's)")
    parser.add_argument("--cost-to-go", choices=("line", "field"), default=None,
                        help="online.cost_to_go (default: robot.yaml's)")
    parser.add_argument("--online", action="append", default=[], metavar="KEY=VALUE",
                        help="an online.KEY of robot.yaml (e.g. to_go_weight=2); repeatable")
    parser.add_argument("--cylinder", action="store_true",
                        help="also walk every world with R3's body the paper's cylinder "
                             "(planner.body_ahead, body_behind 0), side by side")
    parser.add_argument("--baseline", type=Path, default=None,
                        help="also walk every world with the tree at this directory")
    parser.add_argument("--out", type=Path, default=RESULTS, help="JSON results file")
    args = parser.parse_args()
    import yaml

    online = {k: yaml.safe_load(v) for k, _, v in (item.partition("=") for item in args.online)}
    rows: list[dict[str, object]] = []
    for path in args.worlds:
        row = bench(path, args.budget, args.seed, args.max_steps, args.mode, args.optimal,
                    args.iterations, args.adjust_shift, args.edge_cells,
                    cost_to_go=args.cost_to_go, online=online)
        if args.cylinder:
            row["baseline"] = bench(path, args.budget, args.seed, args.max_steps, args.mode,
                                    False, args.iterations, args.adjust_shift,
                                    args.edge_cells, cylinder=True)
        elif args.baseline is not None:
            row["baseline"] = baseline_row(args.baseline.resolve(), path, args)
        rows.append(row)
        _write(args, rows)  # after every world: a long run keeps what it measured
    header = (f"{'world':<17}{'goal':>6}{'steps':>7}{'paper':>7}{'replans':>9}{'mean s':>8}"
              f"{'max s':>7}{'over':>6}{'still':>6}{'R1-R3 x':>8}{'known':>7}{'wrong':>7}"
              f"{'edge':>6}{'sole>2':>7}{'under':>6}{'sole max':>9}"
              f"{'sim s':>7}{'wall s':>8}{'rtf':>6}{'opt':>5}{'ratio':>6}")
    print(header)
    for r in rows:
        paper = "" if r["paper_steps"] is None else r["paper_steps"]
        print(f"{r['world']:<17}{str(r['reached_goal']):>6}{r['steps']:>7}{paper:>7}"
              f"{r['replans']:>9}{r['replan_time_mean_s']:>8.3f}{r['replan_time_max_s']:>7.3f}"
              f"{r['overruns']:>6}{r['standstill_replans']:>6}{r['landings_failed']:>8}"
              f"{r['map_known_fraction']:>7.2f}{r['map_wrong_cells']:>7}{r['map_wrong_at_edges']:>6}"
              f"{r.get('landings_sole_wrong', ''):>7}{r.get('map_wrong_under_soles', ''):>6}"
              f"{r.get('sole_error_max_m', float('nan')):>9.3f}"
              f"{r['sim_time_s']:>7.1f}"
              f"{r['wall_s']:>8.1f}{r['real_time_factor']:>6.2f}"
              f"{'' if r['optimal_steps'] is None else r['optimal_steps']:>5}"
              f"{'' if r['optimal_ratio'] is None else format(r['optimal_ratio'], '.2f'):>6}")
        if not r["reached_goal"]:
            print(f"  {r['world']}: {r['reason']}")
    if args.cylinder:
        _print_baseline(rows, Path("(the cylinder: planner.body_ahead, body_behind 0)"))
    elif args.baseline is not None:
        _print_baseline(rows, args.baseline)
    _write(args, rows)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
