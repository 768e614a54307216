"""Kinematic reach of the legs over the R2 bounds: Pinocchio IK (stance solver) per corner.

For each robot, the swing sole is placed at every corner of its R2 box (dx, ell + dy, dz,
with dtheta 0 and at its bound) relative to the support sole, and the stance solver of
stairkit.robot.stance (weighted DLS on the Pinocchio model: both soles exact, CoM at the
gait's height g/eta^2 above the mean sole height, torso upright, joint limits clamped)
must reach both soles to 0.1 mm (300 Gauss-Newton iterations: with joints clamped at
their limits, 100 stopped some reachable corners short). It also bisects the longest
forward step reachable at either rise. That stance is the robot's pose at the touchdown of
a step down (the gait's moving box then stands at the mean height of the two footsteps,
stairkit/gait/timeline.py). ``--scan-heights`` repeats the corner survey over CoM
heights, which is how robots/hrp4-long's g/eta^2 was chosen. This is the evidence behind
robots/hrp4-long's widened catalogue.

    python benchmarks/ik_reach.py [--robots hrp4 hrp4-long] [--scan-heights 0.70 0.74]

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


ITERATIONS = 300


def reachable(rmodel, dx: float, lateral: float, dz: float, dtheta: float,
              com_height: float | None = None) -> bool:
    """Whether the stance right sole at 0, left sole at (dx, lateral, dz, dtheta) solves."""
    right = np.array([0.0, 0.0, 0.0, 0.0])
    left = np.array([dx, lateral, dz, dtheta])
    try:
        stance_configuration(rmodel, left, right, com_height=com_height, iterations=ITERATIONS)
    except RobotError:
        return False
    return True


def corners(p) -> list[tuple[float, float, float, float]]:
    """The R2 corners (dx, lateral, dz, dtheta) of a robot's planner parameters."""
    return list(itertools.product((-p.dx_minus, p.dx_plus), (p.ell - p.dy_minus, p.ell + p.dy_plus),
                                  (-p.dz_minus, 0.0, p.dz_plus), (0.0, p.dtheta_plus)))


def scan_heights(rmodel, heights: list[float]) -> list[dict]:
    """For each CoM height: the forward R2 corners and the catalogue's longest step, at +-dz."""
    p = rmodel.robot.planner
    x_max = float(p.primitives_right_support[:, 0].max())
    rows = []
    for h in heights:
        forward = [c for c in corners(p) if c[0] > 0 and c[2] != 0.0]
        forward += [(x_max, *c[1:]) for c in forward if x_max != c[0]]
        failed = [c for c in forward if not reachable(rmodel, *c, com_height=h)]
        rows.append({"com_height": h, "failed": failed})
        print(f"{rmodel.robot.name:10s} CoM {h:.3f} m: "
              + ("every corner reached" if not failed else
                 f"{len(failed)} failed, e.g. {failed[0]}"))
    return rows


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
    parser.add_argument("--scan-heights", nargs="+", type=float, default=[],
                        help="also survey the forward corners at these CoM heights [m]")
    args = parser.parse_args()
    report = {"date": time.strftime("%Y-%m-%d %H:%M"), "robots": {}}
    print(f"{'robot':10s} {'dx':>6s} {'lateral':>7s} {'dz':>6s} {'dtheta':>6s}  reached")
    for name in args.robots:
        robot = load_robot(name)
        rmodel = load_robot_model(robot)
        p = robot.planner
        rows = []
        for dx, lateral, dz, dth in corners(p):
            ok = reachable(rmodel, dx, lateral, dz, dth)
            rows.append({"dx": dx, "lateral": lateral, "dz": dz, "dtheta": dth, "ok": ok})
            print(f"{name:10s} {dx:6.2f} {lateral:7.2f} {dz:6.2f} {dth:6.2f}  {ok}")
        longest = {f"{dz:+.2f}": longest_forward(rmodel, p.ell, dz)
                   for dz in (-p.dz_minus, 0.0, p.dz_plus)}
        print(f"{name:10s} longest forward step at lateral {p.ell:.2f} m by rise: "
              + ", ".join(f"dz {k}: {v:.3f} m" for k, v in longest.items()))
        report["robots"][name] = {"corners": rows, "all_corners_reached":
                                  all(r["ok"] for r in rows), "longest_forward": longest,
                                  "dx_plus": p.dx_plus, "dz_plus": p.dz_plus,
                                  "catalogue_x_max": float(p.primitives_right_support[:, 0].max()),
                                  "com_height": robot.gait.com_height, "iterations": ITERATIONS,
                                  "scan": scan_heights(rmodel, args.scan_heights)}
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / "ik_reach.json").write_text(json.dumps(report, indent=2) + "\n")


if __name__ == "__main__":
    main()
