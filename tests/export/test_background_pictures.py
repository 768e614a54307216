"""Pictures drawn in the background (issue 13 item 1): another process draws them while
the command computes; they reach the output folder only with the command's other files,
and a failure or an interrupted command leaves nothing behind."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from stairkit.errors import ExportError
from stairkit.export.atomic import AtomicOutput
from stairkit.export.pictures import BackgroundPictures
from tests.fixtures.drawings import (
    draw_deaf_to_sigterm,
    fail_to_draw,
    write_nothing_but_raise,
    write_pid,
)


@pytest.mark.parametrize("background", [True, False])
def test_pictures_reach_the_output_with_its_files(tmp_path: Path, background: bool) -> None:
    with BackgroundPictures(background=background) as pictures:
        folder = pictures.folder
        pictures.draw("plan.png", write_pid, "plan")
        pictures.draw("gait.png", write_pid, text="gait")
        assert pictures.names == ["plan.png", "gait.png"]
        assert not (tmp_path / "out").exists()
        with AtomicOutput(tmp_path / "out") as out:
            (out.path("footsteps.json")).write_text("{}")
            assert sorted(pictures.collect(out)) == ["gait.png", "plan.png"]
    files = sorted(p.name for p in (tmp_path / "out").iterdir())
    assert files == ["footsteps.json", "gait.png", "plan.png"]
    pid, text = (tmp_path / "out" / "gait.png").read_text().split()
    assert text == "gait"
    assert (int(pid) != os.getpid()) is background  # drawn by the second process or not
    assert folder is not None and not folder.exists() and pictures.folder is None


def test_a_picture_that_fails_fails_the_command_and_writes_nothing(tmp_path: Path) -> None:
    with pytest.raises(ExportError, match="cannot write plan image: disk full"):
        with BackgroundPictures() as pictures:
            folder = pictures.folder
            pictures.draw("plan.png", fail_to_draw)
            with AtomicOutput(tmp_path / "out") as out:
                out.path("footsteps.json").write_text("{}")
                pictures.collect(out)
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())
    assert folder is not None and not folder.exists()


def test_a_drawing_bug_is_named_by_its_picture(tmp_path: Path) -> None:
    with pytest.raises(ExportError, match=r"gait\.png: cannot draw the picture: x and y"):
        with BackgroundPictures() as pictures:
            pictures.draw("gait.png", write_nothing_but_raise)
            pictures.wait()


def test_leaving_by_an_error_stops_the_drawing_and_cleans_up() -> None:
    with pytest.raises(KeyboardInterrupt):
        with BackgroundPictures() as pictures:
            folder = pictures.folder
            pictures.draw("plan.png", write_pid)
            raise KeyboardInterrupt
    assert folder is not None and not folder.exists()


def test_closing_stops_a_drawing_process_that_ignores_sigterm(tmp_path: Path) -> None:
    """Closing kills the drawing process even when SIGTERM cannot end it.

    A drawing process forked while the command's SIGTERM handler was installed (the CLI's
    ``install_signal_handlers``) can catch the signal before it resets the handler; a
    multiprocessing pool's ``terminate`` then waited for it forever (a hung CI run).
    """
    import threading
    import time

    ready = tmp_path / "ready"
    pictures = BackgroundPictures()
    pictures.__enter__()
    pictures.draw("plan.png", draw_deaf_to_sigterm, str(ready))
    for _ in range(600):  # the drawing process has started and ignores SIGTERM
        if ready.exists() and ready.read_text():
            break
        time.sleep(0.05)
    pid = int(ready.read_text())
    closing = threading.Thread(target=pictures.close, daemon=True)
    closing.start()
    closing.join(timeout=60)
    assert not closing.is_alive(), "close() waits for a drawing process that ignores SIGTERM"
    with pytest.raises(ProcessLookupError):
        os.kill(pid, 0)


def test_one_picture_per_name() -> None:
    with BackgroundPictures(background=False) as pictures:
        pictures.draw("plan.png", write_pid)
        with pytest.raises(ValueError, match="already"):
            pictures.draw("plan.png", write_pid)


def test_a_script_without_a_main_guard_runs_once(tmp_path: Path) -> None:
    """The drawing process does not run the program's __main__ again (a spawn would)."""
    import subprocess
    import sys

    script = tmp_path / "unguarded.py"
    script.write_text(
        "from pathlib import Path\n"
        "from stairkit.export.atomic import AtomicOutput\n"
        "from stairkit.export.pictures import BackgroundPictures\n"
        "from tests.fixtures.drawings import write_pid\n"
        "print('script body ran', flush=True)\n"
        f"folder = Path({str(tmp_path / 'o')!r})\n"
        "with BackgroundPictures() as pictures, AtomicOutput(folder) as out:\n"
        "    pictures.draw('plan.png', write_pid)\n"
        "    pictures.collect(out)\n")
    root = Path(__file__).resolve().parents[2]
    path = os.pathsep.join([str(root), os.environ.get("PYTHONPATH", "")])
    env = {**os.environ, "PYTHONPATH": path}
    done = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                          env=env, timeout=120, check=True)
    assert done.stdout.count("script body ran") == 1
    assert (tmp_path / "o" / "plan.png").is_file()
