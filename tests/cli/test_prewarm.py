"""Cold-cache kernel warm-up in background processes (issue 13 item 1)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

from stairkit.cli import prewarm
from stairkit.cli.pipeline import kernel_groups
from stairkit.progress import _cache_index
from stairkit.robot import load_robot

ROOT = Path(__file__).resolve().parents[2]
HRP4 = ROOT / "robots" / "hrp4"


def _dispatcher(index: Path) -> SimpleNamespace:
    """A stand-in of a numba dispatcher whose on-disk cache index is ``index``."""
    cache = SimpleNamespace(_cache_file=SimpleNamespace(_index_path=str(index)))
    return SimpleNamespace(__name__=index.stem, signatures=[], _cache=cache)


def test_commands_name_the_groups_they_run() -> None:
    """Every planner first runs the R2 field's proof (the ``r2`` marker: no kernel)."""
    assert kernel_groups("rrtstar", gait=True, physics=True) == ("r2", "tree", "seed", "gait",
                                                                 "contacts")
    assert kernel_groups("rrtstar", gait=True) == ("r2", "tree", "seed", "gait")
    assert kernel_groups("rrtstar", gait=False) == ("r2", "tree", "seed")
    assert kernel_groups("astar", gait=True) == ("r2", "gait")
    assert kernel_groups("optimal", gait=False) == ("r2",)
    assert kernel_groups(None, gait=False) == ()


def test_the_seed_group_is_the_search_the_world_names() -> None:
    robot = SimpleNamespace(planner=load_robot(HRP4).planner)
    world = SimpleNamespace(planner=SimpleNamespace(extra={}))
    assert prewarm.resolve(("tree", "seed", "gait"), world, robot) == ["tree", "stances", "gait"]
    world = SimpleNamespace(planner=SimpleNamespace(extra={"seed_search": "lattice"}))
    assert prewarm.resolve(("tree", "seed"), world, robot) == ["tree", "lattice"]
    assert prewarm.resolve(("gait",), world, robot) == ["gait"]


def test_groups_are_packed_one_process_per_cpu_seed_before_the_gait() -> None:
    """The plan waits for the tree and the seed search only: with two CPUs the IS-MPC and
    the contact kernel compile after the seed search, while the command plans."""
    groups = ["contacts", "stances", "gait", "tree"]
    assert prewarm.batches(groups, 2) == [["tree"], ["stances", "gait", "contacts"]]
    assert prewarm.batches(groups, 16) == [["tree"], ["stances"], ["gait"], ["contacts"]]
    assert prewarm.batches(groups, 1) == [["tree", "stances", "gait", "contacts"]]
    assert prewarm.batches([], 2) == []


def test_the_r2_field_is_no_kernel_group() -> None:
    """The proof is numpy (planner17): no group, no process; the command's marker only."""
    assert "r2" not in prewarm.GROUPS
    with pytest.raises(ValueError, match="unknown kernel group"):
        prewarm.group_kernels("r2")


def test_the_default_seed_warms_the_stance_search_only() -> None:
    """The stance search (the default seed) never runs the lattice's loop: a warm-up on
    the robot's parameters leaves ``best_first`` uncompiled, and one naming the lattice
    seed leaves the stance search's loop uncompiled."""
    probe = ("import sys, dataclasses; from stairkit.robot import load_robot; "
             "from stairkit.planner.offline import rrtstar; "
             "from stairkit.planner.offline.optimal_kernel import best_first; "
             "from stairkit.planner.offline.stance_search import stance_search; "
             f"r = load_robot({str(HRP4)!r}); p = r.planner; "
             "p = p if sys.argv[1] == 'stances' else dataclasses.replace("
             "p, extra={**p.extra, 'seed_search': 'lattice'}); "
             "rrtstar.warm_up(p, r.foot_size); "
             "print(len(best_first.signatures), len(stance_search.signatures))")
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    for search, counts in (("stances", "0 1"), ("lattice", "1 0")):
        done = subprocess.run([sys.executable, "-c", probe, search], env=env,
                              capture_output=True, text=True, check=False)
        assert done.returncode == 0, done.stderr
        assert done.stdout.split()[-2:] == counts.split(), search


def test_the_tree_group_leaves_the_fields_to_the_seed_group() -> None:
    """The tree's warm-up process compiles its loop (the branch insertion of the seed is
    in it: no kernel of its own) but not the maps' fields, which the seed search's
    process compiles with the search; the full warm-up compiles all three."""
    probe = ("import sys; from stairkit.robot import load_robot; "
             "from stairkit.planner.offline import rrtstar; "
             "from stairkit.planner.kernels.distance_field import footable_kernel, hop_search; "
             "from stairkit.planner.kernels.expand import expand_offline; "
             f"r = load_robot({str(HRP4)!r}); "
             "rrtstar.warm_up(r.planner, r.foot_size, seed=False, fields=sys.argv[1] == '1'); "
             "print(len(expand_offline.signatures), len(footable_kernel.signatures), "
             "len(hop_search.signatures))")
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    for fields, counts in (("0", "1 0 0"), ("1", "1 1 1")):
        done = subprocess.run([sys.executable, "-c", probe, fields], env=env,
                              capture_output=True, text=True, check=False)
        assert done.returncode == 0, done.stderr
        assert done.stdout.split()[-3:] == counts.split(), fields


def test_the_selection_kernels_compiled_apart_are_those_the_loop_calls(tmp_path: Path) -> None:
    """The seed search's process compiles the tree loop's selection kernels for the loop's
    argument types: the tree's process, compiling the loop on that cache, loads them (no
    compile event of theirs) and adds no signature (a type that differed would compile
    each a second time)."""
    probe = f"""
import sys
from numba.core import event
from stairkit.planner.kernels import expand
from stairkit.planner.offline import rrtstar
from stairkit.robot import load_robot

compiled = []

class Seen(event.Listener):
    def on_start(self, ev):
        compiled.append(ev.data["dispatcher"].py_func.__name__)

    def on_end(self, ev):
        pass

event.register("numba:compile", Seen())
r = load_robot({str(HRP4)!r})
if sys.argv[1] == "selection":
    rrtstar.warm_up_selection(r.planner, r.foot_size)
else:
    rrtstar.warm_up(r.planner, r.foot_size, seed=False, fields=False)
kernels = (expand.sample_point, expand.nearest_by_mu, expand.descending_primitive)
print(sum(k.py_func.__name__ in compiled for k in kernels),
      *(len(k.inner.signatures) for k in kernels))
"""
    env = dict(os.environ, PYTHONPATH=str(ROOT), NUMBA_CACHE_DIR=str(tmp_path / "numba"))
    for step, expected in (("selection", "3 1 1 1"), ("tree", "0 1 1 1")):
        done = subprocess.run([sys.executable, "-c", probe, step], env=env,
                              capture_output=True, text=True, check=False)
        assert done.returncode == 0, done.stderr
        assert done.stdout.split()[-4:] == expected.split(), step


@pytest.mark.parametrize("group", prewarm.GROUPS)
def test_every_group_is_told_cold_by_cached_kernels(group: str) -> None:
    kernels = prewarm.group_kernels(group)
    assert kernels and all(_cache_index(k) is not None for k in kernels)


def test_unknown_group_is_refused() -> None:
    with pytest.raises(ValueError, match="unknown kernel group"):
        prewarm.group_kernels("physics")
    done = subprocess.run([sys.executable, "-m", "stairkit.cli.prewarm", "physics", str(HRP4)],
                          capture_output=True, text=True, check=False)
    assert done.returncode == 2 and "usage:" in done.stderr


@pytest.fixture()
def fake_groups(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> dict[str, Path]:
    """Groups ``cold`` (no cache index) and ``warm`` (one), each a 60 s sleeping process."""
    indexes = {"cold": tmp_path / "cold.nbi", "warm": tmp_path / "warm.nbi"}
    indexes["warm"].write_text("")
    monkeypatch.setattr(prewarm, "group_kernels", lambda g: [_dispatcher(indexes[g])])
    real_popen = subprocess.Popen

    def popen(argv: list[str], **kwargs: object) -> subprocess.Popen[bytes]:
        assert argv[1:3] == ["-m", "stairkit.cli.prewarm"]
        # reports its groups done, then goes on (a process with more groups to warm)
        report = "; ".join(f"print('done {g}', flush=True)" for g in argv[3].split(","))
        return real_popen([sys.executable, "-c", f"{report}; import time; time.sleep(60)"],
                          stdout=kwargs.get("stdout"))

    monkeypatch.setattr(prewarm.subprocess, "Popen", popen)
    monkeypatch.delenv("STAIRKIT_PREWARM", raising=False)
    yield indexes
    prewarm.stop()


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="nothing is started on one CPU")
def test_only_cold_groups_start_and_stop_kills_them(fake_groups: dict[str, Path]) -> None:
    assert prewarm.start(["cold", "warm"], HRP4) == ["cold"]
    assert prewarm.start(["cold"], HRP4) == []  # already running
    proc = prewarm._RUNNING["cold"]
    prewarm.stop()
    assert proc.returncode is not None and not prewarm._RUNNING


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="nothing is started on one CPU")
def test_wait_returns_when_the_group_is_reported_done(fake_groups: dict[str, Path]) -> None:
    """The command waits for its group, not for the process (which may warm more groups)."""
    assert prewarm.start(["cold"], HRP4) == ["cold"]
    proc = prewarm._RUNNING["cold"]
    prewarm.wait(["cold"])
    assert "cold" in prewarm._DONE
    prewarm.stop()
    assert proc.returncode is not None


def test_nothing_starts_when_disabled(fake_groups: dict[str, Path],
                                      monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("STAIRKIT_PREWARM", "0")
    assert prewarm.start(["cold"], HRP4) == []
    assert not prewarm._RUNNING


def test_a_warm_up_process_fills_the_cache_the_command_reads(tmp_path: Path) -> None:
    """The gait group compiled by ``python -m stairkit.cli.prewarm`` into an empty cache is
    warm for the next process on that cache."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "numba"), PYTHONPATH=str(ROOT))
    probe = ("from stairkit.cli import prewarm; import sys; "
             "sys.exit(0 if prewarm.cold_groups(['gait']) == ['gait'] else 1)")
    assert subprocess.run([sys.executable, "-c", probe], env=env, check=False).returncode == 0
    done = subprocess.run([sys.executable, "-m", "stairkit.cli.prewarm", "gait", str(HRP4)],
                          env=env, capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
    probe = probe.replace("== ['gait']", "== []")
    assert subprocess.run([sys.executable, "-c", probe], env=env, check=False).returncode == 0
