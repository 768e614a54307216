"""numba's cache keyed by the kernel packages' sources (stairkit.kernel_cache)."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numba
import pytest

from stairkit import kernel_cache


def _package(root: Path) -> Path:
    """A package tree with a kernel module in planner/ and a non-kernel one in cli/."""
    for sub, text in (("planner", "x = 1\n"), ("cli", "y = 1\n")):
        (root / sub).mkdir(parents=True)
        (root / sub / "mod.py").write_text(text)
    return root


def test_the_digest_follows_the_kernel_packages_only(tmp_path: Path) -> None:
    package = _package(tmp_path / "pkg")
    first = kernel_cache.source_digest(package)
    assert first == kernel_cache.source_digest(package)
    (package / "cli" / "mod.py").write_text("y = 2\n")
    assert kernel_cache.source_digest(package) == first
    (package / "planner" / "mod.py").write_text("x = 22\n")
    assert kernel_cache.source_digest(package) != first
    assert kernel_cache.source_digest() == kernel_cache.source_digest()


def test_configure_keys_the_folder_and_keeps_the_newest(tmp_path: Path,
                                                         monkeypatch: pytest.MonkeyPatch
                                                         ) -> None:
    monkeypatch.setattr(numba.core.config, "CACHE_DIR", numba.core.config.CACHE_DIR)
    monkeypatch.setenv("NUMBA_CACHE_DIR", "/somewhere/chosen")
    assert kernel_cache.configure() is None  # the user's choice is left alone
    assert os.environ["NUMBA_CACHE_DIR"] == "/somewhere/chosen"
    monkeypatch.delenv("NUMBA_CACHE_DIR")
    monkeypatch.setenv("STAIRKIT_CACHE_DIR", str(tmp_path))
    for k in range(6):  # keyed folders unused for decades
        old = tmp_path / f"numba-old{k}"
        old.mkdir()
        os.utime(old, (1_000_000 + k, 1_000_000 + k))
    for k in range(4):  # used yesterday by other checkouts
        (tmp_path / f"numba-recent{k}").mkdir()
    folder = kernel_cache.configure()
    assert folder == tmp_path / f"numba-{kernel_cache.source_digest()}" and folder.is_dir()
    assert os.environ["NUMBA_CACHE_DIR"] == str(folder)
    assert numba.core.config.CACHE_DIR == str(folder)
    kept = sorted(p.name for p in tmp_path.glob("numba-*"))
    recent = [f"numba-recent{k}" for k in range(4)]
    assert kept == sorted([folder.name, *recent])  # the old ones beyond the newest KEEP go


_CALLER = """
from numba import njit
from callee import value
@njit(cache=True)
def caller():
    return value()
print(caller())
"""


def test_a_changed_callee_in_another_file_needs_a_new_cache_folder(tmp_path: Path) -> None:
    """Why the cache is keyed: numba keeps the caller's cached code when only its callee's
    file changes (stale result); a cache folder keyed by both files' stamps recompiles."""
    code = tmp_path / "code"
    code.mkdir()
    (code / "caller.py").write_text(textwrap.dedent(_CALLER))

    def write_callee(number: int) -> None:
        (code / "callee.py").write_text(
            f"from numba import njit\n@njit(cache=True)\ndef value():\n    return {number}\n")
        os.utime(code / "callee.py", (number, number))  # a distinct stamp

    def run(cache: Path) -> str:
        env = dict(os.environ, NUMBA_CACHE_DIR=str(cache), PYTHONPATH=str(code))
        done = subprocess.run([sys.executable, str(code / "caller.py")], env=env,
                              capture_output=True, text=True, check=True)
        return done.stdout.strip()

    def keyed() -> Path:
        stamps = [os.stat(code / name) for name in ("caller.py", "callee.py")]
        return tmp_path / "keyed" / "-".join(f"{s.st_size}.{s.st_mtime_ns}" for s in stamps)

    write_callee(1)
    assert run(tmp_path / "plain") == "1" and run(keyed()) == "1"
    write_callee(2)
    assert run(tmp_path / "plain") == "1"  # numba's own rule: the stale callee
    assert run(keyed()) == "2"
