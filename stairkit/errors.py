"""Exception hierarchy of stairkit.

One root, :class:`StairkitError`, and one subclass per stage. Every error carries an
``exit_code``: 2 for bad input (the user must fix a file or an argument), 3 when the work
ran but did not reach its goal (no plan, a fall, a failed expectation). The CLI prints
``str(error)`` on one line and exits with that code; it never shows a traceback for these.
Backend errors (YAML, MuJoCo, Clarabel, ...) are re-raised as one of these with
``raise ... from``.
"""

from __future__ import annotations

from collections.abc import Sequence

__all__ = [
    "StairkitError",
    "InputError",
    "WorldError",
    "RobotError",
    "MapError",
    "SceneError",
    "PlannerError",
    "PlanNotFoundError",
    "PlanInvalidError",
    "GaitError",
    "ControlError",
    "SimulationError",
    "FallError",
    "ExportError",
    "ExpectationError",
    "DataFileError",
]


class StairkitError(Exception):
    """Root of all stairkit errors.

    Attributes:
        exit_code: Process exit code the CLI uses for this error (2: bad input, 3: goal
            not reached).
    """

    exit_code: int = 2


class InputError(StairkitError):
    """A bad command-line argument or input file that is not a world or robot."""


class _ErrorList(InputError):
    """Bad input built from one message or a list of ``FILE:LINE: key: expected ...`` lines.

    Attributes:
        errors: One line per error.
    """

    def __init__(self, errors: str | Sequence[str]) -> None:
        lines = [errors] if isinstance(errors, str) else list(errors)
        super().__init__("\n".join(lines))
        self.errors = lines


class WorldError(InputError):
    """An invalid world file. The message reads ``FILE:LINE: key: what was expected``."""


class RobotError(_ErrorList):
    """An invalid or missing robot folder: ``robot.yaml`` or the URDF it names.

    Built from one message or from the list of every error of the folder (``errors``).
    """


class MapError(StairkitError):
    """A map cannot be built or queried (for example a memory guard refusal)."""


class SceneError(StairkitError):
    """The MJCF scene cannot be built or does not load in MuJoCo."""


class PlannerError(StairkitError):
    """Footstep planning failed for a reason other than the budget."""


class PlanNotFoundError(PlannerError):
    """The planner ran but found no plan reaching the goal within its budget."""

    exit_code = 3


class PlanInvalidError(PlannerError):
    """A footstep plan violates R1, R2, R3 or does not reach the goal."""

    exit_code = 3


class GaitError(StairkitError):
    """IS-MPC cannot realize a plan (infeasible QP, step too long for v_max)."""

    exit_code = 3


class ControlError(StairkitError):
    """The kinematic controller failed (for example inverse kinematics diverged)."""

    exit_code = 3


class SimulationError(StairkitError):
    """The physics simulation could not run."""

    exit_code = 3


class FallError(SimulationError):
    """The simulated robot fell; the message names the time and the cause."""

    exit_code = 3


class ExportError(StairkitError):
    """An output file cannot be written or a stored file cannot be read back."""


class DataFileError(_ErrorList):
    """A data file stairkit reads back that is unreadable or invalid.

    The one class of every reader of stairkit's own files (``footsteps.json``,
    ``gait.npz``, ``replay.npz``, ``elevation.npz``, ``clearance.npz``, campaign files):
    each line names the file, the line (JSON, YAML) or the array (npz), the key and what
    was expected. ``errors`` holds the lines.
    """


class ExpectationError(StairkitError):
    """A world's ``expect`` block was not met by ``stairkit test``."""

    exit_code = 3
