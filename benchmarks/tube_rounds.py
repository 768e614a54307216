"""What each of the tube's weighted searches does on the seed searches' plan, per world.

Deterministic: the two seed searches with the bounds of an ``--iterations N`` run
(:func:`~stairkit.planner.offline.seed_bounds.seed_bounds`), then the tube around their
plan (:func:`~stairkit.planner.offline.refine.tube_lattice`) searched at each
``--weights`` in turn (each bounded by the shortest plan so far, at most ``--expansions``
each, :func:`~stairkit.planner.offline.refine.tube_search`), printing the steps, the
expansions and the CPU seconds of each round (the first world's include compilation).

    python benchmarks/tube_rounds.py --worlds corridor_135 l_stairs stairs_head_on
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path


def main() -> None:
    """Run the diagnostic (module docstring)."""
    root = Path.cwd()
    sys.path.insert(0, str(root))
    from stairkit.maps.prepared import prepare_world
    from stairkit.planner import PlanOptions
    from stairkit.planner.api import world_problem
    from stairkit.planner.offline.refine import REFINE_RADIUS, tube_lattice, tube_search
    from stairkit.planner.offline.seeding import anytime_seed, seed_bounds, seed_options

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--worlds", nargs="+", required=True, help="names in worlds/hard/")
    ap.add_argument("--iterations", type=int, default=20000)
    ap.add_argument("--weights", type=float, nargs="+", default=[2.0, 1.2])
    ap.add_argument("--expansions", type=int, default=8000)
    args = ap.parse_args()
    for name in args.worlds:
        prepared = prepare_world(root / "worlds" / "hard" / f"{name}.yaml")
        problem, _ = world_problem(prepared.world, prepared.robot, prepared.emap,
                                   prepared.clearance, PlanOptions(criterion="steps"))
        cap, weight, share = seed_options(problem)
        bounds = seed_bounds(cap, share, None, args.iterations)
        seed, stats = anytime_seed(problem, None, bounds.expansions, weight, None,
                                   bounds.first_expansions)
        if seed.poses is None:
            print(f"{name}: no seed plan", flush=True)
            continue
        t0 = time.process_time()
        tube = tube_lattice(problem, seed.poses, REFINE_RADIUS)
        out = [f"{name}: seeds {stats['seed_first_steps']}/{stats['refine_steps']} -> "
               f"{seed.steps}, tube bound {tube.h0}, fields {time.process_time() - t0:.2f} "
               "CPU s"]
        bound = seed.steps
        for w in args.weights:
            t1 = time.process_time()
            found, ran, status = tube_search(tube, bound, None, args.expansions, w)
            steps = len(found) - 2 if found is not None else -1
            out.append(f"w {w:g}: {status} {steps} steps, {ran} expansions, "
                       f"{time.process_time() - t1:.2f} CPU s")
            if found is None:
                break
            bound = min(bound, steps)
        print(" | ".join(out), flush=True)


if __name__ == "__main__":
    main()
