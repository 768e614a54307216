"""Seams (stairkit.maps.seams): one-cell slots between patches meant to touch."""

from __future__ import annotations

import contextlib
import io
import math
from pathlib import Path

import numpy as np
import pytest

from stairkit.cli.main import main
from stairkit.maps import ElevationMap
from stairkit.maps.prepared import prepare_world
from stairkit.maps.seams import SEAM_MIN_CELLS, describe_seam, find_seams, seam_cells

REPO = Path(__file__).resolve().parents[2]

# A staircase turned by 2.2 rad and a terrace whose centre was rounded 8 mm too far up
# the flight (the integrator's held-out world of the fourteenth session): the treads end
# 8 mm before the terrace begins.
TURNED = """\
stairkit: 1
name: turned_terrace
map: {{resolution: 0.02, extent: [0.0, 0.0, 6.0, 5.0], base: {base}}}
patches:
  - {{name: plaza, height: 0.0, rect: {{min: [0.0, 0.0], max: [6.0, 1.4]}}}}
  - name: up
    stairs: {{start: [4.0, 1.5], yaw: 2.2, width: 1.0, tread: 0.29, rise: 0.15, steps: 4,
             from: 0.0}}
  - {{name: terrace, height: 0.60, rect: {{center: {centre}, size: [1.0, 1.4], yaw: 2.2}}}}
start: {{left: [1.0, 1.0, 0.0], right: [1.0, 0.8, 0.0], support: right}}
goal: {{center: [3.02, 2.85], radius: 0.25}}
"""
ROUNDED = "[3.02, 2.85]"
# The exact centre 0.5 m past the last tread, and 2 cm further back so the two overlap.
OVERLAPPING = f"[{4.0 + 1.64 * math.cos(2.2):.4f}, {1.5 + 1.64 * math.sin(2.2):.4f}]"


def _world(tmp_path: Path, centre: str, base: str = "0.0") -> Path:
    path = tmp_path / "turned_terrace.yaml"
    path.write_text(TURNED.format(centre=centre, base=base))
    return path


def _emap(heights: np.ndarray) -> ElevationMap:
    return ElevationMap(heights=heights.astype(np.float32), origin=np.zeros(2), resolution=0.02)


def test_a_rounded_edge_leaves_a_dotted_seam_that_names_both_patches(tmp_path) -> None:
    prepared = prepare_world(_world(tmp_path, ROUNDED))
    seams = find_seams(prepared.emap)
    assert len(seams) == 1
    seam = seams[0]
    assert seam.cells >= 10 and seam.level == pytest.approx(0.60)
    assert seam.depth == pytest.approx(0.60)
    # It lies on the line where the fourth tread ends, 4 x 0.29 m up the flight.
    along = (seam.at[0] - 4.0) * math.cos(2.2) + (seam.at[1] - 1.5) * math.sin(2.2)
    assert along == pytest.approx(1.16, abs=0.03)
    text = describe_seam(seam, prepared.world.patches)
    assert "'up' (line 6)" in text and "'terrace' (line 9)" in text and "0.60 m deep" in text


def test_the_same_patches_overlapping_leave_no_seam(tmp_path) -> None:
    assert find_seams(prepare_world(_world(tmp_path, OVERLAPPING)).emap) == []


def test_over_a_hole_base_the_seam_is_a_hole(tmp_path) -> None:
    prepared = prepare_world(_world(tmp_path, ROUNDED, base="hole"))
    seams = find_seams(prepared.emap)
    assert seams and math.isinf(seams[0].depth)
    assert "a hole" in describe_seam(seams[0], prepared.world.patches)


def test_a_one_cell_slot_along_x_y_or_a_diagonal_is_found() -> None:
    for cells in ([(10, c) for c in range(5, 25)], [(r, 10) for r in range(5, 25)],
                  [(r, r) for r in range(5, 25)]):
        h = np.full((30, 30), 0.3)
        for rc in cells:
            h[rc] = 0.0
        mask, level, _ = seam_cells(h)
        assert {tuple(map(int, rc)) for rc in np.argwhere(mask)} >= set(cells[2:-2])
        assert np.all(level[mask] == pytest.approx(0.3))


def test_gaps_two_cells_wide_ledges_and_wedge_tips_are_not_seams() -> None:
    h = np.full((40, 40), 0.2)
    h[:, 18:20] = -np.inf  # a 4 cm gap between two stones
    assert find_seams(_emap(h)) == []
    h = np.zeros((40, 40))
    h[:, 20:] = 0.15  # a step: every cell has a neighbour at its own height
    assert find_seams(_emap(h)) == []
    h = np.full((40, 40), 0.3)
    for r in range(40):  # a wedge of floor narrowing to a one-cell tip between two slopes
        h[r, 20 - r // 4:21 + r // 4] = 0.0
    assert find_seams(_emap(h)) == []


def test_a_lone_low_cell_is_not_reported() -> None:
    h = np.full((20, 20), 0.3)
    h[10, 10] = 0.0
    assert seam_cells(h).mask.sum() < SEAM_MIN_CELLS and find_seams(_emap(h)) == []


@pytest.mark.parametrize("path", sorted((REPO / "worlds").rglob("*.yaml")),
                         ids=lambda p: str(p.relative_to(REPO / "worlds")))
def test_no_bundled_world_has_a_seam(path) -> None:
    assert find_seams(prepare_world(path).emap) == []


def test_build_notes_the_seam_and_still_builds(tmp_path, capsys) -> None:
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        code = main(["build", str(_world(tmp_path, ROUNDED)), "-o", str(tmp_path / "out")])
    assert code == 0 and (tmp_path / "out" / "elevation.npz").is_file()
    notes = [line for line in capsys.readouterr().err.splitlines() if "a seam" in line]
    assert len(notes) == 1 and "turned_terrace.yaml: a seam one cell wide" in notes[0]
