"""How far the walking robot reaches from its stance, by direction (R3's body volume).

Usage (from the repository root, ``PYTHONPATH=$PWD MUJOCO_GL=egl``):
    python benchmarks/body_reach.py [--kinds flat,rises,stones,stone_rises] [--seeds 0,1]
        [--steps 20] [--mode physics] [--replay DIR/replay.npz:DIR/footsteps.json ...]
        [--every 2] [--out body_reach.json]

R3's body cylinder B has radius r_b around the midpoint of a stance's two footsteps, from
z_b above their mean height (paper §3.2.1). This script measures, on recorded walks, where
the robot's collision geoms above that base lie around the stance, in the stance frame
(origin at the midpoint, x along the stance heading = the mean yaw of the two soles):

* **now**: the frame of the two measured soles at each sample (the frame of
  ``stairkit.sim.online.reach.body_reach``): the largest reach forward (u + radius),
  backward (-u + radius) and sideways (|v| + radius), and in all (the hypot);
* **planned**: the frames of the planned stances the planner tests at that moment: in
  double support the stance of the two footsteps the soles stand on; in single support
  on footstep k, the stances (k-1, k) and (k, k+1) (the robot must lie in their union).
  For each geom point, the least axis extension of a stadium of radius r_b (B stretched
  along the heading, :mod:`stairkit.planner.kernels.body_volume`) that holds it, taken in
  whichever of the frames needs less; the largest over the walk, ahead and behind, is
  the ``body_ahead`` / ``body_behind`` that walk needs. A point wider than r_b from the
  axis cannot be held by any extension: counted as ``wide`` with its largest |v| + radius.

Walks: the robust suite's random catalogue walks (benchmarks/bench_simulate.py's
``_Walk``, hrp4, IS-MPC open loop) and stored walks (``--replay replay.npz:footsteps.json``,
e.g. of ``stairkit simulate``). Prints a table; writes ``benchmarks/results/body_reach.json``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from pathlib import Path
from typing import Any

import _checkout  # noqa: F401  (this checkout's stairkit first on sys.path)
import mujoco
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
RESULTS = ROOT / "benchmarks" / "results"


def geom_points(model: Any, data: Any, geoms: list[int]) -> tuple[np.ndarray, np.ndarray,
                                                                   np.ndarray]:
    """Points (K, 3), their radii (K,) and geom ids (K,) of the collision geoms [m].

    Cylinders and capsules by the two ends of their axis, spheres by their centre, boxes by
    their eight corners (radius 0), other geoms by their bounding sphere (as
    ``stairkit.sim.online.reach``).
    """
    pts, rad, ids = [], [], []
    for g in geoms:
        pos = data.geom_xpos[g]
        mat = data.geom_xmat[g].reshape(3, 3)
        size = model.geom_size[g]
        kind = int(model.geom_type[g])
        if kind in (int(mujoco.mjtGeom.mjGEOM_CYLINDER), int(mujoco.mjtGeom.mjGEOM_CAPSULE)):
            axis = mat[:, 2] * size[1]
            # the axis sampled at 5 points, so that a cut at the band's floor is approximated
            for f in np.linspace(-1.0, 1.0, 5):
                pts.append(pos + f * axis)
                rad.append(float(size[0]))
                ids.append(g)
        elif kind == int(mujoco.mjtGeom.mjGEOM_SPHERE):
            pts.append(pos.copy())
            rad.append(float(size[0]))
            ids.append(g)
        elif kind == int(mujoco.mjtGeom.mjGEOM_BOX):
            for sx in (-1, 1):
                for sy in (-1, 1):
                    for sz in (-1, 1):
                        pts.append(pos + mat @ (np.array([sx, sy, sz]) * size[:3]))
                        rad.append(0.0)
                        ids.append(g)
        else:
            pts.append(pos.copy())
            rad.append(float(model.geom_rbound[g]))
            ids.append(g)
    return np.array(pts), np.array(rad), np.array(ids)


def heading(a: float, b: float) -> float:
    """Mean yaw of two soles [rad] (the stance heading)."""
    return a + 0.5 * math.remainder(b - a, 2.0 * math.pi)


def frame_uv(points: np.ndarray, mid: np.ndarray, yaw: float) -> tuple[np.ndarray, np.ndarray]:
    """Stance-frame coordinates (u along the heading, v to its left) of points [m]."""
    c, s = math.cos(yaw), math.sin(yaw)
    dx, dy = points[:, 0] - mid[0], points[:, 1] - mid[1]
    return c * dx + s * dy, -s * dx + c * dy


def need(u: np.ndarray, v: np.ndarray, rad: np.ndarray, r_b: float) -> np.ndarray:
    """Signed axis extension a stadium of radius r_b needs to hold each point (+ ahead) [m].

    ``inf`` (signed) where the point is wider than r_b from the axis.
    """
    room = (r_b - rad) ** 2 - v ** 2
    ext = np.where(room >= 0.0, np.abs(u) - np.sqrt(np.maximum(room, 0.0)), np.inf)
    ext = np.maximum(ext, 0.0)
    return np.where(u >= 0.0, ext, -ext)


def measure(mjcf: str, qpos: np.ndarray, soles: np.ndarray, footstep: np.ndarray,
            poses: np.ndarray, z_b: float, r_b: float, every: int) -> dict:
    """The directional reach of one recorded walk (module docstring)."""
    model = mujoco.MjModel.from_xml_string(mjcf)
    data = mujoco.MjData(model)
    geoms = [g for g in range(model.ngeom)
             if model.geom_bodyid[g] != 0 and (model.geom_contype[g] or model.geom_conaffinity[g])]
    now = {"forward": 0.0, "backward": 0.0, "side": 0.0, "all": 0.0}
    ahead = behind = wide = 0.0
    ahead_at: tuple = (0, [])
    n_wide = 0
    who: dict[str, str] = {}
    n = len(poses)
    for t in range(0, len(qpos), max(every, 1)):
        data.qpos[:] = qpos[t]
        mujoco.mj_kinematics(model, data)
        pts, rad, ids = geom_points(model, data, geoms)
        # now: the measured soles' frame, band from the lower sole (reach.body_reach's)
        mid = 0.5 * (soles[t, 0, :3] + soles[t, 1, :3])
        keep = pts[:, 2] + rad >= min(soles[t, 0, 2], soles[t, 1, 2]) + z_b
        if keep.any():
            u, v = frame_uv(pts[keep], mid, heading(soles[t, 0, 3], soles[t, 1, 3]))
            r = rad[keep]
            for key, val in (("forward", u + r), ("backward", -u + r), ("side", np.abs(v) + r),
                             ("all", np.hypot(u, v) + r)):
                i = int(np.argmax(val))
                if val[i] > now[key]:
                    now[key] = float(val[i])
                    who[key] = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM,
                                                 int(ids[keep][i])) or str(ids[keep][i])
        # planned: the stances the planner tested around this moment
        on = [int(k) for k in footstep[t] if k >= 0]
        if len(on) == 2:
            stances = [tuple(sorted(on))]
        elif len(on) == 1:
            k = on[0]
            stances = [(k - 1, k), (k, k + 1)]
        else:
            continue
        stances = [(a, b) for a, b in stances if 0 <= a and b < n]
        if not stances:
            continue
        best = np.full(len(pts), np.inf)
        for a, b in stances:
            pa, pb = poses[a], poses[b]
            smid = 0.5 * (pa[:3] + pb[:3])
            u, v = frame_uv(pts, smid, heading(pa[3], pb[3]))
            e = need(u, v, rad, r_b)
            e = np.where(pts[:, 2] + rad >= smid[2] + z_b, e, 0.0)  # below B's base: free
            take = np.abs(e) < np.abs(best)
            best = np.where(take, e, best)
        finite = np.isfinite(best)
        if (~finite).any():
            n_wide += 1
            for a, b in stances[:1]:
                pa, pb = poses[a], poses[b]
                u, v = frame_uv(pts[~finite], 0.5 * (pa[:3] + pb[:3]), heading(pa[3], pb[3]))
                wide = max(wide, float((np.abs(v) + rad[~finite]).max()))
        if finite.any():
            if best[finite].max() > ahead:
                ahead = float(best[finite].max())
                ahead_at = (t, stances)
            behind = max(behind, float(-best[finite].min()))
    return {"now": now, "now_geom": who, "need_ahead": ahead,
            "need_ahead_at": {"sample": int(ahead_at[0]), "stances": ahead_at[1]},
            "need_behind": behind,
            "wide_samples": n_wide, "wide_max": wide, "samples": len(range(0, len(qpos),
                                                                            max(every, 1)))}


def _random(kinds: list[str], seeds: list[int], steps: int, mode: str) -> list[tuple]:
    from bench_simulate import SETTINGS, _Walk

    from stairkit.robot import load_robot
    from stairkit.robot.model import load_robot_model
    from stairkit.sim import WalkSimulator
    from stairkit.sim.options import SimOptions, WalkFall

    robot = load_robot("hrp4")
    rmodel = load_robot_model(robot)
    out = []
    for kind in kinds:
        for seed in seeds:
            walk = _Walk(robot, rmodel, kind, seed, steps)
            sim = WalkSimulator(walk.scene, rmodel,
                                SimOptions(**(SETTINGS["open"]["sim"] | {"mode": mode})))
            sim.feed(walk.reference)
            try:
                result = sim.run()
            except WalkFall as exc:
                result = exc.result
            rec = result.recording
            out.append((f"{kind}-{seed}", walk.scene.mjcf, rec.qpos, rec.soles, rec.footstep,
                        walk.plan.poses(), robot.planner))
    return out


def _replays(items: list[str]) -> list[tuple]:
    from stairkit.planner.footsteps import load_plan
    from stairkit.robot import load_robot

    out = []
    for item in items:
        npz, plan_path = item.split(":")
        data = np.load(npz, allow_pickle=True)
        plan = load_plan(Path(plan_path))
        robot = load_robot(plan.robot or "hrp4")
        out.append((Path(npz).parent.name, str(data["mjcf"]), data["qpos"], data["soles"],
                    data["footstep"], plan.poses(), robot.planner))
    return out


def main() -> None:
    """Measure the walks, print the table, write the JSON."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--kinds", default="flat,rises,stones,stone_rises")
    parser.add_argument("--seeds", default="0,1")
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--mode", default="physics", choices=("physics", "kinematic"))
    parser.add_argument("--replay", nargs="*", default=[],
                        help="replay.npz:footsteps.json pairs of recorded walks")
    parser.add_argument("--every", type=int, default=2, help="use one sample in this many")
    parser.add_argument("--out", default="body_reach.json")
    args = parser.parse_args()
    c0 = time.process_time()
    walks = _replays(args.replay)
    if args.kinds:
        walks += _random(args.kinds.split(","), [int(s) for s in args.seeds.split(",")],
                         args.steps, args.mode)
    rows = []
    head = (f"{'walk':<22} {'fwd':>6} {'back':>6} {'side':>6} {'all':>6} | "
            f"{'ahead':>6} {'behind':>6} {'wide':>5}  (now: soles' frame; need: planned, "
            f"r_b) [m]")
    print(head)
    for name, mjcf, qpos, soles, footstep, poses, params in walks:
        m = measure(mjcf, qpos, soles, footstep, poses, float(params.z_b), float(params.r_b),
                    args.every)
        rows.append({"walk": name, **m})
        now = m["now"]
        print(f"{name:<22} {now['forward']:6.3f} {now['backward']:6.3f} {now['side']:6.3f} "
              f"{now['all']:6.3f} | {m['need_ahead']:6.3f} {m['need_behind']:6.3f} "
              f"{m['wide_samples']:5d}  fwd by {m['now_geom'].get('forward', '-')}")
    summary = {key: max(r["now"][key] for r in rows) for key in ("forward", "backward",
                                                                 "side", "all")}
    summary |= {"need_ahead": max(r["need_ahead"] for r in rows),
                "need_behind": max(r["need_behind"] for r in rows)}
    print("max: " + ", ".join(f"{k} {v:.3f}" for k, v in summary.items()))
    RESULTS.mkdir(parents=True, exist_ok=True)
    doc = {"command": " ".join(sys.argv), "load_1min": os.getloadavg()[0],
           "cpu_s": time.process_time() - c0, "rows": rows, "max": summary}
    (RESULTS / args.out).write_text(json.dumps(doc, indent=1), encoding="utf-8")
    print(f"wrote {RESULTS / args.out} ({doc['cpu_s']:.1f} CPU s, load {doc['load_1min']:.1f})")


if __name__ == "__main__":
    main()
