"""Kinematic reach of the legs over the R2 bounds: Pinocchio IK (stance solver) per corner.

For each robot, the swing sole is placed at every corner of its R2 box (dx, ell + dy, dz,
with dtheta 0 and at its bound) relative to the support sole, and the stance solver of
stairkit.robot.stance (weighted DLS on the Pinocchio model: both soles exact, CoM at the
gait's height g/eta^2 above the mean sole height, torso upright, joint limits clamped)
must reach both soles to 0.1 mm. It also bisects the longest forward step reachable at
the largest rise. This is the evidence behind robots/hrp4-long's widened catalogue.

    python benchmarks/ik_reach.py [--robots hrp4 hrp4-long]

Prints a table and writes benchmarks/results/ik_reach.json.
"""

from __future__ import annotations

import argparse
import itertools
import json
import time
from pathlib import Path

import numpy as np

from stairkit.errors import RobotError
from stairkit.robot import load_robot
from stairkit.robot.model import load_robot_model
from stairkit.robot.stance import stance_configuration

RESULTS = Path(__file__).resolve().parent / "results"


def reachable(rmodel, dx: float, lateral: float, dz: float, dtheta: float) -> bool:
    """Whether the stance right sole at 0, left sole at (dx, lateral, dz, dtheta) solves."""
    right = np.array([0.0, 0.0, 0.0, 0.0])
    left = np.array([dx, lateral, dz, dtheta])
    try:
        stance_configuration(rmodel, left, right)
    except RobotError:
        return False
    return True


def longest_forward(rmodel, lateral: float, dz: float, hi: float = 0.6) -> float:
    """Bisect the longest forward step reachable at the given lateral offset and rise [m]."""
    lo = 0.0
    if not reachable(rmodel, lo, lateral, dz, 0.0):
        return float("nan")
    for _ in range(12):
        mid = 0.5 * (lo + hi)
        if reachable(rmodel, mid, lateral, dz, 0.0):
            lo = mid
        else:
            hi = mid
    return lo


def main() -> None:
    """Run the reach survey and print the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", nargs="+", default=["hrp4", "hrp4-long"])
    args = parser.parse_args()
    report = {"date": time.strftime("%Y-%m-%d %H:%M"), "robots": {}}
    print(f"{'robot':10s} {'dx':>6s} {'lateral':>7s} {'dz':>6s} {'dtheta':>6s}  reached")
    for name in args.robots:
        robot = load_robot(name)
        rmodel = load_robot_model(robot)
        p = robot.planner
        rows = []
        for dx, dy, dz, dth in itertools.product(
                (-p.dx_minus, p.dx_plus), (-p.dy_minus, p.dy_plus), (-p.dz_minus, 0.0, p.dz_plus),
                (0.0, p.dtheta_plus)):
            ok = reachable(rmodel, dx, p.ell + dy, dz, dth)
            rows.append({"dx": dx, "lateral": p.ell + dy, "dz": dz, "dtheta": dth, "ok": ok})
            print(f"{name:10s} {dx:6.2f} {p.ell + dy:7.2f} {dz:6.2f} {dth:6.2f}  {ok}")
        longest = {f"{dz:+.2f}": longest_forward(rmodel, p.ell, dz)
                   for dz in (-p.dz_minus, 0.0, p.dz_plus)}
        print(f"{name:10s} longest forward step at lateral {p.ell:.2f} m by rise: "
              + ", ".join(f"dz {k}: {v:.3f} m" for k, v in longest.items()))
        report["robots"][name] = {"corners": rows, "all_corners_reached":
                                  all(r["ok"] for r in rows), "longest_forward": longest,
                                  "dx_plus": p.dx_plus, "dz_plus": p.dz_plus,
                                  "catalogue_x_max": float(p.primitives_right_support[:, 0].max())}
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / "ik_reach.json").write_text(json.dumps(report, indent=2) + "\n")


if __name__ == "__main__":
    main()
