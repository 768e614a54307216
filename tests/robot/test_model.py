"""The HRP-4-like robot loads identically in yourdfpy, Pinocchio and MuJoCo."""

from __future__ import annotations

import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from stairkit.errors import RobotError
from stairkit.robot import load_robot
from stairkit.robot.model import (
    FREEJOINT_NAME,
    load_robot_model,
    mujoco_link_masses,
    pinocchio_link_masses,
    robot_mjspec,
    urdf_link_masses,
)


@pytest.fixture(scope="module")
def robot():
    return load_robot("hrp4")


@pytest.fixture(scope="module")
def mjmodel(robot):
    return robot_mjspec(robot).compile()


def test_masses_agree_in_three_libraries(robot, mjmodel):
    urdf = urdf_link_masses(robot.urdf_path)
    pinm = pinocchio_link_masses(load_robot_model(robot).model)
    mjm = mujoco_link_masses(mjmodel)
    assert set(urdf) == set(pinm) == set(mjm)
    for name, mass in urdf.items():
        assert pinm[name] == pytest.approx(mass)
        assert mjm[name] == pytest.approx(mass)
    total = sum(urdf.values())
    assert 37.0 < total < 41.0  # HRP-4: about 39 kg
    assert load_robot_model(robot).mass == pytest.approx(total)
    assert mjmodel.body_mass.sum() == pytest.approx(total)


def test_dof_layout(robot, mjmodel):
    rmodel = load_robot_model(robot)
    names = rmodel.joint_names
    for side in "lr":
        for j in ("hip_y", "hip_r", "hip_p", "knee", "ankle_p", "ankle_r"):
            assert f"{side}_{j}" in names
    assert {"waist_y", "waist_p", "neck_y", "neck_p"} <= set(names)
    assert sum(n.startswith(("l_shoulder", "l_elbow")) for n in names) == 4
    assert rmodel.model.nq == 7 + len(names)
    assert mjmodel.nq == rmodel.model.nq and mjmodel.nu == len(names)
    assert mjmodel.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
    assert mjmodel.joint(0).name == FREEJOINT_NAME


def _primitive_inertia(mass, geom):
    kind = geom.tag
    if kind == "box":
        sx, sy, sz = (float(v) for v in geom.get("size").split())
        return mass / 12 * np.array([sy**2 + sz**2, sx**2 + sz**2, sx**2 + sy**2])
    if kind == "cylinder":
        r, h = float(geom.get("radius")), float(geom.get("length"))
        i = mass * (3 * r**2 + h**2) / 12
        return np.array([i, i, mass * r**2 / 2])
    r = float(geom.get("radius"))
    return np.full(3, 0.4 * mass * r**2)


def test_primitive_geometry_and_consistent_inertias(robot):
    root = ET.parse(robot.urdf_path).getroot()
    assert not list(root.iter("mesh"))
    for link in root.iter("link"):
        inertial = link.find("inertial")
        if inertial is None:
            continue
        mass = float(inertial.find("mass").get("value"))
        geoms = link.findall("collision/geometry/*")
        assert len(geoms) == 1 and geoms[0].tag in ("box", "cylinder", "sphere")
        assert link.find("collision/origin").get("xyz") == inertial.find("origin").get("xyz")
        el = inertial.find("inertia")
        diag = np.array([float(el.get(k)) for k in ("ixx", "iyy", "izz")])
        np.testing.assert_allclose(diag, _primitive_inertia(mass, geoms[0]), rtol=1e-4)


def test_sole_frames_match_robot_file(robot):
    rmodel = load_robot_model(robot)
    model = rmodel.model
    data = model.createData()
    q = pin.neutral(model)
    pin.framesForwardKinematics(model, data, q)
    for frame in (robot.left_sole_frame, robot.right_sole_frame):
        fid = model.getFrameId(frame)
        sole = data.oMf[fid]
        np.testing.assert_allclose(sole.rotation, np.eye(3), atol=1e-12)
        # The sole frame is the centre of the bottom face of its foot's collision box.
        link = next(f for f in model.frames if f.name == f"{frame[0]}_foot")
        foot = data.oMf[model.getFrameId(link.name)]
        box = next(lk for lk in ET.parse(robot.urdf_path).getroot().iter("link")
                   if lk.get("name") == link.name)
        size = [float(v) for v in box.find("collision/geometry/box").get("size").split()]
        centre = [float(v) for v in box.find("collision/origin").get("xyz").split()]
        assert size[:2] == pytest.approx(list(robot.foot_size))
        bottom = foot.act(np.array([centre[0], centre[1], centre[2] - size[2] / 2]))
        np.testing.assert_allclose(sole.translation, bottom, atol=1e-12)
    assert model.existFrame(robot.camera_frame)


def test_mujoco_sites_and_camera_at_pinocchio_frames(robot, mjmodel):
    rmodel = load_robot_model(robot)
    data = mujoco.MjData(mjmodel)
    mujoco.mj_forward(mjmodel, data)
    pdata = rmodel.model.createData()
    q = pin.neutral(rmodel.model)
    q[:3] = data.qpos[:3]
    pin.framesForwardKinematics(rmodel.model, pdata, q)
    for frame in (robot.left_sole_frame, robot.right_sole_frame):
        np.testing.assert_allclose(data.site(frame).xpos,
                                   pdata.oMf[rmodel.model.getFrameId(frame)].translation,
                                   atol=1e-9)
    cam = data.cam(robot.camera_frame)
    np.testing.assert_allclose(cam.xpos, pdata.oMf[rmodel.camera].translation, atol=1e-9)
    # MuJoCo cameras look along their -z: that is the camera frame's +x (forward).
    np.testing.assert_allclose(-cam.xmat.reshape(3, 3)[:, 2], [1.0, 0.0, 0.0], atol=1e-9)


def test_com_height_in_nominal_posture(robot):
    rmodel = load_robot_model(robot)
    model = rmodel.model
    data = model.createData()
    com = pin.centerOfMass(model, data, rmodel.q_nominal)
    pin.framesForwardKinematics(model, data, rmodel.q_nominal)
    sole_z = data.oMf[rmodel.left_sole].translation[2]
    assert com[2] - sole_z == pytest.approx(robot.gait.com_height, abs=0.01)
    assert robot.gait.com_height == pytest.approx(0.757, abs=1e-3)
    knee = rmodel.q_nominal[rmodel.q_index[rmodel.joint_names.index("l_knee")]]
    assert knee > 0.5  # knees bent: away from the stretched-leg singularity


def test_loader_takes_any_robot_folder(tmp_path: Path):
    src = load_robot("hrp4").folder
    folder = tmp_path / "hrp4_copy"
    shutil.copytree(src, folder)
    text = (folder / "robot.yaml").read_text().replace("name: hrp4", "name: twin")
    (folder / "robot.yaml").write_text(text)
    twin = load_robot(str(folder))
    assert twin.name == "twin"
    model = robot_mjspec(twin).compile()
    assert model.nq == load_robot_model(twin).model.nq


def test_missing_sole_frame_is_a_robot_error(tmp_path: Path):
    folder = tmp_path / "bad"
    shutil.copytree(load_robot("hrp4").folder, folder)
    text = (folder / "robot.yaml").read_text().replace("left_frame: l_sole", "left_frame: nope")
    (folder / "robot.yaml").write_text(text)
    with pytest.raises(RobotError, match="nope"):
        load_robot_model(load_robot(str(folder)))
