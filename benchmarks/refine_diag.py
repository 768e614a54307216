"""Why a hard world's RRT* plan stays above the optimum: the plan refinement's phases.

Per world and seed, an ``--iterations`` run of the default planner (deterministic) and its
statistics (the seed searches, the tube refinement), then the tube search
(:func:`~stairkit.planner.offline.refine.refine_plan`) re-run on that run's final plan
(``--plan seed``: on the first seed search's plan) with each bound (the dense stance field
on 4 cm blocks, or on the lattice's points), tube radius and weight (one search each; 1:
the A*), without the gap rule, for at most ``--expansions``: the tube's bound at the
start, the expansions and time to a shorter plan or a proof. With ``--optimal-budget`` the optimal
planner's plan (dense lattice) is computed too and the farthest of its footsteps from the
RRT* plan's polyline is printed (is the optimum's route inside the tube?).

    python benchmarks/refine_diag.py --worlds corridor_yaw --iterations 20000 --seeds 0 1 2
    python benchmarks/refine_diag.py --worlds three_flights --plan seed --bounds points \
        --weights 2 1.2 1 --radii 0.6 1.0

Prints one line per measurement and writes ``benchmarks/results/refine_diag.json``
(``--output`` elsewhere).
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import time
from pathlib import Path
from typing import Any

import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)
import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def _far(poses: list[np.ndarray], route: list[np.ndarray]) -> float:
    """Largest distance of a footstep of ``route`` to the polyline through ``poses`` [m]."""
    pts = np.asarray([p[:2] for p in poses], dtype=np.float64)
    worst = 0.0
    for q in route:
        best = math.inf
        for a, b in zip(pts[:-1], pts[1:]):
            d = b - a
            t = float(np.clip(np.dot(q[:2] - a, d) / max(float(np.dot(d, d)), 1e-12), 0, 1))
            best = min(best, float(np.hypot(*(a + t * d - q[:2]))))
        worst = max(worst, best)
    return worst


def main() -> None:
    """Run the diagnostic (module docstring)."""
    from stairkit.maps.prepared import prepare_world
    from stairkit.planner import PlanOptions, plan_world
    from stairkit.planner.api import world_problem
    from stairkit.planner.offline.optimal_dense import run_dense
    from stairkit.planner.offline.refine import refine_plan
    from stairkit.planner.offline.seeding import (
        DEFAULT_SEED_EXPANSIONS,
        DEFAULT_SEED_WEIGHT,
        stance_seed,
    )

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--worlds", nargs="+", required=True)
    ap.add_argument("--iterations", type=int, default=20000)
    ap.add_argument("--seeds", type=int, nargs="+", default=[0])
    ap.add_argument("--radii", type=float, nargs="+", default=[0.6])
    ap.add_argument("--bounds", nargs="+", default=["blocks", "points"])
    ap.add_argument("--weights", type=float, nargs="+", default=[1.0],
                    help="one tube search per weight (1: the A*, without the gap rule)")
    ap.add_argument("--expansions", type=int, default=20000)
    ap.add_argument("--optimal-budget", type=float, default=0.0)
    ap.add_argument("--plan", choices=("final", "seed"), default="final",
                    help="the plan the tubes are around: the run's final plan, or the "
                         "first seed search's (w = seed_weight)")
    ap.add_argument("--output", type=Path,
                    default=ROOT / "benchmarks" / "results" / "refine_diag.json")
    args = ap.parse_args()
    rows: list[dict[str, Any]] = []
    for name in args.worlds:
        prepared = prepare_world(ROOT / "worlds" / "hard" / f"{name}.yaml")
        problem, _ = world_problem(prepared.world, prepared.robot, prepared.emap,
                                   prepared.clearance, PlanOptions(criterion="steps"))
        optimum = None
        if args.optimal_budget > 0:
            opt = run_dense(problem, budget=args.optimal_budget)
            optimum = opt.poses
            print(f"{name} optimal {opt.status} steps {opt.steps} lb {opt.lower_bound} "
                  f"{opt.time_s:.1f} s", flush=True)
        for seed in args.seeds:
            t0 = time.process_time()
            out = plan_world(prepared.world, prepared.robot, prepared.emap, prepared.clearance,
                             PlanOptions(criterion="steps", iterations=args.iterations,
                                         seed=seed))
            stats = dict(out.search.stats) if out.search is not None else {}
            row: dict[str, Any] = {"world": name, "seed": seed, "iterations": args.iterations,
                                   "steps": out.n_steps if out.success else None,
                                   "cpu_s": time.process_time() - t0, "stats": stats,
                                   "tubes": []}
            print(f"{name} seed {seed} it {args.iterations}: steps {row['steps']} "
                  f"({row['cpu_s']:.1f} CPU s) "
                  + " ".join(f"{k} {v:.3g}" for k, v in sorted(stats.items())), flush=True)
            poses = out.search.poses if out.search is not None else None
            if args.plan == "seed":
                seed_plan = stance_seed(problem, None, DEFAULT_SEED_EXPANSIONS,
                                        DEFAULT_SEED_WEIGHT)
                poses = seed_plan.poses
                print(f"  seed plan (w {DEFAULT_SEED_WEIGHT:g}): {seed_plan.steps} steps, "
                      f"{seed_plan.expansions} expansions, {seed_plan.time_s:.2f} s", flush=True)
            if poses is None:
                rows.append(row)
                continue
            if optimum is not None:
                row["optimum_far_m"] = _far(poses, optimum)
                print(f"  optimum's farthest footstep from the plan: "
                      f"{row['optimum_far_m']:.2f} m", flush=True)
            for bound, radius, weight in itertools.product(args.bounds, args.radii,
                                                           args.weights):
                if True:
                    t1 = time.process_time()
                    ref = refine_plan(problem, poses, None, args.expansions, radius,
                                      gap=1 << 20, points=bound == "points",
                                      weights=(weight,))
                    tube = {"bound": bound, "radius": radius, "weight": weight,
                            "h0": ref.h0,
                            "steps": ref.steps, "proved": ref.proved,
                            "expansions": ref.expansions, "cells": ref.cells,
                            "fields_s": ref.fields_s, "time_s": ref.time_s,
                            "cpu_s": time.process_time() - t1}
                    row["tubes"].append(tube)
                    print(f"  tube {bound} r {radius} w {weight:g}: from {len(poses) - 2} "
                          f"h0 {ref.h0} -> "
                          f"{ref.steps} proved {ref.proved} exp {ref.expansions} "
                          f"cells {ref.cells} fields {ref.fields_s:.2f} s "
                          f"total {ref.time_s:.2f} s", flush=True)
            rows.append(row)
    args.output.write_text(json.dumps({"load": list(os.getloadavg()), "rows": rows},
                                      indent=1))


if __name__ == "__main__":
    main()
