"""Options and helpers shared by several commands."""

from __future__ import annotations

import argparse
from pathlib import Path

from stairkit.errors import InputError

__all__ = [
    "add_output_option",
    "add_plan_options",
    "output_dir",
    "existing_file",
    "RawFormatter",
]


class RawFormatter(argparse.ArgumentDefaultsHelpFormatter, argparse.RawDescriptionHelpFormatter):
    """Help formatter keeping description line breaks and showing defaults."""


def add_output_option(parser: argparse.ArgumentParser) -> None:
    """Add ``-o/--output DIR`` (default ``build/<world name>/``)."""
    parser.add_argument(
        "-o", "--output", metavar="DIR", type=Path, default=None,
        help="output folder (default: build/<world name>/)",
    )


def output_dir(args: argparse.Namespace, world_name: str) -> Path:
    """The output folder of a command: ``-o DIR`` or ``build/<world name>/``."""
    return Path(args.output) if args.output is not None else Path("build") / world_name


def add_plan_options(parser: argparse.ArgumentParser) -> None:
    """Add the planner options shared by ``plan``, ``gait`` and ``simulate``.

    Defaults (None) mean: from the world's ``planner`` block, then the robot file.
    """
    group = parser.add_argument_group("planning")
    group.add_argument("--criterion", default=None,
                       help="optimality criterion: steps, height, clearance, or a weighted "
                       "combination such as 'steps+0.5*clearance' (default: world, then robot)")
    budget = group.add_mutually_exclusive_group()
    budget.add_argument("--budget", type=float, default=None, metavar="S",
                        help="wall-time budget in seconds (default: world, then robot)")
    budget.add_argument("--iterations", type=int, default=None, metavar="N",
                        help="run exactly N iterations: deterministic, bit for bit")
    group.add_argument("--seed", type=int, default=None, help="random seed")
    group.add_argument("--planner", choices=("rrtstar", "astar", "optimal"), default="rrtstar",
                       help="rrtstar (paper §3.2), the weighted A* baseline of §5, or the "
                       "optimal reference (fewest steps of the catalogue lattice, or a proof "
                       "that it holds no plan)")
    group.add_argument("--preset", choices=("default", "paper"), default=None,
                       help="RRT* sampling and selection: default (the robot file's "
                       "refinements) or paper (§3.2 exactly: uniform sampling, no goal bias, "
                       "no retirement) (default: world, then robot, then default)")


def existing_file(path: str | Path, what: str) -> Path:
    """Return ``path`` if it is a readable file, else raise :class:`InputError`."""
    p = Path(path)
    if not p.is_file():
        raise InputError(f"{p}: {what} not found")
    return p
