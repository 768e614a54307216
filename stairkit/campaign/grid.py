"""Grid expansion: a :class:`~stairkit.campaign.spec.Campaign` into one :class:`RunSpec` per run.

A run is one point of the grid (world x criterion x planner x preset x budget) times one
seed. Each run has a ``config_hash``: the SHA-256 of everything that decides its result,
so that a re-run skips exactly the runs already done with the same inputs:

* ``world_key``: the world as the planner sees it (patches, map, start, goal, planner block,
  events), not its ``expect`` block, description or comments: tightening a regression
  bound does not make a campaign plan the world again, nor its report drop the runs
  already made;
* ``robot_key``: what the planner reads of the robot (its planner parameters, sole size
  and step timing), not its controller, camera or on-line sections;
* criterion, planner, preset, budget and seed.

The file hashes (``world_sha256``, ``robot_sha256``) are recorded beside them, for the
record only.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from stairkit.campaign.paper import paper_iterations
from stairkit.campaign.spec import Budget, Campaign, CampaignError
from stairkit.errors import StairkitError

__all__ = ["RunSpec", "WorldInfo", "config_hash", "expand", "robot_key", "world_info",
           "world_key"]


@dataclass(frozen=True)
class WorldInfo:
    """What the grid needs to know of a world file (read once, in the driver)."""

    path: str
    name: str
    sha256: str
    robot_sha256: str
    key: str = ""
    robot_key: str = ""


@dataclass(frozen=True)
class RunSpec:
    """One run of a campaign.

    Attributes:
        world_path: Absolute world file path (workers read it).
        world: World name.
        world_sha256: SHA-256 of the world file's bytes (recorded, not in the identity).
        robot_sha256: SHA-256 of the robot file's bytes (idem).
        criterion: Optimality criterion.
        planner: ``rrtstar``, ``astar`` or ``optimal``.
        preset: Planner preset.
        budget_kind: ``seconds``, ``iterations`` or ``paper_iterations``.
        budget_value: The budget as written ([s], or an iteration count).
        budget_s: Wall-time budget asked [s] (None for iteration budgets).
        max_iterations: Iteration count asked (None for wall-time budgets).
        seed: Random seed.
        world_key: :func:`world_key` of the world (in the identity).
        robot_key: :func:`robot_key` of its robot (in the identity).
        config_hash: SHA-256 of the identity: the fields above but the paths and the file
            hashes.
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
    world_key: str = ""
    robot_key: str = ""
    config_hash: str = ""

    @property
    def budget(self) -> Budget:
        """The campaign budget this run came from."""
        return Budget(self.budget_kind, self.budget_value)

    def row_fields(self) -> dict[str, object]:
        """The run's identity as written into ``runs.jsonl``."""
        return asdict(self)


#: RunSpec fields left out of the identity: where the files are, and their bytes' hashes.
_NOT_IDENTITY = ("world_path", "world_sha256", "robot_sha256", "config_hash")


def _hash(fields: object) -> str:
    text = json.dumps(fields, sort_keys=True, separators=(",", ":"), default=_plain)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _plain(value: Any) -> Any:
    """JSON form of what ``json`` cannot write: arrays, numpy scalars, dataclasses."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: getattr(value, f.name) for f in dataclasses.fields(value)}
    raise TypeError(f"cannot hash a {type(value).__name__}")


def world_key(world: Any) -> str:
    """SHA-256 of a loaded world as the planner sees it.

    Everything of the validated :class:`~stairkit.world.World` but its ``expect`` block,
    description, source path, file hash and folder: two files that differ only there plan
    alike, and share a key.
    """
    skip = {"expect", "description", "source", "sha256", "base_dir"}
    return _hash({f.name: getattr(world, f.name) for f in dataclasses.fields(world)
                  if f.name not in skip})


def robot_key(robot: Any) -> str:
    """SHA-256 of what the planner reads of a robot.

    Its :class:`~stairkit.robot.PlannerParams` (catalogue, R2 bounds, body, sampling...),
    its sole size and its step timing; not its controller, camera, mapper or on-line
    sections, which a campaign does not use.
    """
    gait = robot.gait
    return _hash({"planner": robot.planner, "foot_size": robot.foot_size,
                  "timing": [gait.single_support, gait.double_support, gait.first_lift]})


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
                     robot_sha256=hashlib.sha256(robot_bytes).hexdigest(),
                     key=world_key(world), robot_key=robot_key(robot))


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
                  budget_s=budget_s, max_iterations=iterations, seed=seed,
                  world_key=info.key, robot_key=info.robot_key)
    return RunSpec(**{**asdict(run), "config_hash": config_hash(asdict(run))})


def config_hash(fields: dict[str, Any]) -> str:
    """The identity hash of a run from its fields (a :class:`RunSpec`'s or a row's)."""
    names = [f.name for f in dataclasses.fields(RunSpec) if f.name not in _NOT_IDENTITY]
    return _hash({name: fields.get(name) for name in names})
