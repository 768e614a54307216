"""Faults: signals at random times, failed replaces, stale staging, unwritable folders.

A command's output folder only ever shows a whole set of files: all the new ones, or all
the old ones (or nothing), never a partial file; a killed run's staging folder is hidden
and removed by the next run.
"""

from __future__ import annotations

import os
import random
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from stairkit.cli.main import main
from stairkit.errors import ExportError
from stairkit.export import atomic
from stairkit.export.atomic import STAGING_PREFIX, AtomicOutput, remove_stale_staging

REPO = Path(__file__).resolve().parents[2]
FLAT = REPO / "tests" / "data" / "flat_small.yaml"
BUILD_FILES = {"elevation.npz", "clearance.npz", "scene.xml", "elevation.png", "terrain.ply"}
PLAN_FILES = {"footsteps.json", "plan.png"}
GAIT_FILES = {"gait.npz", "gait.png"}
SIMULATE_FILES = {"replay.npz", "trajectory.ply", "footsteps.json", "plan.png", "gait.png"}
#: Options of each command's run: small and deterministic.
OPTIONS = {"build": ["--no-robot"], "plan": ["--iterations", "3000"],
           "gait": ["--iterations", "3000"],
           "simulate": ["--iterations", "3000", "--mode", "kinematic"]}


def _visible(folder: Path) -> set[str]:
    return {p.name for p in folder.iterdir() if not p.name.startswith(".")} \
        if folder.exists() else set()


def _run_and_signal(args: list[str], signum: int, delay: float) -> int:
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    proc = subprocess.Popen([sys.executable, "-m", "stairkit", *args], cwd=REPO, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    time.sleep(delay)
    proc.send_signal(signum)
    _, err = proc.communicate(timeout=120)
    assert b"Traceback" not in err, err.decode()
    return proc.returncode


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM, signal.SIGKILL])
@pytest.mark.parametrize(("command", "files"), [
    ("build", BUILD_FILES), ("plan", PLAN_FILES),
    pytest.param("gait", GAIT_FILES, marks=pytest.mark.slow),
    pytest.param("simulate", SIMULATE_FILES, marks=pytest.mark.slow)])
def test_a_signal_at_a_random_time_leaves_a_whole_set(tmp_path: Path, signum: int,
                                                      command: str, files: set[str]) -> None:
    out = tmp_path / "out"
    extra = OPTIONS[command]
    # gait and simulate spend their first seconds loading and planning: a later signal
    # falls in the gait, the walk or the writing.
    high = 4.0 if command in ("build", "plan") else 12.0
    delay = random.Random(f"{command}{signum}").uniform(0.5, high)
    code = _run_and_signal([command, str(FLAT), "-o", str(out), *extra], signum, delay)
    shown = _visible(out)
    assert shown in (set(), files), (code, shown)
    if code != 0 and signum != signal.SIGKILL:
        # 130 / 128 + n: handled by stairkit; -n: the signal came during the interpreter's
        # own start-up (about 0.7 s here), before Python installs any handler
        assert code in (130, 128 + signum, -signum), code
        assert not list(out.glob(f"{STAGING_PREFIX}*"))  # removed on the way out
    # The next run removes any stale staging folder and commits a whole set.
    assert main([command, str(FLAT), "-o", str(out), *extra]) == 0
    assert _visible(out) == files
    assert not list(out.glob(f"{STAGING_PREFIX}*"))


def test_stale_staging_of_a_dead_run_is_removed_and_a_live_one_kept(tmp_path: Path) -> None:
    dead = tmp_path / f"{STAGING_PREFIX}1-dead"
    dead.mkdir()
    (dead / "OWNER").write_text("999999999 1\n")
    (dead / "big.npz").write_bytes(b"x" * 1000)
    alive = tmp_path / f"{STAGING_PREFIX}2-alive"
    alive.mkdir()
    (alive / "OWNER").write_text(f"{os.getpid()} {atomic._start_time(os.getpid())}\n")
    assert remove_stale_staging(tmp_path) == [dead]
    assert alive.is_dir() and not dead.exists()


def test_a_commit_killed_after_its_journal_is_rolled_forward(tmp_path: Path) -> None:
    (tmp_path / "a.txt").write_text("old a")
    (tmp_path / "b.txt").write_text("old b")
    staging = tmp_path / f"{STAGING_PREFIX}3-killed"
    staging.mkdir()
    (staging / "OWNER").write_text("999999999 1\n")
    (staging / "b.txt").write_text("new b")  # a.txt was already replaced
    (tmp_path / "a.txt").write_text("new a")
    (staging / "COMMIT").write_text("a.txt\nb.txt\n")
    remove_stale_staging(tmp_path)
    assert (tmp_path / "a.txt").read_text() == "new a"
    assert (tmp_path / "b.txt").read_text() == "new b"


def test_a_failed_replace_puts_every_old_file_back(tmp_path: Path, monkeypatch) -> None:
    for name in ("a.txt", "b.txt", "c.txt"):
        (tmp_path / name).write_text(f"old {name}")
    real = os.replace
    calls = []

    def flaky(src, dst):
        calls.append(dst)
        if len(calls) == 3 and Path(dst).parent == tmp_path:
            raise OSError(28, "No space left on device")
        return real(src, dst)

    monkeypatch.setattr(atomic.os, "replace", flaky)
    with pytest.raises(ExportError, match="No space left") as info:
        with AtomicOutput(tmp_path) as out:
            for name in ("a.txt", "b.txt", "c.txt", "d.txt"):
                out.path(name).write_text(f"new {name}")
    assert info.value.exit_code == 2
    assert {p.name: p.read_text() for p in tmp_path.iterdir() if not p.name.startswith(".")} \
        == {"a.txt": "old a.txt", "b.txt": "old b.txt", "c.txt": "old c.txt"}
    assert not list(tmp_path.glob(f"{STAGING_PREFIX}*"))


def test_a_discarded_stale_file_goes_with_the_commit_or_stays_with_a_failed_one(
        tmp_path: Path, monkeypatch) -> None:
    (tmp_path / "plan.png").write_text("old picture")
    (tmp_path / "footsteps.json").write_text("old plan")
    with AtomicOutput(tmp_path) as out:
        out.path("plan.png").write_text("new picture")
        out.discard("footsteps.json")
        out.discard("never_there.ply")
    assert {p.name: p.read_text() for p in tmp_path.iterdir()} == {"plan.png": "new picture"}

    (tmp_path / "footsteps.json").write_text("old plan")
    monkeypatch.setattr(Path, "unlink", lambda self, missing_ok=False: (_ for _ in ()).throw(
        OSError(13, "Permission denied")) if self.name == "footsteps.json" else None)
    with pytest.raises(ExportError, match="footsteps.json: cannot write"):
        with AtomicOutput(tmp_path) as out:
            out.path("plan.png").write_text("newer picture")
            out.discard("footsteps.json")
    assert (tmp_path / "plan.png").read_text() == "new picture"
    assert (tmp_path / "footsteps.json").read_text() == "old plan"


def test_roll_forward_removes_a_discarded_file(tmp_path: Path) -> None:
    (tmp_path / "footsteps.json").write_text("old plan")
    staging = tmp_path / f"{STAGING_PREFIX}4-killed"
    staging.mkdir()
    (staging / "OWNER").write_text("999999999 1\n")
    (staging / "plan.png").write_text("new picture")
    (staging / "COMMIT").write_text("plan.png\n-footsteps.json\n")
    remove_stale_staging(tmp_path)
    assert {p.name for p in tmp_path.iterdir()} == {"plan.png"}


def test_a_signal_dropped_inside_a_c_callback_still_stops_the_commit(tmp_path: Path,
                                                                     capsys) -> None:
    import ctypes

    previous = signal.getsignal(signal.SIGTERM), sys.unraisablehook
    try:
        atomic.install_signal_handlers()
        # numba's LLVM object cache calls back into Python through ctypes: a signal handled
        # there raises inside the callback, and Python drops the exception.
        ctypes.CFUNCTYPE(None)(lambda: signal.raise_signal(signal.SIGTERM))()
        with pytest.raises(atomic.Interrupted):
            with AtomicOutput(tmp_path) as out:
                out.path("plan.png").write_text("new picture")
        assert not list(tmp_path.iterdir())
        assert "Traceback" not in capsys.readouterr().err
    finally:
        signal.signal(signal.SIGTERM, previous[0])
        sys.unraisablehook = previous[1]
        atomic._RECEIVED.clear()


def test_an_empty_written_file_is_not_committed(tmp_path: Path) -> None:
    with pytest.raises(ExportError, match="empty"):
        with AtomicOutput(tmp_path / "out") as out:
            out.path("elevation.npz").write_bytes(b"")
    assert _visible(tmp_path / "out") == set()


def test_two_writers_of_one_folder_both_end_with_a_whole_set(tmp_path: Path) -> None:
    out = tmp_path / "out"
    errors: list[BaseException] = []

    def write(tag: str) -> None:
        try:
            for _ in range(20):
                with AtomicOutput(out) as staged:
                    for name in ("a.txt", "b.txt", "c.txt"):
                        staged.path(name).write_text(tag)
        except BaseException as exc:  # noqa: BLE001 - reported below
            errors.append(exc)

    threads = [threading.Thread(target=write, args=(tag,)) for tag in ("x", "y")]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert not errors
    contents = {(out / name).read_text() for name in ("a.txt", "b.txt", "c.txt")}
    assert len(contents) == 1  # one writer's whole set, not a mixture


def test_an_unwritable_output_path_exits_2_naming_it(tmp_path: Path, capsys) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    assert main(["plan", str(FLAT), "--iterations", "200", "-o", str(blocker / "out")]) == 2
    err = capsys.readouterr().err
    assert str(blocker) in err and "Traceback" not in err
