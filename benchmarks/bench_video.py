"""Video rendering speed of ``stairkit replay --video`` at 640x360, before and after.

Usage (from the repository root)::

    PYTHONPATH=$PWD python benchmarks/bench_video.py [--replay build/maze/replay.npz]
        [--baseline DIR] [--seconds 4] [--repeat 3]

Each run is the real command, ``python -m stairkit replay REPLAY --video OUT.mp4 --seconds S
--json``, in a fresh interpreter; its JSON summary gives the frames, the rendering wall
time and the rendering CPU time of the process (the software rasterizer's threads
included). The rows alternate between the trees (``--baseline DIR``: another checkout,
for example ``git archive 800b83a | tar -x -C /tmp/base``), so that both see the same load
of a shared machine; medians are reported. Rows:

- ``EGL`` and ``OSMesa`` (``MUJOCO_GL``) for this tree, ``--quality`` (shadows,
  reflections, skybox, 4x multisampling, default tessellation), and the baseline's default;
- frames per CPU second of rendering (what one free core sustains), frames per wall
  second (on a busy machine, lower), and the whole command's CPU seconds, ffmpeg's
  encoder included; the load average before and after (``--egl-only``: the EGL rows
  alone, for a quick wall-clock reading at a quiet moment).

Without ``--replay``, ``build/maze/replay.npz`` is used, written first by the README's
``stairkit simulate worlds/maze.yaml`` if missing (minutes). Prints a table and writes
``benchmarks/results/bench_video.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

_GL_INFO = """
import os
os.environ.setdefault("MUJOCO_GL", "egl")
if os.environ["MUJOCO_GL"] == "osmesa":
    from mujoco.osmesa import GLContext
else:
    from mujoco.egl import GLContext
from OpenGL import GL
ctx = GLContext(64, 64); ctx.make_current()
print(" / ".join(GL.glGetString(x).decode() for x in (GL.GL_VENDOR, GL.GL_RENDERER, GL.GL_VERSION)))
"""


def _gl_info(backend: str) -> str:
    done = subprocess.run([sys.executable, "-c", _GL_INFO], capture_output=True, text=True,
                          env=dict(os.environ, MUJOCO_GL=backend), check=False)
    lines = done.stdout.strip().splitlines()
    return lines[-1] if done.returncode == 0 and lines else f"unavailable: {done.stderr[-200:]}"


def _render(tree: Path, replay: Path, out: Path, seconds: float, backend: str,
            extra: list[str]) -> dict[str, float]:
    """One ``stairkit replay --video`` run: its JSON numbers and the command's CPU seconds."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    done = subprocess.run([sys.executable, "-m", "stairkit", "replay", str(replay), "--video",
                           str(out), "--seconds", str(seconds), "--json", *extra], cwd=tree,
                          env=dict(os.environ, PYTHONPATH=str(tree), MUJOCO_GL=backend),
                          capture_output=True, text=True, check=False)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        raise SystemExit(f"bench_video: {tree}: exit {done.returncode}: {done.stderr[-400:]}")
    doc = json.loads(done.stdout)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"frames": doc["frames"], "render fps (CPU)": doc["render_cpu_fps"],
            "render fps (wall)": doc["render_fps"], "command CPU s (with ffmpeg)": cpu}


def _ensure_replay(path: Path | None) -> Path:
    if path is not None:
        return path.resolve()
    path = ROOT / "build" / "maze" / "replay.npz"
    if not path.is_file():
        subprocess.run([sys.executable, "-m", "stairkit", "simulate", "worlds/maze.yaml",
                        "-o", str(path.parent)], cwd=ROOT, check=True,
                       env=dict(os.environ, PYTHONPATH=str(ROOT)))
    return path


def main() -> None:
    """Measure and print the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--replay", type=Path, default=None, help="a replay.npz")
    parser.add_argument("--baseline", type=Path, default=None, help="checkout to compare")
    parser.add_argument("--seconds", type=float, default=4.0, help="seconds of video per run")
    parser.add_argument("--repeat", type=int, default=3, help="runs per row (median)")
    parser.add_argument("--json", type=Path, default=None, metavar="FILE",
                        help="write the results here (default: "
                        "benchmarks/results/bench_video.json)")
    parser.add_argument("--egl-only", action="store_true",
                        help="only the EGL rows (this tree, baseline): no OSMesa, --quality")
    args = parser.parse_args()
    replay = _ensure_replay(args.replay)
    rows: dict[str, tuple[Path, str, list[str]]] = {
        "this tree, EGL": (ROOT, "egl", []),
        "this tree, OSMesa": (ROOT, "osmesa", []),
        "this tree, EGL, --quality": (ROOT, "egl", ["--quality"]),
    }
    if args.egl_only:
        rows = {"this tree, EGL": rows["this tree, EGL"]}
    if args.baseline is not None:
        rows["baseline, EGL"] = (args.baseline.resolve(), "egl", [])
    samples: dict[str, list[dict[str, float]]] = {name: [] for name in rows}
    load_before = os.getloadavg()
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.repeat):
            for name, (tree, backend, extra) in rows.items():
                samples[name].append(_render(tree, replay, Path(tmp) / "v.mp4", args.seconds,
                                             backend, extra))
    table = {name: {key: round(statistics.median(s[key] for s in runs), 2) for key in runs[0]}
             for name, runs in samples.items()}
    result: dict[str, object] = {
        "replay": str(replay), "size": "640x360", "seconds": args.seconds,
        "repeat": args.repeat, "EGL": _gl_info("egl"), "OSMesa": _gl_info("osmesa"),
        "rows": table,
        "load average (1, 5, 15 min) before, after": [
            [round(v, 2) for v in load_before], [round(v, 2) for v in os.getloadavg()]],
    }
    if "baseline, EGL" in table:
        result["ratio render fps (CPU), this / baseline"] = round(
            table["this tree, EGL"]["render fps (CPU)"]
            / table["baseline, EGL"]["render fps (CPU)"], 2)
    print(f"replay {replay}, 640x360, {args.seconds:g} s per run, median of {args.repeat}")
    print(f"EGL: {result['EGL']}\nOSMesa: {result['OSMesa']}")
    print(f"load average before, after: {result['load average (1, 5, 15 min) before, after']}")
    keys = list(next(iter(table.values())))
    print(f"{'':28s}" + "".join(f"{k:>30s}" for k in keys))
    for name, values in table.items():
        print(f"{name:28s}" + "".join(f"{values[k]:>30}" for k in keys))
    if "ratio render fps (CPU), this / baseline" in result:
        print(f"ratio render fps (CPU), this / baseline: "
              f"{result['ratio render fps (CPU), this / baseline']}")
    out = args.json or ROOT / "benchmarks" / "results" / "bench_video.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=1) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
