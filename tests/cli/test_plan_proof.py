"""``stairkit plan`` on a world the R2 field proves unreachable: exit 3 before anything else.

Issue 8 item 5: the proof runs before the clearance map, the planners' modules and kernels
and matplotlib are loaded; the picture is the raster one of the reachable region. The field
is numpy: numba is not imported, nor scipy (a fresh process, whatever the kernel cache).
"""

from __future__ import annotations

import io
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
#: Modules the exit-3 path must not load (the proof says no before they are needed).
HEAVY = ("numba", "llvmlite", "scipy", "matplotlib", "mujoco", "pinocchio", "trimesh", "open3d",
         "cvxpy", "stairkit.planner.offline.rrtstar", "stairkit.planner.offline.astar",
         "stairkit.planner.offline.optimal")

_PROBE = """
import sys
from stairkit.cli.main import main
code = main(sys.argv[1:])
heavy = {heavy!r}
print("RC", code, "LOADED", *[m for m in heavy if m in sys.modules])
"""


def _plan(*args: str) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ, PYTHONPATH=str(ROOT), STAIRKIT_PREWARM="0")
    return subprocess.run([sys.executable, "-c", _PROBE.format(heavy=HEAVY), "plan", *args],
                          env=env, capture_output=True, text=True, check=False, timeout=600)


def test_a_proved_world_exits_3_loading_no_planner_and_no_plotting(tmp_path: Path) -> None:
    from PIL import Image

    out = tmp_path / "gap"
    run = _plan(str(ROOT / "worlds/hard/gap_unsolvable.yaml"), "--budget", "30", "-o",
                str(out), "--tree-ply")
    assert "RC 3 LOADED" in run.stdout, run.stdout + run.stderr
    assert run.stdout.split("LOADED")[1].split() == [], run.stdout
    assert "0 iterations" in run.stderr and "proof by the distance field" in run.stderr
    assert sorted(p.name for p in out.iterdir()) == ["plan.png", "tree.ply"]
    with Image.open(io.BytesIO((out / "plan.png").read_bytes())) as image:
        image.load()
        pixels = np.asarray(image)
        assert "gap_unsolvable" in image.info["Title"]
    # the reachable region's orange edge and the gold goal ring are drawn
    assert ((pixels == (245, 130, 0)).all(axis=2)).sum() > 100
    assert ((pixels == (212, 160, 0)).all(axis=2)).sum() > 50
    assert (out / "tree.ply").read_text().splitlines()[3] == "element vertex 1"


def test_both_unsolvable_worlds_exit_3_with_their_reason_without_numba(tmp_path: Path) -> None:
    # a fresh process each, on an empty kernel cache: the proof needs no kernel at all
    for name, reason in (("gap", "0.24 m wide on the way to the goal"),
                         ("ledge", "a rise of 0.30 m > dz_plus 0.16 m")):
        env = dict(os.environ, PYTHONPATH=str(ROOT), STAIRKIT_CACHE_DIR=str(tmp_path / "cache"))
        run = subprocess.run(
            [sys.executable, "-c", _PROBE.format(heavy=HEAVY), "plan",
             str(ROOT / f"worlds/hard/{name}_unsolvable.yaml"), "--budget", "5", "-o",
             str(tmp_path / name), "-q", "--tree-ply"],
            env=env, capture_output=True, text=True, check=False, timeout=600)
        assert run.stdout.split("LOADED")[0].split() == ["RC", "3"], run.stdout + run.stderr
        assert run.stdout.split("LOADED")[1].split() == [], run.stdout
        assert reason in run.stderr and "closest stance" in run.stderr, run.stderr
        assert sorted(p.name for p in (tmp_path / name).iterdir()) == ["plan.png", "tree.ply"]
