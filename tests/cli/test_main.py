"""The dispatcher: help, version, usage errors, exit codes."""

from __future__ import annotations

import subprocess
import sys

import pytest

from stairkit.cli.main import COMMANDS, main
from stairkit.errors import StairkitError


def run_cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "stairkit", *args], capture_output=True, text=True, timeout=120
    )


def test_version_and_help() -> None:
    done = run_cli("--version")
    assert done.returncode == 0
    assert done.stdout.startswith("stairkit ")
    done = run_cli("--help")
    assert done.returncode == 0
    for name in COMMANDS:
        assert name in done.stdout


@pytest.mark.parametrize("name", COMMANDS)
def test_every_command_has_help(name: str) -> None:
    with pytest.raises(SystemExit) as info:
        main([name, "--help"])
    assert info.value.code == 0


def test_usage_error_is_exit_2_without_traceback() -> None:
    done = run_cli("no-such-command")
    assert done.returncode == 2
    assert "Traceback" not in done.stderr
    assert "invalid choice" in done.stderr


def test_missing_world_file_is_exit_2(tmp_path) -> None:
    done = run_cli("build", str(tmp_path / "missing.yaml"), "-o", str(tmp_path / "out"))
    assert done.returncode == 2
    assert "Traceback" not in done.stderr
    assert "missing.yaml" in done.stderr
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())


def test_errors_carry_their_exit_codes() -> None:
    from stairkit import errors

    assert errors.WorldError("x").exit_code == 2
    assert errors.PlanNotFoundError("x").exit_code == 3
    assert errors.FallError("x").exit_code == 3
    assert errors.GaitError("x").exit_code == 3
    for name in errors.__all__:
        assert issubclass(getattr(errors, name), StairkitError)
