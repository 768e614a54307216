"""The steppable walk simulator: one control tick per :meth:`WalkSimulator.step`.

Kinematic controller at the control rate (100 Hz) driving MuJoCo physics at the robot's
physics time step (500 Hz), the servo set points interpolated linearly over the substeps.
Used by the off-line walk (:func:`stairkit.sim.run.run_walk`), the tests, and the on-line
walk, which feeds the footsteps as it plans them::

    scene = PhysicsScene.from_grid(emap, robot, world.start, rmodel.control)
    sim = WalkSimulator(scene, rmodel, SimOptions(mpc_loop="closed"))
    sim.feed(reference_of_step_0, mpc=mpc_0, mpc_tick=0)   # first chunk starts the walk
    while sim.ticks_left:
        state = sim.step()             # SimState: base pose, CoM, ZMP, soles, contacts
        if state.tick == replan_tick:  # append the plan of the next steps while walking
            sim.feed(reference_of_step_1, mpc=mpc_1, mpc_tick=k0)
        rgb = sim.render("head_camera", 240, 180)     # or use sim.model / sim.data
    sim.hold(ticks)                    # stand still (double support) when nothing is fed
    result = sim.result()              # WalkResult: recording, metrics, timing, fall

Per tick (physics mode): read the robot's state (ground-truth base pose standing in for
the localization of §3.4, optional Gaussian noise on it and on the joint encoders), the
ground reaction (centre of pressure as the measured ZMP), check for a fall
(:mod:`stairkit.sim.falls`), re-solve IS-MPC from the measured CoM (closed loop), run the
controller and step the physics. In ``kinematic`` mode the controller runs open loop and
its configuration is the robot's, with no physics.

Footstep indices count the walk's footsteps: the first swing foot's start footstep is 0,
the support foot's 1, and every touchdown takes the next index (the plan's numbering for
an off-line walk, the executed footsteps' for an on-line one).
"""

from __future__ import annotations

import math
import time as _time
from collections.abc import Callable
from dataclasses import replace

import mujoco
import numpy as np
import pinocchio as pin

from stairkit.control.controller import ControllerOptions, KinematicController
from stairkit.control.reference import WalkReference, hold_reference
from stairkit.errors import FallError, SimulationError
from stairkit.robot.joint_map import JointMap
from stairkit.robot.model import RobotModel, sole_geom_name
from stairkit.sim.camera import SceneCamera
from stairkit.sim.contacts import ContactModel, GroundForces, ground_forces
from stairkit.sim.event_clearance import WorldEvents
from stairkit.sim.falls import TIP_MARGIN, FallCheck, check_fall, geom_pair, support_hull_distance
from stairkit.sim.footsteps import FootstepTracker
from stairkit.sim.metrics import walk_metrics
from stairkit.sim.mpc_loop import MpcLoop, estimate_gain
from stairkit.sim.options import SimOptions, SimState, WalkFall, WalkResult
from stairkit.sim.perturb import apply_pushes, measured_configuration
from stairkit.sim.physics import PhysicsScene
from stairkit.sim.recording import Recorder
from stairkit.world.events import Trigger

__all__ = ["ControllerFactory", "WalkSimulator"]

#: Builds the controller from (robot model, reference, start configuration, options);
#: the on-line walk passes :class:`stairkit.sim.gaze.GazeController`.
ControllerFactory = Callable[[RobotModel, WalkReference, np.ndarray, ControllerOptions],
                             KinematicController]
_LOADED = 0.1  # fraction of the weight on a sole for it to count as loaded


class WalkSimulator:
    """One walk in one scene, advanced a control tick at a time.

    Args:
        scene: The compiled scene with the robot at its start (:class:`PhysicsScene`).
        rmodel: The robot model.
        options: Simulation options.
        controller: Controller factory (default :class:`KinematicController`).
        qpos: Start configuration (default ``scene.start_qpos``).
    """

    def __init__(self, scene: PhysicsScene, rmodel: RobotModel,
                 options: SimOptions | None = None,
                 controller: ControllerFactory | None = None,
                 qpos: np.ndarray | None = None) -> None:
        self.options = opts = options or SimOptions()
        self.rmodel = rmodel
        self.control = rmodel.control
        self.physics = opts.mode == "physics"
        self.mjcf = scene.mjcf
        self._factory = controller or KinematicController
        self._pdata = rmodel.model.createData()
        self._torso = rmodel.model.getFrameId(rmodel.torso_link)
        self._rng = np.random.default_rng(opts.seed)
        self._half = 0.5 * np.asarray(rmodel.robot.foot_size, dtype=np.float64)
        self._weight = rmodel.mass * 9.81
        self._omega = float(np.sqrt(9.81 / 0.757))
        self._bind(scene)
        self.data.qpos[:] = scene.start_qpos if qpos is None else qpos
        mujoco.mj_forward(self.model, self.data)
        self.ctl: KinematicController | None = None
        self._k = 0
        self._recorder = Recorder(opts.mode, self.model.nq)
        self._footsteps = FootstepTracker()
        self._tip_ticks = 0
        control = rmodel.control
        self._mpc = MpcLoop(opts.mpc_feedback if opts.mpc_feedback is not None else
                            estimate_gain(control.feedback.com_lag, control.control_period))
        self._events = WorldEvents()
        self._time = {"wall": 0.0, "control": 0.0, "physics": 0.0, "mpc": 0.0}
        self._fall: FallError | None = None
        self._camera = SceneCamera()
        self.state = self._read(0, 0.0)

    # ---------------------------------------------------------------- scene
    def _bind(self, scene: PhysicsScene) -> None:
        self.scene = scene
        self.model = scene.model
        self.data = mujoco.MjData(self.model)
        self.jmap = JointMap.build(self.model, self.rmodel)
        # The servo set points as a slice when the actuators are contiguous (they are in
        # every scene built here): a slice assignment per substep instead of a gather.
        act = self.jmap.actuator_index
        contiguous = len(act) > 0 and bool(np.all(np.diff(act) == 1))
        self._actuators: slice | np.ndarray = (
            slice(int(act[0]), int(act[-1]) + 1) if contiguous else act)
        soles = (sole_geom_name(self.rmodel, "left"), sole_geom_name(self.rmodel, "right"))
        self.contacts = ContactModel.build(self.model, scene.root_body, soles)
        torso = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, self.rmodel.torso_link)
        self._torso_body = torso if torso >= 0 else mujoco.mj_name2id(
            self.model, mujoco.mjtObj.mjOBJ_BODY, scene.root_body)

    def replace_scene(self, scene: PhysicsScene) -> None:
        """Continue in another scene of the same robot (a world event changed the terrain).

        The robot's state (configuration, velocities, servo set points, time) carries over.

        Raises:
            SimulationError: If the robot's configuration size differs.
        """
        if scene.model.nq != self.model.nq:
            raise SimulationError(f"replace_scene: the new scene has nq = {scene.model.nq}, "
                                  f"the walk {self.model.nq}")
        old = self.data
        self._bind(scene)
        for name in ("qpos", "qvel", "ctrl", "act", "qacc_warmstart"):
            getattr(self.data, name)[:] = getattr(old, name)
        self.data.time = old.time
        mujoco.mj_forward(self.model, self.data)
        self._camera.close()

    def schedule_event(self, time: float, scene: Callable[[], PhysicsScene],
                       when: Trigger | None = None) -> None:
        """Replace the scene by ``scene()`` at simulated ``time`` (a world event).

        ``when``: a progress event instead, applied once its trigger is met (footsteps
        landed, the soles' midpoint near a point, a delay after the event before it).
        """
        self._events.schedule(time, scene, when)

    @property
    def applied_events(self) -> tuple[float, ...]:
        """Scheduled times of the world events applied to the scene so far [s]."""
        return tuple(self._events.applied)

    @property
    def pending_events(self) -> int:
        """World events not applied yet (not due, trigger not met, or held back)."""
        return self._events.pending

    @property
    def events_held(self) -> tuple[tuple[float, float | None, str], ...]:
        """``(scheduled, applied, robot geom)`` of each held-back event [s] (None: not yet).

        In physics an event whose terrain would appear inside the robot is held back until
        the robot has left its place (:class:`~stairkit.sim.event_clearance.WorldEvents`).
        """
        return self._events.held

    # ---------------------------------------------------------------- feeding
    def feed(self, reference: WalkReference, mpc: object | None = None,
             mpc_tick: int = 0) -> None:
        """Append ``reference`` to what the robot walks (the first call starts the walk).

        Args:
            reference: Controller reference of the next steps (its own time from 0; it
                continues one period after what was fed before).
            mpc: The :class:`stairkit.gait.ismpc.IsMpc` that produced it; re-solved every
                tick in closed loop (``options.mpc_loop == "closed"``).
            mpc_tick: IS-MPC tick of ``reference``'s first sample.
        """
        start = 0 if self.ctl is None else len(self.ctl.reference)
        if self.ctl is None:
            q0 = self.jmap.from_mujoco(self.data.qpos, self.rmodel.model.nq)
            copy = replace(reference, **{f: getattr(reference, f).copy() for f in (
                "time", "com", "com_vel", "zmp", "left", "right", "support", "step")})
            self.ctl = self._factory(self.rmodel, copy, q0, ControllerOptions.from_control(
                self.control, feedback=self.physics,
                closed_mpc=self.physics and self.options.mpc_loop == "closed"))
            self.data.ctrl[self.jmap.actuator_index] = q0[self.rmodel.q_index]
        else:
            self.ctl.extend(reference)
        if mpc is not None:
            self._mpc.add(start, start + len(reference), mpc, int(mpc_tick))

    def hold(self, ticks: int) -> None:
        """Append ``ticks`` of standing still on the last fed sample (double support)."""
        if self.ctl is None:
            raise SimulationError("hold: feed a reference first")
        self.ctl.extend(hold_reference(self.ctl.reference, ticks))

    @property
    def ticks_left(self) -> int:
        """Ticks fed but not yet walked."""
        return 0 if self.ctl is None else len(self.ctl.reference) - self._k

    @property
    def tick(self) -> int:
        """Index of the next tick."""
        return self._k

    @property
    def fell(self) -> bool:
        """Whether the walk stopped on a fall."""
        return self._fall is not None

    # ---------------------------------------------------------------- state
    def _read(self, k: int, t: float, forces: GroundForces | None = None) -> SimState:
        model, pdata = self.rmodel.model, self._pdata
        if self.physics or self.ctl is None:
            # JointMap.from_mujoco and velocity_from_mujoco, with one rotation matrix.
            jm, qpos, qvel = self.jmap, self.data.qpos, self.data.qvel
            a, b = jm.free_qpos, jm.free_qvel
            q = np.zeros(model.nq)
            q[:3] = qpos[a:a + 3]
            w, x, y, z = qpos[a + 3:a + 7]
            norm = math.sqrt(w * w + x * x + y * y + z * z)
            q[3:7] = (x / norm, y / norm, z / norm, w / norm)
            q[jm.pin_q_index] = qpos[jm.qpos_index]
            rotation = pin.Quaternion(q[6], q[3], q[4], q[5]).toRotationMatrix()
            v = np.zeros(model.nv)
            v[:3] = rotation.T @ qvel[b:b + 3]
            v[3:6] = qvel[b + 3:b + 6]
            v[jm.pin_v_index] = qvel[jm.qvel_index]
        else:
            q = self.ctl.q_cmd.copy()
            v = np.zeros(model.nv)
            rotation = pin.Quaternion(q[6], q[3], q[4], q[5]).toRotationMatrix()
        # One forward pass (positions, velocities, CoM); then the frames.
        com = pin.centerOfMass(model, pdata, q, v, False).copy()
        pin.updateFramePlacements(model, pdata)
        com_vel = pdata.vcom[0].copy()
        soles = np.empty((2, 4))
        for foot, frame in enumerate((self.rmodel.left_sole, self.rmodel.right_sole)):
            placement = pdata.oMf[frame]
            soles[foot, :3] = placement.translation
            rot = placement.rotation
            soles[foot, 3] = np.arctan2(rot[1, 0], rot[0, 0])
        if forces is None:
            foot_force, zmp, other = np.zeros((2, 3)), np.full(3, np.nan), 0.0
        else:
            foot_force, zmp, other = forces.foot_force, forces.cop, forces.other_force
        if self.ctl is not None:
            self._footsteps.update(k, soles, self.ctl.reference)
        return SimState(
            tick=k, time=t, qpos=self.data.qpos.copy(), q=q, base_position=q[:3].copy(),
            base_rotation=rotation,
            com=com, com_vel=com_vel, zmp=zmp, soles=soles, foot_force=foot_force.copy(),
            loaded=foot_force[:, 2] > _LOADED * self._weight, footstep=self._footsteps.ids.copy(),
            other_force=float(other))

    def _check_fall(self, state: SimState, forces: GroundForces, com_ref: np.ndarray) -> None:
        fall = self.control.fall
        other = None
        if forces.other_contact and forces.other_force > fall.contact_force:
            other = geom_pair(self.model, forces.other_geom, forces.other_terrain)
        capture = state.com[:2] + state.com_vel[:2] / self._omega
        distance = support_hull_distance(capture, state.soles, state.loaded, self._half)
        self._tip_ticks = self._tip_ticks + 1 if distance > TIP_MARGIN else 0
        torso_z = self._pdata.oMf[self._torso].rotation[:, 2]
        check = FallCheck(state.time, state.com, com_ref, torso_z, other,
                          self._tip_ticks * self.ctl.dt if self.ctl else 0.0,
                          distance, self._footsteps.last_landing)
        check_fall(check, fall)

    # ---------------------------------------------------------------- stepping
    def step(self) -> SimState:
        """Advance one control tick.

        Returns:
            The state read at the start of the tick (before its command).

        Raises:
            WalkFall: The robot fell (physics mode with ``detect_falls``): the message
                names the time, the cause and the last footstep with its landing error;
                the walk so far is in ``result``.
            SimulationError: Nothing left to walk (``feed`` or ``hold`` first), or the
                physics diverged.
        """
        if self.ctl is None or self._k >= len(self.ctl.reference):
            raise SimulationError("WalkSimulator.step: no reference left (feed or hold)")
        if self._fall is not None:
            raise SimulationError("WalkSimulator.step: the robot fell")
        wall = _time.perf_counter()
        ctl, k = self.ctl, self._k
        ref = ctl.reference
        t = float(ref.time[k])
        if self._events.pending:
            last = self.state  # the previous tick's read-out: progress of the triggers
            mid = last.soles[:, :2].mean(axis=0)
            for scene in self._events.due(t, self.data.qpos if self.physics else None,
                                          max(int(last.footstep.max()) - 1, 0),
                                          (float(mid[0]), float(mid[1]))):
                self.replace_scene(scene)
        forces = ground_forces(self.model, self.data, self.contacts) if self.physics else None
        state = self._read(k, t, forces)
        self.state = state
        if self.physics and self.options.mpc_loop == "closed":
            clock = _time.perf_counter()
            self._mpc.tick(k, state.com, state.com_vel, ctl)
            self._time["mpc"] += _time.perf_counter() - clock
        zmp = state.zmp if self.physics else ref.zmp[k]
        self._recorder.append(
            time=t, qpos=state.qpos, com=state.com, com_vel=state.com_vel, zmp=zmp,
            com_ref=ref.com[k], zmp_ref=ref.zmp[k], soles=state.soles,
            sole_ref=np.stack([ref.left[k], ref.right[k]]), footstep=self._footsteps.ids,
            force=state.foot_force.sum(axis=0), foot_force=state.foot_force,
            other_force=state.other_force)
        if self.physics and self.options.detect_falls:
            assert forces is not None
            try:
                self._check_fall(state, forces, ref.com[k])
            except FallError as exc:
                self._fall = exc
                self._time["wall"] += _time.perf_counter() - wall
                raise WalkFall(str(exc), self.result()) from exc
        if self.physics:
            self._physics_tick(k, state, forces)
        else:
            clock = _time.perf_counter()
            ctl.step(k)
            self._time["control"] += _time.perf_counter() - clock
            self.jmap.to_mujoco(ctl.q_cmd, self.data.qpos)
            mujoco.mj_kinematics(self.model, self.data)
        self._k += 1
        self._time["wall"] += _time.perf_counter() - wall
        return state

    def _physics_tick(self, k: int, state: SimState, forces: GroundForces | None) -> None:
        assert self.ctl is not None
        opts = self.options
        q_meas = measured_configuration(state.q, state.base_rotation, opts, self._rng,
                                        self.rmodel.q_index)
        cop = None if forces is None else forces.cop
        zmp = cop if cop is not None and (math.isfinite(cop[0]) and math.isfinite(cop[1])
                                          and math.isfinite(cop[2])) else None
        idx = self._actuators
        previous = self.data.ctrl[idx].copy()  # (a slice is a view)
        clock = _time.perf_counter()
        if forces is None:
            self.ctl.step(k, q_meas, zmp, state.loaded)
        else:
            self.ctl.step(k, q_meas, zmp, state.loaded, forces.foot_force, forces.foot_cop)
        target = self.ctl.q_cmd[self.rmodel.q_index]
        tock = _time.perf_counter()
        self._time["control"] += tock - clock
        substeps = self.control.substeps
        model, data, ctrl = self.model, self.data, self.data.ctrl
        delta = (target - previous) / substeps
        pushes = opts.pushes
        for s in range(substeps):
            # Set points interpolated linearly over the substeps (the last one on target).
            ctrl[idx] = target if s == substeps - 1 else previous + delta * (s + 1)
            if pushes:
                apply_pushes(model, data, pushes, self._torso_body)
            mujoco.mj_step(model, data)
        self._time["physics"] += _time.perf_counter() - tock
        if not math.isfinite(float(self.data.qpos @ self.data.qpos)):
            raise SimulationError(f"t = {state.time:.2f} s: the physics diverged "
                                  "(non-finite state)")

    def run(self, progress: Callable[[float, float], None] | None = None) -> WalkResult:
        """Step until everything fed is walked.

        Args:
            progress: Called as ``progress(t, duration)`` every simulated second.

        Raises:
            WalkFall: The robot fell (its ``result`` holds the walk up to the fall).
        """
        assert self.ctl is not None
        every = int(round(1.0 / self.ctl.dt))
        while self.ticks_left:
            state = self.step()
            if progress is not None and state.tick % every == 0:
                progress(state.time, self.ctl.reference.duration)
        return self.result()

    def result(self) -> WalkResult:
        """The walk so far: recording, metrics, timing and fall."""
        rec = self._recorder.recording()
        fall = self._fall
        return WalkResult(
            recording=rec,
            metrics=walk_metrics(rec, self.rmodel.robot.foot_size,
                                 self.control.fall.contact_force),
            fall=None if fall is None else str(fall),
            fall_cause=getattr(fall, "cause", None) if fall is not None else None,
            wall_time=self._time["wall"], control_time=self._time["control"],
            physics_time=self._time["physics"], mpc_time=self._time["mpc"],
            mpc_loop=self.options.mpc_loop if self.physics else "open",
            mpc_fallbacks=self._mpc.fallbacks, events=self.applied_events,
            events_held=self.events_held)

    # ---------------------------------------------------------------- camera
    def render(self, camera: str = "head_camera", width: int = 320, height: int = 240,
               depth: bool = False) -> np.ndarray:
        """An image of a named camera of the scene from the simulated robot's state.

        Needs an OpenGL backend (``MUJOCO_GL=egl`` headless).

        Returns:
            (height, width, 3) uint8 RGB, or (height, width) depth [m] with ``depth``.

        Raises:
            SimulationError: If the camera is unknown or MuJoCo cannot render.
        """
        return self._camera.render(self.model, self.data, camera, width, height, depth)
