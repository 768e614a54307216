"""Benchmark the on-line walk of §4 (kinematic mode): replan times, success, map quality.

Each world is walked with the planner's budget of one step (T_ss + T_ds = 1 s, the
paper's ΔT^j) or the budget given. Speed goal: every replan made while walking fits in
one step (``mean s``/``max s``; searches while standing still, §4.5, are counted apart:
``still``). Map quality:
the fraction of known cells of the final map, and the known cells farther than z-bar
(0.02 m) from the true heights at the end of the walk (events applied).

Usage:
    python benchmarks/bench_online.py                        # the three test worlds
    python benchmarks/bench_online.py worlds/maze.yaml --budget 1.0
Prints a table and writes benchmarks/results/bench_online.json.
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np

from stairkit.cli.pipeline import prepare_world
from stairkit.maps import rasterize
from stairkit.sim.online import run_online_walk

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results" / "bench_online.json"
DEFAULT_WORLDS = [ROOT / "tests" / "data" / name for name in
                  ("flat_small.yaml", "online_block.yaml", "stairs_small.yaml")]


def bench(path: Path, budget: float | None, seed: int) -> dict[str, object]:
    """One on-line walk of ``path``: its numbers."""
    prepared = prepare_world(path)
    clock = time.perf_counter()
    walk = run_online_walk(prepared, prepared.robot, budget=budget, seed=seed)
    wall = time.perf_counter() - clock
    truth = rasterize(prepared.world, at=float("inf"))
    heights, true = walk.final_map.heights, truth.heights
    known = ~np.isnan(heights)
    both = known & np.isfinite(heights) & np.isfinite(true)
    wrong = (both & (np.abs(heights - true) > 0.02)) | (known & (np.isinf(heights)
                                                                 != np.isinf(true)))
    kinds = {k: walk.plan_kinds.count(k) for k in sorted(set(walk.plan_kinds))}
    stepping = ~np.array(walk.standstill)
    replan = walk.replan_time_s[stepping]
    return {
        "world": prepared.world.name, "reached_goal": walk.reached_goal,
        "steps": walk.executed.n_steps, "replans": walk.replans, "kinds": kinds,
        "standstill_replans": int((~stepping).sum()),
        "standstill_max_s": float(walk.replan_time_s[~stepping].max()) if (~stepping).any()
        else 0.0,
        "replan_mean_s": float(replan.mean()), "replan_max_s": float(replan.max()),
        "walk_time_s": float(walk.time[-1]) if len(walk.time) else 0.0, "wall_s": wall,
        "known_fraction": float(known.mean()), "wrong_cells": int(wrong.sum()),
        "known_cells": int(known.sum()),
        "landing_error_max_m": float(walk.landing_errors.max()) if walk.landing_errors.size
        else 0.0,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("worlds", nargs="*", type=Path, default=DEFAULT_WORLDS)
    parser.add_argument("--budget", type=float, default=None, help="[s] per replan")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rows = [bench(path, args.budget, args.seed) for path in args.worlds]
    header = (f"{'world':<16}{'goal':>6}{'steps':>7}{'replans':>9}{'mean s':>9}{'max s':>8}"
              f"{'still':>6}{'walk s':>8}{'wall s':>8}{'known':>7}{'wrong':>7}  kinds")
    print(header)
    for r in rows:
        print(f"{r['world']:<16}{str(r['reached_goal']):>6}{r['steps']:>7}{r['replans']:>9}"
              f"{r['replan_mean_s']:>9.3f}{r['replan_max_s']:>8.3f}{r['standstill_replans']:>6}"
              f"{r['walk_time_s']:>8.1f}"
              f"{r['wall_s']:>8.1f}{r['known_fraction']:>7.2f}{r['wrong_cells']:>7}  "
              f"{r['kinds']}")
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps({
        "machine": platform.platform(), "python": platform.python_version(),
        "budget_s": args.budget, "seed": args.seed, "rows": rows,
        "note": "shared 2-core machine; kinematic mode; raycast camera unless MUJOCO_GL set",
    }, indent=2) + "\n")
    print(f"wrote {RESULTS.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
