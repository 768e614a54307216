"""The on-line walk of §4.1: camera, mapping, sensor-based planning and gait, step by step.

At each step start t_s^j the planner (:class:`~stairkit.planner.online.OnlinePlanner`)
is invoked with the stance the robot reaches at t_s^{j+1}, the map snapshot M_z^j and a
budget of one step; meanwhile the robot walks step j of the current plan: IS-MPC is
rebuilt on the plan's footsteps and started from the CoM state the previous step ended
in (continuity), the gaze controller tracks the gait with the camera aimed at the
subgoal, and the mapper fuses a depth image every ``camera.period``. At t_s^{j+1} the
new plan takes over. World ``events`` rebuild the scene (the terrain boxes come from the
rasterized map, not from patches) at their time; the robot's configuration is copied.

Mode ``kinematic`` only: the robot's configuration is the controller's output.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import mujoco
import numpy as np
import pinocchio as pin

from stairkit.control.controller import ControllerOptions
from stairkit.control.reference import SUPPORT_DOUBLE, SUPPORT_LEFT, SUPPORT_RIGHT, WalkReference
from stairkit.errors import GaitError, InputError, SceneError
from stairkit.gait.ismpc import IsMpc, MpcState
from stairkit.maps.elevation import ElevationMap
from stairkit.maps.mapping import ElevationMapper, MappingParams
from stairkit.maps.rasterize import rasterize
from stairkit.planner.footsteps import FootstepPlan
from stairkit.planner.online.planner import OnlineParams, OnlinePlan, OnlinePlanner, Stance
from stairkit.planner.outcome import build_plan
from stairkit.robot.joint_map import JointMap
from stairkit.robot.model import apply_physics_options, load_robot_model
from stairkit.scene import build_scene
from stairkit.scene.start import StanceFeet
from stairkit.sim.gaze import GazeController
from stairkit.sim.rgbd import CameraParams, DepthCamera

__all__ = ["ONLINE_MODES", "OnlineWalk", "run_online_walk"]

ONLINE_MODES = ("kinematic",)


@dataclass(frozen=True)
class OnlineWalk:
    """Result of an on-line walk.

    Attributes:
        executed: The footsteps actually walked, as a plan (footsteps.json).
        reached_goal: A support footstep ended in the goal disc.
        replans: Planner invocations.
        replan_time_s: (replans,) wall time of each invocation [s].
        plan_kinds: Kind of each invocation's plan (goal, frontier, fallback, stance).
        standstill: Whether each invocation searched standing still (no time limit but
            ``standstill_budget``) rather than within one step.
        final_map: The reconstructed map.
        mjcf: Scene XML at the start (replay.npz).
        mode: ``kinematic``.
        time: (T,) sample times [s]; qpos (T, nq) MuJoCo configurations.
        com: (T, 3) CoM of the robot's configuration [m].
        zmp: (T, 3) ZMP (the IS-MPC one: kinematic mode) [m].
        com_ref: (T, 3) IS-MPC CoM [m].
        zmp_ref: (T, 3) IS-MPC ZMP [m].
        soles: (T, 2, 4) left and right sole (x, y, z, yaw) of the configuration [m, rad].
        force: (T, 3) ground reaction force: zero (kinematic mode, as
            :class:`stairkit.sim.metrics.SimulationResult`).
        landing_errors: (steps,) distance from each landed sole to its footstep [m].

    ``write_replay_npz`` and ``write_trajectory_ply`` of :mod:`stairkit.export.replay_files`
    accept it in place of a :class:`~stairkit.sim.metrics.SimulationResult`.
    """

    executed: FootstepPlan
    reached_goal: bool
    replans: int
    replan_time_s: np.ndarray
    plan_kinds: tuple[str, ...]
    standstill: tuple[bool, ...]
    final_map: ElevationMap
    mjcf: str
    mode: str
    time: np.ndarray
    qpos: np.ndarray
    com: np.ndarray
    zmp: np.ndarray
    com_ref: np.ndarray
    zmp_ref: np.ndarray
    soles: np.ndarray
    force: np.ndarray
    landing_errors: np.ndarray


class _Scene:
    """MuJoCo scene of the world at a time, with its camera (rebuilt on events)."""

    def __init__(self, world: Any, robot: Any, rmodel: Any, at: float,
                 camera: CameraParams, seed: int) -> None:
        self.truth = rasterize(world, at=at)
        grid: Any = self.truth  # build_scene's HeightGrid protocol wants settable fields
        scene = build_scene(grid, robot, world.start, name=world.name)
        if scene.feet is None or scene.start_qpos is None:
            raise SceneError(f"scene {world.name!r}: no robot at a start stance")
        spec = mujoco.MjSpec.from_string(scene.xml)
        apply_physics_options(spec, rmodel.control)
        self.model = spec.compile()
        self.xml = spec.to_xml()
        self.data = mujoco.MjData(self.model)
        self.start_qpos = np.asarray(scene.start_qpos)
        self.feet: StanceFeet = scene.feet
        self.floor_z = scene.floor_z
        self.jmap = JointMap.build(self.model, rmodel)
        self.camera = DepthCamera(self.model, robot.camera_frame, camera, seed)

    def pose(self, q_pin: np.ndarray) -> None:
        self.jmap.to_mujoco(q_pin, self.data.qpos)
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_camlight(self.model, self.data)


def _reference(mpc: IsMpc, plan: FootstepPlan, ticks: range, states: list[MpcState],
               period: float) -> WalkReference:
    """Controller reference over ``ticks`` of ``mpc``'s timeline (local time from 0)."""
    tl = mpc.timeline
    n = len(ticks)
    left, right = np.empty((n, 4)), np.empty((n, 4))
    support, step = np.empty(n, dtype=np.int8), np.empty(n, dtype=np.int64)
    for i, k in enumerate(ticks):
        t = k * mpc.schedule.delta
        poses, contact = tl.foot_poses(t), tl.contact(t)
        for arr, foot in ((left, "left"), (right, "right")):
            arr[i, :3], arr[i, 3] = poses[foot]
        both = contact["left"] and contact["right"]
        support[i] = SUPPORT_DOUBLE if both else (SUPPORT_LEFT if contact["left"]
                                                  else SUPPORT_RIGHT)
        step[i] = tl.step_at(t)
    return WalkReference(
        time=np.arange(n) * period, com=np.array([s.com for s in states]),
        com_vel=np.array([s.com_vel for s in states]), zmp=np.array([s.zmp for s in states]),
        left=left, right=right, support=support, step=step,
        swings=tuple(np.asarray(sw.points) for sw in plan.swings))


def _stance(plan: OnlinePlan) -> Stance:
    """The stance after the plan's first step: (poses[1], poses[2])."""
    return Stance(plan.poses[1].copy(), plan.poses[2].copy(), plan.first_foot)


class _Walker:
    """Mutable walk state: scene (rebuilt on events), mapper, clock, recordings."""

    def __init__(self, world: Any, robot: Any, section: dict[str, Any], seed: int) -> None:
        self.world, self.robot, self.seed = world, robot, seed
        self.rmodel = load_robot_model(robot)
        self.camera = CameraParams.from_sections(section.get("camera", {}),
                                                 section.get("mapping", {}))
        self.period = float(section.get("camera", {}).get("period", 0.25))
        self.scene = _Scene(world, robot, self.rmodel, 0.0, self.camera, seed)
        self.mjcf = self.scene.xml
        truth = self.scene.truth
        self.mapper = ElevationMapper(
            tuple(truth.origin), truth.shape, truth.resolution,
            MappingParams.from_section(section.get("mapping", {}), self.scene.floor_z + 1.0))
        feet = self.scene.feet
        self.mapper.seed(truth, np.array([feet.left[:2], feet.right[:2]]),
                         float(section.get("known_radius", 0.6)))
        self.scene.data.qpos[:] = self.scene.start_qpos
        self.q = self.scene.jmap.from_mujoco(self.scene.data.qpos, self.rmodel.model.nq)
        self.scene.pose(self.q)
        self.events = sorted(float(e.at) for e in world.events)
        self.t = 0.0
        self.next_shot = 0.0
        self.rec: dict[str, list[np.ndarray]] = {k: [] for k in ("qpos", "com", "com_ref",
                                                                  "zmp", "soles")}
        self._pdata = self.rmodel.model.createData()
        self.look()

    def look(self) -> None:
        """Fuse one depth image of the current scene into the map."""
        self.mapper.integrate_scan(self.scene.camera.scan(self.scene.data))

    def _tick(self, dt: float, com: np.ndarray, zmp: np.ndarray) -> None:
        while self.events and self.events[0] <= self.t:
            self.scene = _Scene(self.world, self.robot, self.rmodel, self.events.pop(0),
                                self.camera, self.seed)
        self.scene.pose(self.q)
        if self.t >= self.next_shot - 1e-9:
            self.look()
            self.next_shot += self.period
        self.rec["qpos"].append(self.scene.data.qpos.copy())
        self.rec["com_ref"].append(np.asarray(com, dtype=np.float64))
        self.rec["zmp"].append(np.asarray(zmp, dtype=np.float64))
        self.rec["com"].append(pin.centerOfMass(self.rmodel.model, self._pdata, self.q).copy())
        pin.framesForwardKinematics(self.rmodel.model, self._pdata, self.q)
        soles = np.empty((2, 4))
        for i, frame in enumerate((self.rmodel.left_sole, self.rmodel.right_sole)):
            placement = self._pdata.oMf[frame]
            soles[i, :3] = placement.translation
            soles[i, 3] = np.arctan2(placement.rotation[1, 0], placement.rotation[0, 0])
        self.rec["soles"].append(soles)
        self.t += dt

    def walk(self, reference: WalkReference, target: np.ndarray) -> None:
        """Track ``reference`` with the gaze on ``target``, tick by tick."""
        ctl = GazeController(self.rmodel, reference, self.q,
                             ControllerOptions.from_control(self.rmodel.control, feedback=False))
        ctl.target = target
        for k in range(len(reference)):
            self.q = ctl.step(k).copy()
            self._tick(reference.period, reference.com[k], reference.zmp[k])

    def hold(self, duration: float) -> None:
        """Stand still for ``duration`` [s] (looking, mapping, applying events)."""
        dt = self.rmodel.control.control_period
        com = self.rec["com_ref"][-1] if self.rec["com_ref"] else np.full(3, np.nan)
        zmp = self.rec["zmp"][-1] if self.rec["zmp"] else np.full(3, np.nan)
        for _ in range(max(1, round(duration / dt))):
            self._tick(dt, com, zmp)


def _gait_plan(planner: OnlinePlanner, plan: OnlinePlan, following: OnlinePlan,
               timing: tuple[float, float]) -> FootstepPlan:
    """Step 1 of ``plan`` followed by ``following`` (which starts at its stance)."""
    poses = [plan.poses[0]] + [p for p in following.poses]
    apexes = [float(plan.apexes[0])] + [float(h) for h in following.apexes]
    return build_plan(planner.problem, poses, plan.first_foot, apexes, timing, {}, {})


def _bare_stance(plan: OnlinePlan) -> OnlinePlan:
    """A plan of no step standing on the stance after ``plan``'s first step."""
    return OnlinePlan(plan.poses[1:3].copy(), plan.first_foot ^ 1, np.zeros(0), "stance",
                      0.0, 0.0, 0, 0, 0, 0, 0)


def _no_initial_rest(gait: Any) -> Any:
    """The gait parameters with no rest before the first step.

    ``initial_rest`` is a field of :class:`~stairkit.robot.params.GaitParams` (older
    parameter files kept it in ``gait.extra``: both are handled).
    """
    if hasattr(gait, "initial_rest"):
        return replace(gait, initial_rest=0.0)
    return replace(gait, extra={**gait.extra, "initial_rest": 0.0})


def _step_gait(fplan: FootstepPlan, robot: Any, at_rest: bool, state: MpcState | None,
               stopping: bool) -> tuple[FootstepPlan, IsMpc, int, int, list[MpcState],
                                        MpcState]:
    """IS-MPC over step 0 of ``fplan`` (and the rest tail when ``stopping``).

    From rest the walk starts with the robot's initial rest; otherwise at the lift-off of
    step 0 (its initial double support was the previous step's) from ``state``.

    Returns:
        (plan, mpc, first tick, end tick, states of the ticks, state after the last).

    Raises:
        GaitError: If a QP is infeasible.
    """
    mpc = IsMpc(fplan, robot if at_rest else replace(robot, gait=_no_initial_rest(robot.gait)))
    delta = mpc.schedule.delta
    k0 = 0 if at_rest else round(robot.gait.double_support / delta)
    k1 = mpc.n_ticks + 1 if stopping else round(mpc.timeline.step_start(1) / delta)
    current = mpc.initial_state() if at_rest or state is None else state
    states = []
    for k in range(k0, k1):
        states.append(current)
        current = mpc.step(current, k).next_state
    return fplan, mpc, k0, k1, states, current


def run_online_walk(prepared: Any, robot: Any, mode: str = "kinematic",
                    budget: float | None = None, iterations: int | None = None,
                    seed: int = 0, max_steps: int = 200) -> OnlineWalk:
    """Walk a world on-line: the robot knows only the ground around its start feet.

    The gait of step j is IS-MPC on step j of the current plan P^j followed by the plan
    P^{j+1} computed during that step (its first stance is the one step j reaches), so
    that the preview across t_s^{j+1} is the footstep sequence actually walked. When
    P^{j+1} has no step the robot comes to rest at its subgoal (the rest tail) and the
    next gait starts from rest.

    Args:
        prepared: Loaded world (``world``; its map, events and goal are used).
        robot: The robot.
        mode: ``kinematic``.
        budget: Planner budget per step [s] (default T_ss + T_ds).
        iterations: Expansion iterations per invocation instead (deterministic planner).
        seed: Seed of the planner and of the camera noise.
        max_steps: Planner invocations before giving up.

    Raises:
        InputError: On an unknown mode.
        GaitError: If IS-MPC cannot realize a step.
    """
    if mode not in ONLINE_MODES:
        raise InputError(f"on-line walk mode {mode!r}: expected one of {', '.join(ONLINE_MODES)}")
    world, section = prepared.world, robot.section("online")
    online = OnlineParams.from_section(section)
    gait = robot.gait
    timing = (gait.single_support, gait.double_support)
    budget = sum(timing) if budget is None else budget
    walker = _Walker(world, robot, section, seed)
    truth, feet = walker.scene.truth, walker.scene.feet
    planner = OnlinePlanner(robot.planner, online, robot.foot_size, tuple(truth.origin),
                            truth.shape, truth.resolution, tuple(world.goal.center),
                            float(world.goal.radius), seed=seed)
    support = 0 if feet.support == "left" else 1
    poses = {0: np.array(feet.left), 1: np.array(feet.right)}
    stance = Stance(poses[1 - support], poses[support], support)
    walked, apexes, landing = [stance.swing, stance.support], [], []
    goal = (np.asarray(world.goal.center, dtype=np.float64), float(world.goal.radius))
    plan = planner.replan(stance, budget, walker.mapper.snapshot(), iterations)
    replan_s, kinds, still = [plan.time_s], [plan.kind], [False]
    state: MpcState | None = None
    at_rest, reached, gait_stops = True, False, 0
    for _ in range(max_steps):
        if plan.n_steps == 0:
            # No step: look once more, and after repeated fallbacks search without limit.
            walker.look()
            standstill = planner.fallbacks >= online.fallback_repeats
            plan = planner.replan(stance, None if standstill else budget,
                                  walker.mapper.snapshot(), iterations)
            replan_s.append(plan.time_s)
            kinds.append(plan.kind)
            still.append(standstill)
            walker.hold(max(plan.time_s, sum(timing)))
            if plan.n_steps == 0 and standstill:
                break
            continue
        # Invocation j on the snapshot of the step start (run before the step here).
        next_stance = _stance(plan)
        if np.hypot(*(next_stance.support[:2] - goal[0])) <= goal[1]:
            new_plan = _bare_stance(plan)
        else:
            new_plan = planner.replan(next_stance, budget, walker.mapper.snapshot(),
                                      iterations)
            replan_s.append(new_plan.time_s)
            kinds.append(new_plan.kind)
            still.append(False)
        stopping = new_plan.n_steps == 0
        try:
            step = _step_gait(_gait_plan(planner, plan, new_plan, timing), robot, at_rest,
                              state, stopping)
        except GaitError:
            if stopping:
                raise
            # IS-MPC cannot realize the preview: walk this step and stop on it; the new
            # plan starts from rest at the next step.
            stopping = True
            gait_stops += 1
            step = _step_gait(_gait_plan(planner, plan, _bare_stance(plan), timing), robot,
                              at_rest, state, stopping)
        fplan, mpc, k0, k1, states, state = step
        delta = mpc.schedule.delta
        walker.walk(_reference(mpc, fplan, range(k0, k1), states, delta), plan.subgoal[:3])
        landed = walker.rec["soles"][-1][plan.first_foot]
        landing.append(float(np.linalg.norm(landed[:3] - plan.poses[2, :3])))
        walked.append(plan.poses[2].copy())
        apexes.append(float(plan.apexes[0]))
        stance, plan, at_rest = next_stance, new_plan, stopping
        if np.hypot(*(stance.support[:2] - goal[0])) <= goal[1]:
            reached = True
            break
    meta = {"world": world.name, "world_sha256": world.sha256, "robot": robot.name,
            "planner": {"name": "online", "criterion": planner.problem.criterion,
                        "budget_s": budget, "seed": seed}}
    result = {"success": reached, "cost": float(len(apexes)), "replans": len(replan_s),
              "time_s": float(np.sum(replan_s)), "steps": len(apexes),
              "gait_stops": gait_stops}
    executed = build_plan(planner.problem, walked, 1 - support, apexes, timing, meta, result)
    rec = {k: np.array(v) for k, v in walker.rec.items()}
    n = len(rec["qpos"])
    return OnlineWalk(
        executed=executed, reached_goal=reached, replans=len(replan_s),
        replan_time_s=np.array(replan_s), plan_kinds=tuple(kinds), standstill=tuple(still),
        final_map=walker.mapper.snapshot(), mjcf=walker.mjcf, mode=mode,
        time=np.arange(n) * walker.rmodel.control.control_period, qpos=rec["qpos"],
        com=rec["com"], zmp=rec["zmp"], com_ref=rec["com_ref"], zmp_ref=rec["zmp"].copy(),
        soles=rec["soles"], force=np.zeros((n, 3)), landing_errors=np.array(landing))
