"""How each corpus file of tests/inputs/ is fed to stairkit (shared by the test and the
driver benchmarks/robustness_corpus.py).

:func:`command_for` turns a corpus file into the stairkit command line that reads it,
preparing in ``work`` what it needs (a robot folder copy, a world naming it). Every
command must exit 2 with a one-line reason naming the input and leave no output file.
"""

from __future__ import annotations

import shlex
import shutil
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
WORLD = REPO / "tests" / "data" / "flat_small.yaml"
SUFFIXES = (".json", ".yaml", ".urdf", ".npz", ".args")

__all__ = ["HERE", "REPO", "WORLD", "corpus_files", "command_for", "reader_for"]


def corpus_files() -> list[Path]:
    """Every corpus file, sorted."""
    return sorted(p for p in HERE.rglob("*") if p.is_file() and p.suffix in SUFFIXES)


def _robot_world(work: Path, robot_yaml: Path | None, urdf: Path | None) -> Path:
    folder = work / "robot"
    shutil.copytree(REPO / "robots" / "hrp4", folder)
    if robot_yaml is not None:
        shutil.copyfile(robot_yaml, folder / "robot.yaml")
    if urdf is not None:
        shutil.copyfile(urdf, folder / "hrp4.urdf")
    doc = yaml.safe_load(WORLD.read_text(encoding="utf-8"))
    doc["robot"] = "./robot"
    world = work / "world.yaml"
    world.write_text(yaml.safe_dump(doc), encoding="utf-8")
    return world


def reader_for(path: Path) -> str | None:
    """For npz files not read by a command: the reader that must refuse it."""
    if path.parent.name == "npz" and path.name.startswith("gait_"):
        return "gait"
    if path.parent.name == "npz" and path.name.startswith("elevation_"):
        return "elevation"
    return None


def command_for(path: Path, work: Path) -> list[str]:
    """The stairkit arguments that read ``path`` (output folder ``work/out``)."""
    out = work / "out"
    kind = path.parent.name
    if kind == "footsteps":
        return ["check", str(WORLD), str(path)]
    if kind == "worlds":
        return ["build", str(path), "-o", str(out)]
    if kind == "robots":
        return ["build", str(_robot_world(work, path, None)), "-o", str(out)]
    if kind == "urdf":
        return ["build", str(_robot_world(work, None, path)), "-o", str(out)]
    if kind == "npz":
        return ["replay", str(path), "--video", str(out / "video.mp4")]
    if kind == "cli":
        replay = work / "replay.npz"
        shutil.copyfile(HERE / "npz" / "replay_time_nan.npz", replay)
        text = path.read_text(encoding="utf-8").strip()
        text = text.format(world=WORLD, out=work, replay=replay)
        args = shlex.split(text)
        if args[0] in ("plan", "simulate") and "-o" not in args:
            args += ["-o", str(out)]
        return args
    raise ValueError(f"{path}: not a corpus file")
