"""The first seed search alone per world: steps, expansions and CPU, deterministic.

One :func:`~stairkit.planner.offline.seeding.stance_seed` call per world (the default
planner's first search, ``seed_weight`` w = 6, bounded by ``--expansions`` only: no clock),
after the seed fields are built (their CPU printed apart). Prints the plan's steps (-1:
none), the expansions, whether the dense stance field was built (rrt22,
:mod:`~stairkit.planner.offline.seed_dense`) and the search's CPU seconds, the field's
build included. ``--set MODULE.NAME=VALUE`` overrides a constant of
``stairkit.planner.offline.MODULE`` (e.g. ``seed_dense.SEED_DENSE_FIELD=False``: main's
search before rrt22).

    python benchmarks/seed_first.py --worlds stairs_sideways switchback l_stairs
    python benchmarks/seed_first.py --worlds stairs_sideways --set seed_dense.SEED_DENSE_FIELD=False

Runs the package of the current directory (a worktree). Expansions and steps do not depend
on the machine's load; the CPU seconds do a little.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from seed_phases import override_constants


def main() -> None:
    """Run the measurement (module docstring)."""
    root = Path.cwd()
    sys.path.insert(0, str(root))
    from stairkit.maps.prepared import prepare_world
    from stairkit.planner import PlanOptions
    from stairkit.planner.api import world_problem
    from stairkit.planner.offline import seed_dense, seeding

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--worlds", nargs="+", required=True,
                    help="names in worlds/hard/ (else worlds/)")
    ap.add_argument("--expansions", type=int, default=20000)
    ap.add_argument("--weight", type=float, default=seeding.DEFAULT_SEED_WEIGHT)
    ap.add_argument("--set", nargs="*", default=[], metavar="MODULE.NAME=VALUE")
    args = ap.parse_args()
    override_constants(args.set)
    for name in args.worlds:
        path = root / "worlds" / "hard" / f"{name}.yaml"
        prepared = prepare_world(path if path.exists() else root / "worlds" / f"{name}.yaml")
        problem, _ = world_problem(prepared.world, prepared.robot, prepared.emap,
                                   prepared.clearance,
                                   PlanOptions(criterion="steps", iterations=1, seed=0))
        c0 = time.process_time()
        seeding.seed_fields(problem)
        c1 = time.process_time()
        found = seeding.stance_seed(problem, None, args.expansions, args.weight)
        c2 = time.process_time()
        print(f"world={name} steps={found.steps} expansions={found.expansions} "
              f"dense={seed_dense.held_dense(problem) is not None} fields_cpu_s={c1 - c0:.2f} "
              f"search_cpu_s={c2 - c1:.2f} set={' '.join(args.set)}", flush=True)


if __name__ == "__main__":
    main()
