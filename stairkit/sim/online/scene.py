"""The simulated world of an on-line walk: scene, camera, mapper, clock and recording.

:class:`OnlineScene` is the MuJoCo scene of the world at a time with its head camera
(rebuilt when a world event comes: the terrain boxes come from the rasterized map, not
from patches), compiled by :meth:`~stairkit.sim.physics.PhysicsScene.from_grid`, the one
place that builds a walk's scene and applies the physics options. :class:`Walker` owns
the scene, the mapper and the simulated clock: it tracks a step's reference with the gaze
controller tick by tick (``kinematic`` mode: the robot's configuration is the
controller's output), stands still, takes a depth image every ``camera.period`` and fuses
it, applies the events whose time has come, and records the walk in the
:class:`~stairkit.sim.recording.WalkRecording` every walk result embeds. Every tick is
counted by the planner worker, so the ticks run while the planner thinks are known
(:class:`~stairkit.sim.online.timing.PlannerWorker`).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import mujoco
import numpy as np
import pinocchio as pin

from stairkit.control.controller import ControllerOptions
from stairkit.control.reference import SUPPORT_DOUBLE, WalkReference
from stairkit.errors import SceneError
from stairkit.maps.mapping import ElevationMapper
from stairkit.maps.rasterize import rasterize
from stairkit.robot.joint_map import JointMap
from stairkit.robot.model import load_robot_model
from stairkit.robot.online_params import OnlineSection
from stairkit.sim.footsteps import FootstepTracker
from stairkit.sim.gaze import GazeController
from stairkit.sim.online.timing import PlannerWorker, stand_while_planning
from stairkit.sim.physics import PhysicsScene
from stairkit.sim.recording import Recorder, WalkRecording
from stairkit.sim.rgbd import CameraParams, DepthCamera

__all__ = ["OnlineScene", "Walker"]


class OnlineScene:
    """MuJoCo scene of the world at a time, with its camera (rebuilt on events)."""

    def __init__(self, world: Any, robot: Any, rmodel: Any, at: float,
                 camera: CameraParams, seed: int) -> None:
        self.truth = rasterize(world, at=at)
        scene = PhysicsScene.from_grid(self.truth, robot, world.start, rmodel.control,
                                       name=world.name)
        if scene.start_feet is None:
            raise SceneError(f"scene {world.name!r}: no robot at a start stance")
        self.model = scene.model
        self.xml = scene.mjcf
        self.data = mujoco.MjData(self.model)
        self.start_qpos = scene.start_qpos
        self.feet: np.ndarray = scene.start_feet  # (2, 4) left, right (x, y, z, yaw)
        self.floor_z = scene.floor_z
        self.jmap = JointMap.build(self.model, rmodel)
        self.camera = DepthCamera(self.model, robot.camera_frame, camera, seed)

    def pose(self, q_pin: np.ndarray) -> None:
        """Put the robot at the Pinocchio configuration ``q_pin`` (kinematics, cameras)."""
        self.jmap.to_mujoco(q_pin, self.data.qpos)
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_camlight(self.model, self.data)


class Walker:
    """Mutable walk state: scene (rebuilt on events), mapper, clock, recordings."""

    def __init__(self, world: Any, robot: Any, section: OnlineSection, seed: int) -> None:
        self.world, self.robot, self.seed = world, robot, seed
        self.rmodel = load_robot_model(robot)
        self.camera = section.camera
        self.period = float(section.camera.period)
        self.scene = OnlineScene(world, robot, self.rmodel, 0.0, self.camera, seed)
        self.mjcf = self.scene.xml
        truth = self.scene.truth
        self.mapper = ElevationMapper(
            tuple(truth.origin), truth.shape, truth.resolution,
            replace(section.mapping, hole_z=self.scene.floor_z + 1.0))
        self.mapper.seed(truth, self.scene.feet[:, :2], float(section.known_radius))
        self.scene.data.qpos[:] = self.scene.start_qpos
        self.q = self.scene.jmap.from_mujoco(self.scene.data.qpos, self.rmodel.model.nq)
        self.scene.pose(self.q)
        self.events = sorted(float(e.at) for e in world.events)
        self.t = 0.0
        self.next_shot = 0.0
        self._recorder = Recorder("kinematic", self.scene.model.nq)
        self._footsteps = FootstepTracker()
        self._soles = self.feet.copy()
        self._last: tuple[np.ndarray, np.ndarray] | None = None  # (com_ref, zmp_ref)
        self._pdata = self.rmodel.model.createData()
        self.worker: PlannerWorker | None = None
        self.last: WalkReference | None = None
        self.look()

    @property
    def truth(self) -> Any:
        """The true elevation map of the world now (events applied)."""
        return self.scene.truth

    @property
    def feet(self) -> np.ndarray:
        """(2, 4) left and right start soles (x, y, z, yaw) [m, rad]."""
        return np.array(self.scene.feet, dtype=np.float64)

    @property
    def soles(self) -> np.ndarray:
        """(2, 4) left and right soles now (x, y, z, yaw) [m, rad]."""
        return self._soles

    def recording(self) -> WalkRecording:
        """The walk so far (``kinematic``: the ZMP is the reference's, no forces)."""
        return self._recorder.recording()

    def look(self) -> None:
        """Fuse one depth image of the current scene into the map."""
        self.mapper.integrate_scan(self.scene.camera.scan(self.scene.data))

    def _tick(self, dt: float, com: np.ndarray, zmp: np.ndarray,
              reference: WalkReference | None = None, k: int = 0) -> None:
        while self.events and self.events[0] <= self.t:
            self.scene.camera.close()  # its OpenGL context (renderer backend)
            self.scene = OnlineScene(self.world, self.robot, self.rmodel,
                                     self.events.pop(0), self.camera, self.seed)
        self.scene.pose(self.q)
        if self.t >= self.next_shot - 1e-9:
            self.look()
            self.next_shot += self.period
        com_now = pin.centerOfMass(self.rmodel.model, self._pdata, self.q).copy()
        pin.framesForwardKinematics(self.rmodel.model, self._pdata, self.q)
        soles = np.empty((2, 4))
        for i, frame in enumerate((self.rmodel.left_sole, self.rmodel.right_sole)):
            placement = self._pdata.oMf[frame]
            soles[i, :3] = placement.translation
            soles[i, 3] = np.arctan2(placement.rotation[1, 0], placement.rotation[0, 0])
        self._soles = soles
        if reference is not None:
            self._footsteps.update(k, soles, reference)
            sole_ref = np.stack([reference.left[k], reference.right[k]])
        else:
            sole_ref = soles
        com = np.asarray(com, dtype=np.float64)
        zmp = np.asarray(zmp, dtype=np.float64)
        self._last = (com, zmp)
        self._recorder.append(
            time=self._recorder.n * self.rmodel.control.control_period,
            qpos=self.scene.data.qpos, com=com_now, com_vel=np.zeros(3), zmp=zmp,
            com_ref=com, zmp_ref=zmp, soles=soles, sole_ref=sole_ref,
            footstep=self._footsteps.ids, force=np.zeros(3), foot_force=np.zeros((2, 3)),
            other_force=0.0)
        self.t += dt
        if self.worker is not None:
            self.worker.tick()

    def walk(self, reference: WalkReference, target: np.ndarray) -> None:
        """Track ``reference`` with the gaze on ``target``, tick by tick."""
        ctl = GazeController(self.rmodel, reference, self.q,
                             ControllerOptions.from_control(self.rmodel.control, feedback=False))
        ctl.target = target
        self.last = reference
        for k in range(len(reference)):
            self.q = ctl.step(k).copy()
            self._tick(reference.period, reference.com[k], reference.zmp[k], reference, k)

    def standing(self, ticks: int) -> WalkReference | None:
        """``ticks`` of double support on the last sample walked (None before any)."""
        last = self.last
        if last is None:
            return None

        def repeat(a: np.ndarray) -> np.ndarray:
            return np.repeat(a[-1:], ticks, axis=0)

        return WalkReference(
            time=np.arange(ticks) * last.period, com=repeat(last.com),
            com_vel=np.zeros((ticks, 3)), zmp=repeat(last.zmp), left=repeat(last.left),
            right=repeat(last.right), support=np.full(ticks, SUPPORT_DOUBLE, dtype=np.int8),
            step=repeat(last.step), swings=last.swings)

    def hold(self, duration: float, target: np.ndarray | None = None) -> None:
        """Stand still for ``duration`` [s], looking at ``target`` (world, [m]) if given."""
        ticks = max(2, round(duration / self.rmodel.control.control_period))
        reference = self.standing(ticks) if target is not None else None
        if reference is None or target is None:
            for _ in range(ticks):
                self._stand_tick()
            return
        self.walk(reference, target)

    def hold_while(self, worker: PlannerWorker, duration: float, deterministic: bool,
                   target: np.ndarray | None = None) -> None:
        """Stand still for ``duration`` [s], and on while ``worker`` is busy.

        Args:
            worker: The planner worker.
            duration: Shortest standing time [s].
            deterministic: Stand exactly ``duration`` (``--iterations`` runs: the caller
                then waits for the planner, so the walk does not depend on its speed);
                otherwise stand on in real time (the simulated clock kept at the wall
                clock) until the planner is done, as a robot standing while it searches.
            target: Where the camera looks meanwhile (world, [m]); None: it stays still.
        """
        stand_while_planning(self, worker, duration, deterministic,
                             self.rmodel.control.control_period * 10, target)

    def _stand_tick(self) -> None:
        if self._last is not None:
            com, zmp = self._last
        else:  # standing still before the first plan: static balance, ZMP under the CoM
            com = pin.centerOfMass(self.rmodel.model, self._pdata, self.q).copy()
            pin.framesForwardKinematics(self.rmodel.model, self._pdata, self.q)
            ground = min(self._pdata.oMf[f].translation[2]
                         for f in (self.rmodel.left_sole, self.rmodel.right_sole))
            zmp = np.array([com[0], com[1], ground])
        self._tick(self.rmodel.control.control_period, com, zmp)
