"""The docs against the code: every command line shown parses and its inputs exist, the
cheap ones run, and the pictures' legends are the strings the code draws."""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from stairkit.cli.main import build_parser

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
#: Commands run for real (in a temporary folder, with few planner iterations; a replay line
#: plays the walk of a small world); the others (``test``, ``campaign``: regression suites
#: and Ray grids of many minutes, or a line that rewrites the golden files) are parsed and
#: their input files checked; so are ``simulate --online`` lines.
RUN = {"new", "build", "plan", "check", "gait", "simulate", "replay"}
#: The planner iterations a command line shown runs with here.
FEW = "300"
_INPUT = re.compile(r"\.(yaml|yml|json|npz)$")


def _code_lines(text: str) -> list[str]:
    """Lines of fenced and indented code blocks, and inline code spans."""
    lines: list[str] = []
    fenced = False
    for line in text.splitlines():
        if line.strip().startswith("```"):
            fenced = not fenced
            continue
        if fenced or line.startswith("    "):
            lines.append(line.strip())
        lines += re.findall(r"`([^`]*stairkit [^`]*)`", line)
    return lines


def commands() -> list[tuple[str, str]]:
    """``(page, command line)`` of every stairkit command shown in the docs."""
    found: dict[str, str] = {}
    for page in PAGES:
        joined = re.sub(r"\\\n\s*", " ", page.read_text(encoding="utf-8"))
        for line in _code_lines(joined):
            for part in re.split(r"&&|;|\|", line):
                part = part.strip().removeprefix("$ ").split("  #")[0].strip()
                part = part.removeprefix("python -m ")
                words = part.split()
                if not part.startswith("stairkit ") or len(words) < 3 or \
                        not any(re.search(r"\.(yaml|json|npz|mp4)$", w) for w in words) or \
                        re.search(r"\[|\.\.\.|<|WORLD|REPLAY|FOOTSTEPS|\b[A-Z]\b|/[A-Z]\.", part):
                    continue  # a synopsis or a fragment, not a command line
                found.setdefault(part, page.name)
    return sorted((page, line) for line, page in found.items())


COMMANDS = commands()


def test_the_docs_show_commands() -> None:
    names = {shlex.split(line)[1] for _, line in COMMANDS}
    assert {"build", "plan", "simulate", "replay", "new"} <= names


@pytest.fixture(scope="module")
def walk_replay(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The replay.npz of a physics walk on the small flat test world."""
    out = tmp_path_factory.mktemp("walk")
    _stairkit("simulate", str(ROOT / "tests" / "data" / "flat_small.yaml"), "--iterations",
              "3000", "--seed", "0", "-o", str(out), cwd=out)
    return out / "replay.npz"


@pytest.mark.parametrize(("page", "line"), COMMANDS, ids=[c[1] for c in COMMANDS])
def test_command_line_is_current(page: str, line: str, tmp_path: Path,
                                 request: pytest.FixtureRequest) -> None:
    argv = shlex.split(line)[1:]
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        pytest.fail(f"{page}: `{line}` no longer parses (exit {exc.code})")
    for value in vars(args).values():
        for item in value if isinstance(value, list) else [value]:
            text = str(item)
            shipped = text.startswith(("worlds/", "tests/", "docs/"))
            if _INPUT.search(text) and shipped and args.command != "new":
                assert (ROOT / text).is_file(), f"{page}: `{line}`: {text} does not exist"
    if args.command not in RUN or getattr(args, "online", False):
        return  # (an on-line walk maps and replans every step: many minutes whatever its budget)
    if args.command == "check":
        pytest.skip("checks the plan of an earlier command")
    run = [sys.executable, "-m", "stairkit", *_with_few_iterations(argv, args.command)]
    cwd = ROOT
    if args.command == "new":
        run[4] = str(tmp_path / Path(argv[1]).name)
    elif args.command == "replay":
        run[4] = str(request.getfixturevalue("walk_replay"))
        if args.video is not None:
            run[run.index(str(args.video))] = str(tmp_path / Path(args.video).name)
    else:
        if not (ROOT / argv[1]).is_file():  # a world an earlier `stairkit new` line writes
            made = tmp_path / Path(argv[1]).name
            _stairkit("new", str(made), "--template", _template_of(argv[1]), cwd=tmp_path)
            run[4] = str(made)
        if "-o" not in argv and "--output" not in argv:
            run += ["-o", str(tmp_path / "out")]
    done = subprocess.run(run, cwd=cwd, capture_output=True, text=True, timeout=900,
                          env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin",
                               "HOME": str(tmp_path)})
    if args.command == "replay" and args.video is None:  # the viewer: no display here
        assert done.returncode == 2 and "no display" in done.stderr, done.stderr
        return
    # 3: it ran but found no plan in few iterations; 2 would be a stale input or option.
    assert done.returncode in (0, 3), f"{page}: `{line}` -> {done.returncode}: {done.stderr}"


def _template_of(world: str) -> str:
    """The --template of the docs' `stairkit new` line that writes ``world`` (or stairs)."""
    for _, line in COMMANDS:
        words = shlex.split(line)
        if words[1] == "new" and words[2] == world and "--template" in words:
            return words[words.index("--template") + 1]
    return "stairs"


def _stairkit(*argv: str, cwd: Path) -> None:
    done = subprocess.run([sys.executable, "-m", "stairkit", *argv], cwd=cwd, text=True,
                          capture_output=True, timeout=900, env={"PYTHONPATH": str(ROOT)})
    assert done.returncode == 0, done.stderr


def _with_few_iterations(argv: list[str], command: str) -> list[str]:
    """``argv`` with ``--budget S`` or ``--iterations N`` replaced by ``--iterations 300``."""
    if command not in ("plan", "gait", "simulate"):
        return list(argv)
    out: list[str] = []
    skip = False
    for word in argv:
        if skip:
            skip = False
        elif word in ("--budget", "--iterations"):
            skip = True
        else:
            out.append(word)
    return out + ["--iterations", FEW]


def test_picture_legends_match_the_docs(tmp_path: Path) -> None:
    import numpy as np

    from stairkit.export import plot_gait, plot_map, plot_plan

    page = (ROOT / "docs" / "worlds.md").read_text(encoding="utf-8")
    for module in (plot_map, plot_plan, plot_gait):
        for text in module.LEGEND.values():
            assert f'"{text}"' in page, f"docs/worlds.md does not quote {text!r}"
    heights = np.zeros((20, 30), np.float32)
    heights[5:8, 5:8] = -np.inf
    drawn = plot_map.plot_elevation_png(tmp_path / "e.png", heights, (0.0, 0.0), 0.1,
                                        clearance=np.ones_like(heights),
                                        feet={"left": (1, 1, 0), "right": (1, 0.7, 0)},
                                        support="right", goal=((2.0, 1.0), 0.3))
    assert set(drawn) == set(plot_map.LEGEND.values())
