"""The default planner's phases per world and seed: seed searches, tube, RRT*'s iterations.

One ``plan_world`` run per world and seed (a wall-time ``--budget`` or a deterministic
``--iterations`` run, minimizing steps), printing the final steps, RRT*'s iterations, the
wall and CPU seconds of the whole call (compilation of the first run included) and the
``stats`` of the seed searches and the plan refinement (``seed_first_steps``: the first
search's, w = 6; ``refine_steps``: the second's, w = 2; ``tube_*``: the tube's;
``cpu_rate``: the CPU the process got per wall second before the tube; ``tube_skipped``).
``--set MODULE.NAME=VALUE`` overrides a constant of ``stairkit.planner.offline.MODULE``
for the run (a measured alternative, e.g. ``refine.REFINE_SHORTENED_SEED=False``).

    python benchmarks/seed_phases.py --worlds stairs_sideways switchback --budget 5 \\
        --seeds 0 1 2 3 4 --output benchmarks/results/seed_phases.json
    benchmarks/half_core.sh python benchmarks/seed_phases.py ...   # about half a core

Runs the package of the current directory (a worktree), so two worktrees can be compared
in one locked run. Wall-time numbers depend on the machine's load: say it beside them
(each row records the load average).
"""

from __future__ import annotations

import argparse
import ast
import importlib
import json
import os
import sys
import time
from pathlib import Path
from typing import Any

KEYS = ("seed_first_steps", "seed_field_s", "seed_steps", "refine_steps", "tube_steps", "tube_h0",
        "tube_rounds", "tube_weight", "tube_skipped", "cpu_rate", "seed_time_s",
        "refine_time_s", "tube_time_s", "tube_fields_s", "seed_expansions",
        "refine_expansions", "tube_expansions")


def override_constants(items: list[str]) -> None:
    """Apply the ``--set`` overrides (to the module and to rrtstar's imported copy)."""
    rrtstar = importlib.import_module("stairkit.planner.offline.rrtstar")
    for item in items:
        target, value = item.split("=", 1)
        name, const = target.rsplit(".", 1)
        module = importlib.import_module(f"stairkit.planner.offline.{name}")
        if not hasattr(module, const):
            raise SystemExit(f"--set {item}: stairkit.planner.offline.{name} has no {const}")
        setattr(module, const, ast.literal_eval(value))
        if hasattr(rrtstar, const):
            setattr(rrtstar, const, ast.literal_eval(value))


def main() -> None:
    """Run the benchmark (module docstring)."""
    root = Path.cwd()
    sys.path.insert(0, str(root))
    from stairkit.maps.prepared import prepare_world
    from stairkit.planner import PlanOptions, plan_world

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--worlds", nargs="+", required=True,
                    help="names in worlds/hard/ (else worlds/)")
    ap.add_argument("--iterations", type=int, default=None)
    ap.add_argument("--budget", type=float, default=None)
    ap.add_argument("--seeds", type=int, nargs="+", default=[0])
    ap.add_argument("--set", nargs="*", default=[], metavar="MODULE.NAME=VALUE")
    ap.add_argument("--output", type=Path, default=None)
    args = ap.parse_args()
    if (args.iterations is None) == (args.budget is None):
        ap.error("give one of --budget and --iterations")
    override_constants(args.set)
    rows: list[dict[str, Any]] = []
    for name in args.worlds:
        path = root / "worlds" / "hard" / f"{name}.yaml"
        prepared = prepare_world(path if path.exists() else root / "worlds" / f"{name}.yaml")
        for seed in args.seeds:
            t0, c0 = time.perf_counter(), time.process_time()
            out = plan_world(prepared.world, prepared.robot, prepared.emap,
                             prepared.clearance,
                             PlanOptions(criterion="steps", iterations=args.iterations,
                                         budget=args.budget, seed=seed))
            stats = dict(out.search.stats) if out.search is not None else {}
            row = {"world": name, "seed": seed, "steps": out.n_steps if out.success else None,
                   "iterations": out.search.iterations if out.search is not None else 0,
                   "wall_s": time.perf_counter() - t0, "cpu_s": time.process_time() - c0,
                   "load": os.getloadavg()[0], "set": " ".join(args.set),
                   **{k: stats.get(k) for k in KEYS}}
            rows.append(row)
            print(" ".join(f"{k}={v:.3g}" if isinstance(v, float) else f"{k}={v}"
                           for k, v in row.items()), flush=True)
    if args.output is not None:
        args.output.write_text(json.dumps({"budget": args.budget,
                                           "iterations": args.iterations, "rows": rows},
                                          indent=1))


if __name__ == "__main__":
    main()
