"""Run the corpus of bad inputs (tests/inputs/) through the real command line and count.

Each corpus file is fed to ``python -m stairkit`` in a fresh process (the command of
tests/inputs/corpus.py), with a wall-time limit and an address-space cap, and classified:

* ``handled``: exit 2, stderr of at most 3 lines starting with ``stairkit``, no traceback,
  no output file left, within the time limit;
* ``traceback``, ``wrong exit`` (0, 1, 3, ...), ``hang`` (over the limit), ``memory`` (killed
  or MemoryError at the cap), ``leftover`` (an output file written).

``--tree DIR`` runs another checkout's stairkit (for example the commit before this work,
exported with ``git archive <commit> | tar -x -C DIR``) on the same corpus, so the two
columns of the table come from one machine and one corpus. Prints a table and writes
JSON to benchmarks/results/robustness_<label>.json.

Usage:
    PYTHONPATH=$PWD python benchmarks/robustness_corpus.py [--tree DIR] [--label NAME]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from tests.inputs.corpus import command_for, corpus_files, reader_for  # noqa: E402

READER_SNIPPET = {
    "gait": "from stairkit.export.gait_files import read_gait_npz as r; r({path!r})",
    "elevation": "from stairkit.maps import ElevationMap; ElevationMap.load_npz({path!r})",
}


def _limit_memory(cap: int) -> None:
    resource.setrlimit(resource.RLIMIT_AS, (cap, cap))


def run_one(path: Path, tree: Path, timeout: float, cap: int) -> dict[str, object]:
    """Run one corpus file; return its classification, time and peak memory."""
    with tempfile.TemporaryDirectory(prefix="robust-corpus-") as tmp:
        work = Path(tmp)
        reader = reader_for(path)
        if reader is not None:
            code = (f"import sys\nfrom stairkit.errors import StairkitError\ntry:\n    "
                    f"{READER_SNIPPET[reader].format(path=str(path))}\n"
                    f"except StairkitError as e:\n    print('stairkit read:', str(e)"
                    f".splitlines()[0], file=sys.stderr); sys.exit(e.exit_code)\n")
            argv = [sys.executable, "-c", code]
        else:
            argv = [sys.executable, "-m", "stairkit", *command_for(path, work)]
        env = {**os.environ, "PYTHONPATH": str(tree), "MUJOCO_GL": "egl"}
        start = time.perf_counter()
        proc = subprocess.Popen(argv, cwd=tree, env=env, stdout=subprocess.DEVNULL,
                                stderr=subprocess.PIPE, preexec_fn=lambda: _limit_memory(cap))
        try:
            _, err_bytes = proc.communicate(timeout=timeout)
            hang = False
        except subprocess.TimeoutExpired:
            proc.kill()
            _, err_bytes = proc.communicate()
            hang = True
        wall = time.perf_counter() - start
        usage = resource.getrusage(resource.RUSAGE_CHILDREN)
        err = err_bytes.decode(errors="replace")
        out = work / "out"
        leftover = out.exists() and any(not p.name.startswith(".") for p in out.iterdir())
        lines = [line for line in err.strip().splitlines() if line.strip()]
        if hang:
            verdict = "hang"
        elif "MemoryError" in err or proc.returncode in (-9, 137):
            verdict = "memory"
        elif "Traceback" in err:
            verdict = "traceback"
        elif proc.returncode != 2:
            verdict = "wrong exit"
        elif leftover:
            verdict = "leftover"
        elif not lines or len(lines) > 3 or not all(line.startswith("stairkit") for line in lines):
            verdict = "unclear message"
        else:
            verdict = "handled"
        return {"file": str(path.relative_to(REPO / "tests" / "inputs")), "verdict": verdict,
                "exit": proc.returncode, "wall_s": round(wall, 2),
                "children_max_rss_mb": round(usage.ru_maxrss / 1024, 1),
                "message": lines[-1][:200] if lines else ""}


class _Timeout(BaseException):
    """The per-file time limit passed (raised by SIGALRM inside the command)."""


def run_in_process(path: Path, timeout: float) -> dict[str, object]:
    """Run one corpus file through ``stairkit.cli.main.main`` in this process.

    Much cheaper than a fresh interpreter per file on a loaded machine; the limit is a
    SIGALRM (effective between Python bytecodes, so a long compiled call may overrun it).
    """
    import contextlib
    import io
    import signal
    import traceback

    from stairkit.cli.main import main as stairkit_main

    with tempfile.TemporaryDirectory(prefix="robust-corpus-") as tmp:
        work = Path(tmp)
        reader = reader_for(path)
        err = io.StringIO()

        def alarm(*_: object) -> None:
            raise _Timeout

        signal.signal(signal.SIGALRM, alarm)
        signal.setitimer(signal.ITIMER_REAL, timeout)
        start = time.perf_counter()
        verdict = ""
        code: object = None
        try:
            with contextlib.redirect_stderr(err):
                if reader is not None:
                    from stairkit.errors import StairkitError
                    try:
                        exec(READER_SNIPPET[reader].format(path=str(path)), {})
                        code = 0
                    except StairkitError as exc:
                        print(f"stairkit read: {str(exc).splitlines()[0]}", file=sys.stderr)
                        code = exc.exit_code
                else:
                    try:
                        code = stairkit_main(command_for(path, work))
                    except SystemExit as exc:
                        code = exc.code
        except _Timeout:
            verdict = "hang"
        except MemoryError:
            verdict = "memory"
        except BaseException:  # noqa: BLE001 - an escaped exception is the finding
            err.write(traceback.format_exc())
            verdict = "traceback"
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
        wall = time.perf_counter() - start
        text = err.getvalue()
        out = work / "out"
        leftover = out.exists() and any(not p.name.startswith(".") for p in out.iterdir())
        lines = [line for line in text.strip().splitlines() if line.strip()]
        if not verdict:
            if "Traceback" in text:
                verdict = "traceback"
            elif code != 2:
                verdict = "wrong exit"
            elif leftover:
                verdict = "leftover"
            elif not lines or len(lines) > 3 or not all(line.startswith("stairkit")
                                                        for line in lines):
                verdict = "unclear message"
            else:
                verdict = "handled"
        return {"file": str(path.relative_to(REPO / "tests" / "inputs")), "verdict": verdict,
                "exit": code, "wall_s": round(wall, 2), "children_max_rss_mb": None,
                "message": lines[-1][:200] if lines else ""}


def main() -> None:
    """Run the corpus, print the table, write the JSON."""
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tree", type=Path, default=REPO, help="stairkit checkout to run")
    parser.add_argument("--label", default="current", help="name of the results file")
    parser.add_argument("--timeout", type=float, default=60.0, help="per-run limit [s]")
    parser.add_argument("--memory-gb", type=float, default=8.0, help="address-space cap")
    parser.add_argument("--in-process", action="store_true",
                        help="run every file through main() in this process (the tree's "
                        "stairkit first on sys.path); much faster on a loaded machine")
    args = parser.parse_args()
    cap = int(args.memory_gb * 2**30)
    if args.in_process:
        sys.path.insert(0, str(args.tree.resolve()))
        for name in [m for m in sys.modules if m == "stairkit" or m.startswith("stairkit.")]:
            del sys.modules[name]
        _limit_memory(cap)
    rows = []
    for path in corpus_files():
        row = run_in_process(path, args.timeout) if args.in_process else \
            run_one(path, args.tree.resolve(), args.timeout, cap)
        rows.append(row)
        print(f"{row['verdict']:>15}  {row['exit']!s:>4}  {row['wall_s']:>6.1f} s  {row['file']}",
              flush=True)
    by_kind: dict[str, Counter[str]] = {}
    for row in rows:
        by_kind.setdefault(str(row["file"]).split("/")[0], Counter())[str(row["verdict"])] += 1
    print(f"\n{'kind':<10} {'files':>5} {'handled':>8}  other")
    for kind, counts in sorted(by_kind.items()):
        other = ", ".join(f"{k} {v}" for k, v in counts.items() if k != "handled")
        print(f"{kind:<10} {sum(counts.values()):>5} {counts['handled']:>8}  {other}")
    total = Counter(str(r["verdict"]) for r in rows)
    print(f"{'all':<10} {len(rows):>5} {total['handled']:>8}  "
          + ", ".join(f"{k} {v}" for k, v in total.items() if k != "handled"))
    results = REPO / "benchmarks" / "results"
    results.mkdir(parents=True, exist_ok=True)
    target = results / f"robustness_{args.label}.json"
    target.write_text(json.dumps({"tree": str(args.tree), "timeout_s": args.timeout,
                                  "in_process": args.in_process,
                                  "memory_cap_gb": args.memory_gb, "rows": rows,
                                  "totals": dict(total)}, indent=1))
    print(f"-> {target}")


if __name__ == "__main__":
    main()
