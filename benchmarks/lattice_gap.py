"""Why a checker-valid plan is shorter than the dense lattice's optimum: each step asked.

``python benchmarks/lattice_gap.py PLAN_DIR [PLAN_DIR ...] [--json OUT]``

Each ``PLAN_DIR`` holds a ``footsteps.json`` written by ``stairkit plan`` (RRT*: its
footsteps lie anywhere, not on the lattice's 2 cm / 0.1 rad grid). The plan is checked
(``stairkit check``'s :func:`~stairkit.planner.checker.check_plan`), then every footstep
but the start's two is snapped to the nearest lattice pose (as the lattice snaps its
landings: :func:`~stairkit.planner.offline.optimal_dense_kernel.snap_pose`) and each step
of the snapped plan is asked by the dense lattice's own kernels (the code path the A* runs):

* ``R1``: R1 at the snapped landing (:func:`~stairkit.planner.offline.dense_steps.
  footstep_fits`); where it fails, whether some lattice pose one grid step away (x, y, yaw
  each -1, 0, +1 quantum) passes R1 (``R1 near``);
* ``R2`` / ``body`` / ``swing``: :func:`~stairkit.planner.offline.dense_steps.step_test`
  of the snapped step (R2, the body volume, the swing between snapped poses);
* ``edge``: whether one of the lattice's steps (:func:`~stairkit.planner.offline.
  dense_steps.dense_primitives`, landing snapped and adjusted:
  :func:`~stairkit.planner.offline.optimal_dense_kernel.dense_successor`) lands on the
  snapped footstep from the snapped support: the A*'s edge set;
* ``h``: the dense stance field on the points at the snapped support and the steps the plan
  still takes from there (``left``): h > left means the field rules the snapped plan out.

Prints one table per plan and a summary: how many steps each test rejects.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import sys
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from stairkit.cli.pipeline import prepare_world  # noqa: E402
from stairkit.planner import check_plan, load_plan  # noqa: E402
from stairkit.planner.api import world_problem  # noqa: E402
from stairkit.planner.kernels.dense_field import dense_field_hops_reference  # noqa: E402
from stairkit.planner.offline.dense_steps import footstep_fits, step_test  # noqa: E402
from stairkit.planner.offline.optimal_dense import dense_lattice  # noqa: E402
from stairkit.planner.offline.optimal_dense_kernel import (  # noqa: E402
    POS_QUANTUM,
    YAW_QUANTUM,
    dense_successor,
    snap_pose,
)

_CODES = {-1.0: "R2", -2.0: "body", -3.0: "swing"}


def _r1(lat, pose: np.ndarray) -> bool:
    """R1 at a footstep (x, y, z, yaw), z finite."""
    return bool(math.isfinite(pose[2]) and footstep_fits(lat.terrain, lat.search, *pose))


def _near_r1(lat, pose: np.ndarray) -> bool:
    """Does some lattice pose one quantum from ``pose`` (x, y, yaw) pass R1?"""
    t = lat.terrain
    for di, dj, da in itertools.product((-1, 0, 1), repeat=3):
        p = np.array(snap_pose(t.heights, t.x0, t.y0, t.res, pose[0] + di * POS_QUANTUM,
                               pose[1] + dj * POS_QUANTUM, pose[3] + da * YAW_QUANTUM))
        if _r1(lat, p[[0, 1, 2, 3]]):
            return True
    return False


def _is_edge(lat, sup: np.ndarray, foot: int, target: np.ndarray) -> bool:
    """Does one of the lattice's steps from ``sup`` land on ``target`` (x, y, yaw)?"""
    prims = lat.prim_right if foot == 1 else lat.prim_left
    for prim in prims:
        ok, _, cx, cy, _, cyaw = dense_successor(lat.terrain, lat.search, sup, foot, prim)
        if (ok and abs(cx - target[0]) < 1e-9 and abs(cy - target[1]) < 1e-9
                and abs(math.remainder(cyaw - target[3], 2 * math.pi)) < 1e-9):
            return True
    return False


def diagnose(plan_dir: Path) -> dict[str, Any]:
    """Every step of the plan in ``plan_dir`` asked by the dense lattice (module docstring)."""
    data = json.loads((plan_dir / "footsteps.json").read_text())
    world_path = ROOT / "worlds" / "hard" / f"{data['world']}.yaml"
    prepared = prepare_world(str(world_path))
    plan = load_plan(plan_dir / "footsteps.json")
    report = check_plan(plan, prepared.emap, prepared.robot.planner,
                        tuple(prepared.world.goal.center), float(prepared.world.goal.radius),
                        prepared.robot.foot_size)
    problem, _ = world_problem(prepared.world, prepared.robot, prepared.emap,
                               prepared.clearance)
    lat = dense_lattice(problem, points=True)
    t = lat.terrain
    poses = np.asarray(plan.poses(), dtype=np.float64)
    feet = [0 if f == "left" else 1 for f in plan.feet()]
    snapped = poses.copy()
    for j in range(2, len(poses)):
        snapped[j] = snap_pose(t.heights, t.x0, t.y0, t.res, poses[j, 0], poses[j, 1],
                               poses[j, 3])
    n_steps = len(poses) - 2
    rows = []
    for j in range(2, len(poses)):
        sup, swg, tgt = snapped[j - 1], snapped[j - 2], snapped[j]
        foot = feet[j - 1]
        r1 = _r1(lat, tgt)
        apex = float(step_test(t, lat.search, swg, sup, foot, tgt)) if r1 else float("nan")
        h = dense_field_hops_reference(lat.dense, float(tgt[0]), float(tgt[1]),
                                       float(tgt[3]), feet[j])
        rows.append({
            "step": j - 1, "foot": "left" if feet[j] == 0 else "right",
            "raw": [round(float(v), 4) for v in poses[j]],
            "snap_err_m": round(float(math.hypot(*(poses[j, :2] - tgt[:2]))), 4),
            "snap_err_rad": round(abs(math.remainder(poses[j, 3] - tgt[3], 2 * math.pi)), 4),
            "R1": r1, "R1_near": r1 or _near_r1(lat, tgt),
            "step_test": "ok" if apex >= 0 else ("-" if not r1 else _CODES[apex]),
            "edge": _is_edge(lat, sup, foot, tgt),
            "h": h, "left": n_steps - (j - 1),
        })
    return {"plan": str(plan_dir), "world": data["world"], "steps": n_steps,
            "checked": report.ok, "check": report.message, "rows": rows}


def _print(d: dict[str, Any]) -> None:
    print(f"\n## {d['world']}: {d['steps']} steps, check: {d['check']}")
    print("| step | foot | snap err [cm, rad] | R1 | R1 near | R2/body/swing | edge | h | left |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in d["rows"]:
        print(f"| {r['step']} | {r['foot']} | {100 * r['snap_err_m']:.1f}, "
              f"{r['snap_err_rad']:.3f} | {'ok' if r['R1'] else 'FAIL'} | "
              f"{'ok' if r['R1_near'] else 'FAIL'} | {r['step_test']} | "
              f"{'yes' if r['edge'] else 'no'} | {r['h']} | {r['left']} |")
    rs = d["rows"]
    print(f"R1 fails at the snapped pose: {sum(not r['R1'] for r in rs)} of {len(rs)} "
          f"(no R1 pose one quantum away: {sum(not r['R1_near'] for r in rs)}); "
          f"R2/body/swing fail: "
          + ", ".join(f"{c} {sum(r['step_test'] == c for r in rs)}"
                      for c in ("R2", "body", "swing"))
          + f"; not a lattice edge: {sum(not r['edge'] for r in rs)}; "
          f"h > steps left: {sum(r['h'] > r['left'] for r in rs)}")


def main() -> None:
    """Diagnose each plan folder; print the tables; optionally write JSON."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("plans", nargs="+", type=Path, help="folders holding footsteps.json")
    ap.add_argument("--json", type=Path, default=None, help="write the rows here")
    args = ap.parse_args()
    out = []
    for p in args.plans:
        d = diagnose(p)
        _print(d)
        out.append(d)
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()
