"""Per-iteration efficiency of RRT* against the paper's (docs/results.md, issue 11 item 5).

At a fixed iteration count (default: the paper's mean iterations of a row), runs the
paper's planner (preset ``paper``) and variants that each change one thing, and prints the
success rate, the tree size per iteration and the cost, so that a difference to the
paper's success at the same iteration count can be pinned on one mechanism:

* ``paper``: the paper preset (uniform samples over the map extent, no goal bias).
* ``walkable``: samples drawn only over cells a footstep fits on (the sampling region).
* ``relocation``: the other reading of the neighbourhood N (docs/planner.md).
* ``k_mu=0``: the vertex-to-point metric without its heading term.
* ``goal_bias``: 5% of the samples in the goal disc.
* ``margin=0``: R1's footprint without its 1 cm enlargement.

``--world-file`` runs another world (e.g. a variant of a bundled one) under the paper row
of ``--world``.

    python benchmarks/iteration_efficiency.py --world ditch --row 5 --seeds 6

Writes ``benchmarks/results/iteration_efficiency_<world>.json``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

VARIANTS: dict[str, dict[str, object]] = {
    "paper": {},
    "walkable": {"sampling": "walkable"},
    "relocation": {"neighbourhood": "relocation"},
    "k_mu=0": {"k_mu": 0.0},
    "goal_bias": {"goal_bias": 0.05},
    "margin=0": {"footprint_margin": 0.0},
}
_NUMBERS = ("k_mu", "footprint_margin")


def main() -> None:
    sys.path.insert(0, str(ROOT))
    from stairkit.campaign.adapter import prepare
    from stairkit.campaign.paper import paper_iterations
    from stairkit.planner import plan_world
    from stairkit.world.sections import PAPER_PRESET

    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--world", default="ditch")
    parser.add_argument("--criterion", default="steps")
    parser.add_argument("--row", type=float, default=5.0, help="paper row budget [s]")
    parser.add_argument("--iterations", type=int, default=None)
    parser.add_argument("--seeds", type=int, default=6)
    parser.add_argument("--variants", nargs="+", default=list(VARIANTS))
    parser.add_argument("--world-file", type=Path, default=None)
    parser.add_argument("--tag", default="", help="suffix of the JSON file name")
    args = parser.parse_args()
    prepared = prepare(args.world_file or ROOT / "worlds" / f"{args.world}.yaml")
    iterations = args.iterations or paper_iterations("rrtstar", args.criterion, args.world,
                                                     args.row)
    robot = prepared.robot
    results = []
    where = args.world_file or "bundled"
    print(f"{prepared.world.name} ({where}), {args.criterion}, {iterations} iterations, "
          f"seeds 0..{args.seeds - 1}")
    print(f"{'variant':<12} {'successes':>9} {'tree/iter':>9} {'avg cost':>9} {'s/run':>7}")
    for name in args.variants:
        change = VARIANTS[name]
        numbers = {k: v for k, v in change.items() if k in _NUMBERS}
        extra = {**robot.planner.extra, **PAPER_PRESET,
                 **{k: v for k, v in change.items() if k not in _NUMBERS}}
        params = replace(robot.planner, extra=extra, **numbers)  # type: ignore[arg-type]
        variant_robot = replace(robot, planner=params)
        runs = []
        for seed in range(args.seeds):
            t0 = time.perf_counter()
            out = plan_world(prepared.world, variant_robot, prepared.emap, prepared.clearance,
                             criterion=args.criterion, iterations=iterations, seed=seed,
                             preset="default")
            runs.append({"seed": seed, "success": out.success,
                         "cost": out.cost if out.success else None,
                         "tree_size": out.tree_size, "wall_s": time.perf_counter() - t0})
        good = [r["cost"] for r in runs if r["success"]]
        ratio = sum(r["tree_size"] for r in runs) / (iterations * len(runs))
        avg = sum(good) / len(good) if good else None
        wall = sum(r["wall_s"] for r in runs) / len(runs)
        print(f"{name:<12} {len(good):>5}/{len(runs):<3} {ratio:>9.3f} "
              f"{'-' if avg is None else f'{avg:.3f}':>9} {wall:>7.2f}", flush=True)
        results.append({"variant": name, "change": change, "runs": runs,
                        "successes": len(good), "tree_per_iteration": ratio, "cost_avg": avg})
    out_path = ROOT / "benchmarks" / "results" / f"iteration_efficiency_{args.world}{args.tag}.json"
    out_path.parent.mkdir(parents=True, exist_ok=True)
    out_path.write_text(json.dumps({"date": time.strftime("%Y-%m-%d %H:%M"),
                                    "world": args.world,
                                    "world_file": str(args.world_file or ""),
                                    "criterion": args.criterion,
                                    "iterations": iterations, "results": results}, indent=1))
    print(f"-> {out_path}")


if __name__ == "__main__":
    main()
