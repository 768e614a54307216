"""The docs against the code: every stairkit command line shown in README.md and docs/*.md
parses, its input files exist, and it runs; the outputs the README's table names are
written; the pictures' legends are the strings the code draws.

Each page's command lines run in order in a temporary folder (a sandbox, so that a line may
use what an earlier line of its page wrote, and nothing is written into the checkout), in
this process (``stairkit.cli.main.main``: imports and compiled kernels serve every line),
with these substitutions, so that a page costs seconds rather than hours:

- ``--budget S`` / ``--iterations N`` of ``plan``, ``gait`` and ``simulate``:
  ``--iterations 300`` (:data:`FEW`);
- a world file of the checkout's ``worlds/`` (or one no earlier line wrote): a stand-in at
  the same path in the sandbox, a small flat world with the original's ``name`` and a
  plan-only ``expect`` block mirroring the original's (:func:`_stand_in`); ``tests/``
  worlds are copied as they are,
  worlds written by a ``stairkit new`` line and bundled world names (``maze``) are real;
- a campaign file: a copy with one world, criterion, planner and preset, ``{iterations:
  50}``, one run and one worker (its file is first loaded as it is: a stale campaign file
  fails);
- ``-j N`` of ``stairkit test``: ``-j 1`` (no Ray start per line);
- ``stairkit replay R.npz`` where no earlier line wrote ``R.npz``: the walk of a stand-in.

Exit 2 (bad input: a stale option, file or key) fails a line, and so does any exit other
than 0 and 3 (3: the work ran but found no plan in few iterations, or an expectation the
docs show failing); a command that exits 0 must have written the files of its row of the
README's command table. ``test_a_stale_line_fails`` proves the runner catches a stale line.
Benchmark and picture scripts shown (``python benchmarks/X.py ...``) are not run (minutes):
the script must exist and define every option shown; the ``--help`` examples of every
command are parsed.
"""

from __future__ import annotations

import contextlib
import io
import os
import re
import shlex
import shutil
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import pytest
import yaml

from stairkit.cli.main import build_parser

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
#: The planner iterations a command line shown runs with here.
FEW = "300"
#: Bundled world names a line may give instead of a file.
BUNDLED = {p.stem for p in (ROOT / "worlds").glob("*.yaml")}
_INPUT = re.compile(r"\.(yaml|yml|json|npz)$")
_FILEISH = re.compile(r"\.(yaml|json|npz|mp4)$")
#: A synopsis rather than a command line: optional parts, ellipses, placeholders.
_SYNOPSIS = re.compile(r"\[|\.\.\.|<|\|")
_PLACEHOLDER = re.compile(r"^[A-Z][A-Z0-9_]*(\.[a-z0-9]+)?$")
#: The small world standing in for the checkout's worlds (its goal 0.5 m ahead).
STAND_IN = """\
stairkit: 1
name: {name}
description: stand-in of the docs test for {name}
map:
  resolution: 0.02
  extent: [-0.5, -0.6, 1.4, 0.6]
  base: 0.0
patches: []
start:
  left: [0.0, 0.125, 0.0]
  right: [0.0, -0.125, 0.0]
  support: right
goal: {{center: [0.8, 0.0], radius: 0.35}}
planner: {{criterion: steps, iterations: {few}, seed: 0}}
expect:
  plan: {{criterion: steps, iterations: {few}, seeds: [0], success_rate: 1.0}}
"""


# -- the command lines of a page ---------------------------------------------------------------
def _code_lines(text: str) -> list[tuple[str, bool]]:
    """``(line, in a code block)``: lines of fenced and indented code blocks, and inline code
    spans (searched in whole paragraphs, so that a span may wrap)."""
    found: list[tuple[str, bool]] = []
    fenced = False
    paragraph: list[str] = []

    def spans() -> None:
        found.extend((s, False) for s in re.findall(r"`([^`]*stairkit [^`]*)`",
                                                      " ".join(paragraph)))
        paragraph.clear()

    for line in text.splitlines():
        if line.strip().startswith("```"):
            fenced = not fenced
            spans()
            continue
        if fenced or line.startswith("    "):
            spans()
            found.append((line.strip(), True))
        elif not line.strip():
            spans()
        else:
            paragraph.append(line.strip())
    spans()
    return found


def _command(part: str) -> str | None:
    """The ``stairkit ...`` command of one shell command, or None."""
    part = part.strip().removeprefix("$ ").split("  #")[0].strip()
    while re.match(r"^[A-Z_]+=\S*\s", part):  # PYTHONPATH=$PWD python -m stairkit ...
        part = part.split(None, 1)[1]
    part = part.removeprefix("python -m ")
    return part if part.startswith("stairkit ") else None


def _is_command_line(line: str, in_block: bool) -> bool:
    words = line.split()
    parts = [c for w in words[1:] for c in re.split(r"[/=:]", w)]
    if _SYNOPSIS.search(line) or any(_PLACEHOLDER.match(c) for c in parts):
        return False  # a synopsis, not a command line
    if in_block or words[1:] == ["--help"]:
        return True
    # Inline, a command line names a file or a bundled world (not `stairkit build --no-robot`).
    return any(_FILEISH.search(w) or w in BUNDLED for w in words[2:])


def page_commands(text: str) -> list[str]:
    """Every stairkit command line of a page's text, in order, once each."""
    found: dict[str, None] = {}
    joined = re.sub(r"\\\n\s*", " ", text)
    for line, in_block in _code_lines(joined):
        for part in re.split(r"&&|;|(?<!\\)\|", line):
            command = _command(part)
            if command is not None and _is_command_line(command, in_block):
                found.setdefault(command, None)
    return list(found)


COMMANDS = [(page.name, line) for page in PAGES
            for line in page_commands(page.read_text(encoding="utf-8"))]


def _parse(line: str) -> object:
    return build_parser().parse_args(shlex.split(line)[1:])


def test_the_docs_show_commands() -> None:
    names = {shlex.split(line)[1] for _, line in COMMANDS}
    assert {"new", "build", "plan", "gait", "simulate", "replay", "test", "campaign"} <= names


@pytest.mark.parametrize(("page", "line"), COMMANDS, ids=[c[1] for c in COMMANDS])
def test_command_line_parses(page: str, line: str) -> None:
    """Cheap and per line: the options exist, the shipped input files too."""
    if line.split()[1:] == ["--help"]:
        return
    try:
        args = _parse(line)
    except SystemExit as exc:
        pytest.fail(f"{page}: `{line}` no longer parses (exit {exc.code})")
    for value in vars(args).values():
        for item in value if isinstance(value, list) else [value]:
            text = str(item)
            shipped = text.startswith(("worlds/", "tests/", "docs/", "campaigns/"))
            if _INPUT.search(text) and shipped and getattr(args, "command", "") != "new":
                assert (ROOT / text).is_file(), f"{page}: `{line}`: {text} does not exist"


# -- running a page ----------------------------------------------------------------------------
def readme_outputs() -> dict[str, list[str]]:
    """The files each command writes, from the README's command table (third column; the
    parenthesised alternatives, such as ``--online`` or exit 3, left out)."""
    outputs: dict[str, list[str]] = {}
    for row in (ROOT / "README.md").read_text(encoding="utf-8").splitlines():
        cells = re.split(r"(?<!\\)\|", row)
        if len(cells) < 4 or not cells[1].strip().startswith("`stairkit "):
            continue
        name = cells[1].strip().strip("`").split()[1]
        column = re.sub(r"\([^()]*\)", "", cells[3])
        outputs[name] = re.findall(r"`([\w.-]+\.(?:npz|xml|png|ply|json))`", column)
    return outputs


@dataclass
class Sandbox:
    """A temporary folder where a page's lines run, and what they found wrong."""

    root: Path
    problems: list[str] = field(default_factory=list)
    fallback_replay: Callable[[], Path] | None = None

    def path(self, text: str) -> Path:
        return self.root / text


def _stand_in(sandbox: Sandbox, text: str) -> None:
    """Put a stand-in of world ``text`` (a path relative to the sandbox) in the sandbox.

    The stand-in's ``expect.plan`` mirrors the original's (``iterations`` or ``budget``,
    success rate, criterion), on one seed, with few iterations or a short budget.
    """
    target = sandbox.path(text)
    if target.is_file():
        return
    target.parent.mkdir(parents=True, exist_ok=True)
    original = ROOT / text
    if text.startswith("tests/") and original.is_file():
        shutil.copyfile(original, target)
        return
    data = yaml.safe_load(STAND_IN.format(name=Path(text).stem, few=FEW))
    if original.is_file():
        source = yaml.safe_load(original.read_text(encoding="utf-8"))
        data["name"] = source.get("name", data["name"])
        plan = dict((source.get("expect") or {}).get("plan") or {})
        if not plan:
            data.pop("expect")
        else:
            plan.pop("max_cost", None)
            plan["seeds"] = list(plan.get("seeds", [0]))[:1]
            if "iterations" in plan:
                plan["iterations"] = int(FEW)
            if "budget" in plan:
                plan["budget"] = 0.5
            data["expect"] = {"plan": plan}
    target.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")


def _small_campaign(sandbox: Sandbox, text: str) -> None:
    """A one-run copy of campaign ``text`` in the sandbox (its worlds: stand-ins)."""
    from stairkit.campaign import load_campaign

    load_campaign(ROOT / text)  # the file shown must load as it is
    data = yaml.safe_load((ROOT / text).read_text(encoding="utf-8"))
    target = sandbox.path(text)
    target.parent.mkdir(parents=True, exist_ok=True)
    world = data["worlds"][0]
    _stand_in(sandbox, os.path.normpath(str(Path(text).parent / world)))
    for key in ("criteria", "planners", "presets"):
        if key in data:
            data[key] = data[key][:1]
    data.update(worlds=[world], budgets=[{"iterations": 50}], runs=1, workers=1)
    data.pop("seeds", None)
    target.write_text(yaml.safe_dump(data), encoding="utf-8")


def _argv(line: str, sandbox: Sandbox) -> list[str]:
    """The line's arguments with the substitutions of the module docstring."""
    argv = shlex.split(line)[1:]
    if not argv or argv[0].startswith("-"):
        return argv
    command = argv[0]
    out: list[str] = []
    skip = False
    for word in argv:
        if skip:
            skip = False
            continue
        if command in ("plan", "gait", "simulate") and word in ("--budget", "--iterations"):
            skip = True
            continue
        out.append(word)
    if command in ("plan", "gait", "simulate"):
        out += ["--iterations", FEW]
    if command == "test" and "-j" in out:
        out[out.index("-j") + 1] = "1"
    args = build_parser().parse_args(argv)
    worlds: list[str] = []
    if command in ("build", "plan", "check", "gait", "simulate"):
        worlds = [args.world]
    elif command == "test":
        worlds = [str(w) for w in args.worlds] or [
            f"worlds/{p.name}" for p in sorted((ROOT / "worlds").glob("*.yaml"))]
    for world in worlds:
        if world in BUNDLED or (command == "build" and sandbox.path(world).is_file()):
            continue
        _stand_in(sandbox, world)
    if command == "campaign" and args.action == "run":
        _small_campaign(sandbox, args.campaign)
    if command == "replay" and not sandbox.path(args.replay).is_file():
        target = sandbox.path(args.replay)
        target.parent.mkdir(parents=True, exist_ok=True)
        assert sandbox.fallback_replay is not None
        shutil.copyfile(sandbox.fallback_replay(), target)
    return out


#: Whether this module started a Ray session for the campaign lines (ended at teardown).
_RAY: dict[str, bool] = {"started": False}


@pytest.fixture(scope="module", autouse=True)
def _one_ray_session():
    """One local Ray session for every ``campaign run`` line of the module's pages: the
    engine uses a session it finds started (its ``run_campaign``), so the lines pay Ray's
    start-up once, not once a line."""
    yield
    if _RAY["started"]:
        import ray

        ray.shutdown()
        _RAY["started"] = False


def _run(argv: list[str], cwd: Path) -> tuple[int, str]:
    """``(exit code, stderr)`` of ``stairkit ARGV`` run in this process, in folder ``cwd``
    (in process: the imports and compiled kernels of one command serve the next)."""
    from stairkit.cli.main import main

    if argv[:2] == ["campaign", "run"] and not _RAY["started"]:
        from stairkit.campaign.engine import connect_ray

        _RAY["started"] = connect_ray(None, None)[1]

    err = io.StringIO()
    here = Path.cwd()
    display = {k: os.environ.pop(k) for k in ("DISPLAY", "WAYLAND_DISPLAY") if k in os.environ}
    os.chdir(cwd)
    try:
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
            try:
                code = main(argv)
            except SystemExit as exc:  # --help, a usage error
                code = exc.code if isinstance(exc.code, int) else 2
    finally:
        os.chdir(here)
        os.environ.update(display)
    return int(code), err.getvalue()


def _output_folder(args: object, sandbox: Sandbox) -> Path | None:
    out = getattr(args, "output", None)
    if out is not None:
        return sandbox.path(str(out))
    world = sandbox.path(str(getattr(args, "world", "")))
    if not world.is_file():
        world = ROOT / "worlds" / f"{getattr(args, 'world', '')}.yaml"  # a bundled name
    if not world.is_file():
        return None
    name = yaml.safe_load(world.read_text(encoding="utf-8")).get("name", world.stem)
    return sandbox.path(f"build/{name}")


def run_line(page: str, line: str, sandbox: Sandbox) -> None:
    """Run one command line of ``page`` in ``sandbox``; record what is wrong with it."""
    where = f"{page}: `{line}`"
    try:
        args = _parse(line) if line.split()[1:] != ["--help"] else None
        argv = _argv(line, sandbox)
    except SystemExit as exc:
        sandbox.problems.append(f"{where} no longer parses (exit {exc.code})")
        return
    except Exception as exc:  # a stale campaign file, say
        sandbox.problems.append(f"{where}: {type(exc).__name__}: {exc}")
        return
    code, stderr = _run(argv, sandbox.root)
    tail = (stderr.strip().splitlines() or [""])[-1]
    command = getattr(args, "command", None)
    if command == "replay" and getattr(args, "video", None) is None:
        if not (code == 2 and "no display" in stderr):  # the viewer
            sandbox.problems.append(f"{where} -> {code}: {tail}")
        return
    if code not in (0, 3):
        sandbox.problems.append(f"{where} -> exit {code}: {tail}")
        return
    if code == 0 and command in OUTPUTS and not getattr(args, "online", False):
        folder = _output_folder(args, sandbox)
        missing = [f for f in OUTPUTS[command] if folder and not (folder / f).is_file()]
        if missing:
            sandbox.problems.append(f"{where}: exit 0 but no {', '.join(missing)} in "
                                    f"{folder}")
    if command == "replay" and code == 0 and not sandbox.path(
            str(args.video)).is_file():  # type: ignore[union-attr]
        sandbox.problems.append(f"{where}: exit 0 but no {args.video}")  # type: ignore


OUTPUTS = {k: v for k, v in readme_outputs().items() if k in ("build", "plan", "gait",
                                                              "simulate")}


@pytest.fixture(scope="module")
def stand_in_replay(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The replay.npz of a physics walk on a stand-in world."""
    box = Sandbox(tmp_path_factory.mktemp("walk"))
    _stand_in(box, "walk.yaml")
    code, stderr = _run(["simulate", "walk.yaml", "-o", "out"], box.root)
    assert code == 0, stderr
    return box.root / "out" / "replay.npz"


def test_readme_table_names_outputs() -> None:
    assert OUTPUTS["build"] == ["elevation.npz", "clearance.npz", "scene.xml",
                                "elevation.png", "terrain.ply"]
    assert {"replay.npz", "footsteps.json", "plan.png", "gait.png"} <= set(OUTPUTS["simulate"])


PAGES_WITH_RUNS = sorted({page for page, line in COMMANDS})


@pytest.mark.parametrize("page", PAGES_WITH_RUNS)
def test_page_command_lines_run(page: str, tmp_path: Path,
                                request: pytest.FixtureRequest) -> None:
    sandbox = Sandbox(tmp_path, fallback_replay=lambda: request.getfixturevalue(
        "stand_in_replay"))
    for name, line in COMMANDS:
        if name == page:
            run_line(page, line, sandbox)
    assert not sandbox.problems, "\n".join(sandbox.problems)


def test_a_stale_line_fails(tmp_path: Path) -> None:
    """The runner reports a renamed option, a missing file and a stale output name."""
    text = ("Run it:\n\n    python -m stairkit plan worlds/maze.yaml --budget-s 5\n"
            "    python -m stairkit check tests/data/flat_small.yaml build/none.json\n\n"
            "or `stairkit build tests/data/flat_small.yaml --no-robot -o b`.\n")
    lines = page_commands(text)
    assert lines == ["stairkit plan worlds/maze.yaml --budget-s 5",
                     "stairkit check tests/data/flat_small.yaml build/none.json",
                     "stairkit build tests/data/flat_small.yaml --no-robot -o b"]
    sandbox = Sandbox(tmp_path)
    for line in lines[:2]:
        run_line("stale.md", line, sandbox)
    assert len(sandbox.problems) == 2, sandbox.problems
    assert "no longer parses" in sandbox.problems[0]
    assert "exit 2" in sandbox.problems[1] and "none.json" in sandbox.problems[1]
    OUTPUTS["build"].append("stale_name.png")  # a file the table names, not written
    try:
        run_line("stale.md", lines[2], sandbox)
    finally:
        OUTPUTS["build"].remove("stale_name.png")
    assert "no stale_name.png" in sandbox.problems[-1], sandbox.problems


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


def script_lines() -> list[tuple[str, str]]:
    """``(page, line)`` of every ``python benchmarks/X.py ...`` or ``python docs/img/X.py``."""
    found: dict[tuple[str, str], None] = {}
    for page in PAGES:
        text = re.sub(r"\\\n\s*", " ", page.read_text(encoding="utf-8"))
        for match in re.finditer(r"python ((?:benchmarks|docs/img)/\w+\.py)([^`&|;#\n]*)",
                                 text):
            found.setdefault((page.name, match.group(0).strip()), None)
    return list(found)


SCRIPTS = script_lines()


@pytest.mark.parametrize(("page", "line"), SCRIPTS, ids=[s[1] for s in SCRIPTS])
def test_script_line_is_current(page: str, line: str) -> None:
    """A benchmark or picture script shown exists and defines every option the line uses
    (they run for minutes, so they are not run here)."""
    words = line.split()
    script = ROOT / words[1]
    assert script.is_file(), f"{page}: `{line}`: {words[1]} does not exist"
    source = script.read_text(encoding="utf-8")
    for word in words[2:]:
        option = word.split("=")[0]
        if option.startswith("--"):
            assert f'"{option}"' in source or f"'{option}'" in source, \
                f"{page}: `{line}`: {words[1]} has no option {option}"


def test_a_stale_script_line_fails() -> None:
    with pytest.raises(AssertionError, match="has no option --frames-per-second"):
        test_script_line_is_current("x.md", "python benchmarks/bench_video.py "
                                            "--frames-per-second 30")
    with pytest.raises(AssertionError, match="does not exist"):
        test_script_line_is_current("x.md", "python benchmarks/bench_gone.py")


def help_examples() -> list[tuple[str, str]]:
    """``(command, line)`` of the ``example:`` lines of every command's ``--help``."""
    from stairkit.cli.main import COMMANDS

    found = []
    for name in COMMANDS:
        module = __import__(f"stairkit.cli.{name}", fromlist=["DESCRIPTION"])
        text = re.sub(r"\\\n\s*", " ", getattr(module, "DESCRIPTION", ""))
        for line in text.splitlines():
            for part in line.split("  #")[0].split("&&"):
                command = _command(part)
                if command is not None and _is_command_line(command, True):
                    found.append((name, command))
    return found


EXAMPLES = help_examples()


@pytest.mark.parametrize(("name", "line"), EXAMPLES, ids=[e[1] for e in EXAMPLES])
def test_help_example_parses(name: str, line: str) -> None:
    """The examples of ``stairkit COMMAND --help`` parse and name shipped files that exist
    (the docs pages' lines run above; these are the same commands)."""
    test_command_line_parses(f"stairkit {name} --help", line)
