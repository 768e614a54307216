"""Entry point of the ``stairkit`` command.

Each command lives in ``stairkit/cli/<command>.py`` and exposes ``add_parser(subparsers)``
and ``run(args) -> int``; command modules import only the standard library and
``stairkit.cli.common`` at module level (their heavy dependencies load inside ``run``), so
``--help`` and the first stage line come fast. Every command gets ``--quiet``,
``--verbose`` and ``--json`` here (:mod:`stairkit.cli.output`). Errors derived from
:class:`~stairkit.errors.StairkitError` are printed as one line on stderr and turned into
their exit code (2: bad input, 3: goal not reached); no traceback is shown for them.
"""

from __future__ import annotations

import argparse
import importlib
import signal
import sys
from collections.abc import Sequence

from stairkit import __version__
from stairkit.cli.output import CommandOutput, add_output_options
from stairkit.errors import StairkitError

__all__ = ["COMMANDS", "build_parser", "main"]

#: Commands in pipeline order.
COMMANDS = ("new", "build", "plan", "check", "gait", "simulate", "replay", "test", "campaign")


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
        add_output_options(sub.choices[name])
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the process exit code."""
    from stairkit.export.atomic import install_signal_handlers

    install_signal_handlers()  # SIGTERM is handled like SIGINT: staged files are removed
    parser = build_parser()
    args = parser.parse_args(argv)
    from stairkit.cli import prewarm

    try:
        with CommandOutput(args) as output:
            code = _run_command(args, output)
            output.finish(code)
    finally:
        prewarm.stop()  # kernel warm-ups the command did not wait for (it ended early)
    return code


def _run_command(args: argparse.Namespace, output: CommandOutput) -> int:
    """Run the parsed command; turn every user-facing failure into its exit code."""
    from stairkit.export.atomic import Interrupted

    def fail(lines: list[str], code: int) -> int:
        for line in lines:
            print(f"stairkit {args.command}: {line}", file=sys.stderr)
        output.error(lines)
        return code

    try:
        return int(args.run(args))
    except OSError as exc:
        # Input and output failures not turned into a StairkitError on their way (a full
        # disk, a read-only folder): bad input (exit 2), named, no traceback.
        where = f"{exc.filename}: " if exc.filename else ""
        return fail([f"{where}{exc.strerror or exc}"], 2)
    except Interrupted as exc:
        return fail([f"interrupted ({signal_name(exc.signum)})"], 128 + exc.signum)
    except StairkitError as exc:
        # One line per error (a world file may have several); never a traceback.
        lines = [" ".join(line.split()) for line in str(exc).splitlines() if line.strip()]
        return fail(lines or [type(exc).__name__], exc.exit_code)
    except KeyboardInterrupt:
        return fail(["interrupted"], 130)
    except Exception as exc:
        # A signal during an import surfaces as the import's own error (ImportError:
        # initialization failed), caused by the interrupt: still an interrupt.
        signum = _interrupt_in_chain(exc)
        if signum is None:
            raise
        return fail([f"interrupted ({signal_name(signum)})"], 128 + signum)


def _interrupt_in_chain(exc: BaseException) -> int | None:
    """The signal number of an interrupt that caused ``exc`` (its cause chain), if any."""
    from stairkit.export.atomic import Interrupted

    seen: set[int] = set()
    current: BaseException | None = exc
    while current is not None and id(current) not in seen:
        seen.add(id(current))
        if isinstance(current, Interrupted):
            return current.signum
        if isinstance(current, KeyboardInterrupt):
            return int(signal.SIGINT)
        current = current.__cause__ or current.__context__
    return None


def signal_name(signum: int) -> str:
    """``SIGTERM`` for 15."""
    return signal.Signals(signum).name


if __name__ == "__main__":
    raise SystemExit(main())
