"""Edge cells: a known footprint keeps a cell from the top of a level change (the smear)."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from stairkit.errors import RobotError
from stairkit.planner.kernels.known_cells import Z_KNOWN, Z_VIOLATED, footstep_height
from stairkit.planner.online.edges import deep_edges, edge_mask, low_within, with_edges
from stairkit.robot import load_robot
from stairkit.robot.online_params import OnlineParams
from tests.planner.maps import HALF_LENGTH, HALF_WIDTH, RES, flat, with_band

HRP4 = Path(__file__).resolve().parents[2] / "robots" / "hrp4"


def _smeared() -> tuple[np.ndarray, np.ndarray]:
    """Upper tread 0.16 m for x < 1.0 m, lower 0.08 m beyond; the robot's map has the
    first lower cell (x in [1.00, 1.02)) at the upper tread's height. (map, truth)."""
    truth = with_band(flat(2.0, 1.0, 0.16), 1.0, 2.0, 0.08)
    heights = truth.copy()
    heights[:, 50] = np.float32(0.159)
    return heights, truth


def _args(x_front: float) -> tuple[float, ...]:
    """footstep_height's arguments after the map: on the upper tread, unturned, the front
    of its enlarged footprint at ``x_front``."""
    return (0.0, 0.0, RES, x_front - HALF_LENGTH, 0.5, 0.0, HALF_LENGTH, HALF_WIDTH, 0.9,
            0.02, 0.16)


def test_a_footprint_over_a_smeared_nosing_breaks_r1_with_the_margin() -> None:
    heights, truth = _smeared()
    args = _args(1.015)  # covers the smeared cell, not the true lower tread beyond it
    assert footstep_height(heights, *args)[0:2] == (pytest.approx(0.16, abs=2e-3), Z_KNOWN)
    assert footstep_height(truth, *args)[1] == Z_VIOLATED  # the true map: R1 broken
    marked = with_edges(heights, heights, 0.02, 1)
    assert np.isneginf(marked[:, 50]).all() and np.isfinite(marked[:, :50]).all()
    assert footstep_height(marked, *args)[1] == Z_VIOLATED
    # One cell back from the mapped edge the footstep keeps its known z.
    assert footstep_height(marked, *_args(0.995))[1] == Z_KNOWN
    assert with_edges(heights, heights, 0.02, 0) is heights  # 0: off


def test_edge_mask_marks_cells_above_a_lower_one_within_the_reach() -> None:
    heights = with_band(flat(1.0, 0.4, 0.16), 0.5, 1.0, 0.08)  # the edge at x = 0.5
    heights[:, 30] = np.nan  # unknown cells are no low neighbour
    heights[5, 10] = -np.inf  # a hole is
    one, two = edge_mask(heights, 0.02, 1), edge_mask(heights, 0.02, 2)
    assert one[:, 24].all() and not one[:, 23].any() and not one[:, 25:].any()
    assert two[:, 23].all() and not two[:, 22].any()
    assert one[4:7, 9:12].sum() == 8 and not one[5, 10]  # round the hole
    assert not edge_mask(heights, 0.02, 0).any()
    low = low_within(heights, 1)
    assert low[0, 24] == np.float32(0.08) and low[0, 23] == np.float32(0.16)


def test_edge_cells_is_a_validated_online_key(tmp_path: Path) -> None:
    assert OnlineParams().edge_cells == 0
    text = (HRP4 / "robot.yaml").read_text(encoding="utf-8")
    assert load_robot("hrp4").online.planner.edge_cells == 0 and "edge_cells: 0" in text
    folder = tmp_path / "robot"
    shutil.copytree(HRP4, folder)
    (folder / "robot.yaml").write_text(text.replace("edge_cells: 0", "edge_cells: -1"),
                                       encoding="utf-8")
    with pytest.raises(RobotError, match="edge_cells"):
        load_robot(folder)


def test_only_the_nosings_of_deep_treads_get_edge_cells() -> None:
    """Treads shallower than the depth keep every cell (stairs_small's 0.30 m treads)."""
    stairs = flat(2.0, 0.4)
    for k, x in enumerate((0.4, 0.7, 1.1)):  # treads of 0.30 m, then 0.40 m, then the top
        stairs = with_band(stairs, x, 2.0, 0.08 * (k + 1))
    depth = 17  # cells: tread_depth for HRP-4 with one edge cell (0.34 m)
    deep = deep_edges(stairs, 0.02, depth)
    assert not deep[:, 20].any() and deep[:, 35].all() and deep[:, 55].all()
    marked = with_edges(stairs, stairs, 0.02, 1, depth)
    # Drops face -x at x = 0.4, 0.7, 1.1: the tread above 0.4 (0.30 m) keeps its cell,
    # those above 0.7 (0.40 m) and 1.1 (the top) lose theirs.
    assert np.isfinite(marked[:, 20]).all()
    assert np.isneginf(marked[:, 35]).all() and np.isneginf(marked[:, 55]).all()
    assert np.isneginf(with_edges(stairs, stairs, 0.02, 1)[:, 20]).all()  # depth 0: all
