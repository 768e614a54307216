"""The two maps the on-line swing and body tests read (R3 on the robot's map).

From the snapshot's known heights: known cells lowered by ``swing_tolerance`` (map
noise; obstacle cells not, :func:`~stairkit.planner.online.margin.obstacle_cells`, nor
the top edges of risers, :func:`~stairkit.planner.online.edges.edge_mask`), at
least at their trusted face bound (:mod:`~stairkit.planner.online.faces`), raised to the
obstacles grown by the body margin (:func:`~stairkit.planner.online.margin.dilate_known`,
docs/online.md, "Body cylinder"). *strict* (stances whose z is known) reads unseen cells
under free-space rays at their ceiling and other unknown cells as obstacles (NaN);
*optimistic* (stances whose z is unspecified) reads unknown cells as free.

Drop cells (:mod:`~stairkit.planner.online.shadow`: unseen cells behind a step down,
certainly lower than the edge) are read by *strict* as the footstep rule reads them, at
the lower surface beside them, not at their ceiling: a footstep whose footprint covers
some of them has its z known at that surface, and its own swing then lifts off from
and lands on cells at its sole's height. Read at their ceiling (a ray that grazed the
edge passed 4-14 cm above the shadow's first cells), every such footstep was a dead end
of the tree (its swings collide with its own footprint at the first sample): measured on
Corridor, the stance on the staircase's top tread whose tree found neither goal nor
frontier (1500 iterations, three invocations) had 11-step plans on the true map, 4 of
whose 11 steps failed the swing test on the robot's map that way.

The top edge of a step down is found against the unseen cells beyond it too
(:func:`_upper_bounds`: a drop cell's fill, else the free-space ceiling, both upper bounds
of the cell's height): the shadow behind the edge holds no known cell, so the edge cells
were lowered by ``swing_tolerance`` and the lowest apex the test accepts passed them 5 mm
low on the true map (``stairs_small``, physics, seed 1, footsteps 52 and 53, R3 at their
landing; eleventh session).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from stairkit.planner.online.edges import edge_mask
from stairkit.planner.online.faces import trusted_faces
from stairkit.planner.online.margin import dilate_known, obstacle_cells

__all__ = ["swing_maps"]


def _upper_bounds(heights: np.ndarray, ceiling: Any, drops: np.ndarray | None
                  ) -> np.ndarray | None:
    """Each unseen cell's upper bound [m]: its drop fill, else its free-space ceiling.

    A known cell more than z-bar above such a bound is the top of a step down even when
    the cell beyond it was never seen (the occlusion shadow): the ray that grazed the
    edge passed below it there. None when neither is given (no bound).
    """
    if ceiling is None and drops is None:
        return None
    bound = np.full(np.shape(heights), np.nan, dtype=np.float32)
    unseen = np.isnan(heights)
    if ceiling is not None:
        c = np.asarray(ceiling, dtype=np.float32)
        bound[unseen & np.isfinite(c)] = c[unseen & np.isfinite(c)]
    if drops is not None:
        d = np.asarray(drops, dtype=np.float32)
        fill = unseen & np.isfinite(d)
        bound[fill] = np.fmin(bound[fill], d[fill])
    return bound


def swing_maps(heights: np.ndarray, faces: Any, ceiling: Any, swing_tolerance: float,
               body_margin: float, resolution: float,
               drops: np.ndarray | None = None, edge_rise: float | None = None,
               edge_reach: int = 1, step_rise: float | None = None
               ) -> tuple[np.ndarray, np.ndarray]:
    """(strict, optimistic) maps of the swing and body tests.

    Args:
        heights: (ny, nx) known heights [m] (NaN unknown, -inf hole).
        faces: (ny, nx) face bounds [m] (NaN: none), or None.
        ceiling: (ny, nx) free-space ceilings [m] (inf: none), or None.
        swing_tolerance: Known cells are lowered by this [m].
        body_margin: Growth of known obstacles [m].
        resolution: Cell side [m].
        drops: (ny, nx) heights as the footstep rule reads them
            (:func:`~stairkit.planner.online.shadow.with_drops`: drop cells at the lower
            surface), or None (no drop cells).
        edge_rise: Known cells more than this above a known cell or hole within
            ``edge_reach`` cells are not lowered [m] (z-bar; None: every known cell is).
        edge_reach: That neighbourhood's Chebyshev radius [cells] (1: the eight
            neighbours; the planner passes ``1 + online.edge_cells``, so that the cell
            behind a smeared nosing is not lowered either: :mod:`~stairkit.planner.online.
            edges`).
        step_rise: The robot's largest R2 step [m]: a face bound on a known cell that a
            known neighbour a step higher explains is a riser's, not a wall's
            (:func:`~stairkit.planner.online.faces.trusted_faces`, slack ``edge_rise``);
            None: every bound more than an obstacle's rise above its cell counts.

    Returns:
        Two (ny, nx) float32 arrays.
    """
    tol = np.float32(swing_tolerance)
    kept = obstacle_cells(heights, resolution)
    if edge_rise is not None:
        kept |= edge_mask(heights, float(edge_rise), max(int(edge_reach), 1),
                          below=_upper_bounds(heights, ceiling, drops))
    lowered = np.where(kept, heights, heights - tol).astype(np.float32)
    # Cells seen only by their steep faces (walls, crates' sides) are obstacles at least
    # as high as their face points; on a known cell only a wall's or crate's bound counts.
    bounds = (np.full_like(lowered, np.nan) if faces is None
              else (trusted_faces(faces, heights, step_rise,
                                  0.0 if edge_rise is None else float(edge_rise))
                    - tol).astype(np.float32))
    seen = np.fmax(lowered, bounds)
    grown = dilate_known(seen, body_margin, resolution)
    optimistic = np.maximum(np.where(np.isnan(seen), np.float32(-np.inf), seen), grown)
    strict = lowered.copy()
    if ceiling is not None:
        # Unseen cells under free-space rays: their ceiling bounds their height.
        unseen = np.isnan(lowered) & np.isfinite(ceiling)
        strict[unseen] = np.asarray(ceiling, dtype=np.float32)[unseen]
    if drops is not None:
        # Drop cells at the lower surface, as the footstep rule reads them.
        drop = np.isnan(lowered) & np.isfinite(drops)
        strict[drop] = (np.asarray(drops, dtype=np.float32)[drop] - tol).astype(np.float32)
    strict = np.where(np.isnan(strict), strict, np.fmax(strict, bounds))
    strict = np.where(np.isnan(strict), strict, np.maximum(strict, grown)).astype(np.float32)
    return strict, optimistic.astype(np.float32)
