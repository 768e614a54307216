"""IS-MPC per-tick time: fast path (dual active set) vs cvxpy + Clarabel, same plan.

Usage:
    python benchmarks/bench_mpc.py [--footsteps FILE] [--repeat N]

Without ``--footsteps`` the plan is a built-in staircase walk (3 treads of 8 cm up, 3
down, both feet on each tread, 12 steps). Each path runs the whole walk open loop from
rest; per tick the wall time of the whole MPC call (data update plus solve, the
``qp_solve_s`` of gait.npz) is recorded. The first tick of each path (numba load / cvxpy
canonicalization) is reported apart. A third row, ``osqp``, is the reference the issue
measured: the lifted sparse form by OSQP warm-started (eps 1e-6, ``osqp_lifted.py``), run
on its own trajectory; ``max du`` is each path's largest input difference from fast.
Two cases: the paper's parameters, and beta = 10 (the ZMP then reaches the box edges, so
the active set is exercised). Goals (issue 4): fast median <= 0.35 ms, cvxpy median
<= 10 ms. Writes ``benchmarks/results/bench_mpc.json``.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import platform
import time
from pathlib import Path

import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)
import numpy as np

from stairkit.gait import MpcSchedule, generate_gait
from stairkit.planner.footsteps import Footstep, FootstepPlan, Swing, load_plan
from stairkit.robot import Robot, load_robot

RESULTS = Path(__file__).resolve().parent / "results"


def staircase_plan(rise: float = 0.08, tread: float = 0.22, treads: int = 3,
                   half_width: float = 0.125, apex: float = 0.05) -> FootstepPlan:
    """Up ``treads`` treads and down as many, both feet on each tread."""
    heights = [rise * (k + 1) for k in range(treads)] + [rise * (treads - k - 1)
                                                          for k in range(treads)]
    centres = [(0.0, 0.0), (0.0, 0.0)]
    zs = [0.0, 0.0]
    for k, z in enumerate(heights):
        centres += [(tread * (k + 1), 0.0)] * 2
        zs += [z, z]
    poses = []
    for k, ((x, y), z) in enumerate(zip(centres, zs)):
        side = -1.0 if k % 2 == 0 else 1.0  # footsteps[0] is the right foot
        poses.append((x, y + side * half_width, z, 0.0))
    feet = ["right" if k % 2 == 0 else "left" for k in range(len(poses))]
    steps = tuple(Footstep(f, *p) for f, p in zip(feet, poses))
    arr = np.asarray(poses)
    swings = []
    s = np.linspace(0.0, 1.0, 31)
    for j in range(len(poses) - 2):
        a, b = arr[j, :3], arr[j + 2, :3]
        pts = (1 - s)[:, None] * a + s[:, None] * b
        pts[:, 2] += 4 * s * (1 - s) * (max(a[2], b[2]) + apex - 0.5 * (a[2] + b[2]))
        swings.append(Swing(j, j + 2, apex, pts))
    return FootstepPlan("bench-staircase", "", "hrp4", {}, {}, {}, steps, tuple(swings))


def run_osqp(plan: FootstepPlan, robot: Robot) -> tuple[np.ndarray, np.ndarray, float, int]:
    """Reference: OSQP warm-started on the lifted sparse form.

    Returns:
        Per-tick times [s], first inputs, whole wall time [s], ticks not ``solved``.
    """
    from osqp_lifted import OsqpLifted

    start = time.perf_counter()
    sched = MpcSchedule.from_plan(plan, robot)
    solver = OsqpLifted(sched)
    com, vel, zmp = sched.initial_state()
    times, inputs, unsolved = [], [], 0
    for k in range(sched.n_ticks + 1):
        t0 = time.perf_counter()
        u = solver.solve(k, com, vel, zmp)[0]
        times.append(time.perf_counter() - t0)
        unsolved += solver.last_status != "solved"
        inputs.append(u)
        com, vel, zmp = sched.model.integrate(com, vel, zmp, u)
    return np.array(times), np.array(inputs), time.perf_counter() - start, unsolved


def stats(samples: np.ndarray) -> dict[str, float]:
    """Median, p95 and max [ms] of per-tick times [s], first tick excluded."""
    body = samples[1:] * 1e3
    return {"median_ms": float(np.median(body)), "p95_ms": float(np.percentile(body, 95)),
            "max_ms": float(body.max()), "first_ms": float(samples[0] * 1e3)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--footsteps", type=Path, default=None)
    parser.add_argument("--repeat", type=int, default=3, help="runs of the fast path")
    args = parser.parse_args()
    paper = load_robot("hrp4")
    plan = load_plan(args.footsteps) if args.footsteps else staircase_plan()
    # Paper parameters: no inequality is active on this plan. beta = 10 lets the ZMP reach
    # the box edges, so the active-set iterations are exercised too.
    scenarios = {"paper": paper,
                 "beta10": dataclasses.replace(paper, gait=dataclasses.replace(paper.gait,
                                                                              beta=10.0))}
    doc: dict[str, object] = {"benchmark": "bench_mpc", "plan": plan.world,
                              "steps": plan.n_steps, "cpu_count": os.cpu_count(),
                              "machine_shared": True, "python": platform.python_version(),
                              "date": time.strftime("%Y-%m-%dT%H:%M:%S")}
    print(f"plan: {plan.world}, {plan.n_steps} steps")
    print(f"{'case':<8}{'path':<7}{'median ms':>11}{'p95 ms':>9}{'max ms':>9}{'first ms':>10}"
          f"{'gait s':>9}{'gait/walk':>11}{'vs fast':>12}{'max du':>10}")
    goals = {}
    for case, robot in scenarios.items():
        results, gaits = {}, {}
        for method, repeat in (("fast", max(1, args.repeat)), ("cvxpy", 1)):
            best = None
            for _ in range(repeat):
                start = time.perf_counter()
                gait = generate_gait(plan, robot, method=method)
                wall = time.perf_counter() - start
                if best is None or wall < best[0]:
                    best = (wall, gait)
            assert best is not None
            wall, gait = best
            gaits[method] = gait
            duration = float(gait.time[-1])
            results[method] = {**stats(gait.qp_solve_s), "ticks": len(gait.time),
                               "gait_wall_s": wall, "walk_s": duration,
                               "wall_over_walk": wall / duration}
        osqp_times, osqp_u, osqp_wall, osqp_unsolved = run_osqp(plan, robot)
        walk = results["fast"]["walk_s"]
        results["osqp"] = {**stats(osqp_times), "ticks": len(osqp_times),
                           "gait_wall_s": osqp_wall, "walk_s": walk,
                           "wall_over_walk": osqp_wall / walk, "ticks_not_solved": osqp_unsolved}
        osqp_agree = float(np.max(np.abs(osqp_u - gaits["fast"].zmp_vel)))
        agree = float(np.max(np.abs(gaits["fast"].zmp_vel - gaits["cvxpy"].zmp_vel)))
        ratio = results["cvxpy"]["median_ms"] / results["fast"]["median_ms"]
        for method, r in results.items():
            if method == "fast":
                tail = ""
            else:
                rel = r["median_ms"] / results["fast"]["median_ms"]
                diff = agree if method == "cvxpy" else osqp_agree
                tail = f"{rel:>11.0f}x{diff:>10.1e}"
            print(f"{case:<8}{method:<7}{r['median_ms']:>11.4f}{r['p95_ms']:>9.4f}"
                  f"{r['max_ms']:>9.3f}{r['first_ms']:>10.1f}{r['gait_wall_s']:>9.2f}"
                  f"{r['wall_over_walk']:>11.4f}{tail}")
        print(f"{case:<8}osqp: {osqp_unsolved} of {len(osqp_times)} ticks not 'solved' "
              "(iteration limit 4000 or inaccurate)")
        doc[case] = {"results": results, "cvxpy_over_fast": ratio,
                     "max_input_difference": agree, "osqp_max_input_difference": osqp_agree}
        goals[f"{case}_fast_median_le_0.35ms"] = results["fast"]["median_ms"] <= 0.35
        goals[f"{case}_cvxpy_median_le_10ms"] = results["cvxpy"]["median_ms"] <= 10.0
    doc["goals"] = goals
    print(f"walk {results['fast']['walk_s']:.1f} s, {results['fast']['ticks']} ticks; "
          "times: wall time of the whole tick (data update + solve), first tick apart")
    print("goals:", ", ".join(f"{k}: {'met' if v else 'MISSED'}" for k, v in goals.items()))
    print(f"machine: {os.cpu_count()} cores shared with other engineers; "
          f"{platform.processor() or platform.machine()}")
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "bench_mpc.json").write_text(json.dumps(doc, indent=1))
    print(f"-> {RESULTS / 'bench_mpc.json'}")


if __name__ == "__main__":
    main()
