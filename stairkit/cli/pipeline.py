"""Stages shared by several commands: a prepared world, planned with the command's options.

Commands call these so that every command resolves defaults (command line, then the world's
``planner`` block, then the robot file) and builds maps the same way. Loading lives in
:mod:`stairkit.maps.prepared` (the planner, the simulator and the tests use it too); this
module hands it to the commands and imports it only when used, so that ``stairkit --help``
stays fast. Each function reports its stage (``build``, ``compile`` on a cold kernel cache,
``plan``, ``gait``) to :func:`stairkit.progress.current`.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from stairkit.maps.prepared import Prepared
    from stairkit.planner import PlanOutcome
    from stairkit.planner.api import Proof

__all__ = ["PROOF", "Prepared", "WalkProgress", "kernel_groups", "prepare_world", "plan_prepared",
           "prove_prepared", "walk_stages"]


def __getattr__(name: str) -> Any:
    """``Prepared``, imported on first use."""
    if name == "Prepared":
        from stairkit.maps.prepared import Prepared

        return Prepared
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


#: The marker, among a command's groups, of the R2 field's early proof (no kernel: it is
#: not a group of :mod:`stairkit.cli.prewarm`; the others are looked at after it).
PROOF = "r2"
#: Seams of a world's map (:mod:`stairkit.maps.seams`) noted when it is loaded, the longest.
MAX_SEAM_NOTES = 3


def kernel_groups(planner: str | None, gait: bool, physics: bool = False) -> tuple[str, ...]:
    """Kernel groups (:mod:`stairkit.cli.prewarm`) of a command that plans and walks.

    Args:
        planner: The planner that runs (every planner: :data:`PROOF`, the R2 field's early
            proof, numpy, which comes first; ``rrtstar``: the tree's and the seed search's
            kernels, :data:`~stairkit.cli.prewarm.SEED` until the world names the search),
            or None when the command reads its footsteps.
        gait: Whether it runs the fast IS-MPC.
        physics: Whether it walks in MuJoCo physics (the contact kernel).
    """
    from stairkit.cli.prewarm import SEED

    groups: tuple[str, ...] = (PROOF,) if planner is not None else ()  # every planner's proof
    groups += ("tree", SEED) if planner == "rrtstar" else ()
    return groups + (("gait",) if gait else ()) + (("contacts",) if physics else ())


#: Kernel groups whose look for a cold cache waits for the proof: [(groups, world, robot)].
_DEFERRED: list[tuple[list[str], Any, Any]] = []


def _start(kernels: Sequence[str], world: Any, robot: Any) -> None:
    """Start the background compiles of the cold groups among ``kernels``; say so."""
    from stairkit.cli import prewarm
    from stairkit.progress import current

    groups = prewarm.resolve([k for k in kernels if k != PROOF], world, robot)
    started = prewarm.start(groups, robot.folder)
    if started:
        current().note(f"compiling the {', '.join(started)} kernels in {prewarm.processes()} "
                       "background processes: first run only, cached afterwards ...")


def prepare_world(path: str | Path, kernels: Sequence[str] = ()) -> Prepared:
    """:func:`stairkit.maps.prepared.prepare_world` (a file or a bundled world's name).

    Args:
        path: World file or bundled world's name.
        kernels: Kernel groups of :mod:`stairkit.cli.prewarm` the command will run: those
            with a cold cache start compiling in their own processes as soon as the world
            and robot are loaded, while the maps are built. When the R2 field's group
            (``r2``, the early proof: numpy, no kernel) is among them, the others are
            looked at only after the proof (:func:`plan_prepared`): the look imports numba
            and every planner's modules, which a world proved unreachable never needs.
    """
    from stairkit import kernel_cache
    from stairkit.progress import current

    reporter = current()
    proof_first = PROOF in kernels

    def start_compiling(world: Any, robot: Any) -> None:
        if proof_first:
            _DEFERRED[:] = [(list(kernels), world, robot)]
            return
        _start(kernels, world, robot)

    with reporter.stage("build", what=str(path)):  # the stage line first, then the imports
        if not proof_first:  # else after the proof (plan_prepared): it loads no scipy
            kernel_cache.preload_blas()  # numba's first kernel then skips scipy.linalg's import
        from stairkit.maps.prepared import prepare_world as prepare

        prepared = prepare(path, on_loaded=start_compiling if kernels else None)
        emap = prepared.emap
        reporter.detail(f"{prepared.world.name}: {emap.heights.shape[1]} x "
                        f"{emap.heights.shape[0]} cells of {float(emap.resolution):g} m, "
                        f"{len(prepared.world.patches)} patches")
    _note_seams(path, prepared)
    return prepared


def _note_seams(path: str | Path, prepared: Prepared) -> None:
    """A note for each of the first :data:`MAX_SEAM_NOTES` seams of the world's map."""
    from stairkit.maps.seams import describe_seam, find_seams
    from stairkit.progress import current

    seams = find_seams(prepared.emap)
    for seam in seams[:MAX_SEAM_NOTES]:
        current().note(f"{path}: {describe_seam(seam, prepared.world.patches)}")
    if len(seams) > MAX_SEAM_NOTES:
        current().note(f"{path}: {len(seams) - MAX_SEAM_NOTES} more seams")


def prove_prepared(
    prepared: Prepared,
    criterion: str | None = None,
    seed: int | None = None,
    planner: str = "rrtstar",
    preset: str | None = None,
) -> Proof | None:
    """The R2 field's proof that no plan exists (:func:`~stairkit.planner.api.prove_problem`).

    Runs in the ``plan`` stage before anything else a plan needs: the clearance map, the
    planners' modules and kernels. The field is numpy (its tables read from the kernel
    cache's data folder, or built in numpy): numba is not imported, no kernel is loaded.

    Returns:
        The proof, or None when the field does not prove the goal unreachable.
    """
    from stairkit.planner.api import PlanOptions, prove_problem, world_problem
    from stairkit.progress import current

    options = PlanOptions(criterion=criterion, seed=seed, planner=planner, preset=preset)
    with current().stage("plan", what=f"({planner})"):
        problem, chosen = world_problem(prepared.world, prepared.robot, prepared.emap, None,
                                        options)
        return prove_problem(problem, planner, int(chosen.seed or 0))


def plan_prepared(
    prepared: Prepared,
    criterion: str | None = None,
    budget: float | None = None,
    iterations: int | None = None,
    seed: int | None = None,
    planner: str = "rrtstar",
    preset: str | None = None,
) -> PlanOutcome:
    """Plan footsteps on a prepared world (defaults: world ``planner`` block, then robot).

    First the R2 field's proof (:func:`prove_prepared`): a goal it proves unreachable is
    answered before the clearance map is built and before any planner kernel is waited
    for or loaded.
    """
    proof = prove_prepared(prepared, criterion, seed, planner, preset)
    if proof is not None:
        return proof.outcome
    if _DEFERRED:  # the groups prepare_world left until the proof
        groups, world, deferred_robot = _DEFERRED.pop()
        from stairkit import kernel_cache

        kernel_cache.preload_blas()  # before numba's first kernel (it then skips scipy.linalg)
        _start(groups, world, deferred_robot)
    from stairkit.cli import prewarm
    from stairkit.planner import PlanOptions, plan_world
    from stairkit.planner.api import world_params
    from stairkit.progress import compiling, current

    with current().stage("build"):
        clearance = prepared.clearance  # computed on first use
    robot = prepared.robot
    if planner == "rrtstar":  # compile only the kernels of the planner that runs
        from stairkit.planner.offline.rrtstar import warm_up

        groups = prewarm.resolve(("tree", prewarm.SEED), prepared.world, robot)
        with compiling("planner", [k for g in groups for k in prewarm.group_kernels(g)]):
            prewarm.wait(groups)  # the processes started by prepare_world, if any
            # the world's planner block may name the seed search (its kernels only)
            warm_up(world_params(robot.planner, prepared.world.planner.extra),
                    robot.foot_size)
    elif planner in ("astar", "optimal"):  # compiled before the budget starts, as RRT*'s
        from stairkit.planner.offline.warm_searches import search_kernels, warm_up_search

        params = world_params(robot.planner, prepared.world.planner.extra)
        with compiling("planner", search_kernels(planner, params)):
            warm_up_search(planner, params, robot.foot_size)
    expected = None
    if iterations is None:
        expected = budget or prepared.world.planner.budget or robot.planner.budget
    options = PlanOptions(criterion=criterion, budget=budget, iterations=iterations, seed=seed,
                          planner=planner, preset=preset)
    with current().stage("plan", expected_s=expected, what=f"({planner})"):
        return plan_world(prepared.world, prepared.robot, prepared.emap, clearance, options)


class WalkProgress:
    """``progress(t, duration)`` of a walk: the first call starts the walk's stage.

    Args:
        stage: Name of the stage the walk itself runs in (``physics`` or ``kinematic``).
    """

    def __init__(self, stage: str) -> None:
        self.stage = stage
        self.started = False

    def __call__(self, t: float, duration: float) -> None:
        """Report ``t`` of ``duration`` seconds walked."""
        from stairkit.progress import current

        reporter = current()
        if not self.started:
            reporter.begin(self.stage)
            self.started = True
        reporter.advance(t, duration, f"{t:.1f}/{duration:.1f} s walked")

    def close(self) -> None:
        """Nothing to release (the reporter ends the stage)."""


def walk_stages(mode: str) -> WalkProgress:
    """Compile the gait kernels (said once, on a cold cache), start the ``gait`` stage.

    In physics (``mode``) the contact forces' kernel is compiled with them.

    Returns:
        The progress callback of the walk, which starts the ``mode`` stage (physics or
        kinematic) when the walk reports first.
    """
    from stairkit.cli import prewarm
    from stairkit.gait.mpc_fast import KERNELS, warm_up
    from stairkit.progress import compiling, current
    from stairkit.sim import contacts

    physics = mode == "physics"
    with compiling("gait", list(KERNELS) + (list(contacts.KERNELS) if physics else [])):
        # the processes started by prepare_world, if any
        prewarm.wait(["gait", "contacts"] if physics else ["gait"])
        warm_up()
        if physics:  # the contact forces' kernel, before the walk's first physics step
            contacts.warm_up()
    current().begin("gait")
    return WalkProgress("physics" if mode == "physics" else "kinematic")
