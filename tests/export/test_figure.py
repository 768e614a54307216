"""Pictures are drawn without pyplot and leave the caller's matplotlib backend alone."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from stairkit.errors import ExportError
from stairkit.export.figure import new_figure, save_figure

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
