"""Face bounds the on-line swing and body tests trust (planner.online.faces)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from stairkit.maps.mapping import MapSnapshot
from stairkit.planner.online.faces import trusted_faces
from stairkit.planner.online.margin import RISE
from stairkit.planner.online.planner import OnlinePlanner, Stance
from tests.planner.maps import FOOT, PARAMS, RES, ROBOT, flat, with_band

#: stairs_small's first treads: 0.30 m treads of 0.08 m rise from x = 0.8, the start at 0.3.
TREAD, RISER = 0.30, 0.08
STAIRS = flat(3.0, 2.0)
for _k in range(4):
    STAIRS = with_band(STAIRS, 0.8 + TREAD * _k, 3.0, RISER * (_k + 1))
START = Stance(np.array([0.3, 1.125, 0.0, 0.0]), np.array([0.3, 0.875, 0.0, 0.0]), 1)


def spilled_faces(heights: np.ndarray) -> np.ndarray:
    """Face bounds of a depth camera at each riser: the riser's top in the riser's own
    cell and, spilled by depth noise, in the tread cell in front of it."""
    faces = np.full_like(heights, np.nan)
    for k in range(4):
        edge = round((0.8 + TREAD * k) / RES)
        faces[:, edge - 1:edge + 1] = RISER * (k + 1)
    return faces


def test_a_known_cell_keeps_only_an_obstacles_face_bound() -> None:
    heights = np.array([[0.0, 0.0, np.nan, 0.08]], dtype=np.float32)
    faces = np.array([[0.08, 1.0, 0.5, np.nan]], dtype=np.float32)
    out = trusted_faces(faces, heights)
    # riser spill on a known tread cell: dropped; a wall beside floor points: kept; an
    # unknown cell's bound: kept; no bound: none.
    assert np.isnan(out[0, 0]) and out[0, 1] == np.float32(1.0)
    assert out[0, 2] == np.float32(0.5) and np.isnan(out[0, 3])
    assert RISE > RISER


def test_riser_faces_spilled_onto_the_treads_do_not_stop_the_climb() -> None:
    """With the spilled bounds counted the treads were a cell shorter for the swing test
    and the tree stopped at the first tread (stairs_small, physics, on-line adjustment);
    here, with them counted, 48 of 2652 vertices lay above the first tread and the fourth
    tread was not reached (seeds 1 and 2: not even the third)."""
    online = replace(ROBOT.online.planner, adjust_shift=0.06)
    snap = MapSnapshot(heights=STAIRS, origin=np.zeros(2), resolution=RES,
                       ceiling=STAIRS + np.float32(0.1), faces=spilled_faces(STAIRS))
    planner = OnlinePlanner(PARAMS, online, FOOT, (0.0, 0.0), STAIRS.shape, RES, (2.6, 1.0),
                            0.3, seed=0)
    for _ in range(3):
        planner.replan(START, None, snap, iterations=3000)
    tree = planner.tree
    assert tree is not None
    alive = tree.alive[:tree.n] != 0
    levels = np.round(tree.sup[:tree.n, 2][alive] / RISER).astype(int)
    assert set(levels.tolist()) == {0, 1, 2, 3, 4}
    assert int(np.count_nonzero(levels >= 2)) > 400


def test_a_riser_a_step_high_is_a_risers_face_not_a_walls() -> None:
    """Building stairs' 0.16 m risers (more than RISE): the face points spilled onto the
    tread cell in front (0.156 m above it) are the riser's when a known neighbour stands
    at the bound a step (R2's dz) above; a wall whose top was not seen, or is higher than
    a step, keeps its bound."""
    heights = np.array([[0.32, 0.32, 0.48, 0.48, 0.0, 0.0, np.nan, 0.0, 0.0, 1.0]],
                       dtype=np.float32)
    faces = np.array([[np.nan, 0.476, 0.48, np.nan, np.nan, 0.17, 0.5, np.nan, 0.98,
                       np.nan]], dtype=np.float32)
    before = trusted_faces(faces, heights)
    assert before[0, 1] == np.float32(0.476)  # without the step bound: a wall
    out = trusted_faces(faces, heights, step_rise=0.16, slack=0.02)
    assert np.isnan(out[0, 1])  # the riser's spill: the neighbour at 0.48 explains it
    assert out[0, 5] == np.float32(0.17)  # no known neighbour at 0.17: the top unseen
    assert out[0, 6] == np.float32(0.5)  # an unknown cell's bound always counts
    assert out[0, 8] == np.float32(0.98)  # 0.98 above the floor: more than a step
    # one step higher than the robot's step bound: a wall again
    assert trusted_faces(faces, heights, step_rise=0.12, slack=0.02)[0, 1] == np.float32(0.476)

