"""Every command prints its first line on a terminal before its heavy imports (issue 13:
the first output line under 2 s; ``benchmarks/bench_startup.py`` measures the seconds,
this test the cause, without a wall-time assert)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
WORLD = str(ROOT / "tests" / "data" / "flat_small.yaml")

#: Runs ``main(argv)`` with stdout and stderr a fake terminal; at the first complete line,
#: writes which heavy modules were imported by then and stops the process.
_PROBE = r"""
import json, os, sys
HEAVY = ("numba", "matplotlib", "mujoco", "pinocchio", "scipy", "ray", "cvxpy", "open3d",
         "trimesh", "stairkit.maps.prepared", "stairkit.planner", "stairkit.campaign",
         "stairkit.testing.parallel")
out, argv = sys.argv[1], json.loads(sys.argv[2])

class Terminal:
    text = ""
    def isatty(self):
        return True
    def write(self, text):
        Terminal.text += text
        if "\n" in Terminal.text.lstrip("\r\n"):
            with open(out, "w") as f:
                json.dump({"line": Terminal.text.strip(),
                           "heavy": [m for m in HEAVY if m in sys.modules]}, f)
            os._exit(0)
        return len(text)
    def flush(self):
        pass

sys.stdout = sys.stderr = Terminal()
from stairkit.cli.main import main
main(argv)
"""


def _cases(tmp: Path) -> dict[str, list[str]]:
    return {
        "build": ["build", WORLD, "-o", str(tmp / "b")],
        "plan": ["plan", WORLD, "--iterations", "10", "-o", str(tmp / "p")],
        "check": ["check", WORLD, WORLD],
        "gait": ["gait", WORLD, "--iterations", "10", "-o", str(tmp / "g")],
        "simulate": ["simulate", WORLD, "--iterations", "10", "-o", str(tmp / "s")],
        "simulate --online": ["simulate", WORLD, "--online", "-o", str(tmp / "o")],
        "replay --video": ["replay", str(tmp / "none.npz"), "--video", str(tmp / "v.mp4")],
        "test": ["test", WORLD, "--no-simulate", "-o", str(tmp / "t")],
        "campaign run": ["campaign", "run", str(ROOT / "campaigns" / "paper_table4.yaml"),
                         "-o", str(tmp / "c")],
        "campaign report": ["campaign", "report", str(tmp / "c")],
    }


@pytest.mark.parametrize("name", list(_cases(Path("."))))
def test_first_line_comes_before_the_heavy_imports(name: str, tmp_path: Path) -> None:
    out = tmp_path / "probe.json"
    done = subprocess.run([sys.executable, "-c", _PROBE, str(out),
                           json.dumps(_cases(tmp_path)[name])], cwd=tmp_path, timeout=300,
                          env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"},
                          capture_output=True, text=True, check=False)
    assert out.is_file(), f"no output line: exit {done.returncode}: {done.stderr[-2000:]}"
    probe = json.loads(out.read_text())
    assert probe["line"].startswith("stairkit "), probe
    assert probe["heavy"] == [], f"{probe['line']!r} came after importing {probe['heavy']}"
