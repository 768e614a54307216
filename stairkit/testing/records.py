"""Records of a regression run.

One :class:`CheckResult` per expectation, one :class:`WorldReport` per world, and the
:class:`RunOptions` a run is made with.

Every check keeps its measured value and its bound (not only a verdict) and a one-line
message that states the measured value against the expected one.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

__all__ = ["PASSED", "FAILED", "SKIPPED", "CheckResult", "SeedRun", "WorldReport", "RunOptions"]

PASSED, FAILED, SKIPPED = "passed", "failed", "skipped"


@dataclass(frozen=True)
class CheckResult:
    """One expectation and its outcome.

    Attributes:
        name: ``plan.max_cost``, ``simulate.falls``, ``golden.plan``, ...
        status: ``passed``, ``failed`` or ``skipped`` (not run, ``message`` says why).
        measured: The measured value (JSON-serializable; None when not measured).
        bound: The expected value or bound as text, e.g. ``<= 80`` or ``in [3, 9]``.
        message: One line: the measured value against the expected one.
        seconds: Wall time of the stage that measured it [s].
        performance: True for wall-time dependent checks (budgeted plans, replan times):
            their outcome depends on the machine's load.
        details: Further numbers (per-seed runs of a plan check, the golden difference).
        artifacts: Pictures saved for this check (paths).
    """

    name: str
    status: str
    measured: Any = None
    bound: str = ""
    message: str = ""
    seconds: float = 0.0
    performance: bool = False
    details: dict[str, Any] = field(default_factory=dict)
    artifacts: tuple[str, ...] = ()

    @property
    def passed(self) -> bool:
        """Whether the check did not fail (passed or skipped)."""
        return self.status != FAILED

    def to_dict(self) -> dict[str, Any]:
        """JSON form (``passed`` added)."""
        return asdict(self) | {"passed": self.passed, "artifacts": list(self.artifacts)}


@dataclass(frozen=True)
class SeedRun:
    """One planner run of a plan check.

    Attributes:
        seed: Random seed.
        success: Whether the plan reaches the goal.
        cost: Its cost (None without success).
        steps: Steps of the plan (0 without one).
        iterations: Iterations run.
        tree_size: Tree vertices.
        closest_goal_distance: Closest support footstep to the goal centre [m].
        time_s: Wall time of the search [s].
    """

    seed: int
    success: bool
    cost: float | None
    steps: int
    iterations: int
    tree_size: int
    closest_goal_distance: float
    time_s: float


@dataclass
class WorldReport:
    """Every check of one world.

    Attributes:
        world: World name.
        path: World file.
        checks: The checks in expectation order.
        seconds: Wall time of the whole world [s].
        pictures: Pictures of the world (``world``, ``plan``, ``gait``, ``golden``) by kind.
        golden_written: The golden file written by ``--update-golden`` (None: none).
    """

    world: str
    path: str
    checks: list[CheckResult] = field(default_factory=list)
    seconds: float = 0.0
    pictures: dict[str, str] = field(default_factory=dict)
    golden_written: str | None = None

    @property
    def passed(self) -> bool:
        """True when no check failed (a world without expectations passes)."""
        return all(c.passed for c in self.checks)

    @property
    def failed_checks(self) -> list[CheckResult]:
        """The checks that failed."""
        return [c for c in self.checks if not c.passed]

    def summary_line(self) -> str:
        """``PASS maze (12.3 s): 5 checks passed`` or ``FAIL ... 1 of 5 failed: plan.max_cost``."""
        if not self.checks:
            return f"---- {self.world} ({self.seconds:.1f} s): no expectations"
        failed = self.failed_checks
        skipped = sum(c.status == SKIPPED for c in self.checks)
        extra = f", {skipped} skipped" if skipped else ""
        if not failed:
            return (f"PASS {self.world} ({self.seconds:.1f} s): "
                    f"{len(self.checks) - skipped} checks passed{extra}")
        names = ", ".join(c.name for c in failed)
        return (f"FAIL {self.world} ({self.seconds:.1f} s): {len(failed)} of "
                f"{len(self.checks)} failed{extra}: {names}")

    def to_dict(self) -> dict[str, Any]:
        """JSON form."""
        return {"world": self.world, "path": self.path, "passed": self.passed,
                "seconds": self.seconds, "checks": [c.to_dict() for c in self.checks],
                "pictures": dict(self.pictures), "golden_written": self.golden_written}


@dataclass(frozen=True)
class RunOptions:
    """How a world is checked.

    Attributes:
        simulate: Run the ``simulate`` expectations (False: plan expectations only).
        update_golden: Write ``<world stem>.golden.json`` from this run.
        artifacts: Report folder for pictures (one sub-folder per world); None: none saved.
        pictures: Also draw the world, plan and gait pictures of every world (HTML page).
        select: Names of the expectations to evaluate (None: every one); stages none of
            them needs are not run.
    """

    simulate: bool = True
    update_golden: bool = False
    artifacts: Path | None = None
    pictures: bool = False
    select: frozenset[str] | None = None

    def wants(self, name: str) -> bool:
        """Whether expectation ``name`` is selected."""
        return self.select is None or name in self.select

    def wants_any(self, prefix: str) -> bool:
        """Whether any selected expectation starts with ``prefix``."""
        return self.select is None or any(n.startswith(prefix) for n in self.select)
