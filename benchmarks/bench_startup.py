"""Start-up and first-run costs: --help, each command's first output line, the README command
on a cold and a warm numba cache (with the CPU seconds spent compiling), video frame rate.

Usage (from the repository root)::

    PYTHONPATH=$PWD python benchmarks/bench_startup.py [--baseline DIR] [--readme]

``--baseline DIR`` measures another checkout the same way in the same run (for example
``git archive 800b83a | tar -x -C /tmp/base``), so that "before" and "after" see the same
load of a shared machine: single runs alternate between the trees, the README runs of the
two trees run at the same time. Rows:

- ``python -c pass`` and ``stairkit --help``: wall and CPU seconds (median of 5).
- per command (``new``, ``build``, ``plan``, ``check``, ``gait``, ``simulate``, ``replay
  --video``, ``test``, ``campaign run``, ``campaign report``, ``simulate --online``) on the
  small world ``tests/data/flat_small.yaml``: wall seconds to its first output line, run
  under a pseudo-terminal (stdout and stderr both a terminal, as a user sees it: stage
  lines are printed there), warm cache (median of 3; the command is then stopped with
  SIGTERM, which it handles). Goal of issue 13: under 2 s for every command.
- ``--readme``: ``stairkit simulate worlds/maze.yaml`` on an empty ``NUMBA_CACHE_DIR``, then
  again on the filled one: wall and CPU seconds (``getrusage`` of the child), and the CPU
  seconds numba spent compiling, summed over its top-level compile events (``numba:compile``
  listener in the child), in all and per package (``stairkit.planner``, ``stairkit.gait``),
  with the kernels that cost most (that listener sees the command's own process: kernels
  compiled by background warm-up processes count in ``compile_cpu_total_s``, the cold run's
  CPU minus the warm run's, and in the ``compile`` stage's wall time); ``--in-turn`` runs
  the trees one after the other instead of at the same time; then the frame rate of
  ``stairkit replay --video`` (640x360, 4 s) on the walk it wrote. ``--readme-only``: these
  rows alone (the other rows of ``bench_startup.json`` keep their last values).

``--kernels``: instead, the per-kernel table of the README command's cold compile: each
tree in turn on an empty cache with ``STAIRKIT_PREWARM=0`` (every kernel compiled in the
command's process, where the listener sees it), each kernel's own compile CPU seconds
(its callees' compiles subtracted) and how many signatures it was compiled for; written
to ``benchmarks/results/bench_compile_kernels.json``, with each kernel's CPU split into
type inference, lowering (LLVM included) and the other compiler passes.

Prints a table and writes ``benchmarks/results/bench_startup.json`` (rows not measured in
this run keep their values there).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import select
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
WORLD = "tests/data/flat_small.yaml"

#: Runs ``stairkit ARGV`` in this interpreter, recording numba's compile events (CPU s).
#: Guarded: ``simulate`` draws its pictures in a spawned process, which imports the main
#: script; unguarded, every such process ran the whole command again.
_PROFILED = r"""
import json, sys, time
from numba.core import event
records, stack = [], []
class _Listener(event.Listener):
    def on_start(self, ev):
        stack.append([time.process_time(), 0.0])
    def on_end(self, ev):
        start, inner = stack.pop()
        total = time.process_time() - start
        if stack:
            stack[-1][1] += total
        fn = getattr((ev.data or {}).get("dispatcher"), "py_func", None)
        name = f"{fn.__module__}.{fn.__qualname__}" if fn is not None else "?"
        records.append((name, total, total - inner, len(stack)))
event.register("numba:compile", _Listener())
passes, pass_stack = {}, []  # (kernel, stage) -> own CPU s of its compiler passes
class _Passes(event.Listener):
    def on_start(self, ev):
        pass_stack.append([time.process_time(), 0.0])
    def on_end(self, ev):
        start, inner = pass_stack.pop()
        total = time.process_time() - start
        if pass_stack:
            pass_stack[-1][1] += total
        name = ev.data["name"].split(" [")[0]
        stage = ("typing" if "type_inference" in name else
                 "lowering" if name == "native_lowering" else "other")
        key = (f"{ev.data['module']}.{ev.data['qualname']}", stage)
        passes[key] = passes.get(key, 0.0) + total - inner
event.register("numba:run_pass", _Passes())
if __name__ == "__main__":  # a spawned process (simulate's picture pool) imports it
    from stairkit.cli.main import main
    try:
        code = main(sys.argv[2:])
    except SystemExit as exc:
        code = exc.code
    by_kernel, signatures = {}, {}
    for name, total, own, depth in records:
        by_kernel[name] = by_kernel.get(name, 0.0) + own
        signatures[name] = signatures.get(name, 0) + 1
    top = sorted(by_kernel.items(), key=lambda kv: -kv[1])[:8]
    family = {}
    for name, total, own, depth in records:
        if depth == 0:
            key = ".".join(name.split(".")[:2])
            family[key] = round(family.get(key, 0.0) + total, 2)
    json.dump({"exit": code, "compile_cpu_s": round(sum(r[1] for r in records if r[3] == 0), 2),
               "compiled": len(records), "compile_cpu_s_by_package": family,
               "costliest": {k: round(v, 2) for k, v in top},
               "kernels": {k: [round(v, 3), signatures[k]] for k, v in by_kernel.items()},
               "stages": {f"{k}|{st}": round(v, 3) for (k, st), v in passes.items()}},
              open(sys.argv[1], "w"))
"""


def _env(tree: Path, cache: str | None = None) -> dict[str, str]:
    env = dict(os.environ, PYTHONPATH=str(tree))
    if cache is not None:
        env["NUMBA_CACHE_DIR"] = cache
    return env


def _run(argv: list[str], tree: Path) -> tuple[float, float, int]:
    """(wall s, CPU s of the child, exit code) of a run to its end."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(argv, cwd=tree, env=_env(tree), capture_output=True, check=False)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, done.returncode


def _first_line(argv: list[str], tree: Path) -> float:
    """Wall seconds to the first output line under a pseudo-terminal; then SIGTERM."""
    master, slave = os.openpty()
    start = time.perf_counter()
    proc = subprocess.Popen(argv, cwd=tree, env=_env(tree), stdin=subprocess.DEVNULL,
                            stdout=slave, stderr=slave, start_new_session=True)
    os.close(slave)
    seen = b""
    first = float("nan")
    while True:
        ready, _, _ = select.select([master], [], [], 120.0)
        try:
            chunk = os.read(master, 4096) if ready else b""
        except OSError:  # EIO: the child closed the terminal
            chunk = b""
        if not chunk:
            break
        seen += chunk
        if b"\n" in seen.lstrip(b"\r\n"):
            first = time.perf_counter() - start
            break
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
    while True:  # drain, so that the child never blocks on a full terminal
        try:
            if not os.read(master, 65536):
                break
        except OSError:
            break
    proc.wait()
    os.close(master)
    return first if first == first else time.perf_counter() - start


#: A campaign of two planner runs on the small world (campaign run / report rows).
_CAMPAIGN = """campaign: 1
name: startup
worlds: [{world}]
criteria: [steps]
planners: [rrtstar]
budgets: [{{iterations: 300}}]
runs: 2
workers: 1
"""


def _commands(py: str, tmp: Path) -> dict[str, list[str]]:
    sk = [py, "-m", "stairkit"]
    campaign = tmp / "c.yaml"
    if not campaign.is_file():
        tmp.mkdir(parents=True, exist_ok=True)
        campaign.write_text(_CAMPAIGN.format(world=ROOT / WORLD), encoding="utf-8")
    return {
        "new": [*sk, "new", str(tmp / "n.yaml"), "--template", "stairs", "--force"],
        "build": [*sk, "build", WORLD, "-o", str(tmp / "b")],
        "plan": [*sk, "plan", WORLD, "--iterations", "300", "-o", str(tmp / "p")],
        "check": [*sk, "check", WORLD, str(tmp / "p" / "footsteps.json")],
        "gait": [*sk, "gait", WORLD, "--iterations", "300", "-o", str(tmp / "g")],
        "simulate": [*sk, "simulate", WORLD, "--iterations", "300", "-o", str(tmp / "s")],
        "replay --video": [*sk, "replay", str(tmp / "s" / "replay.npz"), "--video",
                           str(tmp / "v.mp4"), "--seconds", "1"],
        "test": [*sk, "test", WORLD, "--no-simulate", "-o", str(tmp / "t")],
        "campaign run": [*sk, "campaign", "run", str(campaign), "-o", str(tmp / "c")],
        "campaign report": [*sk, "campaign", "report", str(tmp / "c")],
        "simulate --online": [*sk, "simulate", WORLD, "--online", "--iterations", "300",
                              "-o", str(tmp / "o")],
    }


def _readme(trees: dict[str, Path], tmp: Path, together: bool = True
            ) -> dict[str, dict[str, object]]:
    """Cold then warm README runs, the trees side by side (at the same time) or in turn.

    Each run also records the command's own stage times (``--json``: ``compile`` is the
    wall time from the first compile note to the kernels loaded, background warm-up
    processes included) and ``compile_cpu_total_s``, the cold run's CPU minus the warm
    run's (every process of the command, so warm-up processes count too).
    """
    script = tmp / "profiled.py"
    script.write_text(_PROFILED, encoding="utf-8")
    rows: dict[str, dict[str, object]] = {name: {} for name in trees}
    caches = {name: tempfile.mkdtemp(prefix=f"nb_{name}_", dir=tmp) for name in trees}
    runs = ("first run (cold cache)", "second run")
    for run in runs:
        batches = [list(trees)] if together else [[name] for name in trees]
        for batch in batches:
            procs = {}
            for name in batch:
                tree = trees[name]
                out = tmp / f"{name}.json"
                argv = [sys.executable, str(script), str(out), "simulate", "worlds/maze.yaml",
                        "-o", str(tmp / f"maze_{name}"), "--json"]
                summary = open(tmp / f"{name}.summary.json", "wb")
                procs[name] = (subprocess.Popen(argv, cwd=tree, env=_env(tree, caches[name]),
                                                stdout=summary, stderr=subprocess.DEVNULL),
                               time.perf_counter(), out, summary)
            for name, (proc, start, out, summary) in procs.items():
                _, status, usage = os.wait4(proc.pid, 0)
                wall = time.perf_counter() - start
                proc.returncode = os.waitstatus_to_exitcode(status)
                summary.close()
                doc = json.loads(out.read_text()) if out.is_file() else {}
                try:
                    stages = json.loads(Path(summary.name).read_text()).get("stages_s", {})
                except (OSError, ValueError):
                    stages = {}
                doc.pop("kernels", None)  # the per-kernel table is --kernels' (one process)
                doc.pop("stages", None)
                rows[name][run] = {"wall_s": round(wall, 1),
                                   "cpu_s": round(usage.ru_utime + usage.ru_stime, 1),
                                   "stages_s": stages, **doc}
    for name in trees:
        cold, warm = (dict(rows[name][run]) for run in runs)
        rows[name][runs[0]]["compile_cpu_total_s"] = round(
            float(cold["cpu_s"]) - float(warm["cpu_s"]), 1)
    return rows


def _kernels(trees: dict[str, Path], tmp: Path) -> dict[str, object]:
    """Per-kernel compile CPU of the README command, every kernel compiled in one process.

    Each tree in turn runs ``simulate worlds/maze.yaml`` on an empty cache with
    ``STAIRKIT_PREWARM=0`` (no warm-up processes: the ``numba:compile`` listener sees every
    compile). A kernel's CPU is its own: its compile events' CPU less that of the kernels
    compiled inside them (its callees), so the linking and LLVM optimization of its
    callees' code into its module count for it. ``signatures``: how many times it was
    compiled (a kernel compiled for several argument types counts each). ``stages``: per
    kernel, the own CPU seconds of its compiler passes (``numba:run_pass`` events, nested
    compiles subtracted) in type inference (``typing``), in ``native_lowering``
    (``lowering``: its LLVM IR built, optimized and compiled to machine code, its
    callees' linked in) and in the other passes (``other``).
    """
    script = tmp / "profiled.py"
    script.write_text(_PROFILED, encoding="utf-8")
    found: dict[str, dict[str, list[float]]] = {}
    stages: dict[str, dict[str, dict[str, float]]] = {}
    totals: dict[str, dict[str, object]] = {}
    for name, tree in trees.items():
        cache = tempfile.mkdtemp(prefix=f"nbk_{name}_", dir=tmp)
        out = tmp / f"kernels_{name}.json"
        env = dict(_env(tree, cache), STAIRKIT_PREWARM="0")
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run([sys.executable, str(script), str(out), "simulate", "worlds/maze.yaml",
                        "-o", str(tmp / f"mazek_{name}"), "--json"], cwd=tree, env=env,
                       capture_output=True, check=False)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        doc = json.loads(out.read_text()) if out.is_file() else {}
        found[name] = dict(doc.get("kernels", {}))
        for key, value in dict(doc.get("stages", {})).items():
            kernel, stage = key.split("|")
            stages.setdefault(name, {}).setdefault(kernel, {})[stage] = value
        by_stage = {st: round(sum(v.get(st, 0.0) for v in stages.get(name, {}).values()), 2)
                    for st in ("typing", "lowering", "other")}
        totals[name] = {"exit": doc.get("exit"), "compile_cpu_s": doc.get("compile_cpu_s"),
                        "compile_cpu_s_by_stage": by_stage,
                        "kernels_compiled": len(found[name]),
                        "compilations": sum(int(v[1]) for v in found[name].values()),
                        "command_cpu_s": round((after.ru_utime - before.ru_utime)
                                               + (after.ru_stime - before.ru_stime), 1)}
    names = sorted({k for kernels in found.values() for k in kernels},
                   key=lambda k: -max(float(found[t].get(k, [0.0])[0]) for t in trees))
    table = {k: {t: found[t].get(k, [0.0, 0]) for t in trees} for k in names}
    split = {k: {t: stages.get(t, {}).get(k, {}) for t in trees} for k in names}
    return {"load": os.getloadavg(), "totals": totals, "kernels": table, "stages": split}


def _video(trees: dict[str, Path], tmp: Path) -> dict[str, float]:
    """Frames per CPU second of rendering, 640x360, 4 s of the maze walk (median of 3)."""
    fps: dict[str, list[float]] = {name: [] for name in trees}
    for _ in range(3):
        for name, tree in trees.items():
            replay = tmp / f"maze_{name}" / "replay.npz"
            done = subprocess.run([sys.executable, "-m", "stairkit", "replay", str(replay),
                                   "--video", str(tmp / "v.mp4"), "--seconds", "4", "--json"],
                                  cwd=tree, env=_env(tree), capture_output=True, text=True,
                                  check=False)
            if done.returncode == 0:
                fps[name].append(json.loads(done.stdout)["render_cpu_fps"])
    return {name: round(statistics.median(v), 1) for name, v in fps.items() if v}


def main() -> None:
    """Measure and print the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path, default=None, help="checkout to compare")
    parser.add_argument("--readme", action="store_true",
                        help="the README command on a cold and a warm cache (minutes)")
    parser.add_argument("--commands", nargs="+", default=None, metavar="NAME",
                        help="first-line rows of these commands only (default: all)")
    parser.add_argument("--readme-only", action="store_true",
                        help="only the --readme rows (no --help or first-line rows)")
    parser.add_argument("--kernels", action="store_true",
                        help="only the per-kernel compile CPU table of the README command "
                             "(every kernel in one process; writes bench_compile_kernels.json)")
    parser.add_argument("--in-turn", action="store_true",
                        help="README runs of the trees one after the other, not at the same "
                             "time (wall-time compile rows: a tree that compiles in parallel "
                             "processes needs the machine's cores to itself)")
    args = parser.parse_args()
    args.readme = args.readme or args.readme_only
    trees = {"this tree": ROOT}
    if args.baseline is not None:
        trees = {"baseline": args.baseline.resolve(), "this tree": ROOT}
    py = sys.executable
    results = ROOT / "benchmarks" / "results"
    if args.kernels:
        with tempfile.TemporaryDirectory() as tmp_name:
            table = _kernels(trees, Path(tmp_name))
        print(f"{'kernel (own compile CPU s, signatures)':<72s}  "
              + "  ".join(f"{name:>14s}" for name in trees))
        for kernel, values in dict(table["kernels"]).items():  # type: ignore[call-overload]
            print(f"{kernel[-72:]:<72s}  " + "  ".join(
                f"{values[n][0]:>9.2f} ({values[n][1]:>2d})" for n in trees))
        for name, total in dict(table["totals"]).items():  # type: ignore[call-overload]
            print(f"{name}: {json.dumps(total)}")
        results.mkdir(parents=True, exist_ok=True)
        doc = {"command": "stairkit simulate worlds/maze.yaml (STAIRKIT_PREWARM=0, empty cache)",
               "trees": {name: str(t) for name, t in trees.items()}, **table}
        (results / "bench_compile_kernels.json").write_text(json.dumps(doc, indent=1) + "\n",
                                                            encoding="utf-8")
        return
    rows: dict[str, dict[str, object]] = {name: {"tree": str(t)} for name, t in trees.items()}
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        for label, argv in () if args.readme_only else (("python -c pass", [py, "-c", "pass"]),
                            ("stairkit --help", [py, "-m", "stairkit", "--help"])):
            runs: dict[str, list[tuple[float, float, int]]] = {name: [] for name in trees}
            for _ in range(5):
                for name, tree in trees.items():
                    runs[name].append(_run(argv, tree))
            for name in trees:
                rows[name][f"{label}: wall / CPU [s]"] = [
                    round(statistics.median(r[0] for r in runs[name]), 3),
                    round(statistics.median(r[1] for r in runs[name]), 3)]
        chosen = [c for c in _commands(py, tmp) if not args.readme_only and (
            args.commands is None or c in args.commands or c.split()[0] in args.commands)]
        for name, tree in trees.items():  # whole runs: fill the caches, write the inputs
            for argv in _commands(py, tmp / name).values() if chosen else ():
                _run(argv, tree)
        for command in chosen:
            firsts: dict[str, list[float]] = {name: [] for name in trees}
            for _ in range(3):
                for name, tree in trees.items():
                    firsts[name].append(_first_line(_commands(py, tmp / name)[command], tree))
            for name in trees:
                rows[name][f"{command}: first output line [s]"] = round(
                    statistics.median(firsts[name]), 2)
        if args.readme:
            for name, values in _readme(trees, tmp, together=not args.in_turn).items():
                rows[name]["README command"] = values
            for name, fps in _video(trees, tmp).items():
                rows[name]["replay --video 640x360: frames per CPU second"] = fps
    keys = list(dict.fromkeys(k for r in rows.values() for k in r))
    width = max(len(k) for k in keys)
    print(f"{'':<{width}}  " + "  ".join(f"{name:>24s}" for name in trees))
    for key in keys:
        if key == "README command":
            continue
        print(f"{key:<{width}}  " + "  ".join(f"{str(rows[n].get(key, '')):>24s}"
                                            for n in trees))
    for name in trees:
        for run, values in dict(rows[name].get("README command", {})).items():
            print(f"README command, {name}, {run}: {json.dumps(values)}")
    results.mkdir(parents=True, exist_ok=True)
    path = results / "bench_startup.json"
    # Rows not measured this time (--readme, other --commands) keep their last values.
    kept = json.loads(path.read_text(encoding="utf-8")) if path.is_file() else {}
    merged = {name: {**dict(kept.get(name, {})), **values} for name, values in rows.items()}
    path.write_text(json.dumps(merged, indent=1) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
