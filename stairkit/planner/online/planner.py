"""Sensor-based anytime footstep planner (paper §4.3, §4.5).

Each :meth:`OnlinePlanner.replan` call is one invocation j: given the stance the robot
will reach at t_s^{j+1}, a map snapshot M_z^j and a time budget, it

1. *initializes* the tree from the previous one: the vertex closest to the stance by
   zeta, eq. (23) (gamma of eq. (4) with ``k_gamma = 1`` on both feet), is the new root,
   its subtree is kept (compacted, pre-order) and the root relocated onto the stance;
2. *updates* it: the pre-order traversal of :func:`~stairkit.planner.online.kernel.
   update_vertices` with depth bound kappa, z from the known-cell rule and the on-line R1,
   R2 and R3 with the reused kernels, removing violating subtrees;
3. *expands* it with the remaining budget: the RRT* loop of the off-line planner
   (``expand_tree`` with ``online=True``), the same sampling parameters (``goal_bias``,
   ``sampling``, ``retire_after``; field-guided sampling is off: docs/online.md), p_rand
   drawn over the informed set while a goal plan exists (:mod:`~.informed`);
4. *retrieves* the plan: the cheapest goal vertex, eq. (8); else the frontier vertex
   minimizing c(v) + g(v), eq. (24) (g: the straight line, or the map's cost-to-go field,
   :mod:`~stairkit.planner.online.cost_to_go`, off by default), the previous subgoal kept
   unless beaten by a step; else (§4.5) the part of the previous plan still valid. The
   branch to v* is refined on the known map (:mod:`~stairkit.planner.online.refine`).

Swing and body tests: :mod:`~stairkit.planner.online.swing_maps` and
:mod:`~stairkit.planner.online.kernel` (``online.volume_unknown_free``: R3's volume beyond
B reads unknown cells as free, except for the root's children, the next step walked).
With ``sampling: walkable`` p_rand is drawn over the cells not known holes.
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np
from numba import njit

from stairkit.errors import PlannerError
from stairkit.maps.elevation import ElevationMap
from stairkit.planner.footsteps import FootstepPlan
from stairkit.planner.kernels.adjust import adjust_offsets
from stairkit.planner.kernels.expand import FLAG_UNKNOWN, expand_online
from stairkit.planner.kernels.guide import FieldGuide
from stairkit.planner.kernels.metrics import zeta
from stairkit.planner.kernels.params import Terrain
from stairkit.planner.kernels.rng import seed_state
from stairkit.planner.kernels.spatial import make_grid_geometry
from stairkit.planner.kernels.tree import (
    GRID_CELL,
    TreeArrays,
    allocate_tree,
    branch_to_root,
    grow_tree,
)
from stairkit.planner.offline.budget import IterationChunks
from stairkit.planner.offline.rrtstar import adjust_options
from stairkit.planner.online import informed
from stairkit.planner.online.clearance import with_apex_margin
from stairkit.planner.online.cost_to_go import planner_field
from stairkit.planner.online.footholds import FootholdMaps
from stairkit.planner.online.invocation_maps import invocation_maps
from stairkit.planner.online.kernel import (
    preorder,
    rebuild_index,
    strict_first_steps,
    update_vertices,
)
from stairkit.planner.online.r2_noise import noisy_r2
from stairkit.planner.online.refine import BranchRefiner
from stairkit.planner.online.retrieval import Selection, select_vertex
from stairkit.planner.online.types import PLAN_KINDS, OnlineParams, OnlinePlan, Stance
from stairkit.planner.online.unobservable import FrontierViews
from stairkit.planner.outcome import build_plan
from stairkit.planner.problem import (
    PlanningProblem,
    build_problem,
    neighbourhood_mode,
    sampling_options,
)
from stairkit.robot.params import PlannerParams

__all__ = ["OnlineParams", "Stance", "OnlinePlan", "OnlinePlanner", "PLAN_KINDS"]

_CHUNK_FIRST = 32  # iterations of the first call of a budgeted expansion


@njit(cache=True, nogil=True)
def _expand_released(*args: Any) -> int:
    """:func:`expand_online`, the interpreter lock released (the walk's worker thread)."""
    return expand_online(*args)


#: Time kept from the budget for the retrieval after the expansion, at least [s].
_RESERVE_S = 0.05
#: The reserve: at least this multiple of the longest stop latency, at most this share.
_LATENCY_FACTOR, _RESERVE_MAX = 1.5, 0.2


def _zeta(tree: TreeArrays, stance: Stance, k_gamma: float) -> np.ndarray:
    """zeta, eq. (23), from every slot to ``stance`` (dead or other support foot: inf)."""
    n = tree.n
    dist = zeta(tree.swg[:n], tree.sup[:n], np.asarray(stance.swing, dtype=np.float64),
                np.asarray(stance.support, dtype=np.float64), k_gamma)
    bad = (tree.alive[:n] == 0) | (tree.sup_foot[:n] != stance.support_foot)
    dist[bad] = np.inf
    return dist


_WARM: dict[str, float] = {}


def _warm_up(params: PlannerParams, online: OnlineParams, foot_size: tuple[float, float]) -> float:
    """Compile or load the on-line kernels once, on a 0.8 m map half unknown [s]."""
    if "online" in _WARM:
        return 0.0
    clock = time.perf_counter()
    heights = np.zeros((40, 40), dtype=np.float32)
    heights[:, 28:] = np.nan
    snapshot = ElevationMap(heights, np.zeros(2), 0.02)
    _WARM["online"] = 0.0  # the constructor below must not warm up again
    planner = OnlinePlanner(params, online, foot_size, (0.0, 0.0), heights.shape, 0.02,
                            (0.6, 0.4), 0.1)
    stance = Stance(np.array([0.3, 0.525, 0.0, 0.0]), np.array([0.3, 0.275, 0.0, 0.0]), 1)
    planner.replan(stance, None, snapshot, iterations=200)
    planner.replan(stance, None, snapshot, iterations=50)
    planner.replan(stance, 1e-3, snapshot)
    _WARM["online"] = time.perf_counter() - clock
    return _WARM["online"]


class OnlinePlanner:
    """The sensor-based planner, keeping its tree across invocations.

    Args:
        params: Robot planner parameters (``reach`` neighbourhoods only).
        online: On-line parameters.
        foot_size: Sole (length, width) [m].
        origin: Map grid corner (xmin, ymin) [m].
        shape: Map shape (ny, nx).
        resolution: Cell side [m].
        goal_center: Goal disc centre (x, y) [m].
        goal_radius: Goal disc radius [m].
        criterion: Optimality criterion (``steps``, ``height`` or a sum of them; the
            clearance term needs a full map and counts 0 on-line).
        seed: Random seed.

    Raises:
        PlannerError: On the ``relocation`` neighbourhood or a map too small for a foot.
    """

    def __init__(self, params: PlannerParams, online: OnlineParams,
                 foot_size: tuple[float, float], origin: tuple[float, float],
                 shape: tuple[int, int], resolution: float, goal_center: tuple[float, float],
                 goal_radius: float, criterion: str = "steps", seed: int = 0) -> None:
        if neighbourhood_mode(params) != "reach":
            raise PlannerError("online planner: planner.neighbourhood must be 'reach' (unknown "
                               "stances are kept out of the neighbourhood grids)")
        ny, nx = int(shape[0]), int(shape[1])
        centre = (origin[0] + 0.5 * nx * resolution, origin[1] + 0.5 * ny * resolution)
        # Only the packed numbers are used: the flat template map makes the start check moot.
        pose = (centre[0], centre[1], 0.0, 0.0)
        self.problem: PlanningProblem = build_problem(
            np.zeros((ny, nx), dtype=np.float32), origin, resolution, None, pose, pose,
            "right", goal_center, goal_radius, params, foot_size, criterion)
        # Footstep adjustment as off-line (docs/planner.md) with online.adjust_shift and
        # the planner block's adjust_turn, on the known cells (adjust_known_footstep).
        shift, turn = float(online.adjust_shift), adjust_options(self.problem)[1]
        self.search = self.problem.search._replace(
            known_ratio=float(online.known_ratio),
            height_tolerance=float(online.height_tolerance),
            adjust=adjust_offsets(shift, turn, resolution),
            volume_unknown_free=bool(online.volume_unknown_free),  # kernels.online_body
            r2=noisy_r2(self.problem.search.r2))  # planner.online.r2_noise
        self.walkable = sampling_options(params)[1] == "walkable"
        self.refiner = BranchRefiner(self.problem, self.search)  # planner.online.refine
        self.online = online
        #: Growth of known obstacle cells for the swing and body tests [m]: how far the
        #: walking robot reaches beyond B (``online.body_reach - r_b``, docs/online.md).
        self.body_margin = max(0.0, float(online.body_reach) - float(params.r_b))
        self.clearance = np.full((ny, nx), np.inf, dtype=np.float32)
        self.geo = make_grid_geometry(*self.problem.extent, GRID_CELL)
        self.rng = seed_state(seed)
        self.tree: TreeArrays | None = None
        self.fallbacks = 0
        #: Longest time from a budgeted expansion's deadline to the invocation's return [s].
        self.stop_latency = 0.0
        self._plan: list[int] = []
        self.field: FieldGuide | None = None  # of the last invocation (cost_to_go)
        self._footholds: FootholdMaps | None = None  # of the invocation (footholds)
        search = self.search
        #: The enlarged footprint's diagonal [m]: the reach of drop and gap cells.
        self.footprint_reach = 2.0 * math.hypot(search.half_length, search.half_width)
        #: Largest turn of one catalogue step [rad] (viewing stances).
        self.turn_step = float(np.abs(self.problem.prim_right[:, 2]).max())
        #: Views of unknown frontier ground from close by (planner.online.unobservable).
        self.views = FrontierViews((ny, nx), origin, resolution,
                                   (float(search.half_length), float(search.half_width)),
                                   int(online.frontier_views), float(online.view_radius))
        _warm_up(params, online, foot_size)

    @property
    def goal(self) -> tuple[tuple[float, float], float]:
        """Goal disc (centre, radius)."""
        return self.problem.goal_center, self.problem.goal_radius

    # -------------------------------------------------------------- invocation
    def replan(self, stance: Stance, budget: float | None, snapshot: Any,
               iterations: int | None = None, until_found: bool | None = None,
               started: float | None = None) -> OnlinePlan:
        """One invocation of the planner (Initializing, Updating, Expanding, retrieval).

        Args:
            stance: The stance the robot reaches at the end of the step in progress.
            budget: Wall-time budget [s]; ``None``: search while standing still, until a
                goal or frontier vertex exists or ``standstill_budget`` ran out.
            snapshot: Map snapshot M_z^j (``heights``, ``origin``, ``resolution``) on the
                planner's grid.
            iterations: Exact number of expansion iterations (deterministic; overrides
                the budget).
            until_found: Stop the expansion as soon as a goal or frontier vertex exists
                (a search while standing still, §4.5); default: when ``budget`` and
                ``iterations`` are both None. With a budget it bounds that search.
            started: ``time.perf_counter()`` at which the budget began (default: now; the
                walk's worker thread passes its own start, so that the time it took to
                get here counts).

        The expansion stops a reserve before the budget: 50 ms, or 1.5 times the longest
        *stop latency* of the budgeted invocations so far (:attr:`stop_latency`: from the
        expansion's deadline to the return, the last kernel chunk, the retrieval and the
        waits for the interpreter lock included), at most a fifth of the budget.

        Raises:
            PlannerError: If the snapshot's grid differs from the planner's.
        """
        start = time.perf_counter() if started is None else float(started)
        heights = np.ascontiguousarray(snapshot.heights, dtype=np.float32)
        if heights.shape != self.clearance.shape:
            raise PlannerError(f"map snapshot shape {heights.shape} differs from the planner's "
                               f"{self.clearance.shape}")
        # The kernels' maps (planner.online.invocation_maps): the soles' ground, drop
        # cells, the swing and body maps, R1's support.
        prepared = invocation_maps(self.problem, self.online, snapshot, stance, self.clearance,
                                   self.footprint_reach, self.body_margin, self.walkable)
        maps, footsteps, p = prepared.terrain, prepared.footsteps, self.problem
        # Gap cells (+inf: unknown, between two levels) are unknown frontier ground too.
        self.views.refresh(np.isnan(footsteps) | np.isposinf(footsteps))
        # Unknown children no measurement can make a foothold (planner.online.footholds).
        r2 = self.search.r2
        self._footholds = FootholdMaps.build(maps.heights, getattr(snapshot, "ceiling", None),
                                             (float(r2[4]), float(r2[5])),
                                             float(self.online.height_tolerance),
                                             float(self.online.known_ratio))
        self.field = (planner_field(p, float(self.online.height_tolerance), footsteps,
                                    getattr(snapshot, "faces", None),
                                    self.views.unobservable_mask())
                      if self.online.cost_to_go == "field" else None)
        reused, removed, previous = self._initialize(stance, maps, self._plan)
        tree = self.tree
        assert tree is not None
        standstill = (budget is None and iterations is None) if until_found is None \
            else until_found
        limit = self.online.standstill_budget if budget is None else budget
        if limit is not None:
            # Retrieval after the expansion, and the stop's own latency.
            reserve = max(_RESERVE_S, _LATENCY_FACTOR * self.stop_latency)
            limit -= min(reserve, _RESERVE_MAX * limit) + self.refiner.reserve(budget)
        if informed.INFORMED_SAMPLING:  # a goal plan: p_rand over the informed set
            maps = informed.goal_phase_terrain(maps, tree, self.problem, self.clearance.shape)
        done = self._expand(maps, limit, iterations, standstill, start)
        if self.search.volume_unknown_free:  # the next step walked: its whole volume strict
            strict_first_steps(maps, self.search, tree.view())
        keep = previous[-1] if len(previous) > 1 else 0
        selection = self.refiner.refine(tree, maps, self._select(tree, keep),
                                        budget if iterations is None else None,
                                        lambda: self._select(tree, keep), keep)
        kind, best, n_frontier = selection.kind, selection.vertex, selection.frontier
        if selection.looked is not None:
            self.views.record_afar(selection.looked)
        if kind == "frontier":
            n = tree.n
            unknown = (tree.alive[:n] != 0) & ((tree.flags[:n] & FLAG_UNKNOWN) != 0)
            self.views.record(tree.sup[:n][unknown], (stance.swing, stance.support))
        if kind == "stance":
            best = previous[-1] if previous else 0
            kind = "fallback" if best != 0 else "stance"
        self.fallbacks = self.fallbacks + 1 if kind in ("fallback", "stance") else 0
        self._plan = branch = branch_to_root(tree.parent, best)
        poses = np.array([tree.swg[0]] + [tree.sup[v] for v in branch])
        if budget is not None and iterations is None and limit is not None:
            self.stop_latency = max(self.stop_latency, time.perf_counter() - start - limit
                                    - self.refiner.spent)  # the refinement: its own share
        return OnlinePlan(
            poses=poses, first_foot=1 - int(tree.sup_foot[0]),
            apexes=with_apex_margin(poses, [float(tree.apex[v]) for v in branch[1:]],
                                    float(p.params.h_min), float(p.params.h_max),
                                    float(self.online.apex_margin),
                                    float(self.online.height_tolerance)),
            kind=kind, cost=float(tree.cost[best]), time_s=time.perf_counter() - start,
            iterations=done, tree_size=tree.size, reused=reused, removed=removed,
            frontier=n_frontier, kept=max(len(previous) - 1, 0), look_at=selection.look_at)

    def _initialize(self, stance: Stance, maps: Terrain,
                    previous: list[int]) -> tuple[int, int, list[int]]:
        """Root the tree at ``stance`` (reusing the closest vertex's subtree) and update it.

        Returns:
            (vertices kept, vertices removed, the previous plan's surviving prefix as new ids).
        """
        swing = np.asarray(stance.swing, dtype=np.float64)
        support = np.asarray(stance.support, dtype=np.float64)
        old = self.tree
        if old is None or old.size == 0:
            self.tree = allocate_tree(swing, support, int(stance.support_foot), self.geo)
            return 0, 0, []
        zeta = _zeta(old, stance, self.online.k_gamma)
        root = int(np.argmin(zeta))
        # Identical stances are common (a primitive drawn twice): prefer the plan's own.
        if len(previous) > 1 and zeta[previous[1]] <= zeta[root] + 1e-9:
            root = previous[1]
        if not math.isfinite(zeta[root]):
            self.tree = allocate_tree(swing, support, int(stance.support_foot), self.geo)
            return 0, 0, []
        order = np.empty(old.n, dtype=np.int32)
        depth = np.zeros(old.capacity, dtype=np.int32)
        m = int(preorder(old.first_child, old.next_sibling, old.alive, root, order,
                         depth, old.stack))
        order = order[:m]
        capacity = 4096
        while capacity < 2 * m:
            capacity *= 2
        tree = allocate_tree(swing, support, int(stance.support_foot), self.geo, capacity)
        inverse = np.full(old.capacity, -1, dtype=np.int32)
        inverse[order] = np.arange(m, dtype=np.int32)
        for name in ("swg", "sup", "sup_foot", "cost", "apex", "flags"):
            getattr(tree, name)[:m] = getattr(old, name)[order]
        tree.parent[:m] = inverse[np.maximum(old.parent[order], 0)]
        tree.parent[0] = -1
        tree.alive[:m] = 1
        tree.swg[0], tree.sup[0] = swing, support
        tree.sup_foot[0], tree.flags[0] = int(stance.support_foot), 0
        view = tree.view()
        removed = int(update_vertices(m, maps, self.search, self.online.max_depth, view,
                                      depth[order]))
        alive = int(rebuild_index(m, view))
        tree.counts[:] = 0
        tree.counts[0], tree.counts[1] = m, alive
        self.tree = tree
        survived: list[int] = []
        for v in previous:
            new = int(inverse[v]) if 0 <= v < old.capacity else -1
            if new < 0:
                continue
            if not survived and new != 0:
                continue
            if new != 0 and (tree.alive[new] == 0 or tree.parent[new] != survived[-1]
                             or tree.flags[new] & FLAG_UNKNOWN):
                break
            survived.append(new)
        return alive, removed, survived

    def _expand(self, maps: Terrain, budget: float | None,
                iterations: int | None, standstill: bool, start: float) -> int:
        """Grow the tree for the rest of ``budget`` (from ``start``) or ``iterations``."""
        tree = self.tree
        assert tree is not None
        p = self.problem
        chunks = IterationChunks(budget, iterations, start, _CHUNK_FIRST)
        while (todo := chunks.next_size()) > 0:
            if (iterations is None and standstill and chunks.done > 0
                    and self._select(tree)[0] != "stance"):
                break
            t0 = time.perf_counter()
            ran = int(_expand_released(todo, maps, self.search, p.prim_right, p.prim_left,
                                       self.rng, tree.view()))
            if ran < todo:
                grow_tree(tree)
            chunks.record(ran, time.perf_counter() - t0)
        return chunks.done

    def _select(self, tree: TreeArrays, keep: int = 0) -> Selection:
        """Retrieval: v* by :func:`~.retrieval.select_vertex` (``keep``: its argument)."""
        weight = float(self.problem.weights[0]) if self.problem.weights[0] > 0 else 1.0
        return select_vertex(tree, self.goal, float(self.problem.params.longest_step), weight,
                             self.views, float(self.online.view_distance), self.turn_step,
                             self.field, keep, float(self.online.keep_margin),
                             float(self.online.to_go_weight), self._footholds)

    # ------------------------------------------------------------------ output
    def footstep_plan(self, plan: OnlinePlan, timing: tuple[float, float],
                      meta: dict[str, Any] | None = None,
                      result: dict[str, Any] | None = None) -> FootstepPlan:
        """``plan`` as a :class:`FootstepPlan` (swings sampled with the planner's engine)."""
        meta = dict(meta or {})
        meta.setdefault("planner", {"name": "online", "criterion": self.problem.criterion})
        info = {"success": plan.kind == "goal", "cost": plan.cost, "kind": plan.kind,
                "iterations": plan.iterations, "tree_size": plan.tree_size,
                "time_s": plan.time_s, "steps": plan.n_steps}
        info.update(result or {})
        poses = [np.asarray(p, dtype=np.float64) for p in plan.poses]
        return build_plan(self.problem, poses, plan.first_foot, [float(h) for h in plan.apexes],
                          timing, meta, info)
