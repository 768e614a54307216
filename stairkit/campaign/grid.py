"""Grid expansion: a :class:`~stairkit.campaign.spec.Campaign` into one :class:`RunSpec` per run.

A run is one point of the grid (world x criterion x planner x preset x budget) times one
seed. Each run has a ``config_hash``: the SHA-256 of everything that decides its result
(world file bytes, robot file bytes, criterion, planner, preset, budget, seed), so that a
re-run skips exactly the runs already done with the same inputs, and a changed world or
robot file is run again.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass
from pathlib import Path

from stairkit.campaign.paper import paper_iterations
from stairkit.campaign.spec import Budget, Campaign, CampaignError
from stairkit.errors import StairkitError

__all__ = ["RunSpec", "WorldInfo", "expand", "world_info"]


@dataclass(frozen=True)
class WorldInfo:
    """What the grid needs to know of a world file (read once, in the driver)."""

    path: str
    name: str
    sha256: str
    robot_sha256: str


@dataclass(frozen=True)
class RunSpec:
    """One run of a campaign.

    Attributes:
        world_path: Absolute world file path (workers read it).
        world: World name.
        world_sha256: SHA-256 of the world file's bytes.
        robot_sha256: SHA-256 of the robot file's bytes.
        criterion: Optimality criterion.
        planner: ``rrtstar``, ``astar`` or ``optimal``.
        preset: Planner preset.
        budget_kind: ``seconds``, ``iterations`` or ``paper_iterations``.
        budget_value: The budget as written ([s], or an iteration count).
        budget_s: Wall-time budget asked [s] (None for iteration budgets).
        max_iterations: Iteration count asked (None for wall-time budgets).
        seed: Random seed.
        config_hash: SHA-256 of the fields above (paths excluded).
    """

    world_path: str
    world: str
    world_sha256: str
    robot_sha256: str
    criterion: str
    planner: str
    preset: str
    budget_kind: str
    budget_value: float
    budget_s: float | None
    max_iterations: int | None
    seed: int
    config_hash: str = ""

    @property
    def budget(self) -> Budget:
        """The campaign budget this run came from."""
        return Budget(self.budget_kind, self.budget_value)

    def row_fields(self) -> dict[str, object]:
        """The run's identity as written into ``runs.jsonl``."""
        return asdict(self)


def _hash(fields: dict[str, object]) -> str:
    text = json.dumps(fields, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def world_info(path: Path) -> WorldInfo:
    """Load a world file (validated) and its robot file's hash.

    Raises:
        CampaignError: If the world or its robot cannot be loaded.
    """
    from stairkit.robot import load_robot
    from stairkit.world import load_world

    try:
        world = load_world(path)
        robot = load_robot(world.robot, relative_to=path.resolve().parent)
        robot_bytes = (Path(robot.folder) / "robot.yaml").read_bytes()
    except (StairkitError, OSError) as exc:
        raise CampaignError(f"{path}: {exc}") from exc
    return WorldInfo(path=str(path), name=world.name, sha256=world.sha256,
                     robot_sha256=hashlib.sha256(robot_bytes).hexdigest())


def expand(campaign: Campaign, infos: dict[Path, WorldInfo] | None = None) -> list[RunSpec]:
    """Every run of the campaign: budget by budget, preset by preset, then seed by seed.

    The order makes an interrupted campaign useful: the budgets listed first complete
    before the later ones start, the presets listed first before the later ones within a
    budget, and within those every row (world, criterion, planner) gains runs evenly.

    Args:
        campaign: The validated campaign.
        infos: World information by path (read here when None).

    Raises:
        CampaignError: If a ``paper_iterations`` budget names a row the paper lacks.
    """
    infos = infos if infos is not None else {p: world_info(p) for p in campaign.worlds}
    runs: list[RunSpec] = []
    for budget in campaign.budgets:
        for preset in campaign.presets:
            for seed in campaign.seeds:
                for path in campaign.worlds:
                    for criterion in campaign.criteria:
                        for planner in campaign.planners:
                            runs.append(_run(infos[path], criterion, planner, preset, budget,
                                             seed))
    return runs


def _run(info: WorldInfo, criterion: str, planner: str, preset: str, budget: Budget,
         seed: int) -> RunSpec:
    budget_s: float | None = None
    iterations: int | None = None
    if budget.kind == "seconds":
        budget_s = budget.value
    elif budget.kind == "iterations":
        iterations = int(budget.value)
    else:
        try:
            iterations = paper_iterations(planner, criterion, info.name, budget.value)
        except CampaignError as exc:
            raise CampaignError(f"{info.path}: {exc}") from exc
    run = RunSpec(world_path=info.path, world=info.name, world_sha256=info.sha256,
                  robot_sha256=info.robot_sha256, criterion=criterion, planner=planner,
                  preset=preset, budget_kind=budget.kind, budget_value=budget.value,
                  budget_s=budget_s, max_iterations=iterations, seed=seed)
    identity = {k: v for k, v in asdict(run).items() if k not in ("world_path", "config_hash")}
    return RunSpec(**{**asdict(run), "config_hash": _hash(identity)})
