"""How far the measured CoM of the servoed robot trails its reference (``com_lag``).

Usage (from the repository root, ``PYTHONPATH=$PWD``):
    python benchmarks/com_lag.py [--kinds flat,rises,stones] [--seeds 0,1] [--steps 12]
        [--stairs] [--out com_lag.json]

Each walk runs in physics, IS-MPC open loop (the reference is the gait computed before
the walk). For delays of 0-120 ms, in steps of one control period, it prints the rms of
the horizontal distance between the measured CoM at ``t`` and the reference at
``t - delay``; the delay with the least rms is the walk's lag. The robust suite's random
walks are hrp4's; ``--stairs`` adds hrp4-long's walks of building_stairs' three stored
plans. Writes ``benchmarks/results/com_lag.json`` (or ``--out``).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

import _checkout  # noqa: E402, F401  (this checkout's stairkit first on sys.path)
from bench_simulate import SETTINGS, _Walk  # noqa: E402

from stairkit.robot import load_robot  # noqa: E402
from stairkit.robot.model import load_robot_model  # noqa: E402

RESULTS = ROOT / "benchmarks" / "results"
DATA = ROOT / "tests" / "sim" / "data"
MAX_DELAY = 12  # control periods


def lag_rms(time: np.ndarray, com: np.ndarray, ref: np.ndarray, period: float
            ) -> list[float]:
    """rms [m] of ``|com(t) - ref(t - d)|`` (x, y) for ``d = 0 .. MAX_DELAY`` periods.

    Only ticks after the first second and before the last second count (the robot
    stands still there).
    """
    lo = int(round(1.0 / period)) + MAX_DELAY
    hi = len(time) - int(round(1.0 / period))
    out = []
    for d in range(MAX_DELAY + 1):
        e = com[lo:hi, :2] - ref[lo - d:hi - d, :2]
        out.append(float(np.sqrt((e ** 2).sum(axis=1).mean())))
    return out


def _random_rows(kinds: list[str], seeds: list[int], steps: int) -> list[dict]:
    from stairkit.sim import WalkSimulator
    from stairkit.sim.options import SimOptions

    robot = load_robot("hrp4")
    rmodel = load_robot_model(robot)
    rows = []
    for kind in kinds:
        for seed in seeds:
            walk = _Walk(robot, rmodel, kind, seed, steps)
            sim = WalkSimulator(walk.scene, rmodel, SimOptions(**SETTINGS["open"]["sim"]))
            sim.feed(walk.reference)
            rec = sim.run().recording
            rows.append(_row(f"hrp4 {kind}-{seed}", rec, rmodel.control.control_period))
    return rows


def _stairs_rows() -> list[dict]:
    from stairkit.cli.pipeline import prepare_world
    from stairkit.planner.footsteps import load_plan
    from stairkit.sim import SimOptions
    from stairkit.sim.run import run_walk

    prepared = prepare_world(ROOT / "worlds" / "hard" / "building_stairs.yaml")
    rows = []
    for name in ("optimal", "rrtstar_22", "rrtstar_24"):
        out = run_walk(prepared, load_plan(DATA / f"building_stairs_{name}.json"),
                       options=SimOptions(mode="physics"))
        period = out.walk.reference.period
        rows.append(_row(f"hrp4-long building_stairs {name}", out.result.recording, period))
    return rows


def _row(name: str, rec, period: float) -> dict:
    rms = lag_rms(rec.time, rec.com, rec.com_ref, period)
    best = int(np.argmin(rms))
    return {"walk": name, "period_s": period, "lag_s": round(best * period, 3),
            "rms_at_lag_m": round(rms[best], 4), "rms_at_0_m": round(rms[0], 4),
            "rms_m": [round(r, 4) for r in rms]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kinds", default="flat,rises,stones")
    ap.add_argument("--seeds", default="0,1")
    ap.add_argument("--steps", type=int, default=12)
    ap.add_argument("--stairs", action="store_true")
    ap.add_argument("--out", default="com_lag.json")
    args = ap.parse_args()
    try:
        kinds = [k for k in args.kinds.split(",") if k]
        seeds = [int(s) for s in args.seeds.split(",") if s]
    except ValueError as exc:
        ap.exit(2, f"com_lag: bad --seeds: {exc}\n")
    rows = _random_rows(kinds, seeds, args.steps)
    if args.stairs:
        rows += _stairs_rows()
    print(f"{'walk':36s} {'lag':>6s} {'rms at lag':>11s} {'rms at 0':>9s}")
    for r in rows:
        print(f"{r['walk']:36s} {1000 * r['lag_s']:4.0f}ms {100 * r['rms_at_lag_m']:9.2f}cm "
              f"{100 * r['rms_at_0_m']:7.2f}cm")
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / args.out).write_text(json.dumps({"rows": rows}, indent=1) + "\n")


if __name__ == "__main__":
    main()
