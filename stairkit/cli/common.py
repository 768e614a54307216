"""Options and helpers shared by several commands."""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable
from pathlib import Path

from stairkit.errors import InputError

__all__ = [
    "add_output_option",
    "add_plan_options",
    "output_dir",
    "existing_file",
    "RawFormatter",
    "check_range",
    "bounded_float",
    "bounded_int",
    "MAX_BUDGET_S",
    "MAX_ITERATIONS",
    "MAX_SEED",
]

#: Largest ``--budget`` [s] (a day).
MAX_BUDGET_S = 86400.0
#: Largest ``--iterations``.
MAX_ITERATIONS = 10**9
#: Largest ``--seed`` (int64).
MAX_SEED = 2**63 - 1


def check_range(option: str, value: float, low: float, high: float,
                low_open: bool = False) -> None:
    """Refuse a command-line number outside ``[low, high]`` (or NaN) with exit 2.

    Raises:
        InputError: Naming the option, the range and the value.
    """
    ok = math.isfinite(value) and (value > low if low_open else value >= low) and value <= high
    if not ok:
        bracket = "(" if low_open else "["
        raise InputError(f"{option}: expected a number in {bracket}{low:g}, {high:g}], "
                         f"got {value!r}")


def bounded_float(low: float, high: float, low_open: bool = False) -> Callable[[str], float]:
    """An argparse ``type``: a finite float in the range (usage error, exit 2, otherwise)."""
    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from exc
        try:
            check_range("", value, low, high, low_open)
        except InputError as exc:
            raise argparse.ArgumentTypeError(str(exc).lstrip(": ")) from exc
        return value

    parse.__name__ = "number"
    return parse


def bounded_int(low: int, high: int) -> Callable[[str], int]:
    """An argparse ``type``: an integer in ``[low, high]`` (usage error, exit 2, otherwise)."""
    def parse(text: str) -> int:
        if len(text) > 30:
            raise argparse.ArgumentTypeError(f"expected an integer in [{low}, {high}]")
        try:
            value = int(text)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from exc
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"expected an integer in [{low}, {high}], "
                                             f"got {value}")
        return value

    parse.__name__ = "integer"
    return parse


class RawFormatter(argparse.ArgumentDefaultsHelpFormatter, argparse.RawDescriptionHelpFormatter):
    """Help formatter keeping description line breaks and showing defaults.

    A default is appended as ``(default: X)`` only when the help text does not already say
    what the default is and the default is a value (not None, False or suppressed).
    """

    def _get_help_string(self, action: argparse.Action) -> str | None:
        text = action.help or ""
        if "default" in text.lower() or action.default in (None, False, argparse.SUPPRESS):
            return text
        return super()._get_help_string(action)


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
    budget.add_argument("--budget", type=bounded_float(0.0, MAX_BUDGET_S, low_open=True),
                        default=None, metavar="S",
                        help="wall-time budget in seconds (default: world, then robot)")
    budget.add_argument("--iterations", type=bounded_int(1, MAX_ITERATIONS), default=None,
                        metavar="N",
                        help="run exactly N iterations: deterministic, bit for bit")
    group.add_argument("--seed", type=bounded_int(0, MAX_SEED), default=None,
                       help="random seed (a non-negative integer)")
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
