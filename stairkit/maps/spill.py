"""The spill rule of the mapper: which points measure a cell (docs/online.md, "Own points").

Depth noise moves a point along its camera ray. Near an edge it can carry the points of
one surface into the neighbouring cell: behind a step down, the upper tread's points
spilled into the occlusion shadow were the only points of the first lower cell, which
then took the upper height with a small variance. :func:`own_points` tells the points
noise cannot have brought from a neighbour; a cell without enough of them is measured
only where :func:`agrees_along_ray` finds the surface going on both ways.
"""

from __future__ import annotations

import numpy as np

__all__ = ["SPILL_REACH", "agrees_along_ray", "own_points"]

#: Cells searched each way along the ray for the measured neighbours of a cell without
#: own points (:func:`agrees_along_ray`): far away, rows of points are sparser than the
#: cells. Behind an 8 cm step down the occlusion shadow is longer than this wherever the
#: rays' depression is below 53 degrees; where it is shorter, the lower tread is within
#: reach and disagrees.
SPILL_REACH = 3


def own_points(xy: np.ndarray, sigma_h: np.ndarray, camera_xy: np.ndarray,
               origin: np.ndarray, resolution: float, sigmas: float) -> np.ndarray:
    """(N,) mask of the points that are their cell's own, not spilled from a neighbour.

    Depth noise moves a point along its ray, horizontally by ``sigma_h`` (one standard
    deviation) towards or away from the camera. A point is its cell's own when it lies
    at least ``sigmas`` of them from the cell's border both ways along the ray's
    horizontal direction: otherwise it may come from the neighbour there (points of an
    upper tread spilled over its edge into the occlusion shadow behind it, measured in
    the ninth session as the upper height one cell onto the lower tread).

    Args:
        xy: (N, 2) points [m].
        sigma_h: (N,) horizontal standard deviation of each point along its ray [m].
        camera_xy: (2,) camera position [m].
        origin: Grid corner (x, y) [m].
        resolution: Cell side [m].
        sigmas: The number of standard deviations.
    """
    xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    d = xy - np.asarray(camera_xy, dtype=np.float64).reshape(1, 2)
    length = np.hypot(d[:, 0], d[:, 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        u = d / length[:, None]
        frac = (xy - np.asarray(origin, dtype=np.float64)) / resolution
        frac -= np.floor(frac)  # position in the cell, [0, 1) per axis
        # Distance along +u and -u to the cell's border, per axis (inf along no motion).
        ahead = np.where(u > 0, (1.0 - frac) / u, np.where(u < 0, frac / -u, np.inf))
        behind = np.where(u > 0, frac / u, np.where(u < 0, (1.0 - frac) / -u, np.inf))
    room = resolution * np.minimum(ahead.min(axis=1), behind.min(axis=1))
    return (length <= 1e-9) | (room >= sigmas * np.asarray(sigma_h, dtype=np.float64))


def agrees_along_ray(image: np.ndarray, cells: np.ndarray, camera_xy: np.ndarray,
                     origin: np.ndarray, resolution: float, tolerance: float,
                     reach: int = SPILL_REACH) -> np.ndarray:
    """(K,) whether each cell's image height agrees with its two neighbours along the ray.

    The neighbours are the first cells measured in this image within ``reach`` steps
    towards and away from the camera (a step: of the eight around a cell, the one nearest
    the horizontal direction from the camera to its centre; far away the image's rows of
    points are sparser than the cells). A cell with no points of its own
    (:func:`own_points`) is measured only on a surface that goes on both ways: behind a
    step down its far neighbour is in the occlusion shadow (none measured within reach)
    or on the lower tread, in front of a riser one of them is at the other level.

    Args:
        image: (ny, nx) this image's height of each cell [m] (NaN: not measured).
        cells: (K,) flat indices of the cells to test.
        camera_xy: (2,) camera position [m].
        origin: Grid corner (x, y) [m].
        resolution: Cell side [m].
        tolerance: The largest height difference to a neighbour [m].
        reach: Cells searched each way for a measured neighbour.
    """
    ny, nx = image.shape
    iy, ix = np.divmod(np.asarray(cells, dtype=np.int64), nx)
    cx = origin[0] + (ix + 0.5) * resolution - camera_xy[0]
    cy = origin[1] + (iy + 0.5) * resolution - camera_xy[1]
    angle = np.arctan2(cy, cx)
    # The step of the eight-neighbourhood nearest the ray's direction (45 degree sectors).
    sector = np.round(angle / (np.pi / 4)).astype(np.int64)
    sx = np.round(np.cos(sector * np.pi / 4)).astype(np.int64)
    sy = np.round(np.sin(sector * np.pi / 4)).astype(np.int64)
    z = image[iy, ix]
    ok = np.ones(len(iy), dtype=bool)
    for sign in (1, -1):
        other = np.full(len(iy), np.nan)
        for k in range(1, reach + 1):  # the first measured cell within reach
            jx, jy = ix + sign * k * sx, iy + sign * k * sy
            todo = np.isnan(other) & (jx >= 0) & (jy >= 0) & (jx < nx) & (jy < ny)
            other[todo] = image[jy[todo], jx[todo]]
        with np.errstate(invalid="ignore"):
            ok &= np.abs(other - z) <= tolerance
    return ok
