"""The on-line walk of §4.1: camera, mapping, sensor-based planning during the step, gait.

The robot knows only the ground around its start feet. After an initial invocation of the
planner (the "initial off-line phase" of §4.1), the walk is a pipeline in which the
planner thinks while the robot walks (:class:`~stairkit.sim.online.timing.PlannerWorker`,
a worker thread):

* while step j of the current plan P^j is walked (IS-MPC on step j followed by P^{j+1},
  the gaze on P^j's subgoal, a depth image fused every ``camera.period``), the planner
  runs invocation j+1 on the snapshot M_z of the step start, for the stance reached at
  the end of P^{j+1}'s first step, within the budget T_ss + T_ds; at t_s^{j+1} its plan
  P^{j+2} is taken, whatever it cost: the simulated time never waits for the planner
  (with a budget; with ``iterations`` the walk waits for the count, deterministically);
* P^{j+1} is thus known when step j starts, so the preview of IS-MPC across t_s^{j+1} is
  the footstep sequence actually walked (with P^j's own preview the QP is infeasible at
  the switch whenever the next footstep changes: measured on ``flat_small``, the ZMP
  0.17 m from the new box). The price is one step of latency: a plan is walked from the
  step after the one during which it was planned.

When a plan has no step (the fallback of §4.5: no goal and no frontier vertex, the still
valid part of the previous plan walked to its subgoal), the robot stands and replans;
after ``fallback_repeats`` such invocations it searches standing still, with no step
budget, stopping as soon as a subgoal exists, on a fresh map every slice of one step, up
to ``standstill_budget`` seconds in all. Every executed footstep is checked against R1-R3
on the true map at its landing time (:mod:`~stairkit.sim.online.checks`).

Mode ``physics`` (default): the robot is simulated by MuJoCo under the off-line walk's
controller, driven through :class:`~stairkit.sim.simulator.WalkSimulator`
(:class:`~stairkit.sim.online.physics.SimWalker`); a fall ends the walk. Mode
``kinematic``: the robot's configuration is the controller's output
(:class:`~stairkit.sim.online.scene.Walker`).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from stairkit.errors import GaitError, InputError
from stairkit.planner.online.planner import OnlineParams, OnlinePlan, OnlinePlanner, Stance
from stairkit.sim.online.checks import LandingCheck, check_landing, true_heights
from stairkit.sim.online.gait import (
    is_in_place,
    own_plan,
    reference,
    remainder,
    resting,
    stance_after,
    stance_where_the_soles_are,
    step_gait,
)
from stairkit.sim.online.physics import SimWalker
from stairkit.sim.online.result import MapFrame, OnlineWalk, assemble
from stairkit.sim.online.scene import Walker
from stairkit.sim.online.stall import stall_reason
from stairkit.sim.online.stop import look_ahead, stop_steps, view_turn
from stairkit.sim.online.timing import Invocation, PlannerWorker, measure_stop_latency
from stairkit.sim.options import WalkFall

__all__ = ["ONLINE_MODES", "run_online_walk"]

#: Modes of the on-line walk, the default first.
ONLINE_MODES = ("physics", "kinematic")


@dataclass
class _Run:
    """Mutable state of the walk loop."""

    walker: Walker | SimWalker
    planner: OnlinePlanner
    worker: PlannerWorker
    budget: float
    iterations: int | None
    step_s: float
    invocations: list[Invocation] = field(default_factory=list)
    frames: list[MapFrame] = field(default_factory=list)
    gait_stops: int = 0
    rests: int = 0

    def start(self, stance: Stance, budget: float | None, standstill: bool = False) -> None:
        """Submit one invocation on the map of now (the budget is moot with iterations)."""
        snapshot = self.walker.mapper.snapshot()
        if self.iterations is not None:
            budget = None
        self._frame = (self.walker.t, snapshot, stance, standstill)
        self.worker.submit(stance, budget, snapshot, self.iterations, self.walker.t,
                           standstill)

    def finish(self) -> OnlinePlan:
        """Collect the running invocation (waiting for it) and record it."""
        inv = self.worker.collect(self.walker.t)
        self.invocations.append(inv)
        t, snapshot, stance, standstill = self._frame
        self.frames.append(MapFrame(
            t, snapshot.heights, inv.plan.poses.copy(), inv.plan.kind,
            getattr(snapshot, "ceiling", None), getattr(snapshot, "faces", None),
            np.array([stance.swing, stance.support], dtype=np.float64),
            int(stance.support_foot), bool(standstill)))
        return inv.plan

    def plan_standing(self, stance: Stance, standstill: bool,
                      look_at: np.ndarray | None = None) -> OnlinePlan:
        """One invocation while the robot stands (one step long, or a §4.5 search).

        ``look_at``: where the camera looks meanwhile (world, [m]).
        """
        # A search standing still runs in slices of one step, each on a fresh map.
        self.start(stance, self.step_s if standstill else self.budget, standstill)
        self.walker.hold_while(self.worker, self.step_s, self.iterations is not None, look_at)
        return self.finish()


def _in_goal(pose: np.ndarray, goal: tuple[np.ndarray, float]) -> bool:
    return bool(np.hypot(*(pose[:2] - goal[0])) <= goal[1])


def run_online_walk(prepared: Any, robot: Any, mode: str = "physics",
                    budget: float | None = None, iterations: int | None = None,
                    seed: int = 0, max_steps: int = 200) -> OnlineWalk:
    """Walk a world on-line: the robot knows only the ground around its start feet.

    Args:
        prepared: Loaded world (``world``; its map, events and goal are used).
        robot: The robot.
        mode: ``physics`` (MuJoCo) or ``kinematic``.
        budget: Planner budget per step [s] (default T_ss + T_ds).
        iterations: Expansion iterations per invocation instead (deterministic walks).
        seed: Seed of the planner and of the camera noise.
        max_steps: Most executed steps.

    Raises:
        InputError: On an unknown mode.
    """
    if mode not in ONLINE_MODES:
        raise InputError(f"on-line walk mode {mode!r}: expected one of {', '.join(ONLINE_MODES)}")
    world, section = prepared.world, robot.online
    online = section.planner
    timing = (robot.gait.single_support, robot.gait.double_support)
    step_s = float(sum(timing))
    budget = step_s if budget is None else float(budget)
    walker: Walker | SimWalker = (SimWalker(world, robot, section, seed) if mode == "physics"
                                  else Walker(world, robot, section, seed))
    truth, feet = walker.truth, walker.feet
    def make_planner() -> OnlinePlanner:
        return OnlinePlanner(robot.planner, online, robot.foot_size, tuple(truth.origin),
                             truth.shape, truth.resolution, tuple(world.goal.center),
                             float(world.goal.radius), seed=seed)

    planner = make_planner()
    worker = PlannerWorker(planner)
    walker.worker = worker
    run = _Run(walker, planner, worker, budget, iterations, step_s)
    support = 0 if world.start.support == "left" else 1
    poses = {0: feet[0].copy(), 1: feet[1].copy()}
    stance = Stance(poses[1 - support], poses[support], support)
    # The executed footsteps (foot, pose), the start stance first: a foot may step twice
    # in a row (after a rest in double support, either foot may step).
    walked = [(1 - support, stance.swing), (support, stance.support)]
    apexes: list[float] = []
    landing: list[Any] = []
    checks: list[Any] = []
    goal = (np.asarray(world.goal.center, dtype=np.float64), float(world.goal.radius))
    if iterations is None:
        # The first invocation's reserve for what follows the expansion (timing module).
        planner.stop_latency = measure_stop_latency(make_planner, stance,
                                                    walker.mapper.snapshot(), budget)
    # The initial off-line phase: the first plan, the robot standing (§4.1).
    run.start(stance, budget)
    plan = run.finish()
    reached, reason, fall = False, "", None
    try:
        reached, reason = _loop(run, online, goal, timing, robot, max_steps, stance, plan,
                                walked, apexes, landing, checks)
    except WalkFall as exc:
        fall, reason = str(exc), f"fell: {exc}"
    except GaitError as exc:
        # IS-MPC realizes no step from the state the robot is in, not even a stop: the
        # walk ends there (the robot would have to stop on the spot).
        reason = f"gait: {exc}"
    if worker.busy:
        worker.collect(walker.t)
    if not reached:
        closest = min(float(np.hypot(*(w[:2] - goal[0]))) for _, w in walked)
        reason += f"; closest support footstep {closest:.2f} m from the goal centre"
    walk = assemble(world, robot, run.planner, run.walker, run.invocations, run.frames,
                    run.gait_stops, walked, apexes, timing, reached, reason, checks,
                    landing, mode, budget, seed, fall)
    return replace(walk, rests=run.rests)


def _loop(run: _Run, online: OnlineParams, goal: tuple[np.ndarray, float],
          timing: tuple[float, float], robot: Any, max_steps: int, stance: Stance,
          plan: OnlinePlan, walked: list[tuple[int, np.ndarray]], apexes: list[float],
          landing: list[float], checks: list[LandingCheck]) -> tuple[bool, str]:
    """The walk loop (fills ``walked``, ``apexes``, ``landing``, ``checks``).

    Step j walks the first step of P^j with P^j as IS-MPC's preview while invocation j+1
    runs for the stance that step reaches; its plan P^{j+1} is walked from step j+1
    (§4.1). When IS-MPC cannot realize P^{j+1} from the state step j ended in, the part
    of P^j that step j previewed and that is still valid on the new map (``kept``) is
    walked instead; when there is none, or P^{j+1} has no step, the robot stops with a
    step beside its support foot (at rest in its double support, no step, when no such
    step satisfies R1-R3 on its map).

    Returns:
        (goal reached, why the walk ended).
    """
    walker, planner = run.walker, run.planner
    state: Any = None
    at_rest, standing_s = True, 0.0
    previous: OnlinePlan | None = None
    reason = f"{max_steps} steps walked without reaching the goal"
    while len(apexes) < max_steps:
        step = None
        if plan.n_steps and not at_rest and previous is not None:
            step, plan = _switch(run, robot, timing, state, previous, plan, goal)
        elif plan.n_steps:
            step = _gait(run, robot, timing, plan, True, state, _arrives(plan, goal), True)
        if step is None:
            if not at_rest:
                # No step to take (or none IS-MPC can realize): stop with a step beside
                # the support foot, the first IS-MPC realizes from the state the robot is
                # in; if none is valid on the robot's map, come to rest in the double
                # support of the stance it is in (the step in place, feet kept down).
                stops = stop_steps(planner, walker.mapper.snapshot(), stance)
                for stop in stops:
                    gait = _gait(run, robot, timing, stop, False, state, True)
                    if gait is not None:
                        break
                else:
                    raise GaitError(f"t = {walker.t:.2f} s: IS-MPC realizes no step that "
                                    "stops the robot (not even one in place)")
                # At rest in the double support (no footstep), the next step may lift
                # either foot: the planner plans it with the other foot lifted, as after
                # the step in place (the foot it just stepped with may step back).
                _execute(run, gait, stop, walked, apexes, landing, checks,
                         rest=is_in_place(stop))
                stance, at_rest, state = stance_after(stop), True, None
            standstill = planner.fallbacks >= online.fallback_repeats
            if standstill and standing_s >= online.standstill_budget:
                # Why (issue 10, item 4): the requirement and the cells blocking the
                # tree's stance nearest the goal (sim.online.stall).
                why = stall_reason(planner, walker.mapper.snapshot(), goal[0])
                return False, (f"no subgoal: searched standing still for {standing_s:.0f} s; "
                               "the known map has neither a goal nor a frontier stance in "
                               f"reach; {why}")
            if standstill and at_rest and plan.kind == "stance":
                # Nothing from this stance: the next search lifts the other foot (the
                # robot stands in double support). Measured on online_door (physics):
                # the robot straddling the forgotten door cells, every step of its back
                # foot landed on unseen ground in front of the other (blind zone).
                stance = Stance(stance.support.copy(), stance.swing.copy(),
                                1 - int(stance.support_foot))
                if len(walked) == 2:
                    # No step yet: the first swing foot is the other one (footsteps[0]).
                    walked.reverse()
            # It plans from the feet it stands on: a sole that slipped counts where it is.
            stance = stance_where_the_soles_are(stance, walker.soles)
            t0 = walker.t
            # No subgoal to look at: the camera looks at the ground LOOK_AHEAD metres
            # from the support foot towards the goal (the nearer ground is seen too).
            look = look_ahead(stance.support, goal[0])
            turn = view_turn(planner, walker.mapper.snapshot(), stance, look) \
                if standstill else None
            step = None if turn is None else _gait(run, robot, timing, turn, True, None, True)
            if turn is not None and step is not None:
                # Beyond the neck's reach: turn towards the goal to look there (§4.5 search).
                _execute(run, step, turn, walked, apexes, landing, checks, gaze=look)
                stance = stance_after(turn)
            plan = run.plan_standing(stance, standstill, look)
            standing_s = standing_s + walker.t - t0 if standstill else 0.0
            continue
        standing_s = 0.0
        next_stance = stance_after(plan)
        arriving = _arrives(plan, goal)
        # Invocation j+1 runs during step j (none after the last step).
        state = _execute(run, step, plan, walked, apexes, landing, checks,
                         None if arriving else next_stance)
        stance, previous, at_rest = next_stance, plan, False
        if arriving:
            # The last step was walked with the rest tail of its IS-MPC.
            return True, "goal reached"
        plan = run.finish()
    return False, reason


_Step = tuple[Any, Any, int, int, list[Any], Any]


def _gait(run: _Run, robot: Any, timing: tuple[float, float], plan: OnlinePlan,
          at_rest: bool, state: Any, stopping: bool = False,
          required: bool = False) -> _Step | None:
    """IS-MPC of ``plan``'s first step previewing ``plan``; None if infeasible.

    ``stopping``: walk the step and come to rest; ``required``: raise instead of None.

    Raises:
        GaitError: If infeasible and ``required``.
    """
    try:
        return step_gait(own_plan(run.planner, plan, timing, walking_on=not stopping), robot,
                         at_rest, state, stopping)
    except GaitError:
        if required:
            raise
        return None


def _arrives(plan: OnlinePlan, goal: tuple[np.ndarray, float]) -> bool:
    """Whether ``plan``'s first step puts the support foot in the goal disc."""
    return _in_goal(plan.poses[2], goal)


def _switch(run: _Run, robot: Any, timing: tuple[float, float], state: Any,
            previous: OnlinePlan, plan: OnlinePlan,
            goal: tuple[np.ndarray, float]) -> tuple[_Step | None, OnlinePlan]:
    """The gait of step j+1 on P^{j+1}, else on the still valid part of P^j.

    Returns:
        (the step's gait or None, the plan it walks).
    """
    step = _gait(run, robot, timing, plan, False, state, _arrives(plan, goal))
    if step is not None:
        return step, plan
    run.gait_stops += 1
    kept = remainder(previous, plan.kept)
    if kept.n_steps:
        step = _gait(run, robot, timing, kept, False, state, _arrives(kept, goal))
        if step is not None:
            return step, kept
    return None, plan


def _execute(run: _Run, step: _Step | None, plan: OnlinePlan,
             walked: list[tuple[int, np.ndarray]],
             apexes: list[float], landing: list[float], checks: list[LandingCheck],
             invoke: Stance | None = None, gaze: np.ndarray | None = None,
             rest: bool = False) -> Any:
    """Walk ``plan``'s first step with its gait ``step``; check and record its landing.

    ``invoke``: submit the planner invocation for this stance as the step starts (its
    reference built), so that it runs while the step is walked. ``gaze``: where the
    camera looks meanwhile (default: the plan's ``look_at``, else its subgoal).
    ``rest``: ``plan`` is the step in place and the robot comes to rest in its double
    support instead
    (:func:`~stairkit.sim.online.gait.resting`): no footstep is landed, none recorded.

    Returns:
        The IS-MPC state the step ended in.
    """
    assert step is not None
    walker, planner = run.walker, run.planner
    fplan, mpc, k0, k1, states, state = step
    ref = reference(mpc, fplan, range(k0, k1), states, mpc.schedule.delta)
    if invoke is not None:
        run.start(invoke, run.budget)
    if gaze is None:
        gaze = plan.subgoal[:3] if plan.look_at is None else plan.look_at
    walker.walk(resting(ref) if rest else ref, gaze)
    if rest:
        run.rests += 1
        return state
    landed = walker.soles[plan.first_foot]
    landing.append(float(np.linalg.norm(landed[:3] - plan.poses[2, :3])))
    checks.append(check_landing(planner.problem, walker.truth, plan.poses[:3],
                                plan.first_foot, float(plan.apexes[0]), len(walked), walker.t,
                                walker.mapper.snapshot().heights))
    # The footstep as walked: its z is the ground it landed on, the true map's (the plan's
    # is the robot's map), as its landing check judged it (kept over a hole).
    pose = plan.poses[2].copy()
    ground = true_heights(walker.truth, pose)[0]
    pose[2] = ground if np.isfinite(ground) else pose[2]
    walked.append((plan.first_foot, pose))
    apexes.append(float(plan.apexes[0]))
    return state


