"""Benchmark ``stairkit build``: wall time per stage and peak memory against cell count.

Each size runs in a fresh subprocess (so peak RSS, ``ru_maxrss``, is that build's alone) on
a synthetic world of tiled 5 m x 5 m blocks (a staircase up and down, a wall, crates, a
hole), at the default 0.02 m resolution. Goals (issue 2): linear growth in the number of
cells; 25 M cells in under 10 s and under 4 GB.

Usage:
    python benchmarks/bench_build.py                 # 1 M, 4 M, 25 M cells
    python benchmarks/bench_build.py --sizes 1 4     # millions of cells
Prints a table and writes benchmarks/results/bench_build.json.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results" / "bench_build.json"
TILE = 5.0  # [m]


def tiled_world_yaml(n_cells: float, resolution: float = 0.02) -> str:
    """A square world of about ``n_cells`` cells made of repeated 5 m blocks."""
    side_cells = int(round(math.sqrt(n_cells)))
    side = side_cells * resolution
    tiles = max(1, int(side // TILE))
    lines = [
        "stairkit: 1",
        "name: bench",
        "map:",
        f"  resolution: {resolution}",
        f"  extent: [0.0, 0.0, {side:.2f}, {side:.2f}]",
        "  base: 0.0",
        "patches:",
    ]
    for i in range(tiles):
        for j in range(tiles):
            x, y = i * TILE, j * TILE
            lines += [
                f"  - stairs: {{start: [{x + 1.0:.2f}, {y + 2.5:.2f}], yaw: 0.0, width: 3.0, "
                "tread: 0.4, rise: 0.08, steps: 3, from: 0.0}",
                f"  - stairs: {{start: [{x + 2.2:.2f}, {y + 2.5:.2f}], yaw: 0.0, width: 3.0, "
                "tread: 0.4, rise: -0.08, steps: 3, from: 0.24}",
                f"  - {{rect: {{min: [{x + 4.0:.2f}, {y + 0.5:.2f}], "
                f"max: [{x + 4.2:.2f}, {y + 4.5:.2f}]}}, height: 1.2}}",
                f"  - {{rect: {{center: [{x + 0.6:.2f}, {y + 0.6:.2f}], size: [0.4, 0.4], "
                "yaw: 0.5}, height: 0.6}",
                f"  - {{circle: {{center: [{x + 3.4:.2f}, {y + 0.6:.2f}], radius: 0.3}}, "
                "height: hole}",
            ]
    lines += [
        "start:",
        "  left: [0.3, 2.625, 0.0]",
        "  right: [0.3, 2.375, 0.0]",
        "  support: right",
        "goal: {center: [4.6, 2.5], radius: 0.5}",
    ]
    return "\n".join(lines) + "\n"


def child(n_million: float) -> dict[str, float]:
    """Build one synthetic world in this process; return the stage timings."""
    from stairkit.export.atomic import AtomicOutput
    from stairkit.export.build_files import write_build_files
    from stairkit.maps import compute_clearance, rasterize
    from stairkit.robot import load_robot
    from stairkit.scene import build_scene
    from stairkit.world import load_world

    stages: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as tmp:
        world_file = Path(tmp) / "bench.yaml"
        world_file.write_text(tiled_world_yaml(n_million * 1e6), encoding="utf-8")
        t_start = time.perf_counter()
        t = t_start
        world = load_world(world_file)
        robot = load_robot(world.robot)
        stages["load"] = time.perf_counter() - t
        t = time.perf_counter()
        emap = rasterize(world)
        stages["rasterize"] = time.perf_counter() - t
        t = time.perf_counter()
        clearance = compute_clearance(emap, robot.planner.clearance_threshold)
        stages["clearance"] = time.perf_counter() - t
        t = time.perf_counter()
        scene = build_scene(emap, robot, world.start, name=world.name)
        stages["scene"] = time.perf_counter() - t
        t = time.perf_counter()
        with AtomicOutput(Path(tmp) / "out") as out:
            summary = write_build_files(out, world, robot, emap, clearance, scene)
        stages["write"] = time.perf_counter() - t
        for name, seconds in summary.seconds.items():
            stages[f"write {name}"] = seconds
        stages["total"] = time.perf_counter() - t_start
    stages["cells"] = float(summary.nx * summary.ny)
    stages["boxes"] = float(summary.n_boxes)
    stages["patches"] = float(len(world.patches))
    stages["peak_rss_gb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2
    return stages


def main() -> None:
    """Run every size in a subprocess, print the table, write the JSON."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=float, nargs="+", default=[1.0, 4.0, 25.0],
                        help="cell counts in millions")
    parser.add_argument("--child", type=float, default=None, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child is not None:
        print(json.dumps(child(args.child)))
        return
    rows = []
    for size in args.sizes:
        done = subprocess.run([sys.executable, __file__, "--child", str(size)],
                              capture_output=True, text=True)
        if done.returncode != 0:
            print(f"{size} M cells: failed\n{done.stderr}", file=sys.stderr)
            continue
        rows.append(json.loads(done.stdout.strip().splitlines()[-1]))
        writes = {k[6:]: v for k, v in rows[-1].items() if k.startswith("write ")}
        print(f"{size:g} M cells, write stage: "
              + ", ".join(f"{k} {v:.2f} s" for k, v in writes.items()))
    cols = ("load", "rasterize", "clearance", "scene", "write", "total")
    print(f"{'cells':>11} {'patches':>7} {'boxes':>6} " + " ".join(f"{c:>9}" for c in cols)
          + f" {'s/Mcell':>8} {'peak GB':>8}")
    for row in rows:
        print(f"{int(row['cells']):>11} {int(row['patches']):>7} {int(row['boxes']):>6} "
              + " ".join(f"{row[c]:>9.2f}" for c in cols)
              + f" {row['total'] / (row['cells'] / 1e6):>8.2f} {row['peak_rss_gb']:>8.2f}")
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps({
        "benchmark": "bench_build",
        "machine": f"{platform.machine()}, {os.cpu_count()} cores (shared with the team)",
        "python": platform.python_version(),
        "goals": {"linear": True, "25M_cells_s": 10.0, "25M_cells_gb": 4.0},
        "rows": rows,
    }, indent=2) + "\n", encoding="utf-8")
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()
