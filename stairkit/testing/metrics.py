"""The one adapter from a finished walk to the numbers the expectations check.

:func:`walk_metrics` is the only place that reads the simulator's records
(:class:`stairkit.sim.WalkOutcome` off-line, :class:`stairkit.sim.online.OnlineWalk`
on-line); every expectation and the golden walk summary use its :class:`WalkMetrics`.

* ``landing_errors``: horizontal landing error of each footstep from the third on [m]
  (off-line: ``SimulationResult.landing_errors``; on-line: the distance of each landed
  sole to its footstep). Footsteps never reached count as NaN and make
  ``landing_error_max`` infinite.
* ``zmp_margin_min``: smallest ZMP margin in the 3D balance pyramid of the gait (paper
  §3.3.4, :func:`stairkit.gait.balance.check_balance`) [m per m of depth]; off-line only.
* ``force_ratio``: physics mode, the 99th percentile of the simulated ``|F_xy| / F_z``
  (touchdown impacts are single samples; the peak is kept in ``force_ratio_peak``);
  kinematic mode, the gait's reference ratio (§3.5); off-line only.
* ``map_known``, ``map_wrong_cells``: on-line, the known fraction of the reconstructed map
  and the known cells more than :data:`MAP_WRONG_TOLERANCE` off the true map after every
  event (or finite where the truth is a hole, or the reverse).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

__all__ = ["MAP_WRONG_TOLERANCE", "WalkMetrics", "walk_metrics"]

#: Height difference [m] beyond which a known cell of a reconstructed map is wrong.
MAP_WRONG_TOLERANCE = 0.02


@dataclass(frozen=True)
class WalkMetrics:
    """The measured numbers of one walk (NaN or None where not measured).

    Attributes:
        mode: ``physics`` or ``kinematic``.
        online: Whether this is the on-line walk.
        reaches_goal: A support foot ends in the goal (and no fall).
        falls: The walk fell.
        fall: The fall message, or None.
        steps: Steps walked (landings reached).
        steps_planned: Steps of the plan walked (off-line) or executed (on-line).
        duration_s: Simulated duration [s].
        landing_errors: Landing error of each footstep from the third on [m].
        landing_error_max: Largest landing error [m] (inf if a footstep was not reached).
        com_error_max: Largest CoM tracking error [m].
        zmp_error_max: Largest ZMP tracking error [m].
        zmp_error_rms: RMS ZMP tracking error [m].
        zmp_margin_min: Smallest ZMP margin in the gait's balance pyramid [m/m].
        force_ratio: Checked force ratio (see the module docstring) [-].
        force_ratio_peak: Peak simulated force ratio [-].
        replan_max_s: Largest on-line replanning time [s].
        replans: On-line planner invocations.
        map_known: Known fraction of the reconstructed map.
        map_wrong_cells: Wrong known cells of the reconstructed map.
        landing_failures: On-line, the validator's line of each executed footstep that broke
            R1-R3 on the true map at its landing (off-line: none; ``stairkit check`` checks
            the plan).
        wall_s: Wall time of the walk [s].
    """

    mode: str
    online: bool
    reaches_goal: bool
    falls: bool
    fall: str | None
    steps: int
    steps_planned: int
    duration_s: float
    landing_errors: tuple[float, ...]
    landing_error_max: float
    com_error_max: float
    zmp_error_max: float
    zmp_error_rms: float
    zmp_margin_min: float = math.nan
    force_ratio: float = math.nan
    force_ratio_peak: float = math.nan
    replan_max_s: float = math.nan
    replans: int = 0
    map_known: float = math.nan
    map_wrong_cells: int = -1
    landing_failures: tuple[str, ...] = ()
    wall_s: float = 0.0
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def landings_valid(self) -> bool:
        """Every executed footstep satisfied R1-R3 on the true map at its landing."""
        return not self.landing_failures

    def to_dict(self) -> dict[str, Any]:
        """JSON form (NaN and inf as None)."""
        return {k: _plain(v) for k, v in asdict(self).items()}


def _plain(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def _max_landing(errors: np.ndarray) -> float:
    if errors.size == 0:
        return 0.0
    return float(np.max(errors)) if np.all(np.isfinite(errors)) else math.inf


def _map_errors(walk: Any, world: Any) -> tuple[float, int]:
    from stairkit.maps.rasterize import rasterize

    truth = rasterize(world, at=math.inf).heights
    heights = walk.final_map.heights
    known = ~np.isnan(heights)
    both = known & np.isfinite(heights) & np.isfinite(truth)
    wrong = (both & (np.abs(heights - truth) > MAP_WRONG_TOLERANCE)) | (
        known & (np.isinf(heights) != np.isinf(truth)))
    return float(known.mean()), int(wrong.sum())


def walk_metrics(walk: Any, world: Any, robot: Any, wall_s: float = 0.0) -> WalkMetrics:
    """The numbers of a finished walk.

    Args:
        walk: A :class:`stairkit.sim.WalkOutcome` (off-line) or
            :class:`stairkit.sim.online.OnlineWalk` (on-line).
        world: The world walked (goal, true map after its events).
        robot: The robot (foot size, for the balance pyramid).
        wall_s: Wall time of the walk [s].
    """
    if hasattr(walk, "final_map"):
        from stairkit.sim.metrics import walk_metrics as recording_metrics

        landing = np.asarray(walk.landing_errors, dtype=np.float64)
        rec = recording_metrics(walk.recording, robot.foot_size)
        com_err, zmp_max, zmp_rms = rec.com_error_max_m, rec.zmp_error_max_m, rec.zmp_error_rms_m
        known, wrong = _map_errors(walk, world)
        replan = np.asarray(walk.replan_time_s, dtype=np.float64)
        return WalkMetrics(
            mode=walk.mode, online=True, reaches_goal=bool(walk.reached_goal),
            falls=walk.fall is not None, fall=walk.fall, steps=int(walk.executed.n_steps),
            steps_planned=int(walk.executed.n_steps),
            duration_s=walk.sim_time,
            landing_errors=tuple(float(v) for v in landing),
            landing_error_max=_max_landing(landing), com_error_max=com_err,
            zmp_error_max=zmp_max, zmp_error_rms=zmp_rms,
            replan_max_s=float(replan.max()) if replan.size else 0.0, replans=int(walk.replans),
            map_known=known, map_wrong_cells=wrong, wall_s=wall_s,
            landing_failures=tuple(c.message for c in walk.landings if not c.ok),
            extra={"plan_kinds": list(walk.plan_kinds)})
    from stairkit.gait.balance import check_balance
    from stairkit.sim.metrics import landings

    result = walk.result
    sim = result.metrics
    landing = landings(result.recording).error
    ratio = sim.force_ratio_p99 if sim.mode == "physics" else sim.force_ratio_ref_peak
    return WalkMetrics(
        mode=sim.mode, online=False, reaches_goal=bool(walk.reached_goal),
        falls=walk.fall is not None, fall=walk.fall, steps=int(sim.steps_done),
        steps_planned=len(landing), duration_s=float(sim.sim_time_s),
        landing_errors=tuple(float(v) for v in landing),
        landing_error_max=_max_landing(landing), com_error_max=float(sim.com_error_max_m),
        zmp_error_max=float(sim.zmp_error_max_m), zmp_error_rms=float(sim.zmp_error_rms_m),
        zmp_margin_min=float(check_balance(walk.gait, robot.foot_size).pyramid_margin),
        force_ratio=float(ratio), force_ratio_peak=float(sim.force_ratio_peak),
        wall_s=wall_s)
