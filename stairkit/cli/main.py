"""Entry point of the ``stairkit`` command.

Each command lives in ``stairkit/cli/<command>.py`` and exposes ``add_parser(subparsers)``
and ``run(args) -> int``. Errors derived from :class:`~stairkit.errors.StairkitError` are
printed as one line on stderr and turned into their exit code (2: bad input, 3: goal not
reached); no traceback is shown for them.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

from stairkit import __version__
from stairkit.errors import StairkitError

__all__ = ["COMMANDS", "build_parser", "main"]

#: Commands in pipeline order.
COMMANDS = ("build", "plan", "check", "gait", "simulate", "replay", "test", "campaign")


class _Parser(argparse.ArgumentParser):
    """Argument parser whose usage errors exit with code 2 and a one-line message."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    """Build the argument parser with every command."""
    parser = _Parser(
        prog="stairkit",
        description="Humanoid motion generation in a world of stairs: build worlds, plan "
        "footsteps (RRT*), generate 3D IS-MPC gaits, simulate in MuJoCo.",
    )
    parser.add_argument("--version", action="version", version=f"stairkit {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for name in COMMANDS:
        module = importlib.import_module(f"stairkit.cli.{name}")
        module.add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the process exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.run(args))
    except StairkitError as exc:
        # One line per error (a world file may have several); never a traceback.
        lines = [" ".join(line.split()) for line in str(exc).splitlines() if line.strip()]
        for line in lines or [type(exc).__name__]:
            print(f"stairkit {args.command}: {line}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print(f"stairkit {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
