"""Why an on-line walk stalled: the requirement and the cells that block the way on.

When the §4.5 search standing still finds neither a goal nor a frontier stance, the walk
ends (exit 3) and says why (issue 10, item 4: "where a world cannot be climbed on-line,
the walk says why"). :func:`stall_reason` takes the planner's last tree, the alive stance
of known z nearest the goal (where the tree stopped growing towards it) and tries every
catalogue step from it on the planner's own maps of the robot's last map
(:func:`~stairkit.planner.online.invocation_maps.invocation_maps`), the landing's z by the
known-cell rule. Each step is counted by the first requirement it fails:

* ``unseen``: fewer than n-bar of the footprint's cells known (the ground was not seen;
  a frontier step, but none of them left an observable frontier: blind zone, shadow);
* ``gap``: the footprint covers a *gap cell* (an unknown cell between two known levels,
  :mod:`~stairkit.planner.online.gaps`): unmeasured cells at an edge; their extent is
  named (the x and y range of the gap cells under those footprints);
* ``R1``: known cells more than z-bar apart under the footprint (a level change);
* ``R2``, ``R3``, ``body margin``: the step's own line
  (:func:`~stairkit.sim.online.checks.step_failure_on_map`);
* ``valid``: a step that passes (the tree had it; what follows it is blocked).

A step whose footprint breaks R1 or covers gap cells is first slid as the planner slides it
(:func:`~stairkit.planner.kernels.adjust.adjust_known_footstep`, the planner's offsets and
R2 bounds): when that finds a pose of known z, the step is counted by what the *slid* step
fails, and the line says how many were slid and at which heights they land (which tread).
Counted by the catalogue pose alone, building_stairs' stall read "24 break R1" while every
slid landing on the next tread lay in R1's window and failed R3's swing (online20).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from typing import Any

import numpy as np

from stairkit.planner.kernels.adjust import adjust_known_footstep_reference
from stairkit.planner.kernels.expand import FLAG_UNKNOWN
from stairkit.planner.kernels.known_cells import Z_KNOWN, Z_UNKNOWN, footstep_height
from stairkit.planner.online.invocation_maps import invocation_maps
from stairkit.planner.online.planner import OnlinePlanner
from stairkit.planner.online.stance_ground import sole_cells
from stairkit.planner.online.types import Stance
from stairkit.sim.online.checks import step_failure_on_map
from stairkit.sim.online.stop import displaced_step

__all__ = ["StallSteps", "stall_reason", "stall_steps"]


@dataclass(frozen=True)
class StallSteps:
    """The catalogue steps from the stance nearest the goal, by what they fail.

    Attributes:
        stance: That stance (the tree's alive vertex of known z nearest the goal).
        distance: Its support footstep's distance to the goal centre [m].
        counts: Steps per failed requirement (``unseen``, ``gap``, ``R1``, ``R2``,
            ``R3``, ``body margin``, ``valid``).
        gap_box: (x_min, x_max, y_min, y_max) of the gap cells under the ``gap`` steps'
            footprints [m], or None.
        slid: Of ``counts``, the steps counted at their slid pose (footstep adjustment).
        landing_z: Per requirement, (lowest, highest) z of the landings of known z it
            counted [m] (the treads they land on).
    """

    stance: Stance
    distance: float
    counts: Counter[str]
    gap_box: tuple[float, float, float, float] | None
    slid: Counter[str]
    landing_z: dict[str, tuple[float, float]]


def _nearest_stance(planner: OnlinePlanner, goal: np.ndarray) -> tuple[Stance, float] | None:
    """The tree's alive stance of known z whose support is nearest ``goal``, and that distance."""
    tree = planner.tree
    if tree is None or tree.n == 0:
        return None
    n = tree.n
    ok = (tree.alive[:n] != 0) & ((tree.flags[:n] & FLAG_UNKNOWN) == 0)
    if not ok.any():
        return None
    index = np.flatnonzero(ok)
    gap = np.hypot(tree.sup[index, 0] - goal[0], tree.sup[index, 1] - goal[1])
    v = int(index[int(np.argmin(gap))])
    stance = Stance(np.array(tree.swg[v], dtype=np.float64),
                    np.array(tree.sup[v], dtype=np.float64), int(tree.sup_foot[v]))
    return stance, float(gap.min())


def stall_steps(planner: OnlinePlanner, snapshot: Any, goal: np.ndarray) -> StallSteps | None:
    """Every catalogue step from the tree's stance nearest ``goal``, counted (module).

    Args:
        planner: The on-line planner after its last invocation (its tree).
        snapshot: The robot's map then (``heights``, ``ceiling``, ``faces``, grid).
        goal: Goal centre (x, y) [m].

    Returns:
        None when the tree has no stance of known z.
    """
    found = _nearest_stance(planner, np.asarray(goal, dtype=np.float64))
    if found is None:
        return None
    stance, distance = found
    problem, online = planner.problem, planner.online
    maps = invocation_maps(problem, online, snapshot, stance, planner.clearance,
                           planner.footprint_reach, planner.body_margin, False)
    support = maps.terrain.heights
    origin = np.asarray(snapshot.origin, dtype=np.float64)
    res = float(snapshot.resolution)
    margin = float(problem.params.footprint_margin)
    half_l = 0.5 * problem.foot_size[0] + margin
    half_w = 0.5 * problem.foot_size[1] + margin
    ratio, tol = float(online.known_ratio), float(online.height_tolerance)
    catalogue = problem.prim_right if stance.support_foot == 1 else problem.prim_left
    counts: Counter[str] = Counter()
    slid: Counter[str] = Counter()
    landing_z: dict[str, tuple[float, float]] = {}
    gaps = np.zeros(support.shape, dtype=bool)
    search = planner.search
    for i in range(len(catalogue)):
        plan = displaced_step(stance, float(catalogue[i, 0]), float(catalogue[i, 1]),
                          float(catalogue[i, 2]), float(problem.params.h_max))
        land = plan.poses[2]
        z, status = footstep_height(support, float(origin[0]), float(origin[1]), res,
                                    float(land[0]), float(land[1]), float(land[3]), half_l,
                                    half_w, ratio, tol, float(stance.support[2]))
        if status == Z_UNKNOWN:
            counts["unseen"] += 1
            continue
        moved = False
        if status != Z_KNOWN:
            # Slid as the planner slides it (adjust_known_footstep) before it is judged.
            # (its Python twin: an inner kernel is not called from Python, and this
            # diagnosis runs once, after a stall)
            slid_pose = adjust_known_footstep_reference(
                support, (float(origin[0]), float(origin[1])), res, search.adjust,
                (half_l, half_w), (ratio, tol), search.r2, int(stance.support_foot),
                np.asarray(stance.support, dtype=np.float64),
                (float(land[0]), float(land[1]), float(land[3])))
            if slid_pose is None:
                cells = sole_cells(support.shape, origin, res, land, problem.foot_size,
                                   margin)
                covered = cells & np.isposinf(support)
                gaps |= covered
                counts["gap" if covered.any() else "R1"] += 1
                continue
            plan.poses[2, :] = slid_pose
            z, moved = slid_pose[2], True
        plan.poses[2, 2] = float(z)
        why = step_failure_on_map(problem, snapshot, plan.poses, plan.first_foot,
                                  float(problem.params.h_max), tol, planner.body_margin, ratio,
                                  int(online.edge_cells), drop_noise=float(online.swing_tolerance),
                                  other_levels=True)
        key = "valid" if why is None else why.split(":")[0]
        counts[key] += 1
        slid[key] += int(moved)
        low, high = landing_z.get(key, (float(z), float(z)))
        landing_z[key] = (min(low, float(z)), max(high, float(z)))
    box = None
    if gaps.any():
        iy, ix = np.nonzero(gaps)
        box = (float(origin[0] + ix.min() * res), float(origin[0] + (ix.max() + 1) * res),
               float(origin[1] + iy.min() * res), float(origin[1] + (iy.max() + 1) * res))
    return StallSteps(stance, distance, counts, box, slid, landing_z)


def stall_reason(planner: OnlinePlanner, snapshot: Any, goal: np.ndarray) -> str:
    """One line saying which requirement blocks the tree's way on (module docstring).

    Args:
        planner: The on-line planner after its last invocation (its tree).
        snapshot: The robot's map then.
        goal: Goal centre (x, y) [m].
    """
    found = stall_steps(planner, snapshot, goal)
    if found is None:
        return "the tree has no stance of known z"
    s = found.stance.support
    what = {"unseen": "land on unseen ground (fewer than n-bar of the footprint known)",
            "gap": "cover cells between two levels that no image measured (gap cells)",
            "R1": "break R1 on known cells (more than z-bar apart)",
            "R2": "break R2", "R3": "break R3 (swing or body)",
            "known z": "take another z", "body margin": "break the body margin",
            "valid": "are valid (what follows them is blocked)"}
    parts = []
    for k, n in found.counts.most_common():
        part = f"{n} {what.get(k, k)}"
        if found.slid[k]:
            part += f" ({found.slid[k]} of them slid into R1's window first)"
        if k in found.landing_z:
            low, high = found.landing_z[k]
            part += (f" landing at z {low:.2f} m" if abs(high - low) < 0.005
                     else f" landing at z {low:.2f}-{high:.2f} m")
        parts.append(part)
    line = (f"the tree's stance nearest the goal, support ({s[0]:.2f}, {s[1]:.2f}) m at "
            f"z {s[2]:.2f} m, {found.distance:.2f} m from the goal centre: of its "
            f"{sum(found.counts.values())} catalogue steps " + ", ".join(parts))
    if found.gap_box is not None:
        x0, x1, y0, y1 = found.gap_box
        line += f"; the gap cells under them lie in x {x0:.2f}-{x1:.2f} m, y {y0:.2f}-{y1:.2f} m"
    return line
