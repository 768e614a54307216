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
"""

from __future__ import annotations

import numpy as np

from stairkit.planner.online.margin import RISE

__all__ = ["trusted_faces"]


def trusted_faces(faces: np.ndarray, heights: np.ndarray) -> np.ndarray:
    """The face bounds the swing and body tests read; NaN elsewhere.

    Args:
        faces: (ny, nx) face bounds [m] (NaN: none).
        heights: (ny, nx) known heights of the same map [m] (NaN: unknown).

    Returns:
        (ny, nx) float32: ``faces`` where the cell is unknown, or known and its bound is
        more than :data:`RISE` above its known height; NaN elsewhere.
    """
    faces = np.asarray(faces, dtype=np.float32)
    heights = np.asarray(heights, dtype=np.float32)
    with np.errstate(invalid="ignore"):
        keep = np.isnan(heights) | (faces > heights + np.float32(RISE))
    return np.where(keep, faces, np.float32(np.nan)).astype(np.float32)
