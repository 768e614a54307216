"""The seed searches' keys and bounds: how much of a run RRT*'s seed may take.

``seed_expansions``, ``seed_weight``, ``seed_share`` and ``seed_search`` of a problem's
planner block (validated here, with the defaults), and :func:`seed_bounds`: the seconds
and expansions of the two seed searches of one run (:func:`~stairkit.planner.offline.
seeding.anytime_seed`) as shares of its budget, the first search's allowed to go on to
:data:`SEED_FIRST_SHARE` while it holds no plan. Docs: docs/planner.md, "Seed search".
"""

from __future__ import annotations

from typing import NamedTuple

from stairkit.errors import PlannerError
from stairkit.planner.problem import PlanningProblem

__all__ = ["DEFAULT_SEED_EXPANSIONS", "DEFAULT_SEED_SHARE", "DEFAULT_SEED_WEIGHT",
           "SEED_FIRST_SHARE", "SEED_REFINE_RATIO", "SEED_SEARCHES", "SeedBounds",
           "seed_bounds", "seed_options", "seed_search"]

#: Expansions of the lattice search of an ``--iterations`` run (absent ``seed_expansions``).
DEFAULT_SEED_EXPANSIONS = 20000
#: Its weight w (absent ``seed_weight``; the lattice seed of planner5 was measured with 3).
DEFAULT_SEED_WEIGHT = 6.0
#: Share of a wall-time budget it may use (absent ``seed_share``; planner5's lattice seed:
#: 0.3). The stance search needs 0.6-2.8 CPU s on the stair worlds (planner7) and ends in
#: 0.01-0.2 s on the bundled ones, and once it holds a plan RRT* only shortens it.
DEFAULT_SEED_SHARE = 0.7
#: Share of the budget (of its seconds, or of an ``--iterations`` run's iterations) the
#: first search may use while it holds no plan, when larger than ``seed_share`` (rrt20):
#: without a plan the tree has nothing for choose-parent and rewire to shorten, and the
#: worlds whose search needs most of the share (stairs_sideways 13 868 expansions, 1.7 CPU
#: s; switchback) are ones the unseeded loop does not solve in the rest, so under load (a
#: process given half a core: 3.5 s of wall time are 1.75 CPU s) the search's last
#: seconds are worth more than the loop's. The second search and the tube get only what
#: is left of ``seed_share`` and of the budget, so they do not run after such a search.
SEED_FIRST_SHARE = 0.9
#: Most expansions of the second (w = 2) search, as a multiple of the first's (rrt24). On
#: the hard worlds whose w = 2 search found a plan at 5 s it needed 2.5-8.2 times the
#: first's expansions (three_flights 6.1, switchback 8.1, l_stairs 8.2); on stairs_yaw_1p1,
#: stairs_sideways and causeway_yaw it ran to the expansion bound (11-18 times) and found
#: none, leaving the tube and RRT*'s loop nothing (docs/planner.md, "Seed search").
SEED_REFINE_RATIO = 10.0
#: The searches of ``seed_search``: ``stances`` (R2-dense steps with adjustment,
#: :mod:`~stairkit.planner.offline.stance_search`, the default) or ``lattice`` (the
#: optimal planner's catalogue lattice).
SEED_SEARCHES = ("stances", "lattice")


def _number(problem: PlanningProblem, key: str, default: float, low: float,
            high: float) -> float:
    value = problem.params.extra.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not low <= value <= high:
        raise PlannerError(f"planner.{key}: expected a number in [{low:g}, {high:g}], "
                           f"got {value!r}")
    return float(value)


def seed_options(problem: PlanningProblem) -> tuple[int, float, float]:
    """``seed_expansions``, ``seed_weight``, ``seed_share`` of a problem (0 expansions: off).

    Seeding is off without field-guided sampling (``field_bias: 0``, the paper preset) and
    under a criterion without a steps term.

    Raises:
        PlannerError: If a key is out of range (expansions a whole number in [0, 1e9],
            weight in [1, 10], share in [0, 1]).
    """
    expansions = _number(problem, "seed_expansions", DEFAULT_SEED_EXPANSIONS, 0, 1e9)
    if not expansions.is_integer():
        raise PlannerError(f"planner.seed_expansions: expected a whole number, got "
                           f"{expansions!r}")
    weight = _number(problem, "seed_weight", DEFAULT_SEED_WEIGHT, 1.0, 10.0)
    share = _number(problem, "seed_share", DEFAULT_SEED_SHARE, 0.0, 1.0)
    guided = float(problem.params.extra.get("field_bias", 0.0)) > 0.0
    if not guided or float(problem.weights[0]) <= 0.0:
        return 0, weight, share
    return int(expansions), weight, share


class SeedBounds(NamedTuple):
    """The bounds of :func:`anytime_seed` in one run (:func:`seed_bounds`).

    Attributes:
        seconds: Wall time of both searches [s] (None: an ``--iterations`` run).
        expansions: Expansions of both searches.
        first_seconds: Wall time of the first search [s] (None: an ``--iterations`` run).
        first_expansions: Expansions of the first search.
    """

    seconds: float | None
    expansions: int
    first_seconds: float | None
    first_expansions: int


def seed_bounds(expansions: int, share: float, budget: float | None,
                iterations: int | None) -> SeedBounds:
    """The seed searches' bounds: ``share`` of the run, the first's to :data:`SEED_FIRST_SHARE`.

    Of a wall-time ``budget`` [s], the shares are of its seconds; of an ``--iterations``
    run, of its iterations (one expansion counted as one iteration, so ``--iterations 20``
    stays a tiny run); ``expansions`` bounds both.
    """
    first = max(share, SEED_FIRST_SHARE)
    if iterations is not None:
        return SeedBounds(None, min(expansions, int(share * iterations)), None,
                          min(expansions, int(first * iterations)))
    seconds = float(budget or 0.0)
    return SeedBounds(share * seconds, expansions, first * seconds, expansions)


def seed_search(problem: PlanningProblem) -> str:
    """``seed_search`` of a problem: ``stances`` (absent) or ``lattice``.

    Raises:
        PlannerError: If it names another search.
    """
    value = problem.params.extra.get("seed_search", SEED_SEARCHES[0])
    if value not in SEED_SEARCHES:
        raise PlannerError(f"planner.seed_search: expected {' or '.join(SEED_SEARCHES)}, "
                           f"got {value!r}")
    return str(value)
