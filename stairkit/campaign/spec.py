"""Campaign files (``campaign: 1``, contract §2): strict loading into a :class:`Campaign`.

A campaign file names grid axes (worlds, criteria, planners, presets, budgets) and the seeds
(``runs: N`` for seeds 0..N-1, or an explicit ``seeds`` list). It is read with the project's
safe YAML reader (:mod:`stairkit.world.yamldoc`); every problem is reported as
``FILE:LINE: key: what was expected`` (exit code 2), all of them at once.

Budgets are one-key mappings:

* ``{seconds: S}``: a wall-time budget [s];
* ``{iterations: N}``: an exact iteration count (deterministic);
* ``{paper_iterations: S}``: the paper's mean iteration count of the row of the same world
  and criterion at the S-second budget (Tables 1-3; Table 4's count for A*), so that our
  planner gets as many iterations as the paper's did: a comparison that holds across
  machines.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from stairkit.errors import InputError, StairkitError
from stairkit.world.yamldoc import Doc, KeyPath, YamlProblem, compose_document, format_path

__all__ = ["CRITERIA", "PLANNERS", "PRESETS", "Budget", "Campaign", "CampaignError",
           "CampaignRunError",
           "load_campaign", "parse_campaign"]

#: Accepted values of the grid axes (the planner validates them again when it runs).
CRITERIA = ("steps", "height", "clearance")
PLANNERS = ("rrtstar", "astar", "optimal")
PRESETS = ("default", "paper")
_BUDGET_KINDS = ("seconds", "iterations", "paper_iterations")
_REQUIRED = ("campaign", "name", "worlds", "budgets")
_OPTIONAL = ("description", "criteria", "planners", "presets", "runs", "seeds", "workers")
_NAME = re.compile(r"^[a-z0-9_-]+$")


class CampaignError(InputError):
    """An invalid campaign file or results folder (exit code 2)."""


class CampaignRunError(StairkitError):
    """The campaign could not run: Ray could not be started or reached (exit code 3)."""

    exit_code = 3


@dataclass(frozen=True)
class Budget:
    """One budget of the grid.

    Attributes:
        kind: ``seconds``, ``iterations`` or ``paper_iterations``.
        value: Seconds [s] for ``seconds`` and ``paper_iterations`` (the paper row's
            budget), an iteration count for ``iterations``.
    """

    kind: str
    value: float

    @property
    def label(self) -> str:
        """Short text: ``5 s``, ``20000 it``, ``paper it @ 5 s``."""
        if self.kind == "seconds":
            return f"{self.value:g} s"
        if self.kind == "iterations":
            return f"{int(self.value)} it"
        return f"paper it @ {self.value:g} s"


@dataclass(frozen=True)
class Campaign:
    """A validated campaign file.

    Attributes:
        name: Identifier ``[a-z0-9_-]+``.
        source: The campaign file.
        worlds: World files, resolved against the campaign file's folder.
        criteria: Optimality criteria.
        planners: Planner names.
        presets: Planner presets.
        budgets: Budgets.
        seeds: Seeds; each grid point runs once per seed.
        workers: Ray workers to start (None: one per CPU of the cluster).
        description: Free text.
    """

    name: str
    source: Path
    worlds: tuple[Path, ...]
    criteria: tuple[str, ...]
    planners: tuple[str, ...]
    presets: tuple[str, ...]
    budgets: tuple[Budget, ...]
    seeds: tuple[int, ...]
    workers: int | None = None
    description: str = ""


class _Reader:
    """Collects every problem of one document, each with its line."""

    def __init__(self, doc: Doc, source: str) -> None:
        self.doc, self.source = doc, source
        self.errors: list[tuple[int, str]] = []

    def error(self, path: KeyPath, what: str) -> None:
        line = self.doc.line(path)
        self.errors.append((line, f"{self.source}:{line}: {format_path(path)}: {what}"))

    def names(self, key: str, allowed: tuple[str, ...], default: tuple[str, ...]
              ) -> tuple[str, ...]:
        value = self.doc.data.get(key, list(default))
        if not isinstance(value, list) or not value:
            self.error((key,), f"expected a non-empty list of {', '.join(allowed)}")
            return ()
        out = []
        for i, item in enumerate(value):
            if item not in allowed:
                self.error((key, i), f"expected one of {', '.join(allowed)}, got {item!r}")
            elif item in out:
                self.error((key, i), f"expected each value once, {item!r} is repeated")
            else:
                out.append(item)
        return tuple(out)

    def worlds(self, base: Path) -> tuple[Path, ...]:
        value = self.doc.data.get("worlds")
        if not isinstance(value, list) or not value:
            self.error(("worlds",), "expected a non-empty list of world files")
            return ()
        out: list[Path] = []
        for i, item in enumerate(value):
            if not isinstance(item, str) or not item:
                self.error(("worlds", i), f"expected a world file path, got {item!r}")
                continue
            path = (base / item).resolve()
            if not path.is_file():
                self.error(("worlds", i), f"expected an existing world file, {path} is missing")
            elif path in out:
                self.error(("worlds", i), f"expected each world once, {item!r} is repeated")
            else:
                out.append(path)
        return tuple(out)

    def budgets(self) -> tuple[Budget, ...]:
        value = self.doc.data.get("budgets")
        if not isinstance(value, list) or not value:
            self.error(("budgets",), "expected a non-empty list of {seconds: S}, "
                       "{iterations: N} or {paper_iterations: S}")
            return ()
        out: list[Budget] = []
        for i, item in enumerate(value):
            if not isinstance(item, dict) or len(item) != 1 or next(iter(item)) not in \
                    _BUDGET_KINDS:
                self.error(("budgets", i), "expected one of {seconds: S}, {iterations: N}, "
                           f"{{paper_iterations: S}}, got {item!r}")
                continue
            kind, number = next(iter(item.items()))
            integer = kind == "iterations"
            good = (not isinstance(number, bool) and isinstance(number, (int, float))
                    and number > 0 and (not integer or isinstance(number, int)))
            if not good:
                want = "a positive integer" if integer else "a positive number of seconds"
                self.error(("budgets", i, kind), f"expected {want}, got {number!r}")
                continue
            budget = Budget(kind, float(number))
            if budget in out:
                self.error(("budgets", i), f"expected each budget once, {item!r} is repeated")
            else:
                out.append(budget)
        return tuple(out)

    def seeds(self) -> tuple[int, ...]:
        data = self.doc.data
        if ("runs" in data) == ("seeds" in data):
            self.error(("runs",), "expected exactly one of 'runs: N' (seeds 0..N-1) and "
                       "'seeds: [...]'")
            return ()
        if "runs" in data:
            runs = data["runs"]
            if isinstance(runs, bool) or not isinstance(runs, int) or runs < 1:
                self.error(("runs",), f"expected a positive integer, got {runs!r}")
                return ()
            return tuple(range(runs))
        seeds = data["seeds"]
        if not isinstance(seeds, list) or not seeds or any(
                isinstance(s, bool) or not isinstance(s, int) or s < 0 for s in seeds):
            self.error(("seeds",), f"expected a non-empty list of non-negative integers, "
                       f"got {seeds!r}")
            return ()
        if len(set(seeds)) != len(seeds):
            self.error(("seeds",), "expected each seed once")
        return tuple(seeds)


def parse_campaign(text: str, source: str = "<string>", base_dir: Path | None = None
                   ) -> Campaign:
    """Validate campaign text; world paths are resolved against ``base_dir`` (default cwd).

    Raises:
        CampaignError: Listing every problem, one ``FILE:LINE: key: what`` per line.
    """
    try:
        doc = compose_document(text)
    except YamlProblem as problem:
        raise CampaignError(f"{source}:{problem.line}: {format_path(problem.path)}: "
                            f"{problem.message}") from problem
    if not isinstance(doc.data, dict):
        raise CampaignError(f"{source}:1: (document): expected a mapping of campaign keys")
    reader = _Reader(doc, source)
    data = doc.data
    for key in data:
        if key not in _REQUIRED + _OPTIONAL:
            reader.error((key,), f"expected one of {', '.join(_REQUIRED + _OPTIONAL)}, "
                         f"got the unknown key {key!r}")
    for key in _REQUIRED:
        if key not in data:
            reader.error((), f"expected the key {key!r}")
    version = data.get("campaign")
    if "campaign" in data and (isinstance(version, bool) or version != 1):
        reader.error(("campaign",), f"expected the format version 1, got {version!r}")
    name = data.get("name", "")
    if "name" in data and (not isinstance(name, str) or not _NAME.match(name)):
        reader.error(("name",), f"expected an identifier [a-z0-9_-]+, got {name!r}")
    description = data.get("description", "")
    if not isinstance(description, str):
        reader.error(("description",), f"expected text, got {description!r}")
    workers = data.get("workers")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)
                                or workers < 1):
        reader.error(("workers",), f"expected a positive integer, got {workers!r}")
    base = base_dir if base_dir is not None else Path.cwd()
    worlds = reader.worlds(base) if "worlds" in data else ()
    criteria = reader.names("criteria", CRITERIA, ("steps",))
    planners = reader.names("planners", PLANNERS, ("rrtstar",))
    presets = reader.names("presets", PRESETS, ("default",))
    budgets = reader.budgets() if "budgets" in data else ()
    seeds = reader.seeds()
    if reader.errors:
        raise CampaignError("\n".join(text for _, text in sorted(reader.errors)))
    return Campaign(name=name, source=Path(source), worlds=worlds, criteria=criteria,
                    planners=planners, presets=presets, budgets=budgets, seeds=seeds,
                    workers=workers, description=description)


def load_campaign(path: str | Path) -> Campaign:
    """Read and validate a campaign file (world paths relative to its folder).

    Raises:
        CampaignError: If the file is missing, unreadable or invalid.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise CampaignError(f"{path}: cannot read the campaign file: {exc}") from exc
    return parse_campaign(text, str(path), path.resolve().parent)

