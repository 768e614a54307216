"""Start-up and first-run costs: --help, each command's first output line, cold compiles.

Usage (from the repository root; ``--tree`` measures another checkout the same way, so a
baseline and the working tree run side by side on the same machine)::

    PYTHONPATH=$PWD python benchmarks/bench_startup.py [--tree DIR] [--cold] [--readme]

Rows:

- ``python -c pass`` and ``python -m stairkit --help``: wall time (median of 3).
- per command: wall time to the first line on stdout or stderr, and to the end, of a
  small run (``tests/data/flat_small.yaml``, ``--iterations 300``), warm numba cache.
- ``--cold``: CPU seconds of compiling each kernel family on an empty ``NUMBA_CACHE_DIR``
  (maps: the clearance transform of a small map; gait: the IS-MPC tick kernel), measured
  in a fresh interpreter (CPU time, so that a busy machine inflates it less than wall).
- ``--readme``: first run (cold cache) and second run of ``stairkit simulate
  worlds/maze.yaml``, wall and CPU seconds (minutes of work).

Prints a table and writes ``benchmarks/results/bench_startup.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
WORLD = "tests/data/flat_small.yaml"

_MAPS = """
import time, numpy as np
from stairkit.maps.clearance import compute_clearance
from stairkit.maps.elevation import ElevationMap
heights = np.zeros((60, 80), np.float32); heights[20:30, 20:30] = 0.5
emap = ElevationMap(heights, np.array([0.0, 0.0]), 0.02)
c = time.process_time(); compute_clearance(emap, 0.16); print(time.process_time() - c)
"""
_GAIT_NEW = """
import time
from stairkit.gait.mpc_fast import warm_up
c = time.process_time(); warm_up(); print(time.process_time() - c)
"""
_GAIT_OLD = """
import sys, time
sys.path.insert(0, "tests/gait")
from plans import straight_walk
from stairkit.robot import load_robot
from stairkit.gait.mpc_fast import FastMpc
from stairkit.gait.schedule import MpcSchedule
from stairkit.gait.timeline import Timeline
import numpy as np
robot = load_robot("hrp4")
plan = straight_walk(2)
from stairkit.gait import generate_gait
c = time.process_time(); generate_gait(plan, robot); print(time.process_time() - c)
"""


def _env(tree: Path, cache: str | None = None) -> dict[str, str]:
    env = dict(os.environ, PYTHONPATH=str(tree))
    if cache is not None:
        env["NUMBA_CACHE_DIR"] = cache
    return env


def _wall(argv: list[str], tree: Path, repeat: int = 3) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        subprocess.run(argv, cwd=tree, env=_env(tree), capture_output=True, check=False)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def _first_line(argv: list[str], tree: Path, out: Path) -> tuple[float, float, int]:
    """(seconds to the first output line, seconds to the end, exit code)."""
    start = time.perf_counter()
    proc = subprocess.Popen(argv + ["-o", str(out)] if "-o" not in argv else argv, cwd=tree,
                            env=_env(tree), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)
    assert proc.stdout is not None
    first = None
    for _ in proc.stdout:
        if first is None:
            first = time.perf_counter() - start
    code = proc.wait()
    end = time.perf_counter() - start
    return (first if first is not None else end), end, code


def _cpu_of(snippet: str, tree: Path, cache: str) -> float | None:
    done = subprocess.run([sys.executable, "-c", snippet], cwd=tree, env=_env(tree, cache),
                          capture_output=True, text=True, check=False)
    try:
        return float(done.stdout.strip().splitlines()[-1])
    except (IndexError, ValueError):
        return None


def _timed_run(argv: list[str], tree: Path, cache: str | None) -> dict[str, float]:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(argv, cwd=tree, env=_env(tree, cache), capture_output=True,
                          check=False)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"wall_s": round(wall, 2), "cpu_s": round(cpu, 2), "exit": done.returncode}


def main() -> None:
    """Measure and print the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tree", type=Path, default=ROOT, help="checkout to measure")
    parser.add_argument("--cold", action="store_true", help="cold-cache compile CPU times")
    parser.add_argument("--readme", action="store_true", help="the README command, twice")
    args = parser.parse_args()
    tree = args.tree.resolve()
    py = sys.executable
    rows: dict[str, object] = {"tree": str(tree)}
    rows["python -c pass [s]"] = round(_wall([py, "-c", "pass"], tree), 3)
    rows["stairkit --help [s]"] = round(_wall([py, "-m", "stairkit", "--help"], tree), 3)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        commands = {
            "build": [py, "-m", "stairkit", "build", WORLD],
            "plan": [py, "-m", "stairkit", "plan", WORLD, "--iterations", "300"],
            "gait": [py, "-m", "stairkit", "gait", WORLD, "--iterations", "300"],
        }
        for name, argv in commands.items():
            _first_line(argv, tree, out / name)  # warm the numba cache of this tree
            first, end, code = _first_line(argv, tree, out / name)
            rows[f"{name}: first line / end [s]"] = [round(first, 2), round(end, 2), code]
        if args.cold:
            for label, snippet in (("maps", _MAPS), ("gait (tick kernel)", _GAIT_NEW)):
                cache = tempfile.mkdtemp(prefix="nb_", dir=tmp)
                rows[f"cold compile CPU, {label} [s]"] = _cpu_of(snippet, tree, cache)
            cache = tempfile.mkdtemp(prefix="nb_", dir=tmp)
            rows["cold first gait CPU (compile + 2-step walk) [s]"] = _cpu_of(_GAIT_OLD, tree,
                                                                              cache)
        if args.readme:
            cache = tempfile.mkdtemp(prefix="nb_", dir=tmp)
            argv = [py, "-m", "stairkit", "simulate", "worlds/maze.yaml", "-o", str(out / "m")]
            rows["README command, first run (cold cache)"] = _timed_run(argv, tree, cache)
            rows["README command, second run"] = _timed_run(argv, tree, cache)
    width = max(len(k) for k in rows)
    for key, value in rows.items():
        print(f"{key:<{width}}  {value}")
    results = ROOT / "benchmarks" / "results"
    results.mkdir(parents=True, exist_ok=True)
    name = "bench_startup.json" if tree == ROOT else "bench_startup_baseline.json"
    (results / name).write_text(json.dumps(rows, indent=1) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
