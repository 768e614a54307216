"""The on-line walk driven by the steppable :class:`~stairkit.sim.simulator.WalkSimulator`.

:class:`SimWalker` has the interface of :class:`~stairkit.sim.online.scene.Walker` (clock,
mapper, true map, ``walk``/``hold``/``hold_while``) but the robot is the simulator's: in
``physics`` mode MuJoCo simulates it under the same controller as the off-line walk
(:class:`~stairkit.sim.gaze.GazeController`, the kinematic controller with its head task
aimed at the subgoal), the depth camera renders from the simulated robot's head, world
events replace the simulator's scene at their time, and a fall ends the walk
(:class:`~stairkit.sim.options.WalkFall`). Each step's reference is fed to the simulator
as it is generated (:meth:`WalkSimulator.feed`) and walked tick by tick.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import mujoco
import numpy as np
import pinocchio as pin

from stairkit.control.reference import SUPPORT_DOUBLE, WalkReference
from stairkit.maps.mapping import ElevationMapper
from stairkit.maps.rasterize import rasterize, rasterize_patches
from stairkit.robot.model import load_robot_model
from stairkit.robot.online_params import OnlineSection
from stairkit.sim.gaze import GazeController
from stairkit.sim.online.timing import PlannerWorker, stand_while_planning
from stairkit.sim.options import SimOptions, WalkResult
from stairkit.sim.physics import PhysicsScene
from stairkit.sim.recording import WalkRecording
from stairkit.sim.rgbd import DepthCamera
from stairkit.sim.run import event_scenes
from stairkit.sim.simulator import WalkSimulator

__all__ = ["SimWalker"]


def _gaze(target: list[np.ndarray | None]) -> Any:
    """Controller factory: a :class:`GazeController` looking at ``target[0]``."""

    def build(rmodel: Any, reference: WalkReference, q0: np.ndarray, options: Any) -> Any:
        ctl = GazeController(rmodel, reference, q0, options)
        ctl.target = target[0]
        return ctl

    return build


class SimWalker:
    """The simulated robot of an on-line walk, its camera, mapper and clock.

    Args:
        world: The world (map, start, events).
        robot: The robot.
        section: The robot's ``online`` block.
        seed: Seed of the camera noise.
        mode: ``physics`` or ``kinematic`` (the simulator's modes).
    """

    def __init__(self, world: Any, robot: Any, section: OnlineSection, seed: int,
                 mode: str = "physics") -> None:
        self.world, self.robot = world, robot
        self.rmodel = load_robot_model(robot)
        self.params = section.camera
        self.period = float(section.camera.period)
        self.seed = seed
        truth = rasterize(world, at=0.0)
        scene = PhysicsScene.from_grid(truth, robot, world.start, self.rmodel.control,
                                       name=world.name)
        self._target: list[np.ndarray | None] = [None]
        self.sim = WalkSimulator(scene, self.rmodel, SimOptions(mode=mode, seed=seed),
                                 controller=_gaze(self._target))
        for at, build, when in event_scenes(world, robot, self.rmodel.control):
            self.sim.schedule_event(at, build, when)
        self.mjcf = scene.mjcf
        self.truth_events = 0  # events applied to the true map
        self.truth = truth
        self.mapper = ElevationMapper(
            tuple(truth.origin), truth.shape, truth.resolution,
            replace(section.mapping, hole_z=scene.floor_z + 1.0))
        feet = np.asarray(scene.start_feet)
        self.mapper.seed(truth, feet[:, :2], float(section.known_radius))
        self.feet = feet
        self.camera = DepthCamera(self.sim.model, robot.camera_frame, self.params, seed)
        self.t = 0.0
        self.next_shot = 0.0
        self.worker: PlannerWorker | None = None
        self.soles = feet.copy()
        self.last: WalkReference | None = None
        self.look()

    @property
    def dt(self) -> float:
        """Control period [s]."""
        return float(self.rmodel.control.control_period)

    def look(self) -> None:
        """Fuse one depth image from the simulated robot's head into the map."""
        if self.camera.model is not self.sim.model:  # an event replaced the scene
            self.camera.close()
            self.camera = DepthCamera(self.sim.model, self.robot.camera_frame, self.params,
                                      self.seed)
        mujoco.mj_camlight(self.sim.model, self.sim.data)
        self.mapper.integrate_scan(self.camera.scan(self.sim.data))

    def _update_truth(self) -> None:
        passed = len(self.sim.applied_events)  # an event held back (robot inside) is not yet
        if passed != self.truth_events:
            self.truth_events = passed
            self.truth = rasterize_patches(self.world.map, self.world.patches_after(passed))

    def _run(self, ticks: int) -> None:
        for _ in range(ticks):
            state = self.sim.step()  # WalkFall propagates: the walk ends on a fall
            self.soles = state.soles
            self.t = state.time + self.dt
            self._update_truth()
            if self.t >= self.next_shot - 1e-9:
                self.look()
                self.next_shot += self.period
            if self.worker is not None:
                self.worker.tick()

    def walk(self, reference: WalkReference, target: np.ndarray) -> None:
        """Feed ``reference`` and walk it, the gaze on ``target`` (world, [m])."""
        self._target[0] = np.asarray(target, dtype=np.float64)
        self.sim.feed(reference)
        if self.sim.ctl is not None:
            self.sim.ctl.target = self._target[0]  # type: ignore[attr-defined]
        self.last = reference
        self._run(len(reference))

    def standing(self, ticks: int) -> WalkReference:
        """``ticks`` of double support on the last sample fed (the start stance at first)."""
        last = self.last
        if last is None:
            q = self.sim.jmap.from_mujoco(self.sim.data.qpos, self.rmodel.model.nq)
            data = self.rmodel.model.createData()
            com = pin.centerOfMass(self.rmodel.model, data, q).copy()
            mid = self.feet[:, :3].mean(axis=0)
            rows = {"com": com[None], "zmp": mid[None], "left": self.feet[:1],
                    "right": self.feet[1:2], "step": np.array([-1])}
            period = self.dt
        else:
            rows = {"com": last.com[-1:], "zmp": last.zmp[-1:], "left": last.left[-1:],
                    "right": last.right[-1:], "step": last.step[-1:]}
            period = last.period
        return WalkReference(
            time=np.arange(ticks) * period, com=np.repeat(rows["com"], ticks, axis=0),
            com_vel=np.zeros((ticks, 3)), zmp=np.repeat(rows["zmp"], ticks, axis=0),
            left=np.repeat(rows["left"], ticks, axis=0),
            right=np.repeat(rows["right"], ticks, axis=0),
            support=np.full(ticks, SUPPORT_DOUBLE, dtype=np.int8),
            step=np.repeat(rows["step"], ticks, axis=0),
            swings=last.swings if last is not None else ())

    def hold(self, duration: float, target: np.ndarray | None = None) -> None:
        """Stand still for ``duration`` [s], looking at ``target`` (or where it looked)."""
        ticks = max(2, round(duration / self.dt))
        if target is not None:
            self._target[0] = np.asarray(target, dtype=np.float64)
        reference = self.standing(ticks)
        self.sim.feed(reference)
        if self.sim.ctl is not None:
            self.sim.ctl.target = self._target[0]  # type: ignore[attr-defined]
        self.last = reference
        self._run(ticks)

    def hold_while(self, worker: PlannerWorker, duration: float, deterministic: bool,
                   target: np.ndarray | None = None) -> None:
        """Stand ``duration`` [s], and on in real time while ``worker`` is busy.

        As :meth:`stairkit.sim.online.scene.Walker.hold_while`.
        """
        stand_while_planning(self, worker, duration, deterministic, self.dt * 10, target)

    def result(self) -> WalkResult:
        """The simulator's walk so far (recording, metrics, fall)."""
        return self.sim.result()

    def recording(self) -> WalkRecording:
        """The simulator's recording of the walk so far."""
        return self.sim.result().recording
