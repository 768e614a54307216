"""Small synthetic elevation maps and problems for the planner tests (0.02 m cells)."""

from __future__ import annotations

from typing import Any

import numpy as np

from stairkit.planner.problem import PlanningProblem, build_problem
from stairkit.robot import load_robot

RES = 0.02
ROBOT = load_robot("hrp4")
PARAMS = ROBOT.planner
FOOT = ROBOT.foot_size
HALF_LENGTH = 0.5 * FOOT[0] + PARAMS.footprint_margin
HALF_WIDTH = 0.5 * FOOT[1] + PARAMS.footprint_margin
BOUNDS = np.array([PARAMS.dx_minus, PARAMS.dx_plus, PARAMS.dy_minus, PARAMS.dy_plus,
                   PARAMS.dz_minus, PARAMS.dz_plus, PARAMS.dtheta_minus, PARAMS.dtheta_plus,
                   PARAMS.ell])


def flat(width: float = 3.0, depth: float = 2.0, height: float = 0.0) -> np.ndarray:
    """A flat map of width (x) by depth (y) metres."""
    return np.full((round(depth / RES), round(width / RES)), height, dtype=np.float32)


def with_band(heights: np.ndarray, x_from: float, x_to: float, height: float,
              y_from: float | None = None, y_to: float | None = None) -> np.ndarray:
    """Copy of ``heights`` with the cells x in [x_from, x_to) (and y range) set to height."""
    out = heights.copy()
    iy0 = 0 if y_from is None else round(y_from / RES)
    iy1 = out.shape[0] if y_to is None else round(y_to / RES)
    out[iy0:iy1, round(x_from / RES):round(x_to / RES)] = height
    return out


def staircase(width: float, depth: float, x_first: float, tread: float, rise: float = 0.15,
              steps: int = 4) -> np.ndarray:
    """A flat map with ``steps`` treads of ``tread`` m rising by ``rise`` m from ``x_first``.

    The last tread runs to the map's far edge (a landing).
    """
    heights = flat(width, depth)
    for k in range(steps):
        heights = with_band(heights, x_first + tread * k, width, rise * (k + 1))
    return heights


def problem(heights: np.ndarray, goal: tuple[float, float], radius: float = 0.3,
            start_x: float = 0.4, start_y: float = 1.0, criterion: str = "steps",
            clearance: np.ndarray | None = None, **overrides: Any) -> PlanningProblem:
    """A problem on ``heights`` (origin 0, 0) starting facing +x, right foot in support."""
    import dataclasses

    # planner keys, named as in robot.yaml: PlannerParams fields, the rest to its extra
    extra = overrides.pop("extra", None) or {}
    names = {f.name for f in dataclasses.fields(PARAMS)}
    overrides.update({k: v for k, v in extra.items() if k in names})
    rest = {k: v for k, v in extra.items() if k not in names}
    if rest:
        overrides["extra"] = {**PARAMS.extra, **rest}
    params = dataclasses.replace(PARAMS, **overrides) if overrides else PARAMS
    z = float(heights[round(start_y / RES), round(start_x / RES)])
    return build_problem(heights, (0.0, 0.0), RES, clearance,
                         (start_x, start_y + 0.125, z, 0.0), (start_x, start_y - 0.125, z, 0.0),
                         "right", goal, radius, params, FOOT, criterion)
