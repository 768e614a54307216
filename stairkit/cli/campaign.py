"""``stairkit campaign run|report``: grids of planner runs on Ray, and their tables and plots."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from stairkit.cli.common import RawFormatter

__all__ = ["add_parser", "run"]

DESCRIPTION = """\
Run a campaign file (campaign: 1, contract section 2) as Ray tasks, one per run, appending
one JSON line per finished run to DIR/runs.jsonl; a second invocation with the same DIR
skips the runs already there (Ctrl-C loses at most the runs in flight). Then write the
paper's Tables 1-4 (ours beside the paper's) and plots from DIR.

By default a private local Ray cluster is started with one worker per CPU (--workers N to
choose). To use several machines, start a cluster and pass its address:

  ray start --head --port 6379              # on the head machine
  ray start --address HEAD:6379             # on every other machine
  stairkit campaign run C.yaml -o DIR --address HEAD:6379

(every machine needs stairkit installed and the world files at the same paths).

examples:
  stairkit campaign run campaigns/paper_tables.yaml -o build/paper_tables
  stairkit campaign report build/paper_tables
"""


def add_parser(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Register ``campaign`` (with ``run`` and ``report``) on the command's subparsers."""
    parser = sub.add_parser("campaign", help="run a grid of planner runs on Ray; report it",
                            description=DESCRIPTION, formatter_class=RawFormatter)
    actions = parser.add_subparsers(dest="action", metavar="ACTION",
                                    parser_class=type(parser))
    actions.required = True
    run_parser = actions.add_parser("run", help="run every run not yet in DIR/runs.jsonl",
                                    description=DESCRIPTION, formatter_class=RawFormatter)
    run_parser.add_argument("campaign", metavar="CAMPAIGN.yaml", help="campaign file")
    run_parser.add_argument("-o", "--out", metavar="DIR", required=True,
                            help="results folder (runs.jsonl)")
    run_parser.add_argument("--address", metavar="ADDR", default=None,
                            help="join this Ray cluster instead of starting a local one")
    run_parser.add_argument("--workers", type=int, default=None, metavar="N",
                            help="worker actors (default: the file's 'workers', else one "
                            "per CPU)")
    run_parser.add_argument("--report", action="store_true",
                            help="write the report when the runs are done")
    report_parser = actions.add_parser("report", help="write tables.md, tables.csv, plots",
                                       description=DESCRIPTION, formatter_class=RawFormatter)
    report_parser.add_argument("folder", metavar="DIR", help="results folder")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run or report a campaign; return the exit code."""
    from stairkit.errors import InputError
    from stairkit.progress import current

    reporter = current()
    if args.action == "report":
        with reporter.stage("report", what=f"{args.folder}/"):  # the line before the imports
            from stairkit.campaign import write_report

            paths = write_report(Path(args.folder))
        for path in paths:
            print(path)
        return 0
    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers: expected a positive integer, got {args.workers}")
    # The stage line before the imports; the stage lasts while Ray and its workers start,
    # then the campaign's own progress bar (stairkit.campaign.progress) takes over.
    reporter.begin("start", what=f"({args.campaign}: Ray, workers)")
    from stairkit.campaign import load_campaign, run_campaign, write_report

    campaign = load_campaign(args.campaign)
    summary = run_campaign(campaign, Path(args.out), address=args.address,
                           workers=args.workers)
    print(f"stairkit campaign: {summary.finished} runs done, {summary.skipped} skipped "
          f"(already in {args.out}/runs.jsonl), {summary.total} in the campaign; "
          f"{summary.workers} workers, {summary.wall_s:.1f} s", file=sys.stderr)
    if args.report:
        with reporter.stage("report", what=f"{args.out}/"):
            paths = write_report(Path(args.out))
        for path in paths:
            print(path)
    return 0
