"""Per swing of a walk: how far the sole gets from its reference, and which joints limit it.

Usage (from the repository root, ``PYTHONPATH=$PWD``):
    python benchmarks/swing_reach.py --world worlds/hard/building_stairs.yaml --plan P.json \
        [--mode kinematic|physics] [--mpc-loop open|closed] [--no-shape] [--tag NAME]

The plan is walked by ``run_walk`` (terrain-shaped swings unless ``--no-shape``). For every
swing it prints the largest distance of the measured sole from its reference (``kinematic``
mode: the controller alone, so the error is what the IK cannot reach; 3 cm of it is the
controller's ``swing_clearance`` bump), the largest yaw error, the CoM reference's height
over the support sole, the swing leg's joints within 0.02 rad of a limit (share of the
swing's ticks) and the lowest ankle pitch of that leg in the double support before it.
Then the walk's fall and its landing errors. Writes ``benchmarks/results/swing_reach_TAG.json``.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)
import mujoco
import numpy as np

from stairkit.cli.pipeline import prepare_world
from stairkit.planner.footsteps import load_plan
from stairkit.sim import SimOptions, landings
from stairkit.sim.run import run_walk

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"
NEAR = 0.02  # [rad] a joint this close to a limit counts as on it


def swing_rows(recording, model, poses) -> list[dict]:
    """One row per swing of ``recording`` (see the module docstring)."""
    adr = {mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j):
           (int(model.jnt_qposadr[j]), model.jnt_range[j]) for j in range(model.njnt)}
    err = recording.soles - recording.sole_ref
    rows = []
    for foot, side in enumerate(("l", "r")):
        idx = np.flatnonzero(recording.footstep[:, foot] < 0)
        if not len(idx):
            continue
        for g in np.split(idx, np.flatnonzero(np.diff(idx) > 1) + 1):
            end = min(g[-1] + 1, len(recording.time) - 1)
            to = int(recording.footstep[end, foot])
            if len(g) < 5 or to < 2:
                continue
            over = recording.com_ref[g, 2] - recording.sole_ref[g, 1 - foot, 2]
            limits = {}
            for name, (a, (lo, hi)) in adr.items():
                if name.startswith(side + "_") and lo < hi:
                    q = recording.qpos[g, a]
                    share = float(((q > hi - NEAR) | (q < lo + NEAR)).mean())
                    if share > 0:
                        limits[name[2:]] = round(share, 3)
            ds = np.flatnonzero((recording.footstep[:g[0], 0] >= 0)
                                & (recording.footstep[:g[0], 1] >= 0))
            ds = ds[ds > g[0] - 40]
            ankle = adr[side + "_ankle_p"][0]
            a, b = poses[to - 2], poses[to]
            rows.append({
                "footstep": to, "foot": side, "t": round(float(recording.time[g[0]]), 2),
                "dx": round(float(np.hypot(*(b[:2] - a[:2]))), 3),
                "dz": round(float(b[2] - a[2]), 3),
                "sole_error": round(float(np.linalg.norm(err[g, foot, :3], axis=1).max()), 4),
                "yaw_error": round(float(np.abs(err[g, foot, 3]).max()), 4),
                "com_over_support": [round(float(over.min()), 3), round(float(over.max()), 3)],
                "limits": limits,
                "ds_ankle_min": round(float(recording.qpos[ds, ankle].min()), 3)
                if len(ds) else None})
    return sorted(rows, key=lambda r: r["footstep"])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--world", required=True)
    ap.add_argument("--plan", required=True)
    ap.add_argument("--mode", default="kinematic", choices=("kinematic", "physics"))
    ap.add_argument("--mpc-loop", default="open", choices=("open", "closed"))
    ap.add_argument("--no-shape", action="store_true")
    ap.add_argument("--tag", default=None)
    args = ap.parse_args()
    prepared = prepare_world(args.world)
    plan = load_plan(args.plan)
    out = run_walk(prepared, plan, options=SimOptions(
        mode=args.mode, mpc_loop=args.mpc_loop, shape_swings=not args.no_shape))
    rec = out.result.recording
    rows = swing_rows(rec, out.walk.scene.model, plan.poses())
    print(f"{'fs':>3} {'foot':4} {'t':>6} {'dx':>5} {'dz':>6} {'sole err':>9} {'yaw':>5} "
          f"{'CoM over sup.':>13} {'DS ankle':>8}  joints on a limit (share of the swing)")
    for r in rows:
        lim = " ".join(f"{k} {v:.0%}" for k, v in r["limits"].items())
        ds = "" if r["ds_ankle_min"] is None else f"{r['ds_ankle_min']:+.2f}"
        lo, hi = r["com_over_support"]
        print(f"{r['footstep']:3d} {r['foot']:4} {r['t']:6.2f} {r['dx']:5.2f} {r['dz']:+6.2f} "
              f"{r['sole_error'] * 100:7.1f}cm {r['yaw_error']:5.2f} {lo:6.3f}-{hi:.3f} "
              f"{ds:>8}  {lim}")
    land = landings(rec)
    summary = {
        "world": args.world, "plan": args.plan, "mode": args.mode, "mpc_loop": args.mpc_loop,
        "shaped": not args.no_shape, "fall": out.fall, "reached_goal": out.reached_goal,
        "steps_done": int(out.result.metrics.steps_done), "steps": int(plan.n_steps),
        "landing_error_max": float(land.error.max()) if len(land) else None,
        "landing_yaw_max": float(land.yaw_error.max()) if len(land) else None,
        "swings": rows}
    print(f"fall: {out.fall}; {summary['steps_done']}/{summary['steps']} steps; landings "
          f"max {summary['landing_error_max']} m, {summary['landing_yaw_max']} rad")
    tag = args.tag or f"{Path(args.plan).stem}_{args.mode}_{args.mpc_loop}"
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / f"swing_reach_{tag}.json").write_text(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()
