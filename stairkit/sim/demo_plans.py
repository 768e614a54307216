"""Hand-written footstep plans for tests, benchmarks and demos (no planner involved).

A plan here is a list of footstep poses with feet alternating; swings come from the
planner's own swing engine (:func:`stairkit.planner.kernels.swing.swing_points`) so that they
follow the same timing law as planned swings.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import mujoco
import numpy as np

from stairkit.planner.footsteps import Footstep, FootstepPlan, Swing
from stairkit.planner.kernels.swing import SWING_SAMPLES, swing_min_apex, swing_points
from stairkit.robot.control_params import load_control_params
from stairkit.robot.model import apply_physics_options, robot_mjspec
from stairkit.robot.params import Robot

__all__ = ["min_apex", "plan_from_poses", "straight_plan", "stairs_height", "stairs_plan",
           "profile_scene"]


def _grid(height: Callable[[float], float], poses: np.ndarray,
          res: float) -> tuple[np.ndarray, float, float]:
    """Height grid (ny, nx) of a height profile along x around the poses, and its origin."""
    x0, y0 = poses[:, 0].min() - 0.5, poses[:, 1].min() - 0.5
    nx = int(np.ceil((poses[:, 0].max() + 0.5 - x0) / res))
    ny = int(np.ceil((poses[:, 1].max() + 0.5 - y0) / res))
    row = np.array([height(x0 + (i + 0.5) * res) for i in range(nx)])
    return np.tile(row, (ny, 1)), float(x0), float(y0)


def min_apex(poses: np.ndarray, j: int, height: Callable[[float], float],
             foot_size: tuple[float, float] = (0.25, 0.13), margin: float = 0.01,
             h_min: float = 0.02, h_max: float = 0.24, dh: float = 0.02) -> float:
    """Smallest collision-free apex of step ``j`` over a height profile along x [m].

    Uses the planner's swing engine (:func:`stairkit.planner.kernels.swing.swing_min_apex`).
    """
    res = 0.01
    grid, x0, y0 = _grid(height, poses, res)
    a, b = poses[j], poses[j + 2]
    h = swing_min_apex(grid, x0, y0, res, a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3],
                       foot_size[0] / 2 + margin, foot_size[1] / 2 + margin,
                       h_min, h_max, dh, SWING_SAMPLES)
    return float(h if h >= 0 else h_max)


def plan_from_poses(feet: Sequence[str], poses: np.ndarray, apex: float = 0.04,
                    single_support: float = 0.6, double_support: float = 0.4,
                    name: str = "demo",
                    height: Callable[[float], float] | None = None) -> FootstepPlan:
    """A plan through given footstep poses.

    Args:
        feet: Foot of each footstep (``left``/``right``, alternating).
        poses: (n, 4) footstep poses (x, y, z, yaw) [m, rad]; ``poses[0]`` is the initial
            swing foot, ``poses[1]`` the initial support foot.
        apex: Swing apex height above the higher end [m].
        single_support: T_ss written into the plan's timing [s].
        double_support: T_ds [s].
        name: World name stored in the plan.
        height: Terrain height profile along x; when given, each step gets the smallest
            collision-free apex of at least ``apex``.

    Returns:
        The plan (``t`` of each footstep per the contract, first lift at 0).
    """
    poses = np.asarray(poses, dtype=np.float64)
    step = single_support + double_support
    steps = tuple(Footstep(f, float(p[0]), float(p[1]), float(p[2]), float(p[3]), step * i)
                  for i, (f, p) in enumerate(zip(feet, poses)))
    apexes = [apex if height is None else max(apex, min_apex(poses, j, height))
              for j in range(len(poses) - 2)]
    swings = tuple(Swing(j, j + 2, h, swing_points(poses[j], poses[j + 2], h)[0])
                   for j, h in enumerate(apexes))
    return FootstepPlan(
        world=name, world_sha256="", robot="hrp4",
        planner={"name": "hand-written"}, result={"success": True, "cost": float(len(swings))},
        timing={"single_support_s": single_support, "double_support_s": double_support},
        footsteps=steps, swings=swings,
    )


def stairs_height(x0: float, tread: float, rise: float, steps: int,
                  platform: int = 1) -> Callable[[float], float]:
    """Height profile along x of stairs up then down.

    Args:
        x0: Leading edge of the first tread [m].
        tread: Tread depth [m].
        rise: Rise per tread [m].
        steps: Number of treads up (and as many down).
        platform: Number of tread depths of the top platform.

    Returns:
        A function x -> height [m].
    """
    def height(x: float) -> float:
        k = int(np.floor((x - x0) / tread))
        if k < 0:
            return 0.0
        up = min(k + 1, steps)
        down = max(0, k + 1 - steps - platform)
        return float(rise * max(0, up - down))

    return height


def straight_plan(n_steps: int, stride: float = 0.2, width: float = 0.25,
                  height: Callable[[float], float] | None = None, apex: float = 0.04,
                  first: str = "right") -> FootstepPlan:
    """Straight walk along +x from a stance at the origin, ending feet together.

    Args:
        n_steps: Number of steps after the start stance.
        stride: Advance of each footstep over the previous one [m].
        width: Lateral distance between the feet [m].
        height: Terrain height under a footstep x (default flat).
        apex: Swing apex [m].
        first: The foot that swings first.

    Returns:
        The plan; the last two footsteps are side by side.
    """
    other = "left" if first == "right" else "right"
    feet = [first if i % 2 == 0 else other for i in range(n_steps + 2)]
    xs = [0.0, 0.0] + [stride * (i + 1) for i in range(n_steps - 1)]
    xs.append(xs[-1])
    heights = height or (lambda x: 0.0)
    poses = np.array([[x, width / 2 if f == "left" else -width / 2, heights(x), 0.0]
                      for f, x in zip(feet, xs)])
    return plan_from_poses(feet, poses, apex=apex, height=height)


#: Stairs of :func:`stairs_plan`: 3 treads of 0.35 m up by 0.08 m from x = 0.6, a 0.7 m
#: platform, 3 treads down.
STAIRS = {"x0": 0.6, "tread": 0.35, "rise": 0.08, "steps": 3, "platform": 2}


def stairs_plan() -> tuple[FootstepPlan, Callable[[float], float]]:
    """A walk up and down :data:`STAIRS`, both feet on every tread, and its height profile.

    The leading foot steps onto the next tread centre, the trailing foot joins it (the
    usual stair gait of position-controlled humanoids).

    Returns:
        (plan, height profile along x).
    """
    height = stairs_height(**STAIRS)  # type: ignore[arg-type]
    x0, tread = STAIRS["x0"], STAIRS["tread"]
    centres = [0.35] + [x0 + tread * (i + 0.5) for i in range(7)] + [x0 + tread * 7.5]
    xs = [0.0, 0.0] + [c for c in centres for _ in range(2)]
    feet = ["right" if i % 2 == 0 else "left" for i in range(len(xs))]
    poses = np.array([[x, 0.125 if f == "left" else -0.125, height(x), 0.0]
                      for f, x in zip(feet, xs)])
    return plan_from_poses(feet, poses, apex=0.04, height=height, name="stairs"), height


def profile_scene(robot: Robot, height: Callable[[float], float], x_range: tuple[float, float],
                  width: float = 2.0, resolution: float = 0.01) -> mujoco.MjSpec:
    """A scene spec with the robot and terrain boxes following a height profile along x.

    For tests and benchmarks that do not go through a world file (the real scenes come
    from :func:`stairkit.scene.build_scene`). Terrain geoms are static boxes reaching
    from their top down to 1 m below zero, plus a floor plane.

    Args:
        robot: The robot (attached without prefix, its free joint first).
        height: Height profile along x [m].
        x_range: (x_min, x_max) of the terrain [m].
        width: Extent along y, centred on y = 0 [m].
        resolution: Sampling step of the profile [m].

    Returns:
        The spec, physics options set; set ``qpos`` from the stance yourself.
    """
    spec = robot_mjspec(robot)
    apply_physics_options(spec, load_control_params(robot))
    floor = spec.worldbody.add_geom(name="terrain_floor", type=mujoco.mjtGeom.mjGEOM_PLANE,
                                    size=[0.0, 0.0, 1.0], pos=[0.0, 0.0, -1.0])
    floor.conaffinity = 1
    xs = np.arange(x_range[0], x_range[1], resolution)
    tops = np.array([height(x + resolution / 2) for x in xs])
    start = 0
    for i in range(1, len(xs) + 1):
        if i == len(xs) or tops[i] != tops[start]:
            x0, x1, top = xs[start], xs[i - 1] + resolution, tops[start]
            geom = spec.worldbody.add_geom(
                name=f"terrain_box{start}", type=mujoco.mjtGeom.mjGEOM_BOX,
                size=[(x1 - x0) / 2, width / 2, (top + 1.0) / 2],
                pos=[(x0 + x1) / 2, 0.0, (top - 1.0) / 2],
                rgba=[0.55, 0.6 + top, 0.65, 1.0])
            geom.conaffinity = 1
            start = i
    return spec
