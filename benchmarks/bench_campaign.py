"""Campaign engine throughput: runs per minute with 1 and 2 Ray workers, overhead per task.

Runs the same small campaign (``--runs`` runs of one world and criterion at a fixed
iteration count, paper preset) once with each worker count on one local Ray session, and
measures from the rows themselves (after each worker's warm-up): the span from the first
run's start to the last run's end gives runs per minute; span x workers / runs minus the
mean planning time is the engine's overhead per task (dispatch, transfer, the fsync'd
append). A second pass with a 1-iteration budget measures the overhead alone.

    python benchmarks/bench_campaign.py --world ditch --iterations 3000 --runs 24

Writes ``benchmarks/results/bench_campaign.json``. The machine is shared: say its load.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def measure(run_campaign, parse_campaign, read_rows, world: Path, iterations: int,
            runs: int, workers: int) -> dict:
    campaign = parse_campaign(
        f"campaign: 1\nname: bench\nworlds: [{world}]\ncriteria: [steps]\npresets: [paper]\n"
        f"budgets: [{{iterations: {iterations}}}]\nruns: {runs}\n")
    with tempfile.TemporaryDirectory() as folder:
        summary = run_campaign(campaign, Path(folder), workers=workers,
                               progress_every_s=1e9)
        rows = read_rows(Path(folder) / "runs.jsonl")
    span = max(r["finished"] for r in rows) - min(r["started"] for r in rows)
    plan_s = sum(r["time_s"] for r in rows) / len(rows)
    task_s = span * workers / len(rows)
    return {"workers": workers, "iterations": iterations, "runs": len(rows),
            "span_s": span, "runs_per_min": len(rows) / span * 60.0,
            "plan_s_mean": plan_s, "task_s": task_s, "overhead_s": task_s - plan_s,
            "wall_s_with_start": summary.wall_s, "warm_s": list(summary.warm_s)}


def main() -> None:
    sys.path.insert(0, str(ROOT))
    from stairkit.campaign import parse_campaign, read_rows, run_campaign
    from stairkit.campaign.engine import connect_ray

    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--world", default="ditch")
    parser.add_argument("--iterations", type=int, default=3000)
    parser.add_argument("--runs", type=int, default=24)
    parser.add_argument("--json", type=Path,
                        default=ROOT / "benchmarks" / "results" / "bench_campaign.json")
    args = parser.parse_args()
    world = ROOT / "worlds" / f"{args.world}.yaml"
    t0 = time.perf_counter()
    ray, _ = connect_ray(None, 2)
    start_s = time.perf_counter() - t0
    results = []
    try:
        for iterations in (args.iterations, 1):
            for workers in (1, 2):
                r = measure(run_campaign, parse_campaign, read_rows, world, iterations,
                            args.runs, workers)
                results.append(r)
                print(f"{workers} worker(s), {iterations:>6} iterations: "
                      f"{r['runs_per_min']:7.1f} runs/min, plan {r['plan_s_mean']:.3f} s, "
                      f"task {r['task_s']:.3f} s, overhead {r['overhead_s'] * 1000:.1f} ms "
                      "per task", flush=True)
    finally:
        ray.shutdown()
    load = os.getloadavg()
    doc = {"date": time.strftime("%Y-%m-%d %H:%M"), "world": args.world,
           "ray_start_s": start_s,
           "machine": {"platform": platform.platform(), "cpus": os.cpu_count(),
                       "loadavg": load, "note": "shared machine"},
           "results": results}
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(doc, indent=1))
    print(f"Ray start {start_s:.1f} s; load average {load[0]:.1f}; -> {args.json}")


if __name__ == "__main__":
    main()
