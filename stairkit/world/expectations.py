"""Frozen dataclasses of a world's ``expect`` block: what ``stairkit test`` checks.

Built only by :mod:`stairkit.world.expect`, which validates every value once.
"""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["PlanExpect", "SimulateExpect", "GoldenTolerance", "Expect"]


@dataclass(frozen=True)
class PlanExpect:
    """Planning expectations of ``stairkit test`` (None: not checked / default).

    Attributes:
        criterion: Criterion of the runs (None: the world's planner criterion).
        budget: Wall-time budget per run [s]: a *performance* check (depends on the
            machine's load).
        iterations: Exact iteration count per run instead: deterministic (regression).
        seeds: One run per seed (None: seed 0).
        success_rate: Minimum fraction of runs that reach the goal.
        max_cost: Maximum cost of every successful run.
    """

    criterion: str | None = None
    budget: float | None = None
    seeds: tuple[int, ...] | None = None
    success_rate: float | None = None
    max_cost: float | None = None
    iterations: int | None = None

    @property
    def timed(self) -> bool:
        """Whether the runs are wall-time budgeted (a performance check, not deterministic)."""
        return self.iterations is None


@dataclass(frozen=True)
class SimulateExpect:
    """Simulation expectations of ``stairkit test`` (None: not checked).

    Attributes:
        online: Check the on-line walk of paper §4 instead of the off-line one.
        mode: ``physics`` or ``kinematic`` (None: physics off-line, kinematic on-line).
        iterations: On-line planner iterations per invocation (deterministic walk).
        reaches_goal: The walk ends with a support foot in the goal.
        falls: The walk falls.
        max_landing_error: Largest landing error of a footstep [m].
        min_zmp_margin: Smallest ZMP margin in the balance pyramid of the gait [m/m].
        max_force_ratio: Largest |F_xy| / F_z (99th percentile of the simulated contacts in
            physics mode, the gait's reference ratio in kinematic mode) [-].
        steps: (min, max) number of steps walked.
        duration: (min, max) simulated duration of the walk [s].
        max_replan_s: Largest on-line replanning time [s] (a performance check).
        map_known: Minimum known fraction of the reconstructed map (on-line).
        map_wrong_cells: Maximum number of known cells of the reconstructed map more than
            :data:`stairkit.testing.metrics.MAP_WRONG_TOLERANCE` off the truth (on-line).
        landings_valid: Every executed footstep satisfies R1-R3 on the true map at the time
            of its landing (on-line, §4).
    """

    reaches_goal: bool | None = None
    falls: bool | None = None
    online: bool = False
    mode: str | None = None
    iterations: int | None = None
    max_landing_error: float | None = None
    min_zmp_margin: float | None = None
    max_force_ratio: float | None = None
    steps: tuple[int, int] | None = None
    duration: tuple[float, float] | None = None
    max_replan_s: float | None = None
    map_known: float | None = None
    map_wrong_cells: int | None = None
    landings_valid: bool | None = None


@dataclass(frozen=True)
class GoldenTolerance:
    """Tolerances of the golden walk summary (the golden plan is compared bit for bit).

    Attributes:
        landing_error: Per-step landing error difference [m].
        tracking: CoM and ZMP tracking error difference (max and rms) [m].
        duration: Simulated duration difference [s].
    """

    landing_error: float = 0.005
    tracking: float = 0.005
    duration: float = 1e-9


@dataclass(frozen=True)
class Expect:
    """The ``expect`` block: each part None when absent.

    Attributes:
        plan: Planning expectations.
        simulate: Walk expectations.
        golden: Tolerances of the golden walk comparison (defaults when absent).
    """

    plan: PlanExpect | None = None
    simulate: SimulateExpect | None = None
    golden: GoldenTolerance = field(default_factory=GoldenTolerance)
