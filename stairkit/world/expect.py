"""Reader of a world's ``expect`` block: the regression expectations of ``stairkit test``.

Every key is optional; unknown keys are refused with a did-you-mean like every world key.
``plan.iterations`` (deterministic, the recommended form for regression tests) and
``plan.budget`` (wall time: a performance check) exclude each other. The on-line metrics
(``max_replan_s``, ``map_known``, ``map_wrong_cells``, ``landings_valid``, ``iterations``)
need ``simulate.online: true``; the off-line ones that an on-line walk does not measure
(``min_zmp_margin``, ``max_force_ratio``) are refused there. The on-line walk runs in
kinematic mode unless ``mode: physics``.
"""

from __future__ import annotations

from typing import Any

from stairkit.world.checker import Checker
from stairkit.world.expectations import Expect, GoldenTolerance, PlanExpect, SimulateExpect
from stairkit.world.sections import read_criterion
from stairkit.world.yamldoc import KeyPath

__all__ = ["PLAN_EXPECT_KEYS", "SIMULATE_EXPECT_KEYS", "ONLINE_ONLY_KEYS", "OFFLINE_ONLY_KEYS",
           "read_expect"]

#: Keys of ``expect.plan`` and what each expects.
PLAN_EXPECT_KEYS = {
    "criterion": "a criterion", "budget": "seconds (a performance check)",
    "iterations": "a positive integer (deterministic)", "seeds": "a list of seeds",
    "success_rate": "a fraction in [0, 1]", "max_cost": "a number",
}
#: Keys of ``expect.simulate`` and what each expects.
SIMULATE_EXPECT_KEYS = {
    "online": "true or false", "mode": "physics or kinematic",
    "iterations": "a positive integer", "reaches_goal": "true or false",
    "falls": "true or false", "max_landing_error": "metres",
    "min_zmp_margin": "a number", "max_force_ratio": "a number",
    "steps": "an integer or [min, max]", "duration": "seconds or [min, max]",
    "max_replan_s": "seconds (a performance check)", "map_known": "a fraction in [0, 1]",
    "map_wrong_cells": "an integer >= 0", "landings_valid": "true or false",
}
#: ``expect.simulate`` keys that need ``online: true``.
ONLINE_ONLY_KEYS = ("iterations", "max_replan_s", "map_known", "map_wrong_cells",
                    "landings_valid")
#: ``expect.simulate`` keys an on-line walk does not measure.
OFFLINE_ONLY_KEYS = ("min_zmp_margin", "max_force_ratio")
_GOLDEN_KEYS = {"landing_error": "metres", "tracking": "metres", "duration": "seconds"}


def _plan_expect(ck: Checker, path: KeyPath, value: Any) -> PlanExpect | None:
    data = ck.mapping(path, value, {}, PLAN_EXPECT_KEYS)
    if data is None:
        return None
    errors_before = ck.count
    criterion = read_criterion(ck, path + ("criterion",), data["criterion"]) \
        if "criterion" in data else None
    budget = ck.number(path + ("budget",), data["budget"], positive=True) \
        if "budget" in data else None
    iterations = ck.integer(path + ("iterations",), data["iterations"], 1) \
        if "iterations" in data else None
    if "budget" in data and "iterations" in data:
        ck.error(path + ("iterations",), "expected either budget (seconds) or iterations "
                 "(deterministic), not both")
    seeds: tuple[int, ...] | None = None
    if "seeds" in data:
        raw = data["seeds"]
        if not isinstance(raw, list) or not raw or not all(
                isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in raw):
            ck.error(path + ("seeds",), f"expected a non-empty list of integers >= 0, got {raw!r}")
        else:
            seeds = tuple(raw)
    rate = ck.number(path + ("success_rate",), data["success_rate"], non_negative=True,
                     at_most=1.0) if "success_rate" in data else None
    max_cost = ck.number(path + ("max_cost",), data["max_cost"], non_negative=True,
                         bound=1e15) \
        if "max_cost" in data else None
    if ck.count > errors_before:
        return None
    return PlanExpect(criterion=criterion, budget=budget, iterations=iterations, seeds=seeds,
                      success_rate=rate, max_cost=max_cost)


def _range(ck: Checker, path: KeyPath, value: Any, integer: bool) -> tuple[Any, Any] | None:
    """A bound written as one value (steps: exactly; duration: at most) or ``[min, max]``."""
    kind = "integers" if integer else "numbers"
    if isinstance(value, list):
        if len(value) != 2:
            ck.error(path, f"expected [min, max] ({kind}), got {value!r}")
            return None
        low = ck.integer(path, value[0], 0) if integer else ck.number(path, value[0],
                                                                        non_negative=True)
        high = ck.integer(path, value[1], 0) if integer else ck.number(path, value[1],
                                                                         non_negative=True)
        if low is None or high is None:
            return None
        if low > high:
            ck.error(path, f"expected min <= max, got {value!r}")
            return None
        return (low, high)
    if integer:
        exact = ck.integer(path, value, 0)
        return None if exact is None else (exact, exact)
    most = ck.number(path, value, non_negative=True)
    return None if most is None else (0.0, most)


def _simulate_expect(ck: Checker, path: KeyPath, value: Any) -> SimulateExpect | None:
    data = ck.mapping(path, value, {}, SIMULATE_EXPECT_KEYS)
    if data is None:
        return None
    errors_before = ck.count

    def get(key: str, read: Any, *args: Any, **kwargs: Any) -> Any:
        return read(path + (key,), data[key], *args, **kwargs) if key in data else None

    online = bool(get("online", ck.boolean))
    mode = get("mode", ck.choice, ("physics", "kinematic"))
    for key in ONLINE_ONLY_KEYS if not online else OFFLINE_ONLY_KEYS:
        if key in data:
            need = "online: true (an on-line walk metric)" if not online else \
                "an off-line walk (online: false); the on-line walk does not measure it"
            ck.error(path + (key,), f"expected only with {need}")
    found = SimulateExpect(
        online=online, mode=mode,
        iterations=get("iterations", ck.integer, 1),
        reaches_goal=get("reaches_goal", ck.boolean), falls=get("falls", ck.boolean),
        max_landing_error=get("max_landing_error", ck.number, non_negative=True),
        min_zmp_margin=get("min_zmp_margin", ck.number),
        max_force_ratio=get("max_force_ratio", ck.number, non_negative=True),
        steps=_range(ck, path + ("steps",), data["steps"], True) if "steps" in data else None,
        duration=_range(ck, path + ("duration",), data["duration"], False)
        if "duration" in data else None,
        max_replan_s=get("max_replan_s", ck.number, positive=True),
        map_known=get("map_known", ck.number, non_negative=True, at_most=1.0),
        map_wrong_cells=get("map_wrong_cells", ck.integer, 0),
        landings_valid=get("landings_valid", ck.boolean),
    )
    return None if ck.count > errors_before else found


def _golden(ck: Checker, path: KeyPath, value: Any) -> GoldenTolerance | None:
    data = ck.mapping(path, value, {}, _GOLDEN_KEYS)
    if data is None:
        return None
    errors_before = ck.count
    values: dict[str, float] = {}
    for key in _GOLDEN_KEYS:
        number = ck.number(path + (key,), data[key], non_negative=True) if key in data else None
        if number is not None:
            values[key] = number
    return None if ck.count > errors_before else GoldenTolerance(**values)


def read_expect(ck: Checker, path: KeyPath, value: Any) -> Expect | None:
    """Validate ``expect``: optional ``plan``, ``simulate`` and ``golden`` blocks."""
    data = ck.mapping(path, value, {}, {"plan": "a mapping", "simulate": "a mapping",
                                        "golden": "golden walk tolerances"})
    if data is None:
        return None
    plan = _plan_expect(ck, path + ("plan",), data["plan"]) if "plan" in data else None
    simulate = _simulate_expect(ck, path + ("simulate",), data["simulate"]) \
        if "simulate" in data else None
    golden = _golden(ck, path + ("golden",), data["golden"]) if "golden" in data else None
    return Expect(plan=plan, simulate=simulate, golden=golden or GoldenTolerance())
