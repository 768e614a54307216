"""A wheel carries the bundled worlds and robots: `stairkit build maze` works from any folder."""

from __future__ import annotations

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

#: Building the wheel alone takes over 30 s.
pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[1]
#: What a wheel is built from (a copy, so that the build leaves nothing in the checkout).
SOURCES = ("stairkit", "worlds", "robots", "pyproject.toml", "setup.py", "MANIFEST.in",
           "README.md")


def _run(args: list[str], cwd: Path, timeout: float = 900) -> subprocess.CompletedProcess:
    done = subprocess.run(args, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    assert done.returncode == 0, f"{' '.join(args)}: exit {done.returncode}\n{done.stderr}"
    return done


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    source = tmp_path_factory.mktemp("source")
    for name in SOURCES:
        path = ROOT / name
        if path.is_dir():
            shutil.copytree(path, source / name,
                            ignore=shutil.ignore_patterns("__pycache__", "*.nbi", "*.nbc"))
        else:
            shutil.copy2(path, source / name)
    dist = tmp_path_factory.mktemp("dist")
    _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
          "--no-index", "-q", "-w", str(dist), str(source)], cwd=source)
    (found,) = dist.glob("stairkit-*.whl")
    return found


def test_wheel_holds_every_bundled_world_and_robot_file(wheel: Path) -> None:
    names = set(zipfile.ZipFile(wheel).namelist())
    for folder in ("worlds", "robots"):
        files = [p for p in (ROOT / folder).rglob("*") if p.is_file()
                 and "__pycache__" not in p.parts]
        assert files
        for path in files:
            assert f"stairkit/data/{folder}/{path.relative_to(ROOT / folder).as_posix()}" \
                in names


def test_installed_wheel_builds_a_bundled_world_outside_the_repository(
        wheel: Path, tmp_path: Path) -> None:
    venv = tmp_path / "venv"
    # The dependencies come from this interpreter's site-packages; stairkit from the wheel.
    _run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], cwd=tmp_path)
    python = venv / "bin" / "python"
    _run([str(python), "-m", "pip", "install", "--no-deps", "--no-index", "-q", str(wheel)],
         cwd=tmp_path)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    where = _run([str(python), "-c", "import stairkit; print(stairkit.__file__)"],
                 cwd=elsewhere).stdout.strip()
    assert Path(where).is_relative_to(venv), f"stairkit imported from {where}, not the wheel"
    _run([str(venv / "bin" / "stairkit"), "build", "maze"], cwd=elsewhere)
    built = elsewhere / "build" / "maze"
    assert (built / "scene.xml").is_file() and (built / "elevation.npz").is_file()
    # A name that is neither a file nor a bundled world is a user error (exit 2).
    missing = subprocess.run([str(venv / "bin" / "stairkit"), "build", "no-such-world"],
                             cwd=elsewhere, capture_output=True, text=True, timeout=300)
    assert missing.returncode == 2 and "bundled worlds: " in missing.stderr
