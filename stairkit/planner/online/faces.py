"""Which face bounds of the robot's map the on-line swing and body tests trust.

A face bound (:attr:`~stairkit.maps.mapping.MapSnapshot.faces`) is a lower bound of a
cell's height from the steep points seen in it: walls and crates' sides seen from the
side, and risers. On an unknown cell it is all the map knows of that cell and always
counts. On a *known* cell it counts only where it rises above the cell's known height by
more than an obstacle's rise (:data:`~stairkit.planner.online.margin.RISE`, 0.15 m): a
wall or a crate whose side shares the cell with floor points. A riser's face points
spilled by depth noise into the tread cell in front of it (a bound 8 cm above a cell
known, correctly, at the lower tread) made every tread one cell shorter for the swing
test: on ``tests/data/stairs_small.yaml`` (0.30 m treads, the 0.27 m enlarged sole) the
tree reached the first tread and never the second on the walked map (physics, 1500
iterations, footstep adjustment 0.06), and reached the landing with those bounds
dropped. Steps are the footstep rule's business (known heights, R1-R2).

A riser taller than :data:`RISE` spills the same way: on building stairs (0.16 m rises,
``robot: hrp4-long``) the tread cell in front of each riser was known at its tread and
carried face points 0.156 m above it, so it counted as a wall and every landing on the
next tread, whose enlarged sole must cover that cell to fit the 0.30 m tread, had no swing
(R3, online20: replayed frame of the walk's stall). With ``step_rise`` (the robot's
largest R2 step), a bound on a known cell is a *riser's*, not a wall's, when a known cell
among its eight neighbours stands at the bound (within ``slack``) at most a step above the
cell: the face is that neighbour's, which the swing and body tests already read at its own
known height. A wall or crate whose top was not seen, or is higher than a step, keeps its
bound. The on-line planner does not pass ``step_rise`` (off): with it, descend_bridge's walk
(physics, seed 0, 1500 iterations) landed 5 footsteps breaking R1 on the true map, main 1
(docs/online.md, 2026-12-25 (online20)).
"""

from __future__ import annotations

import numpy as np

from stairkit.planner.online.margin import RISE

__all__ = ["trusted_faces"]


def _neighbour_top(heights: np.ndarray) -> np.ndarray:
    """The highest known height among each cell's eight neighbours (-inf: none) [m]."""
    known = np.where(np.isfinite(heights), heights, np.float32(-np.inf)).astype(np.float32)
    padded = np.pad(known, 1, constant_values=np.float32(-np.inf))
    ny, nx = known.shape
    top = np.full_like(known, np.float32(-np.inf))
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            if dy or dx:
                np.maximum(top, padded[1 + dy:1 + dy + ny, 1 + dx:1 + dx + nx], out=top)
    return top


def trusted_faces(faces: np.ndarray, heights: np.ndarray, step_rise: float | None = None,
                  slack: float = 0.0) -> np.ndarray:
    """The face bounds the swing and body tests read; NaN elsewhere.

    Args:
        faces: (ny, nx) face bounds [m] (NaN: none).
        heights: (ny, nx) known heights of the same map [m] (NaN: unknown).
        step_rise: The robot's largest step up or down (R2's dz bounds) [m]; None: no
            riser test (every bound more than :data:`RISE` above a known cell counts).
        slack: Map noise allowed between a bound and the neighbour that explains it [m].

    Returns:
        (ny, nx) float32: ``faces`` where the cell is unknown, or known and its bound is
        more than :data:`RISE` above its known height and is no riser's (module text);
        NaN elsewhere.
    """
    faces = np.asarray(faces, dtype=np.float32)
    heights = np.asarray(heights, dtype=np.float32)
    with np.errstate(invalid="ignore"):
        keep = np.isnan(heights) | (faces > heights + np.float32(RISE))
        if step_rise is not None:
            top = _neighbour_top(heights)
            step = np.float32(step_rise) + np.float32(slack)
            riser = (np.isfinite(heights) & (faces <= heights + step)
                     & (top >= faces - np.float32(slack)) & (top <= heights + step))
            keep &= ~riser
    return np.where(keep, faces, np.float32(np.nan)).astype(np.float32)
