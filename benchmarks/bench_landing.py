"""Where the landing error comes from: swing tracking (IK), base drift, servo lag, slip.

Usage (from the repository root, ``PYTHONPATH=$PWD``):
    python benchmarks/bench_landing.py [--walks rises,turns,backward,lateral] [--mpc-loop L]
    python benchmarks/bench_landing.py --world worlds/hard/building_stairs.yaml --plan P.json

Walks (hand-written catalogue primitives, tests/fixtures/walks.py): ``rises`` (staggered
feet up three 0.16 m rises, then down three), ``turns`` (0.4 rad per step), ``backward``
(-0.08 m steps), ``lateral`` (the widest 0.30 m primitive, then 0.20 m). At the tick a
landing is measured (``SETTLE`` after the planned touchdown), the sole error against the
footstep splits exactly into

* ``ik``: the controller's own commanded sole (its joints at its predicted base) against
  the footstep (swing tracking and IK weights),
* ``base``: the commanded joints placed at the *measured* base against that (base drift:
  the controller's base estimate against the real base),
* ``servo``: the measured sole against the commanded joints at the measured base (servo
  lag and compliance),

and ``slip`` is how far the sole then moves until it lifts off. Prints the largest norm
of each part per walk (and the landing yaw error) and writes
``benchmarks/results/bench_landing.json``.
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import replace
from pathlib import Path

import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)
import numpy as np
import pinocchio as pin

from stairkit.control.controller import KinematicController
from stairkit.control.reference import reference_from_gait
from stairkit.control.swing_shape import shape_plan_swings
from stairkit.gait import generate_gait
from stairkit.gait.ismpc import IsMpc
from stairkit.robot import load_robot
from stairkit.robot.model import load_robot_model
from stairkit.sim import PhysicsScene, SimOptions, WalkFall, WalkSimulator
from stairkit.sim.metrics import SETTLE
from stairkit.sim.mpc_loop import MAX_ITER
from tests.fixtures.walks import footstep_grid, grid_plan, primitive_poses

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"


def walk_poses(robot, name: str) -> tuple[np.ndarray, str]:
    """The footsteps of a named walk and its terrain kind."""
    if name == "rises":
        # Staggered feet (the catalogue's 0.20 m reach cannot put both feet on a tread):
        # after a first flat step, every swing climbs or descends one 0.16 m rise (the
        # first step is flat so that no two footsteps of different heights overlap, R1).
        steps = [(0.16, 0.25, 0.0)] * 13 + [(0.0, 0.25, 0.0)]
        dz = [0.0] + [0.16, 0.0] * 3 + [-0.16, 0.0] * 3 + [0.0]
        return primitive_poses(robot, steps, dz), "terraces"
    if name == "turns":
        return primitive_poses(robot, [(0.0, 0.20, 0.4), (0.0, 0.20, 0.0)] * 3), "terraces"
    if name == "backward":
        return primitive_poses(robot, [(-0.08, 0.20, 0.0)] * 6), "terraces"
    if name == "lateral":
        return primitive_poses(robot, [(0.0, 0.30, 0.0), (0.0, 0.20, 0.0)] * 3), "terraces"
    raise SystemExit(f"unknown walk {name!r}")


def _wrap(angle: float) -> float:
    return float(np.arctan2(np.sin(angle), np.cos(angle)))


def _sole(model, data, q, frame) -> np.ndarray:
    pin.framesForwardKinematics(model, data, q)
    placement = data.oMf[frame]
    rot = placement.rotation
    return np.array([*placement.translation, np.arctan2(rot[1, 0], rot[0, 0])])


def world_walk(world_path: str, plan_path: str, mpc_loop: str, overrides: dict,
               verbose: bool = False, shape: bool = True) -> dict:
    """Walk a world's plan file (``--world``, ``--plan``) and split each landing error."""
    from stairkit.cli.pipeline import prepare_world
    from stairkit.planner.footsteps import load_plan
    from stairkit.sim.run import event_scenes
    from stairkit.sim.scene_walk import prepare_walk

    prepared = prepare_world(world_path)
    plan = load_plan(plan_path)
    robot = prepared.robot
    floors: tuple = ()
    if shape:  # as run_walk does (SimOptions.shape_swings)
        shaped = shape_plan_swings(plan, prepared.emap, robot)
        plan, floors = shaped.plan, shaped.floors
    gait = generate_gait(plan, robot)
    walk = prepare_walk(prepared.emap, robot, prepared.world, gait, floors)
    sim = _simulator(walk.scene, walk.rmodel, plan, robot, mpc_loop, overrides, walk.reference)
    for at, build, when in event_scenes(prepared.world, robot, walk.rmodel.control):
        sim.schedule_event(at, build, when)
    return _split(sim, walk.rmodel, walk.reference, plan, prepared.world.name, mpc_loop,
                  verbose)


def _simulator(scene, rmodel, plan, robot, mpc_loop: str, overrides: dict, ref):
    def factory(rm, reference, q0, options):
        return KinematicController(rm, reference, q0, replace(options, **overrides))

    sim = WalkSimulator(scene, rmodel, SimOptions(mpc_loop=mpc_loop), controller=factory)
    sim.feed(ref, mpc=IsMpc(plan, robot, max_iter=MAX_ITER) if mpc_loop == "closed" else None)
    return sim


def breakdown(robot, rmodel, name: str, mpc_loop: str, overrides: dict,
              verbose: bool = False, shape: bool = True) -> dict:
    """Walk one plan and split each landing error."""
    poses, kind = walk_poses(robot, name)
    grid = footstep_grid(poses, robot.foot_size, kind)
    plan = grid_plan(poses, grid, name=name)
    floors: tuple = ()
    if shape:
        shaped = shape_plan_swings(plan, grid, robot)
        plan, floors = shaped.plan, shaped.floors
    gait = generate_gait(plan, robot)
    ref = reference_from_gait(gait, rmodel.control.control_period)
    if floors:
        ref = replace(ref, floors=floors)
    start = type("Start", (), {"left": tuple(poses[1, [0, 1, 3]]),
                               "right": tuple(poses[0, [0, 1, 3]]), "support": "left"})()
    scene = PhysicsScene.from_grid(grid, robot, start, rmodel.control, name=name)
    sim = _simulator(scene, rmodel, plan, robot, mpc_loop, overrides, ref)
    return _split(sim, rmodel, ref, plan, name, mpc_loop, verbose)


def _split(sim, rmodel, ref, plan, name: str, mpc_loop: str, verbose: bool) -> dict:
    """Step ``sim`` to its end and split every landing (see the module docstring)."""
    model, data = rmodel.model, rmodel.model.createData()
    frames = (rmodel.left_sole, rmodel.right_sole)
    settle = int(round(SETTLE / ref.period))
    rows, touch, last_ids = [], {}, np.array([0, 1])
    fall = None
    clock = time.perf_counter()
    try:
        while sim.ticks_left:
            q_cmd = sim.ctl.q_cmd.copy()
            state = sim.step()
            for f in range(2):
                i = int(state.footstep[f])
                if i >= 2 and last_ids[f] != i:
                    touch[f] = (i, state.tick)
                if f in touch and state.tick - touch[f][1] == settle:
                    planned = (ref.left if f == 0 else ref.right)[state.tick]
                    cmd = _sole(model, data, q_cmd, frames[f])
                    mix_q = q_cmd.copy()
                    mix_q[:7] = state.q[:7]
                    mix = _sole(model, data, mix_q, frames[f])
                    meas = state.soles[f]
                    rows.append({"footstep": touch[f][0], "ik": cmd[:2] - planned[:2],
                                 "yaw_ik": _wrap(cmd[3] - planned[3]),
                                 "base": mix[:2] - cmd[:2], "servo": meas[:2] - mix[:2],
                                 "total": meas[:2] - planned[:2],
                                 "yaw": float(np.arctan2(np.sin(meas[3] - planned[3]),
                                                         np.cos(meas[3] - planned[3])))})
                    if verbose:
                        r = rows[-1]
                        print(name, r["footstep"], *(f"{k} {np.linalg.norm(r[k]):.4f}" for k in
                                                     ("ik", "base", "servo", "total")),
                              f"yaw {r['yaw']:+.3f} (ik {r['yaw_ik']:+.3f})")
            last_ids = state.footstep.copy()
    except WalkFall as exc:
        fall = str(exc)
    result = sim.result()
    land = result.metrics
    out = {"walk": name, "mpc_loop": mpc_loop, "steps": plan.n_steps,
           "steps_done": land.steps_done, "fall": fall,
           "wall_s": time.perf_counter() - clock, "rtf": result.real_time_factor}
    for part in ("ik", "base", "servo", "total"):
        norms = [float(np.linalg.norm(r[part])) for r in rows]
        out[f"{part}_max_m"] = max(norms) if norms else None
    out["yaw_max_rad"] = max(abs(r["yaw"]) for r in rows) if rows else None
    out["yaw_ik_max_rad"] = max(abs(r["yaw_ik"]) for r in rows) if rows else None
    out["slip_max_m"] = land.slip_max_m
    out["landing_error_max_m"] = land.landing_error_max_m
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--walks", default="rises,turns,backward,lateral")
    parser.add_argument("--mpc-loop", default="open", choices=("open", "closed"))
    parser.add_argument("--tag", default="", help="label stored with the rows")
    parser.add_argument("--set", action="append", default=[], metavar="OPTION=VALUE",
                        help="override a ControllerOptions field (float), e.g. com_vertical=0.1")
    parser.add_argument("--verbose", action="store_true", help="print every landing")
    parser.add_argument("--world", help="walk this world's --plan instead of --walks "
                        "(its robot, events applied)")
    parser.add_argument("--plan", help="footsteps.json of --world")
    parser.add_argument("--no-shape", action="store_true",
                        help="walk the plan's own swings (not shaped to the terrain)")
    args = parser.parse_args()
    overrides = {k: float(v) for k, v in (item.split("=", 1) for item in args.set)}
    if args.world:
        if not args.plan:
            raise SystemExit("--world needs --plan FOOTSTEPS.json")
        rows = [world_walk(args.world, args.plan, args.mpc_loop, overrides, args.verbose,
                           not args.no_shape)
                | {"overrides": overrides, "plan": args.plan, "shaped": not args.no_shape}]
    else:
        robot = load_robot("hrp4")
        rmodel = load_robot_model(robot)
        rows = [breakdown(robot, rmodel, w, args.mpc_loop, overrides, args.verbose,
                          not args.no_shape) | {"overrides": overrides,
                                                "shaped": not args.no_shape}
                for w in args.walks.split(",")]
    head = ("walk", "steps", "ik", "base", "servo", "total", "yaw", "yaw ik", "slip", "fall")
    print(" | ".join(head))
    for r in rows:
        def f(v):
            return "-" if v is None else f"{v:.4f}"
        print(" | ".join([r["walk"], f"{r['steps_done']}/{r['steps']}", f(r["ik_max_m"]),
                          f(r["base_max_m"]), f(r["servo_max_m"]), f(r["total_max_m"]),
                          f(r["yaw_max_rad"]), f(r["yaw_ik_max_rad"]), f(r["slip_max_m"]),
                          (r["fall"] or "no")[:90]]))
    RESULTS.mkdir(parents=True, exist_ok=True)
    path = RESULTS / "bench_landing.json"
    old = json.loads(path.read_text()) if path.exists() else {}
    old[args.tag or args.mpc_loop] = rows
    path.write_text(json.dumps(old, indent=1))


if __name__ == "__main__":
    main()
