"""Edge costs of the footstep tree, eqs. (5)-(7), and their weighted combination.

``l1 = 1`` (one step), ``l2 = |z_sup^b - z_swg^a|`` (height change of the swinging foot),
``l3 = 1 / sigma(f_sup^b)`` with sigma read from the clearance map at the cell holding the
landing footstep's centre, floored at one cell side (a cell's clearance is at least that
far from any other cell centre) and 0 where sigma is infinite (no obstacle anywhere). The
edge cost of a criterion such as ``steps+0.5*clearance`` is ``w1 l1 + w2 l2 + w3 l3``.
"""

from __future__ import annotations

import math

import numpy as np

from stairkit.planner.kernels.jit import inner_kernel
from stairkit.planner.kernels.params import SearchParams, Terrain

__all__ = ["edge_cost", "edge_cost_reference"]


@inner_kernel
def edge_cost(params: SearchParams, terrain: Terrain, swing_z: float, x: float, y: float,
              z: float) -> float:
    """Weighted edge cost w1*l1 + w2*l2 + w3*l3 of a step.

    Args:
        params: Search numbers (weights ``w_steps``, ``w_height``, ``w_clearance``).
        terrain: Map arrays (``clearance`` and its grid).
        swing_z: Height the swing foot leaves [m].
        x: Landing footstep x [m] (the new support).
        y: Landing footstep y [m].
        z: Landing footstep z [m].
    """
    cost = params.w_steps + params.w_height * abs(z - swing_z)
    if params.w_clearance > 0.0:
        clearance = terrain.clearance
        res = terrain.res
        ix = min(max(int(math.floor((x - terrain.x0) / res)), 0), clearance.shape[1] - 1)
        iy = min(max(int(math.floor((y - terrain.y0) / res)), 0), clearance.shape[0] - 1)
        sigma = clearance[iy, ix]
        if sigma < res:
            sigma = res
        if math.isfinite(sigma):
            cost += params.w_clearance / sigma
    return cost


def edge_cost_reference(weights: np.ndarray, clearance: np.ndarray, origin: tuple[float, float],
                        res: float, swing_z: float, landing: np.ndarray) -> float:
    """Numpy twin of :func:`edge_cost` (weights (steps, height, clearance), landing (x, y, z))."""
    w_steps, w_height, w_clearance = (float(w) for w in weights)
    cost = w_steps * 1.0 + w_height * abs(landing[2] - swing_z)
    if w_clearance > 0.0:
        ny, nx = clearance.shape
        ix = int(np.clip(math.floor((landing[0] - origin[0]) / res), 0, nx - 1))
        iy = int(np.clip(math.floor((landing[1] - origin[1]) / res), 0, ny - 1))
        sigma = max(float(clearance[iy, ix]), res)
        if math.isfinite(sigma):
            cost += w_clearance / sigma
    return cost
