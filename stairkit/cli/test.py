"""``stairkit test``: check every world's ``expect`` block (scenario regression tests).

The work is in :mod:`stairkit.testing`; this module parses the options, prints one
summary line per world (and one line per failing check) and writes the reports.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from stairkit.cli.common import RawFormatter
from stairkit.errors import InputError

__all__ = ["add_parser", "run"]

DESCRIPTION = """\
Check each world's `expect` block (docs/testing.md):

  expect.plan      one planner run per seed (`iterations: N` deterministic, the
                   recommended form; `budget: S` wall time, a performance check):
                   success_rate, max_cost
  expect.simulate  the walk of the first seed's plan (physics; `online: true` the on-line
                   walk): reaches_goal, falls, max_landing_error, min_zmp_margin,
                   max_force_ratio, steps, duration; on-line (kinematic unless
                   `mode: physics`) max_replan_s, map_known, map_wrong_cells,
                   landings_valid. Not run for a world whose plan check failed.
  golden file      <world stem>.golden.json next to the world: the plan (bit for bit) and
                   the walk summary (within expect.golden tolerances); --update-golden
                   writes it.

Pictures of failures (a failing seed's plan.png, golden-diff.png: golden plan beside this
run's) go into -o DIR/<world>/. Exit 0 when all hold, 3 when one fails, 2 on a bad world
or expectation (before anything runs).

example:
  stairkit test                                  # every worlds/*.yaml
  stairkit test worlds/online                    # every *.yaml in a folder and below
  stairkit test worlds/rod.yaml --junit build/junit.xml --html build/test-html
  stairkit test worlds/rod.yaml --update-golden   # writes worlds/rod.golden.json
  stairkit test -j 2 --report build/test.json
"""


def add_parser(sub: Any) -> None:
    """Register the ``test`` command."""
    parser = sub.add_parser("test", help="check the worlds' expect blocks (regression tests)",
                            description=DESCRIPTION, formatter_class=RawFormatter)
    parser.add_argument("worlds", nargs="*", type=Path, metavar="WORLD.yaml",
                        help="world files, or folders: every *.yaml in them and below "
                        "(default: every worlds/*.yaml)")
    parser.add_argument("--no-simulate", action="store_true",
                        help="check only the plan expectations")
    parser.add_argument("--update-golden", action="store_true",
                        help="write <world stem>.golden.json next to each world from this run")
    parser.add_argument("--report", type=Path, default=None, metavar="FILE",
                        help="also write the results as JSON to FILE")
    parser.add_argument("--junit", type=Path, default=None, metavar="FILE",
                        help="also write JUnit XML (one testcase per expectation) to FILE")
    parser.add_argument("--html", type=Path, default=None, metavar="DIR",
                        help="also write a static page DIR/index.html with each world's "
                        "pictures, plan, gait and failing checks")
    parser.add_argument("-o", "--output", type=Path, default=Path("build") / "test",
                        metavar="DIR", help="report folder for pictures of failures")
    parser.add_argument("-j", "--jobs", type=int, default=1, metavar="N",
                        help="check N worlds at once (Ray tasks)")
    parser.set_defaults(run=run)


def _default_worlds() -> list[Path]:
    for folder in (Path("worlds"), Path(__file__).resolve().parents[2] / "worlds"):
        found = sorted(folder.glob("*.yaml"))
        if found:
            return found
    raise InputError("no world files given and no worlds/*.yaml found")


def _world_files(given: list[Path]) -> list[Path]:
    """The world files of the command line: a folder stands for its ``*.yaml`` files."""
    paths: list[Path] = []
    for path in given:
        if not path.is_dir():
            paths.append(path)
            continue
        found = sorted(path.rglob("*.yaml"))
        if not found:
            raise InputError(f"{path}: a folder with no *.yaml world file in it or below")
        paths += found
    return paths


def run(args: argparse.Namespace) -> int:
    """Run ``stairkit test``; return 0 (all hold) or 3 (an expectation failed)."""
    from stairkit.progress import current

    if args.jobs < 1:
        raise InputError(f"-j: expected a positive number of jobs, got {args.jobs}")
    paths = _world_files(list(args.worlds)) or _default_worlds()
    reporter = current()
    # The stage line first, then the imports; the bar counts the worlds checked.
    reporter.begin("check", what=f"({len(paths)} world{'s' * (len(paths) != 1)})")
    from stairkit.testing.parallel import check_worlds
    from stairkit.testing.records import RunOptions
    from stairkit.testing.report import console_lines
    from stairkit.testing.scenario import validate_worlds

    validate_worlds(paths, update_golden=args.update_golden)
    options = RunOptions(simulate=not args.no_simulate, update_golden=args.update_golden,
                         artifacts=args.output, pictures=args.html is not None)
    checked: list[Any] = []
    advance = reporter.bar()
    advance(0, len(paths))

    def show(report: Any) -> None:
        checked.append(report)
        reporter.echo("\n".join(console_lines(report, args.verbose)))
        advance(len(checked), len(paths))

    reports = check_worlds(paths, options, jobs=args.jobs, on_report=show)
    reporter.end()
    failed = [r.world for r in reports if not r.passed]
    checks = sum(len(r.checks) for r in reports)
    print(f"{len(reports) - len(failed)} of {len(reports)} worlds passed ({checks} checks"
          f"{'; failed: ' + ', '.join(failed) if failed else ''})")
    current().record(passed=len(reports) - len(failed), failed=len(failed), checks=checks)
    if _asks_reports(args):
        with reporter.stage("writing"):
            page = _write_reports(args, reports)
        if page is not None:
            print(f"report page: {page}")
    return 3 if failed else 0


def _asks_reports(args: argparse.Namespace) -> bool:
    return any(getattr(args, name) is not None for name in ("report", "junit", "html"))


def _write_reports(args: argparse.Namespace, reports: list[Any]) -> Path | None:
    """Write the reports asked for; return the HTML page's path (None without --html)."""
    from stairkit.testing.html import write_html
    from stairkit.testing.junit import write_junit
    from stairkit.testing.report import write_report

    if args.report is not None:
        write_report(args.report, reports)
    if args.junit is not None:
        write_junit(args.junit, reports)
    return write_html(args.html, reports) if args.html is not None else None
