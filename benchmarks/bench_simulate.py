"""Simulated walks: real-time factor per stage, landing errors, and the robustness suite.

Usage (from the repository root, ``PYTHONPATH=$PWD``):
    python benchmarks/bench_simulate.py [WORLD.yaml ...] [--iterations N] [--mode M]
    python benchmarks/bench_simulate.py --suite hard [--loops open] [--seeds 0,1,2]
    python benchmarks/bench_simulate.py --suite robust [--seeds 0,1] [--steps 30]

``--suite worlds`` (default): the staircase test world ``tests/sim/data/stairs_walk.yaml``
with its hand-written plan (18 steps), then every bundled world under ``worlds/`` planned
with ``--iterations`` RRT* iterations (seed 0), each walked with IS-MPC open loop and
closed loop (``--loops``). ``--suite hard``: the same for every world of ``worlds/hard/``
(the planner work's hard-world suite), planned by the optimal planner (the unsolvable
world reports its exit) or by RRT* (``--hard-planner rrtstar``: ``--iterations``, doubled
twice when no plan is found, once per seed of ``--seeds``, default 0; rows carry their
``seed``). Stages: build, plan, gait (IS-MPC fast path), scene (MJCF,
compile, reference), simulate (controller 100 Hz, MuJoCo 500 Hz; split into control,
physics, closed-loop IS-MPC and the rest).

``--suite robust``: random catalogue walks of ``--steps`` steps (tests/fixtures/walks.py
``random_walk``: flat, up and down 0.16 m rises, flat stepping stones, stepping stones
with 0.16 m rises; the stones are 0.31 m x 0.19 m, the sole and 3 cm), one per kind and
seed, each walked with every setting of ``--controllers`` (IS-MPC open and closed loop)
side by side in the same run; then pushes (a force of N newtons for 0.1 s at the torso,
``--directions`` directions, at mid-swing; the largest N every direction survives),
base-pose noise and joint-encoder noise on a flat walk. Real-time factor "all" counts gait
(swing shaping, IS-MPC, reference), scene and simulation, not the random walk's own making
(a test fixture standing in for the world and the planner, ``fixture_cpu_s``); "RTF cpu"
divides by the process's CPU time instead of the wall time (on a machine shared with other
jobs the wall time mostly measures the wait for a core).

``--baseline DIR`` (robust suite; worlds and hard suites: each world planned and walked
by the other tree right after this one's, rows marked ``tree``): the same walks also
walked by another tree (a
baseline checkout, e.g. ``git -C /work/main archive f9cbf81 | tar -x -C /tmp/base``), in a
subprocess running this script on that tree's ``stairkit`` (``PYTHONPATH=DIR``), kind by
kind, alternating with this tree's walks; both warm up first (``--warmup``: one short
walk, not recorded, so that numba's cached kernels are loaded before any timing). The
table then shows both side by side with the aggregate real-time factor per CPU second.

Prints tables and writes ``benchmarks/results/bench_simulate.json`` (worlds) or
``benchmarks/results/bench_simulate_robust.json``. The machine is shared: timings vary.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)
import numpy as np

from stairkit.cli.pipeline import plan_prepared, prepare_world
from stairkit.control.controller import KinematicController
from stairkit.control.reference import reference_from_gait
from stairkit.errors import StairkitError
from stairkit.gait import generate_gait
from stairkit.gait.ismpc import IsMpc
from stairkit.robot import load_robot
from stairkit.robot.model import load_robot_model
from stairkit.sim import PhysicsScene, Push, SimOptions, WalkFall, WalkSimulator, run_walk
from stairkit.sim.mpc_loop import MAX_ITER
from tests.fixtures.walks import WALK_KINDS, grid_plan, random_walk, stairs_plan

try:  # a baseline tree (--baseline) from before the terrain-shaped swings lacks it
    from stairkit.control.swing_shape import shape_plan_swings
except ImportError:  # pragma: no cover - baseline trees only
    shape_plan_swings = None  # type: ignore[assignment]

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"
STAIRS_WORLD = ROOT / "tests" / "sim" / "data" / "stairs_walk.yaml"

#: Controller settings the robust suite can compare side by side (``--controllers``).
#: ``closed``: IS-MPC from the measured CoM with the robot's weight (``mpc_feedback``
#: None: ``control.feedback.com_lag``, 0.2 per tick for hrp4; before 2026-12-24 1, which a
#: baseline tree's ``closed`` still is); ``closed-1``, ``closed-0.2``, ``closed-0.05``: from
#: IS-MPC's prediction corrected by that fraction of the measured error; ``open-heel``,
#: ``closed-heel``: with the climb heel lift (``ControllerOptions.climb_heel_lift``).
SETTINGS: dict[str, dict[str, Any]] = {
    "open": {"mpc_loop": "open", "controller": {}, "sim": {}},
    "closed": {"mpc_loop": "closed", "controller": {}, "sim": {}},
    "closed-1": {"mpc_loop": "closed", "controller": {}, "sim": {"mpc_feedback": 1.0}},
    "closed-0.2": {"mpc_loop": "closed", "controller": {}, "sim": {"mpc_feedback": 0.2}},
    "closed-0.05": {"mpc_loop": "closed", "controller": {}, "sim": {"mpc_feedback": 0.05}},
    # The climb heel lift (robot key control.toe_off.climb) switched on for this robot.
    "open-heel": {"mpc_loop": "open", "controller": {"climb_heel_lift": True}, "sim": {}},
    "closed-heel": {"mpc_loop": "closed", "controller": {"climb_heel_lift": True}, "sim": {}},
}


def _machine() -> dict:
    import stairkit

    return {"platform": platform.platform(), "cpus": os.cpu_count(),
            "load_1min": os.getloadavg()[0], "note": "shared 2-core machine",
            "stairkit": str(Path(stairkit.__file__).parent)}


def _row_metrics(result: Any) -> dict:
    m = result.metrics
    return {
        "steps_done": m.steps_done, "sim_time_s": m.sim_time_s, "simulate_s": result.wall_time,
        "control_s": result.control_time, "physics_s": result.physics_time,
        "mpc_s": result.mpc_time, "mpc_fallbacks": result.mpc_fallbacks,
        "landing_error_max_m": m.landing_error_max_m,
        "landing_yaw_error_max_rad": m.landing_yaw_error_max_rad, "slip_max_m": m.slip_max_m,
        "zmp_margin_min_m": m.zmp_margin_min_m, "zmp_error_rms_m": m.zmp_error_rms_m,
        "force_ratio_p99": m.force_ratio_p99, "force_ratio_peak": m.force_ratio_peak,
        "fall": result.fall,
    }


# ------------------------------------------------------------------ worlds suite
def timed_walk(world_path: Path, iterations: int, mode: str, loops: list[str],
               planner: str = "rrtstar", seed: int = 0, plans_dir: Path | None = None
               ) -> list[dict]:
    """One world planned once (RRT*: with ``seed``) and walked with each IS-MPC loop,
    timed per stage; the plan written to ``plans_dir/<world>-s<seed>.json`` if given."""
    base: dict = {"world": world_path.stem, "mode": mode, "planner": planner, "seed": seed}
    t0 = time.perf_counter()
    prepared = prepare_world(world_path)
    base["build_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    if world_path == STAIRS_WORLD:
        plan = stairs_plan()[0]
    elif planner == "optimal":
        outcome = plan_prepared(prepared, planner="optimal")
        if not (outcome.success and outcome.plan is not None):
            return [base | {"error": "no plan (optimal planner)"}]
        plan = outcome.plan
    else:
        for attempt in range(3):  # double the iterations when no plan was found
            base["plan_iterations"] = iterations * 2**attempt
            outcome = plan_prepared(prepared, iterations=base["plan_iterations"], seed=seed)
            if outcome.success and outcome.plan is not None:
                break
        else:
            return [base | {"error": f"no plan in {base['plan_iterations']} iterations"}]
        plan = outcome.plan
    base["plan_s"] = time.perf_counter() - t0
    if plans_dir is not None:
        plans_dir.mkdir(parents=True, exist_ok=True)
        (plans_dir / f"{world_path.stem}-s{seed}.json").write_text(plan.to_json() + "\n")
    rows = []
    for loop in loops:
        walk = run_walk(prepared, plan, options=SimOptions(mode=mode, mpc_loop=loop))
        result = walk.result
        row = base | {"mpc_loop": loop, "steps": plan.n_steps,
                      "reached_goal": walk.reached_goal,
                      "gait_s": walk.stage_time["gait"], "scene_s": walk.stage_time["scene"]}
        row.update(_row_metrics(result))
        stages = ("build_s", "plan_s", "gait_s", "scene_s", "simulate_s")
        row["total_s"] = sum(row[k] for k in stages)
        row["rtf_simulate"] = row["sim_time_s"] / row["simulate_s"]
        row["rtf_total"] = row["sim_time_s"] / row["total_s"]
        rows.append(row)
    return rows


def _f(v: Any, fmt: str = ".3f") -> str:
    return "-" if v is None or (isinstance(v, float) and not np.isfinite(v)) else format(v, fmt)


def _baseline_world_rows(baseline: Path, world: Path, planner: str, seed: int,
                         args: argparse.Namespace) -> list[dict]:
    """One world planned (with ``seed``) and walked by the tree at ``baseline`` (this
    script, its stairkit; a tree without ``--seeds`` plans with seed 0 only)."""
    option = "--hard-planner" if args.suite == "hard" else "--planner"
    extra = ["--seeds", str(seed)] if seed != 0 else []
    return _run_baseline(baseline, ["--suite", args.suite, str(world), option, planner,
                                    "--iterations", str(args.iterations), "--mode", args.mode,
                                    "--loops", args.loops, *extra])


def _run_baseline(baseline: Path, arguments: list[str]) -> list[dict]:
    """The result rows of this script run with ``arguments`` by the tree at ``baseline``
    (its copy of this script, its stairkit), in a subprocess."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "rows.json"
        command = [sys.executable, str(Path(__file__).resolve()), *arguments,
                   "--out", str(out)]
        env = os.environ | {"PYTHONPATH": str(baseline)}
        done = subprocess.run(command, cwd=baseline, env=env, capture_output=True, text=True,
                              check=False)
        if done.returncode != 0 or not out.exists():
            raise SystemExit(f"baseline {baseline} failed:\n{done.stdout}\n{done.stderr}")
        return list(json.loads(out.read_text())["rows"])


def worlds_suite(args: argparse.Namespace) -> None:
    """Every world, each IS-MPC loop."""
    if args.suite == "hard":
        worlds = args.worlds or sorted((ROOT / "worlds" / "hard").glob("*.yaml"))
    else:
        worlds = args.worlds or [STAIRS_WORLD, *sorted((ROOT / "worlds").glob("*.yaml"))]
    planner = args.hard_planner if args.suite == "hard" else args.planner
    loops = args.loops.split(",")
    # The optimal planner is deterministic: one plan whatever the seeds.
    seeds = [int(s) for s in (args.seeds or "0").split(",")] if planner != "optimal" else [0]
    print(f"{'world':<12} {'sd':<2} {'loop':<6} {'steps':>7} {'sim s':>6} {'plan':>6} {'gait':>6} "
          f"{'sim':>6} {'ctrl':>6} {'phys':>6} {'mpc':>6} {'RTF sim':>8} {'RTF all':>8} "
          f"{'p99':>6} {'land':>6} {'yaw':>6}  result")
    rows = []
    baseline = Path(args.baseline).resolve() if args.baseline else None
    for seed, world in ((s, w) for s in seeds for w in worlds):
        try:
            got = timed_walk(world.resolve(), args.iterations, args.mode, loops, planner,
                             seed, Path(args.plans_dir) if args.plans_dir else None)
        except StairkitError as exc:
            got = [{"world": world.stem, "seed": seed, "error": str(exc)}]
        for row in got:
            row["tree"] = "this"
        if baseline is not None:
            got += [row | {"tree": "base", "seed": seed} for row in _baseline_world_rows(
                baseline, world.resolve(), planner, seed, args)]
        rows += got
        for row in got:
            if "error" in row:
                print(f"{row['world']:<12} s{seed} {row['tree']:<4} {row['error']}",
                      flush=True)
                continue
            status = "fell: " + row["fall"] if row["fall"] else (
                "ok" if row["reached_goal"] else "goal missed")
            if baseline is not None:
                status = f"[{row['tree']}] {status}"
            print(f"{row['world'][:12]:<12} s{seed} {row['mpc_loop']:<6} {row['steps_done']:>3}/"
                  f"{row['steps']:<3} {row['sim_time_s']:>6.1f} {row['plan_s']:>6.2f} "
                  f"{row['gait_s']:>6.2f} {row['simulate_s']:>6.2f} {row['control_s']:>6.2f} "
                  f"{row['physics_s']:>6.2f} {row['mpc_s']:>6.2f} {row['rtf_simulate']:>8.1f} "
                  f"{row['rtf_total']:>8.1f} {_f(row['force_ratio_p99']):>6} "
                  f"{_f(row['landing_error_max_m']):>6} "
                  f"{_f(row['landing_yaw_error_max_rad']):>6}  {status}", flush=True)
    RESULTS.mkdir(parents=True, exist_ok=True)
    out = {"machine": _machine(), "iterations": args.iterations, "planner": planner,
           "seeds": seeds, "rows": rows}
    if baseline is not None:
        out["baseline"] = str(baseline)
    path = RESULTS / (args.out or ("bench_simulate_hard.json" if args.suite == "hard"
                                   else "bench_simulate.json"))
    path.write_text(json.dumps(out, indent=1))
    print(f"-> {path}")


# ------------------------------------------------------------------ robust suite
class _Walk:
    """A random walk's plan, gait, reference and scene, built once for several runs."""

    def __init__(self, robot: Any, rmodel: Any, kind: str, seed: int, steps: int) -> None:
        # The random catalogue walk and its grid stand in for the world and the planner:
        # test fixtures, not a stage of the pipeline, timed apart (``fixture_cpu``).
        c0 = time.process_time()
        poses, grid = random_walk(robot, np.random.default_rng(seed), steps, kind)
        self.plan = grid_plan(poses, grid, name=f"{kind}-{seed}")
        self.fixture_cpu = time.process_time() - c0
        t0, c0 = time.perf_counter(), time.process_time()
        floors: tuple = ()
        if shape_plan_swings is not None:  # as run_walk does (a baseline tree may lack it)
            shaped = shape_plan_swings(self.plan, grid, robot)
            self.plan, floors = shaped.plan, shaped.floors
        self.gait = generate_gait(self.plan, robot)
        self.gait_s, self.gait_cpu = time.perf_counter() - t0, time.process_time() - c0
        t0, c0 = time.perf_counter(), time.process_time()
        self.reference = reference_from_gait(self.gait, rmodel.control.control_period)
        if floors:
            self.reference = replace(self.reference, floors=floors)
        start = type("Start", (), {"left": tuple(poses[1, [0, 1, 3]]),
                                   "right": tuple(poses[0, [0, 1, 3]]), "support": "left"})()
        self.scene = PhysicsScene.from_grid(grid, robot, start, rmodel.control, name=kind)
        self.scene_s, self.scene_cpu = time.perf_counter() - t0, time.process_time() - c0
        self.robot, self.rmodel = robot, rmodel

    def run(self, setting: dict, **options: Any) -> dict:
        """Walk it with a controller setting and simulation options."""
        overrides = setting["controller"]

        def factory(rm: Any, ref: Any, q0: Any, opts: Any) -> KinematicController:
            return KinematicController(rm, ref, q0, replace(opts, **overrides))

        t0, c0 = time.perf_counter(), time.process_time()
        mpc = IsMpc(self.plan, self.robot, max_iter=MAX_ITER) \
            if setting["mpc_loop"] == "closed" else None
        sim = WalkSimulator(self.scene, self.rmodel,
                            SimOptions(mpc_loop=setting["mpc_loop"],
                                       **(setting["sim"] | options)),
                            controller=factory)
        sim.feed(self.reference, mpc=mpc)
        try:
            result = sim.run()
        except WalkFall as exc:
            result = exc.result
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        row = {"steps": self.plan.n_steps} | _row_metrics(result)
        row["rtf_all"] = row["sim_time_s"] / (self.gait_s + self.scene_s + wall)
        # CPU seconds of this process (all stages): what the code costs on a shared machine.
        row["cpu_all_s"] = self.gait_cpu + self.scene_cpu + cpu
        row["rtf_all_cpu"] = row["sim_time_s"] / row["cpu_all_s"]
        row["fixture_cpu_s"] = self.fixture_cpu
        row["gait_cpu_s"], row["scene_cpu_s"], row["walk_cpu_s"] = \
            self.gait_cpu, self.scene_cpu, cpu
        return row


def _warm_up(robot: Any, rmodel: Any) -> None:
    """One short walk, not recorded: loads numba's cached kernels before any timing."""
    _Walk(robot, rmodel, "flat", 0, 2).run(SETTINGS["open"])


def _baseline_rows(baseline: Path, kind: str, seeds: list[int], args: argparse.Namespace
                   ) -> list[dict]:
    """The walks of ``kind`` walked by the tree at ``baseline`` (this script, its stairkit)."""
    return _run_baseline(baseline, ["--suite", "robust", "--kinds", kind, "--seeds",
                                    ",".join(map(str, seeds)), "--steps", str(args.steps),
                                    "--controllers", args.controllers, "--no-perturb",
                                    "--warmup"])


def _aggregate(rows: list[dict]) -> dict:
    """Summed simulated time over summed CPU seconds, the slowest walk, falls, errors."""
    sim = sum(r["sim_time_s"] for r in rows)
    cpu = sum(r["cpu_all_s"] for r in rows)
    land = [r["landing_error_max_m"] for r in rows if r["landing_error_max_m"] is not None]
    return {"walks": len(rows), "sim_time_s": sim, "cpu_all_s": cpu,
            "rtf_all_cpu": sim / cpu if cpu > 0 else float("nan"),
            "rtf_all_cpu_min": min((r["rtf_all_cpu"] for r in rows), default=float("nan")),
            "falls": sum(r["fall"] is not None for r in rows),
            "landing_error_max_m": max(land, default=float("nan"))}


def robust_suite(args: argparse.Namespace) -> None:
    """Random walks by both controllers (and by a baseline tree), pushes and noise."""
    robot = load_robot("hrp4")
    rmodel = load_robot_model(robot)
    if args.warmup:
        _warm_up(robot, rmodel)
    seeds = [int(s) for s in (args.seeds or "0,1").split(",")]
    kinds = args.kinds.split(",") if args.kinds else list(WALK_KINDS)
    settings = {name: SETTINGS[name] for name in args.controllers.split(",")}
    baseline = Path(args.baseline).resolve() if args.baseline else None
    rows: list[dict] = []
    base_rows: list[dict] = []
    print(f"{'walk':<16} {'ctl':<8} {'tree':<5} {'steps':>7} {'land m':>7} {'yaw':>6} "
          f"{'ZMP mrg':>8} {'p99':>6} {'peak':>6} {'RTF all':>8} {'RTF cpu':>8}  result")

    def show(name: str, label: str, row: dict, tree: str = "this") -> None:
        print(f"{name:<16} {label:<8} {tree:<5} {row['steps_done']:>3}/{row['steps']:<3} "
              f"{_f(row['landing_error_max_m'], '.4f'):>7} "
              f"{_f(row['landing_yaw_error_max_rad']):>6} "
              f"{_f(row['zmp_margin_min_m']):>8} {_f(row['force_ratio_p99']):>6} "
              f"{_f(row['force_ratio_peak']):>6} {row['rtf_all']:>8.1f} "
              f"{row['rtf_all_cpu']:>8.1f}  "
              f"{(row['fall'] or 'ok')[:100]}", flush=True)

    for kind in kinds:
        got = _baseline_rows(baseline, kind, seeds, args) if baseline else []
        base_rows += got
        for seed in seeds:
            walk = _Walk(robot, rmodel, kind, seed, args.steps)
            for label, setting in settings.items():
                row = walk.run(setting) | {"walk": kind, "seed": seed, "controller": label}
                rows.append(row)
                show(f"{kind}-{seed}", label, row)
                for old in got:
                    if old["seed"] == seed and old["controller"] == label:
                        show(f"{kind}-{seed}", label, old, "base")
    summary = {label: _aggregate([r for r in rows if r["controller"] == label])
               for label in settings}
    base_summary = {label: _aggregate([r for r in base_rows if r["controller"] == label])
                    for label in settings} if baseline else {}
    for tree, table in (("this", summary), ("base", base_summary)):
        for label, agg in table.items():
            print(f"all walks {label:<8} {tree:<5} {agg['walks']} walks, {agg['falls']} falls, "
                  f"max landing error {agg['landing_error_max_m']:.4f} m, RTF per CPU second "
                  f"{agg['rtf_all_cpu']:.2f} (slowest walk {agg['rtf_all_cpu_min']:.2f}): "
                  f"{agg['sim_time_s']:.0f} s simulated in {agg['cpu_all_s']:.1f} CPU s")
    flat = _Walk(robot, rmodel, "flat", seeds[0], args.push_steps)
    for label, setting in ({} if args.no_perturb else settings).items():
        survived = 0.0
        for force in args.pushes:
            ok = True
            for i in range(args.directions):
                angle = 2 * np.pi * i / args.directions
                push = Push(args.push_time, 0.1, (force * np.cos(angle), force * np.sin(angle),
                                                  0.0))
                row = flat.run(setting, pushes=(push,))
                if row["fall"] is not None:
                    ok = False
                    break
            if not ok:
                break
            survived = force
        rows.append({"walk": "push", "controller": label, "largest_push_survived_n": survived})
        print(f"{'push':<16} {label:<8} largest push survived ({args.directions} directions, 0.1 s "
              f"at the torso): {survived:.0f} N")
        for noise in ({"base_noise": 0.002}, {"base_noise": 0.005}, {"joint_noise": 0.002},
                      {"joint_noise": 0.005}):
            row = flat.run(setting, **noise) | {"walk": "noise", "controller": label} | noise
            rows.append(row)
            show("noise " + ",".join(f"{k}={v}" for k, v in noise.items())[:16], label, row)
    RESULTS.mkdir(parents=True, exist_ok=True)
    out = {"machine": _machine(), "seeds": seeds, "steps": args.steps,
           "settings": settings, "rows": rows, "summary": summary}
    if baseline:
        out |= {"baseline": str(baseline), "baseline_rows": base_rows,
                "baseline_summary": base_summary}
    path = RESULTS / (args.out or "bench_simulate_robust.json")
    path.write_text(json.dumps(out, indent=1))
    print(f"-> {path}")


def main() -> None:
    """Run the chosen suite."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("worlds", nargs="*", type=Path)
    parser.add_argument("--suite", choices=("worlds", "hard", "robust"), default="worlds")
    parser.add_argument("--planner", default="rrtstar", choices=("rrtstar", "astar", "optimal"),
                        help="planner of the worlds suite (the hard suite uses optimal)")
    parser.add_argument("--hard-planner", default="optimal", choices=("optimal", "rrtstar"),
                        help="planner of the hard suite (rrtstar: --iterations, seed 0)")
    parser.add_argument("--iterations", type=int, default=40000)
    parser.add_argument("--mode", choices=("physics", "kinematic"), default="physics")
    parser.add_argument("--loops", default="open,closed", help="IS-MPC loops (worlds suite)")
    parser.add_argument("--seeds", default="",
                        help="robust suite: walk seeds (default 0,1); worlds and hard "
                        "suites: RRT* plan seeds (default 0)")
    parser.add_argument("--kinds", default="", help="walk kinds (default: all)")
    parser.add_argument("--steps", type=int, default=30)
    parser.add_argument("--controllers", default="open,closed",
                        help="settings compared side by side (robust suite): "
                        + ", ".join(SETTINGS))
    parser.add_argument("--directions", type=int, default=8, help="push directions")
    parser.add_argument("--no-perturb", action="store_true",
                        help="robust suite: walks only (no pushes, no noise)")
    parser.add_argument("--plans-dir", default="",
                        help="worlds and hard suites: write each plan there "
                        "(<world>-s<seed>.json, footsteps.json format)")
    parser.add_argument("--out", default="", help="result file name under benchmarks/results")
    parser.add_argument("--baseline", default="",
                        help="robust suite: also walk every walk with the tree at this path")
    parser.add_argument("--warmup", action="store_true",
                        help="one short unrecorded walk first (numba caches loaded)")
    parser.add_argument("--push-steps", type=int, default=6)
    parser.add_argument("--push-time", type=float, default=2.1,
                        help="push start [s] (mid-swing of the first step by default)")
    parser.add_argument("--pushes", type=float, nargs="+", default=[50, 100, 150, 200, 300])
    args = parser.parse_args()
    if args.suite == "robust":
        robust_suite(args)
    else:
        worlds_suite(args)


if __name__ == "__main__":
    main()
