"""The simulated walk: kinematic controller at 100 Hz driving MuJoCo physics at 500 Hz.

Per control tick: read the robot's state (ground-truth base pose standing in for the
localization of §3.4, optional Gaussian noise on it; joint encoders), the ground reaction
(centre of pressure as the measured ZMP), check for a fall, run the controller, and step
the physics with the servo set points interpolated linearly over the substeps. In
``kinematic`` mode the controller runs open loop and its configuration is recorded, with
no physics.
"""

from __future__ import annotations

import time as _time
from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import numpy as np
import pinocchio as pin

from stairkit.control.controller import ControllerOptions, KinematicController
from stairkit.control.reference import WalkReference
from stairkit.errors import FallError, SimulationError
from stairkit.robot.joint_map import JointMap
from stairkit.robot.model import RobotModel, apply_physics_options, sole_geom_name
from stairkit.sim.contacts import ContactModel, ground_forces
from stairkit.sim.falls import FallCheck, check_fall
from stairkit.sim.metrics import SimulationResult, finish_result

__all__ = ["MODES", "SimOptions", "WalkFall", "simulate_walk"]

#: Simulation modes.
MODES = ("physics", "kinematic")
_SETTLE_TICKS = 10  # ticks after touchdown before a landed foot is checked


class WalkFall(FallError):
    """A fall, with the walk recorded up to it (``result``)."""

    def __init__(self, message: str, result: SimulationResult) -> None:
        super().__init__(message)
        self.result = result


@dataclass(frozen=True)
class SimOptions:
    """Options of a simulated walk.

    Attributes:
        mode: ``physics`` or ``kinematic``.
        base_noise: Standard deviation of the noise on the measured base position [m]
            and orientation [rad] (localization error); 0 for ground truth.
        seed: Seed of the noise.
        detect_falls: Raise on a fall (physics mode).
        push: Optional external push ``(t_start, duration, fx, fy, fz)`` on the robot's
            base [s, s, N, N, N] (tests of the fall detector).
    """

    mode: str = "physics"
    base_noise: float = 0.0
    seed: int = 0
    detect_falls: bool = True
    push: tuple[float, float, float, float, float] | None = None


def _contact_indices(reference: WalkReference, timeline: object,
                     feet_of_plan: list[str]) -> np.ndarray:
    """(T, 2) footstep index of the left/right sole when in contact, else -1."""
    out = np.full((len(reference), 2), -1, dtype=np.int64)
    for k, t in enumerate(reference.time):
        for index in timeline.stance_indices(float(t)):  # type: ignore[attr-defined]
            out[k, 0 if feet_of_plan[index] == "left" else 1] = index
    return out


def simulate_walk(model: mujoco.MjModel, qpos_start: np.ndarray, rmodel: RobotModel,
                  reference: WalkReference, timeline: object, root_body: str,
                  options: SimOptions | None = None,
                  progress: Callable[[float, float], None] | None = None) -> SimulationResult:
    """Walk the reference in the scene ``model``.

    Args:
        model: Compiled scene (terrain and robot; the robot's free joint first). Its
            options are set to the robot's physics time step and integrator.
        qpos_start: Start configuration (nq,), the robot standing on the first stance.
        rmodel: The robot model.
        reference: Controller reference of the walk.
        timeline: The walk's :class:`stairkit.gait.timeline.Timeline`.
        root_body: Name of the robot's floating-base body in ``model``.
        options: Simulation options.
        progress: Called as ``progress(t, duration)`` every simulated second.

    Returns:
        The recorded walk and its metrics.

    Raises:
        WalkFall: The robot fell (the message names the time and the cause).
        SimulationError: The physics diverged or the model lacks the robot.
    """
    opts = options or SimOptions()
    if opts.mode not in MODES:
        raise SimulationError(f"mode {opts.mode!r}: expected one of {', '.join(MODES)}")
    control = rmodel.control
    physics = opts.mode == "physics"
    apply_physics_options(model, control)
    data = mujoco.MjData(model)
    jmap = JointMap.build(model, rmodel)
    sole_geoms = (sole_geom_name(rmodel, "left"), sole_geom_name(rmodel, "right"))
    contacts = ContactModel.build(model, root_body, sole_geoms)
    data.qpos[:] = qpos_start
    mujoco.mj_forward(model, data)
    q_start = jmap.from_mujoco(data.qpos, rmodel.model.nq)
    ctl = KinematicController(rmodel, reference, q_start,
                              ControllerOptions.from_control(control, feedback=physics))
    data.ctrl[jmap.actuator_index] = q_start[rmodel.q_index]
    pdata = rmodel.model.createData()
    torso = rmodel.model.getFrameId(rmodel.torso_link)
    base_body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, root_body)
    in_contact = _contact_indices(reference, timeline, [f.foot for f in
                                                        timeline.plan.footsteps])  # type: ignore[attr-defined]
    plan_poses = timeline.plan.poses()  # type: ignore[attr-defined]
    rng = np.random.default_rng(opts.seed)
    n = len(reference)
    substeps = control.substeps
    rec = {
        "qpos": np.zeros((n, model.nq)), "com": np.zeros((n, 3)), "zmp": np.full((n, 3), np.nan),
        "force": np.zeros((n, 3)), "soles": np.zeros((n, 2, 4)),
    }
    since_touchdown = np.zeros(2, dtype=np.int64)
    brush_ticks, brush_peak, brush_first = 0, 0.0, None
    control_time = physics_time = 0.0
    lowest = np.zeros(2)
    half_sole = 0.5 * np.asarray(rmodel.robot.foot_size, dtype=np.float64)
    wall_start = _time.perf_counter()
    fall: FallError | None = None
    k = 0
    for k in range(n):
        t = float(reference.time[k])
        q_meas = jmap.from_mujoco(data.qpos, rmodel.model.nq)
        pin.framesForwardKinematics(rmodel.model, pdata, q_meas)
        com = pin.centerOfMass(rmodel.model, pdata, q_meas)
        rec["qpos"][k] = data.qpos
        rec["com"][k] = com
        for foot, frame in enumerate((rmodel.left_sole, rmodel.right_sole)):
            placement = pdata.oMf[frame]
            tilt = placement.rotation[2]
            lowest[foot] = placement.translation[2] - abs(tilt[0]) * half_sole[0] \
                - abs(tilt[1]) * half_sole[1]
            rec["soles"][k, foot, :3] = placement.translation
            rot = placement.rotation
            rec["soles"][k, foot, 3] = np.arctan2(rot[1, 0], rot[0, 0])
        if not physics:
            rec["zmp"][k] = reference.zmp[k]
            tick = _time.perf_counter()
            ctl.step(k)
            control_time += _time.perf_counter() - tick
            q_next = ctl.q_cmd
            jmap.to_mujoco(q_next, data.qpos)
            mujoco.mj_kinematics(model, data)
            continue
        forces = ground_forces(model, data, contacts)
        rec["zmp"][k] = forces.cop
        rec["force"][k] = forces.force
        since_touchdown = np.where(in_contact[k] >= 0, since_touchdown + 1, 0)
        if opts.detect_falls:
            landed = tuple(
                (("left", "right")[f], rec["soles"][k, f, :3], plan_poses[in_contact[k, f], :3],
                 int(in_contact[k, f]), lowest[f])
                for f in range(2) if in_contact[k, f] >= 0 and since_touchdown[f] > _SETTLE_TICKS)
            bearing = forces.other_contact and forces.other_force > control.fall.contact_force
            if forces.other_contact:
                brush_ticks += 1
                brush_peak = max(brush_peak, forces.other_force)
                if brush_first is None:
                    brush_first = f"{_geom_pair(model, forces.other_geom, forces.other_terrain)}" \
                        f" at t = {t:.2f} s"
            other = _geom_pair(model, forces.other_geom, forces.other_terrain) \
                if bearing else None
            check = FallCheck(t, com, reference.com[k], pdata.oMf[torso].rotation[:, 2], other,
                              landed)
            try:
                check_fall(check, control.fall)
            except FallError as exc:
                fall = exc
                break
        if opts.base_noise > 0.0:
            q_meas = q_meas.copy()
            q_meas[:3] += rng.normal(0.0, opts.base_noise, 3)
            rot = pin.Quaternion(q_meas[6], q_meas[3], q_meas[4], q_meas[5]).toRotationMatrix()
            rot = rot @ pin.exp3(rng.normal(0.0, opts.base_noise, 3))
            q_meas[3:7] = pin.Quaternion(rot).coeffs()
        zmp_meas = forces.cop if np.all(np.isfinite(forces.cop)) else None
        previous = data.ctrl[jmap.actuator_index].copy()
        tick = _time.perf_counter()
        ctl.step(k, q_meas, zmp_meas)
        target = ctl.joint_command()
        tock = _time.perf_counter()
        control_time += tock - tick
        push = opts.push
        for s in range(substeps):
            data.ctrl[jmap.actuator_index] = previous + (target - previous) * (s + 1) / substeps
            if push is not None:
                active = push[0] <= data.time < push[0] + push[1]
                data.xfrc_applied[base_body, :3] = push[2:] if active else 0.0
            mujoco.mj_step(model, data)
        physics_time += _time.perf_counter() - tock
        if not np.all(np.isfinite(data.qpos)):
            raise SimulationError(f"t = {t:.2f} s: the physics diverged (non-finite state)")
        if progress is not None and k % int(round(1.0 / reference.period)) == 0:
            progress(t, reference.duration)
    wall = _time.perf_counter() - wall_start
    last = k if fall is not None else n
    result = finish_result(opts.mode, reference, plan_poses, in_contact, rec, last, wall,
                           brushes=(brush_ticks * reference.period, brush_peak, brush_first),
                           split=(control_time, physics_time))
    if fall is not None:
        raise WalkFall(str(fall), result)
    return result


def _geom_pair(model: mujoco.MjModel, robot_geom: int, terrain_geom: int) -> str:
    """``<robot geom> (on <terrain geom>)`` for fall messages."""
    def name(i: int) -> str:
        return mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, i) or f"geom {i}"

    if terrain_geom < 0:
        return name(robot_geom)
    top = float(model.geom_pos[terrain_geom][2] + model.geom_size[terrain_geom][2])
    return f"{name(robot_geom)} ({name(terrain_geom)}, top at z = {top:.2f} m)"
