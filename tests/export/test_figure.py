"""Pictures are drawn without pyplot and leave the caller's matplotlib backend alone."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from matplotlib.collections import LineCollection

from stairkit.errors import ExportError
from stairkit.export.figure import new_figure, save_figure
from stairkit.export.plot_plan import MAX_TREE_EDGES, draw_tree
from stairkit.planner import TreeDrawing

#: Imports every picture writer after choosing a non-Agg backend, draws a plan, and prints
#: the backend in force and whether pyplot was imported.
_SCRIPT = r"""
import sys
import matplotlib
matplotlib.use("svg")
import numpy as np
import stairkit.campaign.plots, stairkit.export.online_files, stairkit.export.plot_gait
import stairkit.export.plot_map, stairkit.testing.pictures
from stairkit.export.plot_plan import draw_plan
heights = np.zeros((20, 30))
draw_plan(sys.argv[1], heights, (0.0, 0.0), 0.02, (0.25, 0.13), None, None, (0.5, 0.2), 0.1,
          [("left", 0.1, 0.1, 0.0), ("right", 0.1, -0.1, 0.0)], "t")
print(matplotlib.get_backend(), "matplotlib.pyplot" in sys.modules)
"""


def test_drawing_keeps_the_callers_backend_and_never_imports_pyplot(tmp_path: Path) -> None:
    out = tmp_path / "plan.png"
    done = subprocess.run([sys.executable, "-c", _SCRIPT, str(out)], capture_output=True,
                          text=True, check=False)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["svg", "False"]
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_an_unwritable_picture_is_one_export_error(tmp_path: Path) -> None:
    fig = new_figure(figsize=(2, 2))
    fig.subplots().plot([0, 1], [0, 1])
    with pytest.raises(ExportError, match=r"missing/p\.png: cannot write test picture"):
        save_figure(fig, tmp_path / "missing" / "p.png", "test picture")
    assert save_figure(fig, tmp_path / "p.png", "test picture") == tmp_path / "p.png"
    assert (tmp_path / "p.png").stat().st_size > 0


def test_a_large_tree_is_shaded_by_cell_and_a_subset_of_its_edges_drawn() -> None:
    rng = np.random.default_rng(0)
    n = MAX_TREE_EDGES * 3
    support = np.column_stack([rng.uniform(0.0, 0.6, n), rng.uniform(0.0, 0.4, n),
                               np.zeros(n)])
    support[-1, :2] = (0.59, 0.39)   # the last vertex alone in its corner cell
    support[:, 0] *= np.where(np.arange(n) < n - 1, 0.5, 1.0)   # the others in x < 0.3
    tree = TreeDrawing(support=support, parent=np.r_[-1, np.arange(n - 1)],
                       foot=np.zeros(n, dtype=np.int8))
    fig = new_figure(figsize=(3, 2))
    ax = fig.subplots()
    note = draw_tree(ax, tree, (0.0, 0.6, 0.0, 0.4), 0.02)
    assert note == f"tree: {MAX_TREE_EDGES:,} of {n:,} edges drawn, every cell it reached shaded"
    (lines,) = [c for c in ax.collections if isinstance(c, LineCollection)]
    assert len(lines.get_segments()) == MAX_TREE_EDGES
    (shade,) = ax.images
    cells = shade.get_array()
    assert not np.ma.is_masked(cells[19, 29])          # the lone last vertex's cell is shaded
    assert cells[:, 15:29].mask.all()                   # nothing reached x in [0.3, 0.58)
    small = TreeDrawing(support=support[:50], parent=tree.parent[:50], foot=tree.foot[:50])
    ax2 = new_figure(figsize=(3, 2)).subplots()
    assert draw_tree(ax2, small, (0.0, 0.6, 0.0, 0.4), 0.02) == ""
    assert len(ax2.collections[0].get_segments()) == 50 and not ax2.images
