"""Swing heights shaped by the terrain under the swing, instead of the plan's fixed apex.

The planner's swing (``stairkit.planner.kernels.swing``) is one symmetric family: the
bump ``16 s^2 (1 - s)^2`` scaled until every sample clears the terrain. A foot whose toe
stands 2 cm from a riser must be 0.16 m higher a fifth of the way into its swing, where
the bump is at 0.44 of its peak, so the apex grows to 0.20-0.24 m over the higher end:
on ``worlds/hard/building_stairs.yaml`` (RRT*, two treads per swing) 0.55 m over the
support foot, beyond the swing leg's knee and hip limits (the commanded sole landed 14 cm
behind; ``docs/simulation.md``). The walk instead follows the lowest smooth height that
clears what lies under the swing:

1. ``required[i]``: the highest map cell under the enlarged sole (the planner's footprint,
   at both the checker's and the controller's yaw law) over the path between the
   neighbouring samples, plus ``clearance * 16 s^2 (1 - s)^2`` (the planner's ``h_min`` by
   default: its own least apex); the ends are the footstep heights;
2. the concave majorant of those points (the foot rises as early and as slowly as it can
   and comes down as late as it can), interpolated by a monotone cubic (Fritsch-Carlson,
   zero vertical velocity at lift-off and touchdown);
3. every sample at which the cubic dips below ``required`` becomes a knot, until none does.

The horizontal path is the plan's, so the footprints, yaw and R3 ii of the plan are
unchanged, and every interior sample stays strictly above the terrain (R3 i). A swing
that climbs or stays level keeps the plan's timing, and is reshaped only where this lowers
its highest point by more than :data:`MIN_GAIN` (flat steps keep the plan's bump).

A swing that **steps down** is always reshaped, and its timing too: *forward, then down*
(:func:`descent_timing`). Its horizontal motion is done by :data:`DESCENT_FORWARD` of the
swing, and it spends the rest going straight down onto its footstep. Measured in kinematic
mode (the controller alone) on ``worlds/hard/building_stairs.yaml`` with
``robots/hrp4-long`` (24-step RRT* plan, ``tests/sim/data/building_stairs_rrtstar_24.json``,
``docs/simulation.md``): the plan's descent over two treads (0.60-0.65 m forward, 0.32 m
down) rises 0.23 m over the upper tread to clear the lower one's nosing, its foot 0.39 m
over the support sole a third into the swing while the CoM reference is 0.70 m over it;
the swing knee folds onto its limit (2.39 of 2.4 rad), and the sole ends 17-21 cm and up
to 1.17 rad off its reference. The foot must stay over the upper treads until its heel has
passed the lower nosing, which with the plan's timing is 97 % of the swing: the terrain's
lowest smooth swing on the plan's timing then drops 0.3 m in the last ticks (still 4.5-6.8
cm off, physics fell). Forward then down: 3.6-5.5 cm off (the controller's 3 cm
``swing_clearance`` bump included), 0.12-0.19 rad, knee on its limit 0-7 % of the swing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

__all__ = ["MIN_GAIN", "SHAPED_SAMPLES", "CLEARANCE", "RISE", "DESCENT_FORWARD", "descent_timing",
           "hermite_slopes", "hermite_eval",
           "cover_heights", "footprint_tops", "required_heights", "shape_swing", "ShapedPlan",
           "shape_plan_swings"]

#: A swing is reshaped only if its highest point comes down by more than this [m]. With
#: 0.01 m, hrp4's random walks up and down 0.16 m rises (robustness suite) reshaped flat
#: steps beside a terrace for 3 cm and rises-1 closed loop landed 0.0315 rad turned (0.010
#: with the plan's swings, 0.009 at 0.05 m); the climbs that fell come down 0.09-0.20 m.
MIN_GAIN = 0.05
#: Samples of a reshaped swing (both ends included), equally spaced in time: 2x the
#: planner's 41 intervals, so the linear interpolation of the controller's reference is
#: smooth.
SHAPED_SAMPLES = 81
_SUB = 3  # footprints tested per sample interval (conservative between samples)
#: Clearance of the shaped swing over the terrain under it [m] (the controller adds its
#: ``swing_clearance`` bump on top). 0.02 m (the planner's h_min) lifted the sole 3 mm in
#: the first 10 % of the swing, and a trailing toe dragged on its tread at lift-off.
CLEARANCE = 0.05
#: Fraction of the swing over which the clearance ramps up from lift-off (and down to
#: touchdown).
RISE = 0.15
_DESCENT = 1e-3  # [m] a swing ending this much lower than it starts is a step down
#: Fraction of a step-down swing's time by which its horizontal motion is done: the foot
#: goes forward over the upper treads first, then down onto its footstep (a path the
#: folded swing leg can follow; :func:`descent_timing`). The last 30 % of a 0.6 s single
#: support (0.18 s) lowers the foot at most 0.37 m on building_stairs (0.32 m riser plus
#: clearance).
DESCENT_FORWARD = 0.7


def descent_timing(s: np.ndarray, plan_law: np.ndarray,
                   forward: float = DESCENT_FORWARD) -> np.ndarray:
    """Path fraction of a step-down swing at time fractions ``s``: forward first, then down.

    The plan's horizontal timing law (its path fraction at equally spaced times) is run
    ``1 / forward`` times faster: the foot has travelled its whole horizontal path at
    ``forward`` of the swing and spends the rest going straight down.

    Args:
        s: (K,) time fractions 0..1.
        plan_law: (P,) the plan's path fraction at ``P`` equally spaced times, 0 to 1.
        forward: Time fraction at which the horizontal motion ends.

    Returns:
        (K,) path fractions, 0 to 1, non-decreasing.
    """
    law = np.maximum.accumulate(np.clip(np.asarray(plan_law, dtype=np.float64), 0.0, 1.0))
    t = np.minimum(np.asarray(s, dtype=np.float64) / forward, 1.0)
    return np.interp(t, np.linspace(0.0, 1.0, len(law)), law)


def _descent_path(points: np.ndarray, s: np.ndarray) -> np.ndarray:
    """(K, 2) horizontal sole positions of a step-down swing at times ``s`` (forward first)."""
    seg = np.linalg.norm(np.diff(points[:, :2], axis=0), axis=1)
    arc = np.concatenate([[0.0], np.cumsum(seg)])
    if arc[-1] < 1e-9:
        return np.repeat(points[:1, :2], len(s), axis=0)
    law = arc / arc[-1]
    w = descent_timing(s, law)
    return np.stack([np.interp(w, law, points[:, 0]), np.interp(w, law, points[:, 1])], 1)


def hermite_slopes(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Fritsch-Carlson slopes of the monotone cubic through ``(x, y)``; 0 at both ends.

    Args:
        x: (n,) increasing knots.
        y: (n,) values.

    Returns:
        (n,) slopes dy/dx: the weighted harmonic mean of the neighbouring secants where
        they have the same sign, else 0 (the cubic then stays between the knot values on
        every interval).
    """
    n = len(x)
    d = np.zeros(n)
    if n < 3:
        return d
    h = np.diff(x)
    delta = np.diff(y) / h
    for k in range(1, n - 1):
        a, b = delta[k - 1], delta[k]
        if a * b <= 0.0:
            continue
        w1, w2 = 2.0 * h[k] + h[k - 1], h[k] + 2.0 * h[k - 1]
        d[k] = (w1 + w2) / (w1 / a + w2 / b)
    return d


def hermite_eval(x: np.ndarray, y: np.ndarray, d: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The cubic Hermite interpolant of knots ``(x, y)`` with slopes ``d`` at ``t``."""
    t = np.asarray(t, dtype=np.float64)
    k = np.clip(np.searchsorted(x, t, side="right") - 1, 0, len(x) - 2)
    h = x[k + 1] - x[k]
    u = (t - x[k]) / h
    u2, u3 = u * u, u * u * u
    return ((2 * u3 - 3 * u2 + 1) * y[k] + (u3 - 2 * u2 + u) * h * d[k]
            + (-2 * u3 + 3 * u2) * y[k + 1] + (u3 - u2) * h * d[k + 1])


def _upper_hull(s: np.ndarray, r: np.ndarray) -> list[int]:
    """Indices of the vertices of the concave majorant of points ``(s, r)`` (s sorted)."""
    hull: list[int] = []
    for i in range(len(s)):
        while len(hull) >= 2:
            a, b = hull[-2], hull[-1]
            # b lies on or below the chord a -> i: drop it.
            if (r[b] - r[a]) * (s[i] - s[a]) <= (r[i] - r[a]) * (s[b] - s[a]):
                hull.pop()
            else:
                break
        hull.append(i)
    return hull


def cover_heights(s: np.ndarray, required: np.ndarray) -> np.ndarray:
    """Lowest-knotted smooth heights at ``s`` at least ``required`` (ends kept exactly).

    Args:
        s: (K,) sample times, 0 to 1, increasing.
        required: (K,) least height at each sample [m]; ``required[0]`` and
            ``required[-1]`` are the lift-off and touchdown heights, met exactly.

    Returns:
        (K,) heights: the monotone cubic through the concave majorant's vertices (and
        through every sample it would otherwise dip below), zero slope at both ends.
    """
    knots = set(_upper_hull(s, required))
    for _ in range(len(s)):
        idx = np.array(sorted(knots))
        z = hermite_eval(s[idx], required[idx], hermite_slopes(s[idx], required[idx]), s)
        short = required - z
        worst = int(np.argmax(short))
        if short[worst] <= 1e-12:
            return z
        knots.add(worst)
    return np.asarray(required, dtype=np.float64).copy()  # every sample a knot: exact


def _swept_top(heights: np.ndarray, x0: float, y0: float, res: float, xy: np.ndarray,
               half_length: float, half_width: float) -> float:
    """Highest cell of the box holding the sole (any yaw) along the path (NaN: ``inf``)."""
    ext = math.hypot(half_length, half_width) + 0.5 * res
    rows, cols = heights.shape
    ix0 = max(int(math.floor((xy[:, 0].min() - ext - x0) / res)), 0)
    ix1 = min(int(math.floor((xy[:, 0].max() + ext - x0) / res)), cols - 1)
    iy0 = max(int(math.floor((xy[:, 1].min() - ext - y0) / res)), 0)
    iy1 = min(int(math.floor((xy[:, 1].max() + ext - y0) / res)), rows - 1)
    if ix1 < ix0 or iy1 < iy0:
        return -math.inf
    box = heights[iy0:iy1 + 1, ix0:ix1 + 1]
    if np.isnan(box).any():
        return math.inf
    return float(box.max())


def footprint_tops(heights: np.ndarray, x0: float, y0: float, res: float, xs: np.ndarray,
                   ys: np.ndarray, yaws: np.ndarray, half_length: float,
                   half_width: float) -> np.ndarray:
    """Highest map cell under a sole rectangle at each of many poses, at once [m].

    The same cells as :func:`~stairkit.planner.kernels.grid_cells.rect_height_range_reference`
    (cell centres strictly inside the rectangle grown by half a cell along each axis;
    ``-inf`` outside the grid, ``inf`` where a cell is NaN), for every pose in one array
    pass (the per-pose reference costs about 25 us of numpy overhead per call: 0.7 CPU s
    for a 30-step walk up and down rises).

    Args:
        heights: Elevation grid (rows y, columns x) [m].
        x0: Grid origin x [m].
        y0: Grid origin y [m].
        res: Cell size [m].
        xs: (S,) rectangle centres x [m].
        ys: (S,) rectangle centres y [m].
        yaws: (S,) rectangle yaws [rad].
        half_length: Half length [m].
        half_width: Half width [m].

    Returns:
        (S,) the highest cell of each footprint.
    """
    xs, ys, yaws = (np.asarray(v, dtype=np.float64) for v in (xs, ys, yaws))
    half = 0.5 * res
    reach = math.hypot(half_length, half_width) + half
    width = int(math.ceil(2.0 * reach / res)) + 2
    steps = np.arange(width)
    ix = np.floor((xs - reach - x0) / res).astype(np.int64)[:, None] + steps  # (S, W)
    iy = np.floor((ys - reach - y0) / res).astype(np.int64)[:, None] + steps
    dx = (x0 + (ix + 0.5) * res - xs[:, None])[:, None, :]  # (S, 1, W)
    dy = (y0 + (iy + 0.5) * res - ys[:, None])[:, :, None]  # (S, W, 1)
    c, s = np.cos(yaws)[:, None, None], np.sin(yaws)[:, None, None]
    ext_x = half_length * np.abs(c) + half_width * np.abs(s) + half
    ext_y = half_length * np.abs(s) + half_width * np.abs(c) + half
    slack = half * (np.abs(c) + np.abs(s))
    overlap = ((np.abs(dx) < ext_x) & (np.abs(dy) < ext_y)
               & (np.abs(dx * c + dy * s) < half_length + slack)
               & (np.abs(-dx * s + dy * c) < half_width + slack))
    rows, cols = heights.shape
    inside = ((iy >= 0) & (iy < rows))[:, :, None] & ((ix >= 0) & (ix < cols))[:, None, :]
    values = np.full(overlap.shape, -np.inf)
    grid_y = np.broadcast_to(np.clip(iy, 0, rows - 1)[:, :, None], overlap.shape)
    grid_x = np.broadcast_to(np.clip(ix, 0, cols - 1)[:, None, :], overlap.shape)
    take = overlap & inside
    values[take] = heights[grid_y[take], grid_x[take]]
    values = np.where(np.isnan(values), np.inf, values)
    return values.reshape(len(xs), -1).max(axis=1)


def required_heights(heights: np.ndarray, x0: float, y0: float, res: float, s: np.ndarray,
                     xy: np.ndarray, a: np.ndarray, b: np.ndarray, half_length: float,
                     half_width: float, clearance: float, rise: float = RISE) -> np.ndarray:
    """Least sole height at each swing sample: the terrain under the path, plus clearance.

    Args:
        heights: Elevation grid (rows y, columns x) [m]; NaN cells are obstacles.
        x0: Grid origin x [m].
        y0: Grid origin y [m].
        res: Cell size [m].
        s: (K,) sample times 0..1.
        xy: (K, 2) horizontal sole positions at ``s`` [m].
        a: Lift-off footstep (x, y, z, yaw).
        b: Touchdown footstep (x, y, z, yaw).
        half_length: Half length of the (enlarged) sole [m].
        half_width: Half width [m].
        clearance: Extra height over the terrain, ramped from 0 at lift-off to its
            value at ``rise`` of the swing, and back to 0 at touchdown [m].
        rise: Fraction of the swing of each ramp.

    Returns:
        (K,) heights; the ends are ``a[2]`` and ``b[2]``. Each interior sample covers the
        footprints between its neighbours (``_SUB`` per interval), at the yaw of the
        checker (by horizontal progress) and of the controller (linear in time).
    """
    span = b[:2] - a[:2]
    length2 = float(span @ span)
    dyaw = math.atan2(math.sin(b[3] - a[3]), math.cos(b[3] - a[3]))
    n = len(s)
    out = np.empty(n)
    out[0], out[-1] = a[2], b[2]
    ramp = clearance * np.minimum(1.0, np.minimum(s, 1.0 - s) / rise)
    floor = min(a[2], b[2])
    if _swept_top(heights, x0, y0, res, xy, half_length, half_width) <= floor:
        out[1:-1] = floor + ramp[1:-1]  # nothing under the path above the lower end
        return out
    fine_s = np.linspace(0.0, 1.0, (n - 1) * _SUB + 1)
    fine_xy = np.stack([np.interp(fine_s, s, xy[:, 0]), np.interp(fine_s, s, xy[:, 1])], 1)
    u = (np.clip((fine_xy - a[:2]) @ span / length2, 0.0, 1.0) if length2 > 1e-12
         else fine_s)
    top = footprint_tops(heights, x0, y0, res, fine_xy[:, 0], fine_xy[:, 1], a[3] + dyaw * u,
                         half_length, half_width)
    if dyaw != 0.0:  # the controller's yaw (linear in time) as well as the checker's
        top = np.maximum(top, footprint_tops(heights, x0, y0, res, fine_xy[:, 0],
                                             fine_xy[:, 1], a[3] + dyaw * fine_s,
                                             half_length, half_width))
    for i in range(1, n - 1):
        lo, hi = (i - 1) * _SUB, (i + 1) * _SUB
        out[i] = max(float(top[lo:hi + 1].max()), floor) + ramp[i]
    return out


def shape_swing(points: np.ndarray, a: np.ndarray, b: np.ndarray, emap: Any,
                half_length: float, half_width: float, clearance: float,
                samples: int = SHAPED_SAMPLES) -> tuple[np.ndarray | None, np.ndarray]:
    """Terrain-shaped swing points (or ``None`` where the plan's swing is kept) and floor.

    Args:
        points: (K, 3) the plan's swing sole positions, equally spaced in time [m].
        a: Lift-off footstep (x, y, z, yaw).
        b: Touchdown footstep (x, y, z, yaw).
        emap: Elevation map (``heights``, ``origin``, ``resolution``) or such a tuple.
        half_length: Half length of the enlarged sole [m].
        half_width: Half width [m].
        clearance: Clearance over the terrain [m] (:func:`required_heights`).
        samples: Samples of the reshaped swing.

    Returns:
        ``(shaped, floor)``: ``shaped`` (samples, 3) is the plan's horizontal path
        resampled in time (a step down: forward first, :func:`descent_timing`) with heights
        from :func:`cover_heights` of :func:`required_heights`, or ``None`` where the plan's
        swing is kept: a climb or level step that this does not lower by more than
        :data:`MIN_GAIN`, or a terrain with no finite bound under the path; ``floor`` is the
        required height at each point of the swing walked (``shaped``, else ``points``),
        never above that swing's own height (what the descent hold keeps a lagging sole
        above).
    """
    from stairkit.planner.checker import map_arrays

    heights, x0, y0, res = map_arrays(emap)
    points = np.asarray(points, dtype=np.float64)
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    s_plan = np.linspace(0.0, 1.0, len(points))
    descent = b[2] < a[2] - _DESCENT
    s = np.linspace(0.0, 1.0, samples)
    if descent:
        xy = _descent_path(points, s)
    else:
        xy = np.stack([np.interp(s, s_plan, points[:, 0]), np.interp(s, s_plan, points[:, 1])],
                      1)
    required = required_heights(heights, x0, y0, res, s, xy, a, b, half_length, half_width,
                                clearance)
    finite = bool(np.all(np.isfinite(required)))
    if not finite:
        return None, points[:, 2].copy()
    if descent:
        z = cover_heights(s, required)
        return np.column_stack([xy, z]), np.minimum(required, z)
    z = cover_heights(s, required)
    if float(z.max()) > float(points[:, 2].max()) - MIN_GAIN:
        return None, np.minimum(np.interp(s_plan, s, required), points[:, 2])
    return np.column_stack([xy, z]), np.minimum(required, z)


@dataclass(frozen=True)
class ShapedPlan:
    """A plan whose swings follow the terrain (:func:`shape_plan_swings`).

    Attributes:
        plan: The plan walked (the input plan when no swing changed).
        reshaped: Indices of the swings replaced.
        floors: Least sole height at every point of each swing of ``plan`` (``(K,)``
            each, the terrain under it plus clearance): the descent hold's heights
            (:attr:`stairkit.control.reference.WalkReference.floors`).
    """

    plan: Any
    reshaped: tuple[int, ...]
    floors: tuple[np.ndarray, ...]


def shape_plan_swings(plan: Any, emap: Any, robot: Any,
                      clearance: float | None = None) -> ShapedPlan:
    """The plan with every swing that :func:`shape_swing` lowers replaced.

    Args:
        plan: A :class:`~stairkit.planner.footsteps.FootstepPlan`.
        emap: The world's elevation map.
        robot: The robot (foot size, ``planner.footprint_margin``).
        clearance: Clearance over the terrain [m] (default :data:`CLEARANCE`).

    Returns:
        The :class:`ShapedPlan`. Each reshaped swing's ``apex`` is its new highest point
        over its higher end.
    """
    p = robot.planner
    half_length = 0.5 * float(robot.foot_size[0]) + float(p.footprint_margin)
    half_width = 0.5 * float(robot.foot_size[1]) + float(p.footprint_margin)
    clear = CLEARANCE if clearance is None else float(clearance)
    poses = plan.poses()
    swings, reshaped, floors = list(plan.swings), [], []
    for j, sw in enumerate(plan.swings):
        a, b = poses[sw.from_index], poses[sw.to_index]
        points, floor = shape_swing(sw.points, a, b, emap, half_length, half_width, clear)
        floors.append(floor)
        if points is None:
            continue
        apex = float(points[:, 2].max() - max(a[2], b[2]))
        swings[j] = replace(sw, apex=apex, points=points)
        reshaped.append(j)
    walked = replace(plan, swings=tuple(swings)) if reshaped else plan
    return ShapedPlan(walked, tuple(reshaped), tuple(floors))
