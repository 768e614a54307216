"""Run a campaign on Ray: one task per run, results appended to ``DIR/runs.jsonl``.

``ray.init(address="local")`` starts a private local cluster (never one that another
process on this machine started); ``address`` joins an existing cluster, started with
``ray start --head`` on the head node and ``ray start --address HEAD:6379`` on the others
(each node needs stairkit installed and the campaign's world files at the same paths).

Each worker is a Ray actor (one CPU): it prepares each world once, warms the numba kernels
once when it starts, then runs one actor task per run. The actor is restarted and its task
retried if its process dies. The driver keeps a bounded number of runs in flight and
appends each result as it arrives, so an interrupted campaign loses at most those runs;
the next invocation skips every run whose ``config_hash`` is already recorded.
"""

from __future__ import annotations

import os
import time
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from stairkit.campaign.adapter import (
    PreparedWorld,
    code_version,
    machine,
    plan_run,
    prepare,
    warm_up,
)
from stairkit.campaign.grid import RunSpec, expand
from stairkit.campaign.progress import Progress
from stairkit.campaign.spec import Campaign, CampaignError, CampaignRunError
from stairkit.campaign.store import RunLog
from stairkit.progress import current

__all__ = ["CampaignSummary", "CampaignWorker", "connect_ray", "run_campaign"]

#: Runs queued per worker beyond the one it executes (hides the driver round trip).
_QUEUED_PER_WORKER = 1


class CampaignWorker:
    """Ray actor body: plans runs, keeping each prepared world and warm kernels."""

    def __init__(self) -> None:
        self._worlds: dict[str, PreparedWorld] = {}
        self._machine = machine()
        self._code = code_version()
        self._warm_s: float | None = None
        self._rrtstar_warm = False

    def _world(self, path: str) -> PreparedWorld:
        if path not in self._worlds:
            self._worlds[path] = prepare(path)
        return self._worlds[path]

    def warm(self, world_path: str, planners: tuple[str, ...] = ("rrtstar",)) -> dict[str, Any]:
        """Prepare a world and compile or load its planners' kernels before any clock.

        RRT*'s warm-up runs once per worker process; the others' once per process and
        lattice (:func:`~stairkit.campaign.adapter.warm_up`), so each run's budget is
        planning time only, whichever planner and world come first.
        """
        prepared = self._world(world_path)
        for planner in planners:
            if planner == "rrtstar" and self._rrtstar_warm:
                continue
            self._warm_s = (self._warm_s or 0.0) + warm_up(prepared, planner)
            self._rrtstar_warm |= planner == "rrtstar"
        return {"pid": os.getpid(), "warm_s": self._warm_s or 0.0, **self._machine}

    def run(self, run: RunSpec) -> dict[str, Any]:
        """Plan one run; its result fields plus where it ran."""
        self.warm(run.world_path, (run.planner,))
        result = plan_run(self._world(run.world_path), run)
        return {**result, "machine": self._machine, "pid": os.getpid(), "code": self._code}


@dataclass(frozen=True)
class CampaignSummary:
    """What one invocation did."""

    total: int
    skipped: int
    finished: int
    workers: int
    wall_s: float
    warm_s: tuple[float, ...]


def connect_ray(address: str | None, workers: int | None, tries: int = 3
                ) -> tuple[Any, bool]:
    """Ray, connected; True when this call started the session (and must end it).

    Used by :func:`run_campaign`, and by whoever runs Ray tasks beside a campaign (tests,
    benchmarks): a session already initialized in this process is used as it is.
    Ray waits a fixed 30 s for a new node to register, which a loaded machine can miss:
    starting is tried ``tries`` times.

    Args:
        address: Ray cluster address (None: a new private local cluster).
        workers: CPUs of the local cluster (None: one per CPU of this machine); ignored
            with ``address``.
        tries: Start attempts.

    Returns:
        The ``ray`` module and whether this call started the session.

    Raises:
        CampaignRunError: If Ray cannot be started or reached.
    """
    import ray

    import stairkit

    if ray.is_initialized():
        return ray, False
    options: dict[str, Any] = {"log_to_driver": False}
    if address is None:
        root = str(Path(stairkit.__file__).resolve().parents[1])
        path = os.pathsep.join(p for p in (root, os.environ.get("PYTHONPATH", "")) if p)
        options.update(address="local", num_cpus=workers or os.cpu_count() or 1,
                       include_dashboard=False,
                       runtime_env={"env_vars": {"PYTHONPATH": path}})
    else:
        options.update(address=address)
    for attempt in range(1, tries + 1):
        try:
            ray.init(**options)
            return ray, True
        except Exception as exc:  # noqa: BLE001 - Ray raises a bare Exception on a slow start
            ray.shutdown()
            if attempt == tries:
                where = "start a local Ray cluster" if address is None else \
                    f"connect to the Ray cluster at {address}"
                raise CampaignRunError(f"could not {where} ({tries} tries): "
                                       f"{' '.join(str(exc).split())}") from exc
    raise AssertionError("unreachable")


def run_campaign(campaign: Campaign, out_dir: Path, address: str | None = None,
                 workers: int | None = None, progress_every_s: float = 30.0
                 ) -> CampaignSummary:
    """Run every run of ``campaign`` not yet in ``out_dir/runs.jsonl``.

    Args:
        campaign: The validated campaign.
        out_dir: Results folder (created if missing).
        address: Ray cluster address (None: a new local cluster). When Ray is already
            initialized in this process, that session is used and left running.
        workers: Worker actors (None: the campaign's ``workers``, else one per CPU of the
            cluster).
        progress_every_s: Seconds between progress lines when stderr is not a terminal.

    Raises:
        CampaignError: On a bad campaign value or a run that raised an error.
        CampaignRunError: If Ray cannot be started or reached.
    """
    runs = expand(campaign)
    t0 = time.monotonic()
    with RunLog(out_dir) as log:
        done = log.done()
        todo = deque(r for r in runs if r.config_hash not in done)
        skipped = len(runs) - len(todo)
        if not todo:
            return CampaignSummary(len(runs), skipped, 0, 0, 0.0, ())
        wanted = workers or campaign.workers
        ray, owned = connect_ray(address, wanted)
        actors: list[Any] = []
        try:
            count = max(1, min(wanted or int(ray.cluster_resources().get("CPU", 1)),
                               len(todo)))
            remote = ray.remote(num_cpus=1, max_restarts=-1, max_task_retries=3)(
                CampaignWorker)
            actors += [remote.remote() for _ in range(count)]
            planners = tuple(sorted({r.planner for r in todo}))
            warm = ray.get([a.warm.remote(todo[0].world_path, planners) for a in actors])
            current().end()  # the command's start stage (Ray, workers); this bar follows
            progress = Progress(campaign.name, len(runs), skipped, every_s=progress_every_s)
            finished = _drain(ray, actors, todo, log, campaign.name, progress)
            progress.close()
        finally:
            for actor in actors:
                ray.kill(actor)
            if owned:
                ray.shutdown()
    return CampaignSummary(len(runs), skipped, finished, count, time.monotonic() - t0,
                           tuple(float(w["warm_s"]) for w in warm))


def _drain(ray: Any, actors: list[Any], todo: deque[RunSpec], log: RunLog, name: str,
           progress: Progress) -> int:
    """Keep every actor busy until ``todo`` is empty; append each result as it arrives."""
    pending: dict[Any, tuple[RunSpec, Any]] = {}

    def submit(actor: Any) -> None:
        if todo:
            run = todo.popleft()
            pending[actor.run.remote(run)] = (run, actor)

    for actor in actors:
        for _ in range(1 + _QUEUED_PER_WORKER):
            submit(actor)
    finished = 0
    while pending:
        ready, _ = ray.wait(list(pending), num_returns=1)
        for ref in ready:
            run, actor = pending.pop(ref)
            try:
                result = ray.get(ref)
            except ray.exceptions.RayTaskError as exc:
                raise CampaignError(f"run {run.world} / {run.criterion} / {run.planner} / "
                                    f"{run.preset} / {run.budget.label} / seed {run.seed}: "
                                    f"{exc.cause!r}") from exc
            log.append({"campaign": name, **run.row_fields(), **result})
            finished += 1
            progress.step()
            submit(actor)
    return finished
