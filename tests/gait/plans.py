"""Hand-written footstep plans for the gait tests (no planner involved)."""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.footsteps import Footstep, FootstepPlan, Swing

__all__ = ["make_plan", "straight_walk", "turning_walk", "stair_walk", "standing", "wide_walk",
           "catalogue_walk"]

STEP_DURATION = 1.0  # T_ss + T_ds of the hrp4 robot file [s]


def _swing(a: np.ndarray, b: np.ndarray, apex: float, count: int = 31) -> np.ndarray:
    s = np.linspace(0.0, 1.0, count)
    xy = (1 - s)[:, None] * a[None, :2] + s[:, None] * b[None, :2]
    top = max(a[2], b[2]) + apex
    z = (1 - s) * a[2] + s * b[2] + 4 * s * (1 - s) * (top - 0.5 * (a[2] + b[2]))
    return np.column_stack([xy, z])


def make_plan(poses: list[tuple[float, float, float, float]], first_foot: str = "right",
              apex: float = 0.05) -> FootstepPlan:
    """Plan from sole poses (x, y, z, yaw); footsteps alternate starting with first_foot."""
    other = "left" if first_foot == "right" else "right"
    steps = tuple(
        Footstep(first_foot if k % 2 == 0 else other, *map(float, p), t=k * STEP_DURATION)
        for k, p in enumerate(poses)
    )
    arr = np.asarray(poses, dtype=float)
    swings = tuple(Swing(j, j + 2, apex, _swing(arr[j], arr[j + 2], apex))
                   for j in range(len(poses) - 2))
    return FootstepPlan("handmade", "", "hrp4", {"name": "handmade"}, {"success": True},
                        {"single_support_s": 0.6, "double_support_s": 0.4}, steps, swings)


def _pairs(centers: list[tuple[float, float, float, float]], half_width: float = 0.125,
           first_foot: str = "right") -> list[tuple[float, float, float, float]]:
    """Alternate feet around a path of (x, y, z, yaw) centres."""
    out = []
    for k, (x, y, z, yaw) in enumerate(centers):
        side = -1.0 if (k % 2 == 0) == (first_foot == "right") else 1.0
        out.append((x - side * half_width * math.sin(yaw), y + side * half_width * math.cos(yaw),
                    z, yaw))
    return out


def standing() -> FootstepPlan:
    return make_plan(_pairs([(0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0)]))


def straight_walk(n_steps: int = 6, length: float = 0.16) -> FootstepPlan:
    centers = [(0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0)]
    centers += [(length * (k + 1), 0.0, 0.0, 0.0) for k in range(n_steps)]
    centers[-1] = (centers[-2][0], 0.0, 0.0, 0.0)
    return make_plan(_pairs(centers))


def turning_walk(n_steps: int = 8, length: float = 0.12, dyaw: float = 0.3) -> FootstepPlan:
    centers = [(0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0)]
    x = y = yaw = 0.0
    for _ in range(n_steps):
        yaw += dyaw
        x += length * math.cos(yaw)
        y += length * math.sin(yaw)
        centers.append((x, y, 0.0, yaw))
    return make_plan(_pairs(centers))


def stair_walk(rise: float = 0.08, tread: float = 0.22, n_up: int = 3,
               n_down: int = 3) -> FootstepPlan:
    """Up n_up treads and down n_down treads, both feet on each tread."""
    centers = [(0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0)]
    heights = [rise * (k + 1) for k in range(n_up)]
    heights += [rise * (n_up - k - 1) for k in range(n_down)]
    for k, z in enumerate(heights):
        x = tread * (k + 1)
        centers += [(x, 0.0, z, 0.0), (x, 0.0, z, 0.0)]
    return make_plan(_pairs(centers), apex=0.05)


def wide_walk(n_steps: int = 6, length: float = 0.22, half_width: float = 0.15) -> FootstepPlan:
    """Long, wide steps: the moving box constraints become active."""
    centers = [(0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0)]
    centers += [(length * (k + 1), 0.0, 0.0, 0.0) for k in range(n_steps)]
    return make_plan(_pairs(centers, half_width=half_width))


def catalogue_walk(robot, rng: np.random.Generator, n_steps: int = 5) -> FootstepPlan:
    """Random steps from the robot's primitive catalogue, each up or down by 0, 8 or 16 cm."""
    params = robot.planner
    poses = [(0.0, -0.125, 0.0, 0.0), (0.0, 0.125, 0.0, 0.0)]  # right swing, left support
    support_left = True
    for _ in range(n_steps):
        sx, sy, sz, syaw = poses[-1]
        prim = params.primitives_left_support if support_left else params.primitives_right_support
        dx, dy, dth = prim[rng.integers(len(prim))]
        dz = float(rng.choice([-0.16, -0.08, 0.0, 0.08, 0.16]))
        c, s = math.cos(syaw), math.sin(syaw)
        poses.append((sx + c * dx - s * dy, sy + s * dx + c * dy, sz + dz, syaw + dth))
        support_left = not support_left
    return make_plan(poses, first_foot="right")
