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

``--swings``: reach **over the whole swing**, not only at touchdown. For each forward R2
bound and catalogue step (dx) and rise (dz = +dz_plus, 0, -dz_minus), a straight staircase
of such steps (``tests/fixtures/walks``: one terrace per footstep, the planner's swings,
shaped by ``stairkit.control.swing_shape`` as the walk does, the IS-MPC gait) gives the
references of every swing over two treads: at every control tick of the single support,
the support sole on its footstep, the swing sole on its reference (with the controller's
``swing_clearance`` bump and heel lift) and the CoM on the IS-MPC reference; an IK
(warm-started from the previous tick, 200 Gauss-Newton iterations, soles weighted 1000,
CoM 10, joint limits clamped) must meet the swing sole to 1 cm and the CoM to 1 cm at
every tick. Reported: the largest swing-sole and CoM residuals over the swing.

    python benchmarks/ik_reach.py [--robots hrp4 hrp4-long] [--scan-heights 0.70 0.74] [--swings]
        [--climb-heel-lift]

Prints a table and writes benchmarks/results/ik_reach.json (with ``--swings``:
ik_reach_swings.json; with ``--climb-heel-lift``, ik_reach_swings_climb_lift.json).
"""

from __future__ import annotations

import argparse
import itertools
import json
import time
from dataclasses import replace
from pathlib import Path

import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)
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


SWING_ITERATIONS = 200
SWING_TOLERANCE = 0.01  # [m] swing sole and CoM residual that counts as reached


def swing_reach(rmodel, dx: float, lateral: float, dz: float, steps: int = 6,
                climb_lift: bool = False) -> dict:
    """Whole-swing reach of a staircase of ``steps`` equal steps (see the module docstring)."""
    import pinocchio as pin

    from stairkit.control.leg_reach import LegReach
    from stairkit.control.options import ControllerOptions
    from stairkit.control.reference import SUPPORT_DOUBLE, reference_from_gait
    from stairkit.control.sole_targets import SoleTargets
    from stairkit.control.swing import toe_offset
    from stairkit.control.swing_shape import shape_plan_swings
    from stairkit.gait import generate_gait
    from stairkit.robot.kinematics import (
        clamp_joints,
        com_task,
        orientation_task,
        pose_task,
        posture_task,
        solve_dls,
        yaw_rotation,
    )
    from tests.fixtures.walks import footstep_grid, grid_plan, primitive_poses

    robot = rmodel.robot
    poses = primitive_poses(robot, [(dx, lateral, 0.0)] * steps,
                            dz=[0.0] + [dz] * (steps - 2) + [0.0])
    grid = footstep_grid(poses, tuple(robot.foot_size))
    plan = shape_plan_swings(grid_plan(poses, grid, foot_size=tuple(robot.foot_size)), grid,
                             robot).plan
    gait = generate_gait(plan, robot)
    ref = reference_from_gait(gait, rmodel.control.control_period)
    options = replace(ControllerOptions.from_control(rmodel.control, feedback=False),
                      climb_heel_lift=climb_lift)
    targets = SoleTargets(ref, options,
                          LegReach.from_model(rmodel) if options.climb_heel_lift else None)
    model, data = rmodel.model, rmodel.model.createData()
    soles = (rmodel.left_sole, rmodel.right_sole)
    torso = model.getFrameId(rmodel.torso_link)
    half = 0.5 * float(robot.foot_size[0])
    q = stance_configuration(rmodel, ref.left[0], ref.right[0], iterations=ITERATIONS)
    worst_sole, worst_com, worst_at = 0.0, 0.0, None
    for k in range(len(ref)):
        step = int(ref.step[k])
        # Solved at every tick (continuity), counted over the swings over two treads (the
        # first and last steps are flat).
        counted = ref.support[k] != SUPPORT_DOUBLE and 1 <= step <= steps - 2
        tasks_at = []
        for foot in range(2):
            now, _ = targets.target(k, foot, None)
            rot = yaw_rotation(float(now[3]))
            toe = float(targets.toe[k, foot])
            if toe:
                now[:3] += toe_offset(float(now[3]), toe, half)
                c, s = np.cos(toe), np.sin(toe)
                rot = rot @ np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
            tasks_at.append(pin.SE3(rot, now[:3].copy()))
        upright = yaw_rotation(float(0.5 * (ref.left[k, 3] + ref.right[k, 3])))

        def solve(q: np.ndarray) -> tuple[np.ndarray, float, float]:
            for _ in range(SWING_ITERATIONS):
                pin.computeJointJacobians(model, data, q)
                pin.updateFramePlacements(model, data)
                tasks = [pose_task(model, data, f, t, 1000.0)
                         for f, t in zip(soles, tasks_at, strict=True)]
                tasks.append(com_task(model, data, q, ref.com[k], 10.0))
                tasks.append(orientation_task(model, data, torso, upright, 1.0))
                tasks.append(posture_task(q, rmodel.q_nominal, rmodel.q_index,
                                          rmodel.v_index, model.nv, 1e-3))
                q = pin.integrate(model, q, solve_dls(tasks, model.nv, 1e-4))
                clamp_joints(q, rmodel.q_index, rmodel.lower, rmodel.upper)
            pin.framesForwardKinematics(model, data, q)
            sole = max(float(np.linalg.norm(data.oMf[f].translation - t.translation))
                       for f, t in zip(soles, tasks_at, strict=True))
            return q, sole, float(np.linalg.norm(pin.centerOfMass(model, data, q)
                                                 - ref.com[k]))

        q, sole, com = solve(q)
        if counted and max(sole, com) > SWING_TOLERANCE:
            # Warm starts can stall on a straight knee: retry from the nominal posture
            # with the base over the soles' midpoint (the stance solver's start).
            fresh = rmodel.q_nominal.copy()
            fresh[3:7] = pin.Quaternion(upright).coeffs()
            pin.framesForwardKinematics(model, data, fresh)
            mid = 0.5 * (tasks_at[0].translation + tasks_at[1].translation)
            fresh[:3] += mid - 0.5 * (data.oMf[soles[0]].translation
                                      + data.oMf[soles[1]].translation)
            q2, sole2, com2 = solve(fresh)
            if max(sole2, com2) < max(sole, com):
                q, sole, com = q2, sole2, com2
        if not counted:
            continue
        if max(sole, com) > max(worst_sole, worst_com):
            worst_at = round(float(ref.time[k]), 2)
        worst_sole, worst_com = max(worst_sole, sole), max(worst_com, com)
    return {"dx": dx, "lateral": lateral, "dz": dz, "sole_residual": worst_sole,
            "com_residual": worst_com, "worst_at_s": worst_at,
            "ok": worst_sole <= SWING_TOLERANCE and worst_com <= SWING_TOLERANCE}


def swing_survey(rmodel, climb_lift: bool = False) -> list[dict]:
    """:func:`swing_reach` of the forward R2 bound and catalogue steps at every rise."""
    p = rmodel.robot.planner
    x_max = float(p.primitives_right_support[:, 0].max())
    rows = []
    for dx in sorted({x_max, float(p.dx_plus)}):
        for dz in (float(p.dz_plus), 0.0, -float(p.dz_minus)):
            row = swing_reach(rmodel, dx, float(p.ell), dz, climb_lift=climb_lift)
            rows.append(row)
            print(f"{rmodel.robot.name:10s} swing dx {dx:.2f} lateral {p.ell:.2f} dz {dz:+.2f}: "
                  f"sole residual {row['sole_residual'] * 100:.1f} cm, CoM "
                  f"{row['com_residual'] * 100:.1f} cm (t {row['worst_at_s']} s) "
                  f"{'reached' if row['ok'] else 'NOT reached'}")
    return rows


def main() -> None:
    """Run the reach survey and print the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", nargs="+", default=["hrp4", "hrp4-long"])
    parser.add_argument("--scan-heights", nargs="+", type=float, default=[],
                        help="also survey the forward corners at these CoM heights [m]")
    parser.add_argument("--swings", action="store_true",
                        help="also test the reach over whole swings of straight staircases")
    parser.add_argument("--climb-heel-lift", action="store_true",
                        help="swings with the heel lift before a climb sized from the leg's "
                             "reach (ControllerOptions.climb_heel_lift)")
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
                                  "scan": scan_heights(rmodel, args.scan_heights),
                                  "climb_heel_lift": args.climb_heel_lift,
                                  "swings": swing_survey(rmodel, args.climb_heel_lift)
                                  if args.swings else []}
    RESULTS.mkdir(exist_ok=True)
    name = ("ik_reach_swings_climb_lift.json" if args.climb_heel_lift else
            "ik_reach_swings.json") if args.swings else "ik_reach.json"
    (RESULTS / name).write_text(json.dumps(report, indent=2) + "\n")


if __name__ == "__main__":
    main()
